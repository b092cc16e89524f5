# Helpers of rules/friction.smk: Coulomb friction switched on for the default's packings, or
# packings made with friction.

FRICTION = config["friction"]
#: mu = 0, the default's engine, is every comparison's reference
FR_MU = {label(m): float(m) for m in sorted({0.0, *FRICTION["coefficients"]})}
#: the case sets (protocol, mu label): mu = 0 once, the default's packings, as switched_on
FR_CASES = [("switched_on", label(0.0))] + [
    (p, m) for p in FRICTION["protocols"] for m in FR_MU if FR_MU[m] > 0.0
]
FR_PROTOCOLS = sorted({p for p, _ in FR_CASES})
FR_DELTA0 = {label(d): d for d in FRICTION["delta0"]}
FR_SEEDS = {str(s): s for s in FRICTION["seeds"]}

#: fronts after the piston stops (friction.coasting; none without it)
COASTING = FRICTION.get("coasting")
CO_DELTA0 = {label(d): d for d in COASTING["delta0"]} if COASTING else {}
CO_SEEDS = {str(s): s for s in COASTING["seeds"]} if COASTING else {}
#: the page's figures flagged for snakemake's report: {file stem: its caption's}
FRICTION_FIGURES = (
    {f"{kind}_{p}": kind for p in FR_PROTOCOLS for kind in ("speed_ratio", "shares")}
    | {"packings": "packings"}
    | ({"coasting": "coasting"} if COASTING else {})
)

# the study runs on the default's packings: each of its delta0 and seeds must be one of them
for key, values, known in (
    ("delta0", FR_DELTA0, DELTA0),
    ("seeds", FR_SEEDS, SEEDS),
    ("coasting.delta0", CO_DELTA0, DELTA0),
    ("coasting.seeds", CO_SEEDS, SEEDS),
):
    for value in values:
        if value not in known:
            raise ValueError(
                f"config friction.{key}: {value} is not allowed; the study runs on the "
                f"default's packings, so use one of packing.{key}: {sorted(known, key=float)}"
            )


def study_ratios(section, key, delta0):
    """The u_P ratios of config friction.<key> run at delta0: those within shock.strain_max,
    as the default's (hertz_ratios); beyond it the piston drives grains into each other.
    """
    limit = config["shock"]["strain_max"]
    kept = ratios_within_strain(section["up_ratios"], delta0, limit, MODEL["alpha"])
    if not kept:
        raise ValueError(
            f"config friction.{key}up_ratios: none is within shock.strain_max={limit!r} at "
            f"delta0={delta0!r} (the smallest has model strain "
            f"{model_strain(min(section['up_ratios']), delta0, MODEL['alpha']):.3g}); add smaller ratios"
        )
    return kept


for d in FR_DELTA0.values():
    study_ratios(FRICTION, "", d)
for d in CO_DELTA0.values():
    study_ratios(COASTING, "coasting.", d)


PATH_STRAINS = FRICTION["path"]["strains"]
if sorted(PATH_STRAINS) != PATH_STRAINS:
    raise ValueError(
        f"config friction.path.strains: {PATH_STRAINS} is not allowed; a path's strains must "
        f"increase, so use {sorted(PATH_STRAINS)}"
    )


if COASTING and not COASTING["drive_fraction"] < config["shock"]["stop_fraction"]:
    raise ValueError(
        f"config friction.coasting.drive_fraction: {COASTING['drive_fraction']} is not allowed; "
        f"the piston must stop before the front reaches shock.stop_fraction "
        f"({config['shock']['stop_fraction']}), so use a smaller value"
    )


wildcard_constraints:
    mu="|".join(re.escape(m) for m in FR_MU),
    fr_protocol="|".join(FR_PROTOCOLS),
    fr_delta0="|".join(FR_DELTA0),
    fr_seed="|".join(FR_SEEDS),
    co_delta0="|".join(CO_DELTA0) or "none",
    co_seed="|".join(CO_SEEDS) or "none",


def friction_case_path(protocol, mu, delta0, seed):
    return study_path(f"friction/{protocol}/mu_{mu}/delta0_{delta0}/seed_{seed}.nc")


def made_packing_path(mu, seed, delta0):
    return study_path(
        f"friction/made_with_friction/packings/mu_{mu}/seed_{seed}/delta0_{delta0}.nc"
    )


#: the packings of one friction_packing job: one mu and seed, each delta0 (wildcard patterns)
MADE_PACKINGS = [made_packing_path("{mu}", "{fr_seed}", d) for d in FR_DELTA0]


def friction_packing_file(wildcards):
    """A case's packing: the default's, or for made_with_friction the one made at its mu."""
    if wildcards.fr_protocol == "made_with_friction":
        return made_packing_path(wildcards.mu, wildcards.fr_seed, wildcards.fr_delta0)
    return packing_file(wildcards.fr_delta0, wildcards.fr_seed)


def friction_reference_file(wildcards):
    """The default's packing of the case's delta0 and seed, which sets its runs' u_P."""
    return packing_file(wildcards.fr_delta0, wildcards.fr_seed)


def friction_files(wildcards=None):
    return [
        friction_case_path(p, m, d, s)
        for p, m in FR_CASES
        for d in FR_DELTA0
        for s in FR_SEEDS
    ]


def friction_mu_files(wildcards):
    return [
        friction_case_path(wildcards.fr_protocol, wildcards.mu, d, s)
        for d in FR_DELTA0
        for s in FR_SEEDS
    ]


def friction_scaling_path(protocol, mu):
    return study_path(f"friction/{protocol}/mu_{mu}/scaling.nc")


def friction_scaling_files(wildcards=None):
    return [friction_scaling_path(p, m) for p, m in FR_CASES]


def friction_packing_params(wildcards):
    return to_json(
        dict(
            mu=FR_MU[wildcards.mu],
            poisson_ratio=FRICTION["poisson_ratio"],
            delta0=list(FR_DELTA0.values()),
            seed=FR_SEEDS[wildcards.fr_seed],
            n=N,
            aspect=config["packing"]["aspect"],
            dimension=DIMENSION,
            **MODEL,
            **FRICTION["packing"],
        )
    )


def friction_packing_runtime(wildcards):
    """Minutes for one seed's decompression with friction through each delta0, and its moduli:
    4 x the frictionless estimate at the smallest delta0 (velocity-Verlet steps with spins and
    springs; N = 4400: at most 17 min a seed at mu = 1 in config/friction.yaml)."""
    delta0 = min(FR_DELTA0.values())
    return sizing.minutes(4 * sizing.packing_seconds(N, delta0, THREADS))


def friction_case_params(wildcards):
    return to_json(
        dict(
            protocol=wildcards.fr_protocol,
            mu=FR_MU[wildcards.mu],
            poisson_ratio=FRICTION["poisson_ratio"],
            tolerance=FRICTION["packing"]["tolerance"],
            path_strains=PATH_STRAINS,
            delta0=FR_DELTA0[wildcards.fr_delta0],
            seed=FR_SEEDS[wildcards.fr_seed],
            up_ratios=study_ratios(FRICTION, "", FR_DELTA0[wildcards.fr_delta0]),
            shock=config["shock"],
            fronts=config["fronts"],
        )
    )


def coasting_case_path(mu, delta0, seed):
    return study_path(f"friction/coasting/mu_{mu}/delta0_{delta0}/seed_{seed}.nc")


def coasting_packing_file(wildcards):
    return packing_file(wildcards.co_delta0, wildcards.co_seed)


def coasting_files(wildcards=None):
    return [
        coasting_case_path(m, d, s) for m in FR_MU for d in CO_DELTA0 for s in CO_SEEDS
    ]


def coasting_study_files(wildcards=None):
    """The coasting study's dataset, if the config asks for it."""
    return [study_path("friction/coasting.nc")] if COASTING else []


def coasting_case_params(wildcards):
    return to_json(
        dict(
            mu=FR_MU[wildcards.mu],
            poisson_ratio=FRICTION["poisson_ratio"],
            delta0=CO_DELTA0[wildcards.co_delta0],
            seed=CO_SEEDS[wildcards.co_seed],
            coasting=dict(
                COASTING,
                up_ratios=study_ratios(
                    COASTING, "coasting.", CO_DELTA0[wildcards.co_delta0]
                ),
            ),
            shock=config["shock"],
        )
    )


def coasting_params(wildcards):
    return to_json(dict(cases=coasting_files()))


def coasting_runtime(wildcards):
    """Minutes for the case's runs: at most t_max, 4 x a driven run's time to the stop
    fraction (the pulse may die sooner), at up to twice a frictionless step's cost."""
    delta0 = CO_DELTA0[wildcards.co_delta0]
    seconds = 0.0
    for ratio in study_ratios(COASTING, "coasting.", delta0):
        steps = sizing.shock_steps(
            N,
            config["packing"]["aspect"],
            delta0,
            ratio,
            config["shock"]["dt_factor"],
            config["shock"]["stop_fraction"],
            dimension=DIMENSION,
            **MODEL,
        )
        seconds += 8.0 * sizing.md_seconds(steps, N, THREADS)
    return sizing.minutes(seconds)


def friction_scaling_params(wildcards):
    return to_json(
        dict(
            mu=FR_MU[wildcards.mu],
            protocol=wildcards.fr_protocol,
            cases=friction_mu_files(wildcards),
            scaling=config["scaling"],
            alpha=MODEL["alpha"],
        )
    )


def friction_params(wildcards):
    return to_json(
        dict(
            cases=[
                (p, FR_MU[m], friction_case_path(p, m, d, s))
                for p, m in FR_CASES
                for d in FR_DELTA0
                for s in FR_SEEDS
            ],
            scalings=[(p, FR_MU[m], friction_scaling_path(p, m)) for p, m in FR_CASES],
            weak_max=config["scaling"]["weak_max"],
            strong_min=config["scaling"]["strong_min"],
            strain_max=config["scaling"]["strain_max"],
            alpha=MODEL["alpha"],
        )
    )


def friction_report_params(wildcards):
    return to_json(
        dict(
            config=config,
            templates="report/templates",
            figures=study_path("friction/figures"),
            scalings=friction_scaling_files(),
            coasting=coasting_study_files(),
        )
    )


def friction_runtime(wildcards):
    """Minutes for the case's piston runs; frictional steps cost up to twice a frictionless
    one (python -m jamshock.bench md --friction)."""
    delta0 = FR_DELTA0[wildcards.fr_delta0]
    seconds = 0.0
    for ratio in study_ratios(FRICTION, "", delta0):
        steps = sizing.shock_steps(
            N,
            config["packing"]["aspect"],
            delta0,
            ratio,
            config["shock"]["dt_factor"],
            config["shock"]["stop_fraction"],
            dimension=DIMENSION,
            **MODEL,
        )
        seconds += 2.0 * sizing.md_seconds(steps, N, THREADS)
    return sizing.minutes(seconds)

# Helpers of rules/friction.smk: Coulomb friction switched on for the default's packings.

FRICTION = config["friction"]
#: mu = 0, the default's engine, is every comparison's reference
FR_MU = {label(m): float(m) for m in sorted({0.0, *FRICTION["coefficients"]})}
FR_DELTA0 = {label(d): d for d in FRICTION["delta0"]}
FR_SEEDS = {str(s): s for s in FRICTION["seeds"]}

#: fronts after the piston stops (friction.coasting; none without it)
COASTING = FRICTION.get("coasting")
CO_DELTA0 = {label(d): d for d in COASTING["delta0"]} if COASTING else {}
CO_SEEDS = {str(s): s for s in COASTING["seeds"]} if COASTING else {}
#: the page's figures flagged for snakemake's report
FRICTION_FIGURES = ("speed_ratio", "shares") + (("coasting",) if COASTING else ())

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


if COASTING and not COASTING["drive_fraction"] < config["shock"]["stop_fraction"]:
    raise ValueError(
        f"config friction.coasting.drive_fraction: {COASTING['drive_fraction']} is not allowed; "
        f"the piston must stop before the front reaches shock.stop_fraction "
        f"({config['shock']['stop_fraction']}), so use a smaller value"
    )


wildcard_constraints:
    mu="|".join(re.escape(m) for m in FR_MU),
    fr_delta0="|".join(FR_DELTA0),
    fr_seed="|".join(FR_SEEDS),
    co_delta0="|".join(CO_DELTA0) or "none",
    co_seed="|".join(CO_SEEDS) or "none",


def friction_case_path(mu, delta0, seed):
    return study_path(f"friction/mu_{mu}/delta0_{delta0}/seed_{seed}.nc")


def friction_packing_file(wildcards):
    return packing_file(wildcards.fr_delta0, wildcards.fr_seed)


def friction_files(wildcards=None):
    return [
        friction_case_path(m, d, s) for m in FR_MU for d in FR_DELTA0 for s in FR_SEEDS
    ]


def friction_mu_files(wildcards):
    return [friction_case_path(wildcards.mu, d, s) for d in FR_DELTA0 for s in FR_SEEDS]


def friction_scaling_files(wildcards=None):
    return [study_path(f"friction/mu_{m}/scaling.nc") for m in FR_MU]


def friction_case_params(wildcards):
    return to_json(
        dict(
            mu=FR_MU[wildcards.mu],
            poisson_ratio=FRICTION["poisson_ratio"],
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
            protocol="switched_on",
            cases=friction_mu_files(wildcards),
            scaling=config["scaling"],
            alpha=MODEL["alpha"],
        )
    )


def friction_params(wildcards):
    return to_json(
        dict(
            cases=[
                (FR_MU[m], friction_case_path(m, d, s))
                for m in FR_MU
                for d in FR_DELTA0
                for s in FR_SEEDS
            ],
            scalings=[
                (FR_MU[m], path) for m, path in zip(FR_MU, friction_scaling_files())
            ],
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

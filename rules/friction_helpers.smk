# Helpers of rules/friction.smk: Coulomb friction switched on for the default's packings.

FRICTION = config["friction"]
#: mu = 0, the default's engine, is every comparison's reference
FR_MU = {label(m): float(m) for m in sorted({0.0, *FRICTION["coefficients"]})}
FR_DELTA0 = {label(d): d for d in FRICTION["delta0"]}
FR_SEEDS = {str(s): s for s in FRICTION["seeds"]}

# the study runs on the default's packings: each of its delta0 and seeds must be one of them
for key, values, known in (
    ("delta0", FR_DELTA0, DELTA0),
    ("seeds", FR_SEEDS, SEEDS),
):
    for value in values:
        if value not in known:
            raise ValueError(
                f"config friction.{key}: {value} is not allowed; the study runs on the "
                f"default's packings, so use one of packing.{key}: {sorted(known, key=float)}"
            )


wildcard_constraints:
    mu="|".join(re.escape(m) for m in FR_MU),
    fr_delta0="|".join(FR_DELTA0),
    fr_seed="|".join(FR_SEEDS),


def friction_case_path(mu, delta0, seed):
    return study_path(f"friction/mu_{mu}/delta0_{delta0}/seed_{seed}.nc")


def friction_packing_file(wildcards):
    return packing_file(wildcards.fr_delta0, wildcards.fr_seed)


def friction_files(wildcards=None):
    return [
        friction_case_path(m, d, s) for m in FR_MU for d in FR_DELTA0 for s in FR_SEEDS
    ]


def friction_case_params(wildcards):
    return to_json(
        dict(
            mu=FR_MU[wildcards.mu],
            poisson_ratio=FRICTION["poisson_ratio"],
            delta0=FR_DELTA0[wildcards.fr_delta0],
            seed=FR_SEEDS[wildcards.fr_seed],
            up_ratios=FRICTION["up_ratios"],
            shock=config["shock"],
            fronts=config["fronts"],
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
            weak_max=config["scaling"]["weak_max"],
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
        )
    )


def friction_runtime(wildcards):
    """Minutes for the case's piston runs; frictional steps cost up to twice a frictionless
    one (python -m jamshock.bench md --friction)."""
    delta0 = FR_DELTA0[wildcards.fr_delta0]
    seconds = 0.0
    for ratio in FRICTION["up_ratios"]:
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

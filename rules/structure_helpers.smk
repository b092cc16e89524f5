# Helpers of rules/structure.smk: more paths of a few packings, quenched shocked material.

STRUCTURE = config["structure"]
STRUCTURE_SEEDS = {str(s): s for s in STRUCTURE["seeds"]}
STRUCTURE_PATHS = [
    (protocol, per_decade)
    for protocol, steps in STRUCTURE["paths"].items()
    for per_decade in steps
    if (protocol, per_decade)
    != (config["hugoniot"]["protocol"], config["hugoniot"]["per_decade"])
]
for _seed in STRUCTURE_SEEDS.values():
    if str(_seed) not in SEEDS:
        raise ValueError(
            f"config structure.seeds contains {_seed!r}, which is not allowed; use seeds of "
            f"packing.seeds, {sorted(SEEDS.values())}"
        )
STRUCTURE_PATH = (
    "results/structure/paths/{protocol}_{per_decade}/delta0_{delta0}/seed_{seed}.nc"
)
QUENCHED = "results/structure/quench/delta0_{delta0}/seed_{seed}.nc"


wildcard_constraints:
    protocol="|".join(STRUCTURE["paths"]),
    per_decade="[0-9]+",


def structure_path_cases():
    """(label, delta0, seed, file) of every path of the study."""
    return [
        (
            f"{protocol}_{per_decade}",
            DELTA0[d],
            STRUCTURE_SEEDS[s],
            STRUCTURE_PATH.format(
                protocol=protocol, per_decade=per_decade, delta0=d, seed=s
            ),
        )
        for protocol, per_decade in STRUCTURE_PATHS
        for d in DELTA0
        for s in STRUCTURE_SEEDS
    ]


def structure_path_params(wildcards):
    return to_json(
        dict(
            config["hugoniot"],
            protocol=wildcards.protocol,
            per_decade=int(wildcards.per_decade),
            delta0=DELTA0[wildcards.delta0],
            largest_strain=largest_strain(wildcards),
            tolerance=config["packing"]["tolerance"],
            seed=int(wildcards.seed),
            heating=None,
        )
    )


def structure_path_runtime(wildcards):
    """Minutes for the relaxations of one path (its strains at its own step)."""
    strains = hugoniot.hugoniot_strains(
        DELTA0[wildcards.delta0],
        largest_strain(wildcards),
        int(wildcards.per_decade),
        config["hugoniot"]["strain_margin"],
    ).size
    return sizing.minutes(sizing.path_seconds(N, strains, THREADS))


def strong_ratios(delta0):
    """The u_P ratios (values) of delta0's strong runs (at least scaling.strong_min)."""
    alpha = next(iter(ALPHAS))
    return [
        r for r in run_ratios(delta0, alpha) if r >= config["scaling"]["strong_min"]
    ]


def quench_params(wildcards):
    return to_json(
        dict(
            ratios=strong_ratios(wildcards.delta0),
            margin=STRUCTURE["margin"],
            tolerance=config["packing"]["tolerance"],
        )
    )


def structure_params(wildcards):
    return to_json(
        dict(
            paths=structure_path_cases(),
            quenched=[
                (DELTA0[d], SEEDS[s], QUENCHED.format(delta0=d, seed=s))
                for d in DELTA0
                for s in SEEDS
            ],
            default_path=f"{config['hugoniot']['protocol']}_{config['hugoniot']['per_decade']}",
            **{
                k: config["scaling"][k]
                for k in ("weak_max", "strong_min", "strain_max")
            },
            alpha=MODEL["alpha"],
        )
    )

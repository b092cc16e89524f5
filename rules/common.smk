# Helpers shared by the rules: config validation, wildcards <-> values, code version, sizing.

import json
import os
from pathlib import Path

from snakemake.utils import validate

from jamshock.model.theory import model_strain, ratios_within_strain
from jamshock.studies import hugoniot
from jamshock.systems.lattice import PLANE_SPACING
from jamshock.units import MEAN_RADIUS, grains_in_box
from jamshock.workflow import sizing
from jamshock.workflow.code_version import job_code_version

validate(config, schema="../config/schema.yaml")


def code_version(rule_name):
    """Hash of the jamshock code the rule's job runs (`jamshock.workflow.code_version`): a rule
    reruns when that code changes, and not when another rule's does."""
    import jamshock

    return job_code_version(rule_name, Path(jamshock.__file__).parent)


def label(value):
    """How a number appears in a path: 0.001 -> '0.001', 100.0 -> '100'."""
    return f"{value:.4g}"


DELTA0 = {label(d): d for d in config["packing"]["delta0"]}
SEEDS = {str(s): s for s in config["packing"]["seeds"]}
UP_RATIOS = {label(r): r for r in config["shock"]["up_ratios"]}


def hertz_ratios(delta0):
    """Labels of the u_P ratios run at delta0: those whose model strain u_P / v_S
    (jamshock.model.theory.model_strain) is at most shock.strain_max, so every run stays inside
    Hertz's small-strain range and packings nearer jamming reach stronger shocks."""
    limit = config["shock"]["strain_max"]
    alpha = config["model"]["alpha"]
    kept = ratios_within_strain(UP_RATIOS.values(), delta0, limit, alpha)
    if not kept:
        raise ValueError(
            f"config shock.strain_max={limit!r} leaves no u_P ratio at delta0={delta0!r}: the "
            f"smallest of shock.up_ratios has model strain "
            f"{model_strain(min(UP_RATIOS.values()), delta0, alpha):.3g}; raise it or add smaller ratios"
        )
    return sorted((label(r) for r in kept), key=float)


RUN_RATIOS = {d: hertz_ratios(value) for d, value in DELTA0.items()}


wildcard_constraints:
    delta0="|".join(DELTA0),
    seed="|".join(SEEDS),


def to_json(params):
    return json.dumps(params, sort_keys=True)


def packing_params(wildcards):
    p = config["packing"]
    return to_json(
        dict(
            n=p["n"],
            aspect=p["aspect"],
            delta0=DELTA0[wildcards.delta0],
            seed=SEEDS[wildcards.seed],
            tolerance=p["tolerance"],
            **config["model"],
        )
    )


def shock_params(wildcards):
    params = dict(config["shock"], up_ratios=run_ratios(wildcards.delta0))
    if (wildcards.delta0, wildcards.seed) == (FIG_DELTA0, FIG_SEED):
        params["snapshot"] = dict(
            up_ratio=UP_RATIOS[FIG_SNAPSHOT], fronts=animation_fronts()
        )
    return to_json(params)


def run_ratios(delta0):
    """The u_P ratios (values) run at delta0 (a label)."""
    return [UP_RATIOS[r] for r in RUN_RATIOS[delta0]]


def animation_fronts():
    """Front positions (fractions of L) of the Fig. 1 run's full snapshots: mid-box, and
    `figures.animation_frames` from 0.05 to the stop (the animation's frames)."""
    frames = config["figures"]["animation_frames"]
    stop = config["shock"]["stop_fraction"]
    steps = [round(0.05 + (stop - 0.05) * k / (frames - 1), 4) for k in range(frames)]
    return sorted(set(steps) | {0.5})


def fronts_params(wildcards):
    return to_json(config["fronts"])


def runs_file(delta0, seed):
    return f"results/shocks/delta0_{delta0}/seed_{seed}.nc"


def fronts_file(delta0, seed):
    return f"results/fronts/delta0_{delta0}/seed_{seed}.nc"


def front_files(wildcards=None):
    return [fronts_file(d, s) for d in DELTA0 for s in SEEDS]


def packing_files(wildcards=None):
    return [f"results/packings/delta0_{d}/seed_{s}.nc" for d in DELTA0 for s in SEEDS]


def collect_params(wildcards):
    return to_json(
        dict(
            fronts=[
                (DELTA0[d], SEEDS[s], fronts_file(d, s)) for d in DELTA0 for s in SEEDS
            ],
            packings=[
                (DELTA0[d], SEEDS[s], f"results/packings/delta0_{d}/seed_{s}.nc")
                for d in DELTA0
                for s in SEEDS
            ],
        )
    )


THREADS = config["resources"]["threads"]
N = config["packing"]["n"]
MODEL = dict(
    alpha=config["model"]["alpha"], prefactor_form=config["model"]["prefactor_form"]
)


def shock_steps(delta0, ratio):
    """Expected MD steps of the run at u_P ratio `ratio` on a packing at delta0 (values)."""
    p = config["packing"]
    return sizing.shock_steps(
        p["n"],
        p["aspect"],
        delta0,
        ratio,
        config["shock"]["dt_factor"],
        config["shock"]["stop_fraction"],
        **MODEL,
    )


def packing_runtime(wildcards):
    """Minutes for FIRE to jam N grains at delta0 (jamshock.workflow.sizing)."""
    return sizing.minutes(sizing.packing_seconds(N, DELTA0[wildcards.delta0], THREADS))


def shock_runtime(wildcards):
    """Minutes for the expected MD steps of the packing's runs (jamshock.workflow.sizing)."""
    delta0 = DELTA0[wildcards.delta0]
    steps = [shock_steps(delta0, r) for r in run_ratios(wildcards.delta0)]
    return sizing.minutes(sum(sizing.md_seconds(s, N, THREADS) for s in steps))


def chain_runtime(wildcards):
    """Minutes for every chain run of the study, one thread."""
    c = config["chain"]
    ratios = c["up_ratios"] * len(c["dampings"]) + [c["scan_up_ratio"]] * len(
        c["scan_dampings"]
    )
    steps = [sizing.chain_steps(c["n"], c["delta0"], r, **MODEL) for r in ratios]
    return sizing.minutes(sum(sizing.md_seconds(s, c["n"], 1) for s in steps))


def ordered_runtime(wildcards):
    """Minutes for the lattice run (zero overlap) and the disordered packing's, same u_P."""
    o = config["ordered"]
    lattice_n = o["planes"] * o["rows"]
    lattice = sizing.piston_steps(
        o["planes"] * PLANE_SPACING, 0.0, o["u_p"], [MEAN_RADIUS], **MODEL
    )
    disordered = sizing.piston_steps(
        sizing.box_length(N, config["packing"]["aspect"]),
        min(DELTA0.values()),
        o["u_p"],
        sizing.EXTREME_RADII,
        speed_ratio=sizing.SOUND_SPEED_RATIO,
        **MODEL,
    )
    return sizing.minutes(
        sizing.md_seconds(lattice, lattice_n, THREADS)
        + sizing.md_seconds(disordered, N, THREADS)
    )


def curved_runtime(wildcards):
    """Minutes for the packings (FIRE, plus the modulus) and every curved-piston run, the
    shocks' and their weak-drive controls'."""
    c = config["curved"]
    runs = len(c["amplitudes"]) * len(c["modes"])
    seconds = 0.0
    for delta0 in c["delta0"]:
        seconds += 1.5 * sizing.packing_seconds(c["n"], delta0, THREADS)
        for ratio in (c["up_ratio"], c["control_up_ratio"]):
            steps = sizing.shock_steps(c["n"], c["aspect"], delta0, ratio, **MODEL)
            seconds += runs * sizing.md_seconds(steps, c["n"], THREADS)
    return sizing.minutes(seconds)


def shock_memory_mb(wildcards):
    """MB for the grains and the recorded fields (frames x bins along x) of every run of a
    packing, which its job holds until it writes them."""
    bins = (
        sizing.box_length(N, config["packing"]["aspect"]) / config["shock"]["bin_width"]
    )
    runs = max(len(r) for r in RUN_RATIOS.values())
    return sizing.memory_mb(N, runs * config["shock"]["frames"], int(bins) + 1)


def memory_mb(wildcards=None):
    """MB for a job holding the packing's grains (jamshock.workflow.sizing)."""
    return sizing.memory_mb(N)


def job_command(rule_name, inputs=(), outputs=()):
    """Shell command of a rule's job with its inputs and outputs by name (NAME={input.NAME}; an
    entry NAME=PATH passes a fixed path), Numba's threads and a node-local cache."""

    def named(kind, names):
        return " ".join(n if "=" in n else f"{n}={{{kind}.{n}}}" for n in names)

    given = f" --input {named('input', inputs)}" if inputs else ""
    return (
        "export NUMBA_NUM_THREADS={threads} "
        'NUMBA_CACHE_DIR="${{TMPDIR:-/tmp}}/jamshock-numba"; '
        f"python -m jamshock.workflow.jobs {rule_name} --params '{{params.args}}'{given} "
        f"--output {named('output', outputs)} > {{log}} 2>&1"
    )


def check_choice(section, key, allowed):
    """A config value that must be one of the values listed elsewhere in the config."""
    value = config[section][key]
    if label(value) not in allowed:
        raise ValueError(
            f"config {section}.{key}={value!r} is not allowed; use one of {sorted(allowed)}"
        )
    return label(value)


FIG_DELTA0 = check_choice("figures", "delta0", DELTA0)
FIG_SEED = str(config["figures"]["seed"])
if FIG_SEED not in SEEDS:
    raise ValueError(
        f"config figures.seed={config['figures']['seed']!r} is not allowed; use one of {sorted(SEEDS)}"
    )
FIG_SNAPSHOT = check_choice("figures", "snapshot_up_ratio", RUN_RATIOS[FIG_DELTA0])
FIG_PROFILE = check_choice("figures", "profile_up_ratio", RUN_RATIOS[FIG_DELTA0])
FIGURES = [
    "fig1",
    "fig2a",
    "fig2b",
    "fig2c",
    "fig3a",
    "fig3b",
    "fig3c",
    "fig3d",
    "fig4a",
    "fig4b",
    "exponents",
    "steady",
    "finite_size",
    "crossover",
    "overlap_rise",
    "shocked_state",
]


STEADY_DELTA0 = sorted({FIG_DELTA0, label(min(DELTA0.values()))}, key=float)


def steady_front_files(wildcards=None):
    """Files of the fronts shown in the v_S(t) panel: the figures' seed at the figures' delta0
    and at the smallest."""
    return [fronts_file(d, FIG_SEED) for d in STEADY_DELTA0]


def steady_fronts():
    """(fronts file, u_P ratio) of the v_S(t) panel's runs: the weakest, a crossover and the
    strongest u_P of each delta0 of `steady_front_files`."""
    chosen = []
    for d in STEADY_DELTA0:
        ratios = RUN_RATIOS[d]
        for r in (ratios[0], ratios[len(ratios) // 2], ratios[-1]):
            chosen.append((fronts_file(d, FIG_SEED), UP_RATIOS[r]))
    return chosen


def figures_params(wildcards):
    return to_json(
        dict(
            snapshot_up_ratio=UP_RATIOS[FIG_SNAPSHOT],
            profile_up_ratio=UP_RATIOS[FIG_PROFILE],
            steady=steady_fronts(),
        )
    )


def trajectories_params(wildcards):
    return to_json(dict(snapshot_up_ratio=UP_RATIOS[FIG_SNAPSHOT]))


FIGURE_RUNS = runs_file(FIG_DELTA0, FIG_SEED)


CONVERGENCE = config["convergence"]
CONVERGENCE_DELTA0 = [
    label(min(DELTA0.values())),
    label(max(DELTA0.values())),
]
CONVERGENCE_SEED = str(CONVERGENCE["seed"])
if CONVERGENCE_SEED not in SEEDS:
    raise ValueError(
        f"config convergence.seed={CONVERGENCE['seed']!r} is not allowed; use one of {sorted(SEEDS)}"
    )
CONVERGENCE_RATIOS = []
for ratio in CONVERGENCE["up_ratios"]:
    for d in CONVERGENCE_DELTA0:
        if label(ratio) not in RUN_RATIOS[d]:
            raise ValueError(
                f"config convergence.up_ratios holds {ratio!r}, which is not allowed; use "
                f"ratios run at delta0 = {d} (shock.up_ratios within shock.strain_max): "
                f"{RUN_RATIOS[d]}"
            )
    CONVERGENCE_RATIOS.append(label(ratio))


def convergence_packings(wildcards=None):
    return [
        f"results/packings/delta0_{d}/seed_{CONVERGENCE_SEED}.nc"
        for d in CONVERGENCE_DELTA0
    ]


def convergence_fronts(wildcards=None):
    return [fronts_file(d, CONVERGENCE_SEED) for d in CONVERGENCE_DELTA0]


def convergence_params(wildcards):
    return to_json(
        dict(
            cases=[
                (
                    DELTA0[d],
                    f"results/packings/delta0_{d}/seed_{CONVERGENCE_SEED}.nc",
                    fronts_file(d, CONVERGENCE_SEED),
                    [UP_RATIOS[r] for r in CONVERGENCE_RATIOS],
                )
                for d in CONVERGENCE_DELTA0
            ],
            seed=SEEDS[CONVERGENCE_SEED],
            shock=config["shock"],
            fronts=config["fronts"],
            packing_tolerance=config["packing"]["tolerance"],
            dt_divisor=CONVERGENCE["dt_divisor"],
            tolerance_divisor=CONVERGENCE["tolerance_divisor"],
        )
    )


def convergence_runtime(wildcards):
    """Minutes for the repeated runs (the halved time step costs dt_divisor times the steps)
    and the tighter packings (one FIRE relaxation and the modulus each)."""
    seconds = 0.0
    for d in CONVERGENCE_DELTA0:
        seconds += 3 * sizing.packing_seconds(N, DELTA0[d], THREADS)
        for r in CONVERGENCE_RATIOS:
            steps = shock_steps(DELTA0[d], UP_RATIOS[r])
            seconds += (1 + CONVERGENCE["dt_divisor"]) * sizing.md_seconds(
                steps, N, THREADS
            )
    return sizing.minutes(seconds)


def hugoniot_strains(delta0):
    """Strains of the quasi-static path at delta0 (a label): up past the model strain of the
    strongest run there (jamshock.studies.hugoniot.hugoniot_strains)."""
    h = config["hugoniot"]
    largest = model_strain(
        max(run_ratios(delta0)), DELTA0[delta0], config["model"]["alpha"]
    )
    return hugoniot.hugoniot_strains(
        DELTA0[delta0], largest, h["per_decade"], h["strain_margin"]
    )


def hugoniot_case_params(wildcards):
    delta0 = DELTA0[wildcards.delta0]
    return to_json(
        dict(
            config["hugoniot"],
            delta0=delta0,
            largest_strain=model_strain(
                max(run_ratios(wildcards.delta0)), delta0, config["model"]["alpha"]
            ),
            tolerance=config["packing"]["tolerance"],
        )
    )


def hugoniot_case_file(delta0, seed):
    return f"results/hugoniot/delta0_{delta0}/seed_{seed}.nc"


def hugoniot_files(wildcards=None):
    return [hugoniot_case_file(d, s) for d in DELTA0 for s in SEEDS]


def hugoniot_params(wildcards):
    return to_json(
        dict(
            cases=[
                (DELTA0[d], SEEDS[s], hugoniot_case_file(d, s))
                for d in DELTA0
                for s in SEEDS
            ]
        )
    )


def hugoniot_runtime(wildcards):
    """Minutes for the relaxations of one packing's path."""
    strains = hugoniot_strains(wildcards.delta0).size
    return sizing.minutes(sizing.path_seconds(N, strains, THREADS))


def scaling_params(wildcards):
    return to_json(dict(alpha=config["model"]["alpha"], **config["scaling"]))


def report_params(wildcards):
    return to_json(
        dict(
            config=config,
            figures=FIGURES,
            benchmarks="results/benchmarks",
            # relative: a copied or moved project keeps its params (and reruns nothing)
            templates=os.path.relpath(Path(workflow.basedir) / "report" / "templates"),
        )
    )


# --- finite-size study: boxes of growing width at a fixed length -----------------------------
FINITE_SIZE = config["finite_size"]
FS_DELTA0 = {label(d): d for d in FINITE_SIZE["delta0"]}
FS_WIDTHS = {label(w): w for w in FINITE_SIZE["widths"]}
FS_SEEDS = {str(s): s for s in FINITE_SIZE["seeds"]}


wildcard_constraints:
    fs_delta0="|".join(FS_DELTA0),
    width="|".join(FS_WIDTHS),
    fs_seed="|".join(FS_SEEDS),


def finite_size_box(wildcards):
    """(N, L/W) of the case's box, W x L near jamming."""
    width, length = FS_WIDTHS[wildcards.width], FINITE_SIZE["length"]
    return grains_in_box(width, length, sizing.PHI_JAMMED), length / width


def finite_size_files(wildcards=None):
    return [
        f"results/finite_size/delta0_{d}/width_{w}/seed_{s}.nc"
        for d in FS_DELTA0
        for w in FS_WIDTHS
        for s in FS_SEEDS
    ]


def finite_size_case_params(wildcards):
    n, aspect = finite_size_box(wildcards)
    return to_json(
        dict(
            n=n,
            aspect=aspect,
            width=FS_WIDTHS[wildcards.width],
            delta0=FS_DELTA0[wildcards.fs_delta0],
            seed=FS_SEEDS[wildcards.fs_seed],
            tolerance=config["packing"]["tolerance"],
            up_ratios=FINITE_SIZE["up_ratios"],
            shock=config["shock"],
            fronts=config["fronts"],
            **config["model"],
        )
    )


def finite_size_params(wildcards):
    return to_json(
        dict(
            cases=[
                (FS_WIDTHS[w], f"results/finite_size/delta0_{d}/width_{w}/seed_{s}.nc")
                for d in FS_DELTA0
                for w in FS_WIDTHS
                for s in FS_SEEDS
            ],
            length=FINITE_SIZE["length"],
            weak_max=config["scaling"]["weak_max"],
            strain_max=config["scaling"]["strain_max"],
            alpha=config["model"]["alpha"],
        )
    )


def finite_size_runtime(wildcards):
    """Minutes for the packing (FIRE, plus the modulus) and the case's piston runs."""
    n, aspect = finite_size_box(wildcards)
    delta0 = FS_DELTA0[wildcards.fs_delta0]
    seconds = 1.5 * sizing.packing_seconds(n, delta0, THREADS)
    for ratio in FINITE_SIZE["up_ratios"]:
        steps = sizing.shock_steps(
            n,
            aspect,
            delta0,
            ratio,
            config["shock"]["dt_factor"],
            config["shock"]["stop_fraction"],
            **MODEL,
        )
        seconds += sizing.md_seconds(steps, n, THREADS)
    return sizing.minutes(seconds)


def finite_size_memory_mb(wildcards):
    """MB for the case's grains and one run's recorded fields."""
    n, _ = finite_size_box(wildcards)
    bins = FINITE_SIZE["length"] / config["shock"]["bin_width"]
    return sizing.memory_mb(n, config["shock"]["frames"], int(bins) + 1)

# Helpers shared by the rules: config validation, wildcards <-> values, code version, sizing.

import json
import os
import re
import threading
from pathlib import Path

from snakemake.utils import validate

from jamshock.model.theory import model_strain, ratios_within_strain
from jamshock.studies import hugoniot
from jamshock.systems.lattice import PLANE_SPACING
from jamshock.systems.packing import check_packing_parameters
from jamshock.units import MEAN_RADIUS, box_size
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


DIMENSION = config["packing"]["dimension"]
# a box too narrow for its grains fails here, before any job runs
try:
    check_packing_parameters(
        config["packing"]["n"],
        min(config["packing"]["delta0"]),
        aspect=config["packing"]["aspect"],
        dimension=DIMENSION,
    )
except ValueError as error:
    raise ValueError(f"config packing: {error}") from None

DELTA0 = {label(d): d for d in config["packing"]["delta0"]}
SEEDS = {str(s): s for s in config["packing"]["seeds"]}
for _seed in config["hugoniot"]["heating"]["seeds"]:
    if str(_seed) not in SEEDS:
        raise ValueError(
            f"config hugoniot.heating.seeds contains {_seed!r}, which is not allowed; use seeds of "
            f"packing.seeds, {sorted(SEEDS.values())}"
        )
UP_RATIOS = {label(r): r for r in config["shock"]["up_ratios"]}

# model.alpha a number: one contact law in today's layout (results/, logs/), with every study.
# A list: the alpha study, each alpha's packings, runs, paths and scaling under
# results/alpha_<alpha>/ (logs/alpha_<alpha>/), judged against the claims at that alpha
# (jamshock.model.claims), and the report across alpha (rules/alpha.smk); the studies that
# are Hertz's alone (chain, lattice, curved piston, finite size, convergence) are not run.
ALPHA_STUDY = isinstance(config["model"]["alpha"], list)
ALPHAS = {
    label(a): float(a)
    for a in (config["model"]["alpha"] if ALPHA_STUDY else [config["model"]["alpha"]])
}
# packing.dimension 3: spheres, under results/3d/ (logs/3d/), with the studies that 3D has
# (rules/dimension.smk); a 2D project's results/ beside it are read for the 2D/3D comparison.
THREE_D = DIMENSION == 3
# a `friction` section: the friction study alone (rules/friction.smk), on the default's packings
FRICTION_STUDY = "friction" in config
RESULTS = (
    "results/alpha_{alpha}" if ALPHA_STUDY else ("results/3d" if THREE_D else "results")
)
LOGS = "logs/alpha_{alpha}" if ALPHA_STUDY else ("logs/3d" if THREE_D else "logs")


def study_path(path, alpha=None, **values):
    """results/<path> of one alpha's part of the workflow (results/alpha_{alpha}/<path> in the
    alpha study, results/3d/<path> for spheres): a pattern for a rule, or, given the alpha
    label and the values of the other wildcards, one file."""
    pattern = f"{RESULTS}/{path}"
    return pattern if alpha is None else pattern.format(alpha=alpha, **values)


def log_path(path):
    """logs/<path>, with the alpha study's alpha in it."""
    return f"{LOGS}/{path}"


def alpha_label(wildcards):
    """The label of the job's alpha: its wildcard in the alpha study, else the one alpha."""
    return wildcards.alpha if ALPHA_STUDY else next(iter(ALPHAS))


def model_of(wildcards):
    """The contact law of the job's alpha (the config's model section at that alpha)."""
    return dict(
        alpha=ALPHAS[alpha_label(wildcards)],
        prefactor_form=config["model"]["prefactor_form"],
    )


def hertz_ratios(delta0, alpha):
    """Labels of the u_P ratios run at delta0 and contact exponent alpha: those whose model
    strain u_P / v_S (jamshock.model.theory.model_strain) is at most shock.strain_max, so every
    run stays inside Hertz's small-strain range and packings nearer jamming reach stronger
    shocks."""
    limit = config["shock"]["strain_max"]
    kept = ratios_within_strain(UP_RATIOS.values(), delta0, limit, alpha)
    if not kept:
        at = f"delta0={delta0!r}" + (f" and alpha={alpha!r}" if ALPHA_STUDY else "")
        raise ValueError(
            f"config shock.strain_max={limit!r} leaves no u_P ratio at {at}: the "
            f"smallest of shock.up_ratios has model strain "
            f"{model_strain(min(UP_RATIOS.values()), delta0, alpha):.3g}; raise it or add smaller ratios"
        )
    return sorted((label(r) for r in kept), key=float)


# alpha label -> delta0 label -> labels of the u_P ratios run there
RUN_RATIOS = {
    a: {d: hertz_ratios(value, alpha) for d, value in DELTA0.items()}
    for a, alpha in ALPHAS.items()
}


wildcard_constraints:
    delta0="|".join(DELTA0),
    seed="|".join(SEEDS),
    alpha="|".join(re.escape(a) for a in ALPHAS),


def to_json(params):
    return json.dumps(params, sort_keys=True)


def packing_args(n, aspect, delta0, seed, model):
    """The packing job's params: N grains at L/W = aspect, delta0, seed, the config's tolerance
    and dimension, and the contact law `model` (`model_of`)."""
    return to_json(
        dict(
            n=n,
            aspect=aspect,
            delta0=delta0,
            seed=seed,
            tolerance=config["packing"]["tolerance"],
            dimension=DIMENSION,
            **model,
        )
    )


def packing_params(wildcards):
    p = config["packing"]
    return packing_args(
        p["n"],
        p["aspect"],
        DELTA0[wildcards.delta0],
        SEEDS[wildcards.seed],
        model_of(wildcards),
    )


def shock_params(wildcards):
    params = dict(
        config["shock"], up_ratios=run_ratios(wildcards.delta0, alpha_label(wildcards))
    )
    if not ALPHA_STUDY and (wildcards.delta0, wildcards.seed) == (FIG_DELTA0, FIG_SEED):
        params["snapshot"] = dict(
            up_ratio=UP_RATIOS[FIG_SNAPSHOT], fronts=animation_fronts()
        )
    return to_json(params)


def run_ratios(delta0, alpha):
    """The u_P ratios (values) run at delta0 and alpha (labels)."""
    return [UP_RATIOS[r] for r in RUN_RATIOS[alpha][delta0]]


def animation_fronts():
    """Front positions (fractions of L) of the Fig. 1 run's full snapshots: mid-box, and
    `figures.animation_frames` from 0.05 to the stop (the animation's frames)."""
    frames = config["figures"]["animation_frames"]
    stop = config["shock"]["stop_fraction"]
    steps = [round(0.05 + (stop - 0.05) * k / (frames - 1), 4) for k in range(frames)]
    return sorted(set(steps) | {0.5})


def fronts_params(wildcards):
    return to_json(config["fronts"])


PACKING = "packings/delta0_{delta0}/seed_{seed}.nc"
RUNS = "shocks/delta0_{delta0}/seed_{seed}.nc"
FRONTS = "fronts/delta0_{delta0}/seed_{seed}.nc"


def per_packing_files(path, wildcards):
    """(delta0, seed, file) of every packing of the job's alpha, `path` one packing's pattern."""
    alpha = alpha_label(wildcards)
    return [
        (DELTA0[d], SEEDS[s], study_path(path, alpha, delta0=d, seed=s))
        for d in DELTA0
        for s in SEEDS
    ]


def front_files(wildcards):
    return [f for _, _, f in per_packing_files(FRONTS, wildcards)]


def packing_files(wildcards):
    return [f for _, _, f in per_packing_files(PACKING, wildcards)]


def collect_params(wildcards):
    return to_json(
        dict(
            fronts=per_packing_files(FRONTS, wildcards),
            packings=per_packing_files(PACKING, wildcards),
        )
    )


# Which ready job a free core takes first (Snakemake's `priority`, larger first).  Without
# priorities the greedy scheduler prefers the jobs with the largest inputs, which left a
# packing for the last 4 minutes of a 32-minute default run on 2 cores and its shocks, front
# fits and the serial tail (collect, scaling, figures, report) after it, on one core.  So the
# aggregates run as soon as they can; packings, which every later job waits on, go first of
# the rest; a front fit follows its shock run; the runs and the studies the figures wait on
# (chain, lattice, curved piston) come next; the convergence study and the trajectories, which
# only the report and the target wait on, go last, on the core the serial tail leaves free.
PRIORITY = {"aggregate": 4, "packing": 3, "front": 2, "run": 1, "study": 0}


def cancel_pending_timers():
    """`onsuccess`/`onerror`: cancel the job-rate limiter's pending timers (see
    profiles/default/config.yaml), which Snakemake would otherwise wait out before it exits.
    """
    for thread in threading.enumerate():
        if isinstance(thread, threading.Timer):
            thread.cancel()


THREADS = config["resources"]["threads"]
N = config["packing"]["n"]
if not ALPHA_STUDY:
    # the one contact law of the studies beyond the shocks (chain, lattice, curved piston,
    # finite size, convergence, figures): its label and model
    ALPHA = next(iter(ALPHAS))
    MODEL = model_of(None)


def shock_steps(delta0, ratio, model):
    """Expected MD steps of the run at u_P ratio `ratio` on a packing at delta0 (values), for
    the contact law `model` (`model_of`)."""
    p = config["packing"]
    return sizing.shock_steps(
        p["n"],
        p["aspect"],
        delta0,
        ratio,
        config["shock"]["dt_factor"],
        config["shock"]["stop_fraction"],
        dimension=DIMENSION,
        **model,
    )


def packing_runtime(wildcards):
    """Minutes for FIRE to jam N grains at delta0 (jamshock.workflow.sizing)."""
    return sizing.minutes(sizing.packing_seconds(N, DELTA0[wildcards.delta0], THREADS))


def shock_runtime(wildcards):
    """Minutes for the expected MD steps of the packing's runs (jamshock.workflow.sizing)."""
    delta0 = DELTA0[wildcards.delta0]
    steps = [
        shock_steps(delta0, r, model_of(wildcards))
        for r in run_ratios(wildcards.delta0, alpha_label(wildcards))
    ]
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
        sizing.box_length(N, config["packing"]["aspect"], DIMENSION)
        / config["shock"]["bin_width"]
    )
    runs = max(len(r) for r in RUN_RATIOS[alpha_label(wildcards)].values())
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


if not ALPHA_STUDY:
    FIG_DELTA0 = check_choice("figures", "delta0", DELTA0)
    FIG_SEED = str(config["figures"]["seed"])
    if FIG_SEED not in SEEDS:
        raise ValueError(
            f"config figures.seed={config['figures']['seed']!r} is not allowed; use one of {sorted(SEEDS)}"
        )
    FIG_SNAPSHOT = check_choice(
        "figures", "snapshot_up_ratio", RUN_RATIOS[ALPHA][FIG_DELTA0]
    )
    FIG_PROFILE = check_choice(
        "figures", "profile_up_ratio", RUN_RATIOS[ALPHA][FIG_DELTA0]
    )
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
    "collapse_prediction",
    "shock_stability",
    "shocked_structure",
]


if not ALPHA_STUDY:
    STEADY_DELTA0 = sorted({FIG_DELTA0, label(min(DELTA0.values()))}, key=float)


def fronts_file(delta0, seed):
    """The fronts file of one packing in the single-alpha layout."""
    return study_path(FRONTS, ALPHA, delta0=delta0, seed=seed)


def packing_file(delta0, seed):
    """The packing file in the single-alpha layout."""
    return study_path(PACKING, ALPHA, delta0=delta0, seed=seed)


def steady_front_files(wildcards=None):
    """Files of the fronts shown in the v_S(t) panel: the figures' seed at the figures' delta0
    and at the smallest."""
    return [fronts_file(d, FIG_SEED) for d in STEADY_DELTA0]


def steady_fronts():
    """(fronts file, u_P ratio) of the v_S(t) panel's runs: the weakest, a crossover and the
    strongest u_P of each delta0 of `steady_front_files`."""
    chosen = []
    for d in STEADY_DELTA0:
        ratios = RUN_RATIOS[ALPHA][d]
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


CONVERGENCE = config["convergence"]
CONVERGENCE_DELTA0 = [
    label(min(DELTA0.values())),
    label(max(DELTA0.values())),
]
CONVERGENCE_SEED = str(CONVERGENCE["seed"])
CONVERGENCE_RATIOS = [label(ratio) for ratio in CONVERGENCE["up_ratios"]]
if not ALPHA_STUDY:
    FIGURE_RUNS = study_path(RUNS, ALPHA, delta0=FIG_DELTA0, seed=FIG_SEED)
if not ALPHA_STUDY and not THREE_D:
    # the convergence study is the 2D default's (its config section comes with any config)
    if CONVERGENCE_SEED not in SEEDS:
        raise ValueError(
            f"config convergence.seed={CONVERGENCE['seed']!r} is not allowed; use one of {sorted(SEEDS)}"
        )
    for ratio in CONVERGENCE["up_ratios"]:
        for d in CONVERGENCE_DELTA0:
            if label(ratio) not in RUN_RATIOS[ALPHA][d]:
                raise ValueError(
                    f"config convergence.up_ratios holds {ratio!r}, which is not allowed; use "
                    f"ratios run at delta0 = {d} (shock.up_ratios within shock.strain_max): "
                    f"{RUN_RATIOS[ALPHA][d]}"
                )


def convergence_packings(wildcards=None):
    return [packing_file(d, CONVERGENCE_SEED) for d in CONVERGENCE_DELTA0]


def convergence_fronts(wildcards=None):
    return [fronts_file(d, CONVERGENCE_SEED) for d in CONVERGENCE_DELTA0]


def convergence_params(wildcards):
    return to_json(
        dict(
            cases=[
                (
                    DELTA0[d],
                    packing_file(d, CONVERGENCE_SEED),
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
            steps = shock_steps(DELTA0[d], UP_RATIOS[r], MODEL)
            seconds += (1 + CONVERGENCE["dt_divisor"]) * sizing.md_seconds(
                steps, N, THREADS
            )
    return sizing.minutes(seconds)


def largest_strain(wildcards):
    """Model strain of the strongest run of the job's delta0 and alpha."""
    alpha = alpha_label(wildcards)
    return model_strain(
        max(run_ratios(wildcards.delta0, alpha)),
        DELTA0[wildcards.delta0],
        ALPHAS[alpha],
    )


def hugoniot_case_params(wildcards):
    heating = config["hugoniot"]["heating"]
    return to_json(
        dict(
            config["hugoniot"],
            delta0=DELTA0[wildcards.delta0],
            largest_strain=largest_strain(wildcards),
            tolerance=config["packing"]["tolerance"],
            seed=int(wildcards.seed),
            heating=dict(heating, heated=int(wildcards.seed) in heating["seeds"]),
        )
    )


QUASISTATIC_PATH = "hugoniot/delta0_{delta0}/seed_{seed}.nc"


def hugoniot_files(wildcards):
    return [f for _, _, f in per_packing_files(QUASISTATIC_PATH, wildcards)]


def hugoniot_params(wildcards):
    return to_json(dict(cases=per_packing_files(QUASISTATIC_PATH, wildcards)))


def hugoniot_runtime(wildcards):
    """Minutes for the relaxations of one packing's path (its strains:
    jamshock.studies.hugoniot.hugoniot_strains)."""
    h = config["hugoniot"]
    strains = hugoniot.hugoniot_strains(
        DELTA0[wildcards.delta0],
        largest_strain(wildcards),
        h["per_decade"],
        h["strain_margin"],
    ).size
    # a heated packing's heated runs and quenches cost about as much as its path again
    heated = int(wildcards.seed) in h["heating"]["seeds"]
    return sizing.minutes(
        (2 if heated else 1) * sizing.path_seconds(N, strains, THREADS)
    )


def scaling_params(wildcards):
    return to_json(dict(alpha=ALPHAS[alpha_label(wildcards)], **config["scaling"]))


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

# jamshock: from a config to shock datasets (see README.md and docs/workflow.md).


configfile: "config/config.yaml"


include: "rules/common.smk"


onsuccess:
    cancel_pending_timers()


onerror:
    cancel_pending_timers()


include: "rules/packing.smk"
include: "rules/shock.smk"
include: "rules/fronts.smk"
include: "rules/collect.smk"
include: "rules/hugoniot.smk"
include: "rules/scaling.smk"


if ALPHA_STUDY:

    include: "rules/alpha.smk"

    rule all:
        default_target: True
        input:
            report="results/alpha/index.html",

elif FRICTION_STUDY:

    include: "rules/friction.smk"

    rule all:
        default_target: True
        input:
            report=study_path("friction/index.html"),

elif THREE_D:

    include: "rules/finite_size.smk"
    include: "rules/dimension.smk"

    rule all:
        default_target: True
        input:
            report=study_path("report/index.html"),
            trajectory=rules.dimension_trajectory.output,

else:

    include: "rules/convergence.smk"
    include: "rules/finite_size.smk"
    include: "rules/structure.smk"
    include: "rules/figures.smk"
    include: "rules/chain.smk"
    include: "rules/ordered.smk"
    include: "rules/curved.smk"
    include: "rules/trajectories.smk"
    include: "rules/report.smk"

    rule all:
        default_target: True
        input:
            report="results/report/index.html",
            trajectories=rules.trajectories.output,

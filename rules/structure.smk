# The structure a front leaves (results/structure.nc, jamshock.studies.structure): more
# quasi-static paths of a few packings per delta0, other protocols and steps beside the
# default's own, and the shocked material of every strong run quenched behind its front.


include: "structure_helpers.smk"


rule structure_path:
    input:
        packing=study_path(PACKING),
    output:
        path=STRUCTURE_PATH,
    log:
        "logs/structure/paths/{protocol}_{per_decade}/delta0_{delta0}/seed_{seed}.log",
    benchmark:
        "results/benchmarks/structure/paths/{protocol}_{per_decade}/delta0_{delta0}/seed_{seed}.tsv"
    priority: PRIORITY["run"]
    conda:
        "envs/jamshock.yaml"
    threads: THREADS
    resources:
        mem_mb=memory_mb,
        runtime=structure_path_runtime,
    params:
        args=structure_path_params,
        code=code_version("hugoniot_case"),
    shell:
        job_command("hugoniot_case", ["packing"], ["path"])


rule quench:
    input:
        packing=study_path(PACKING),
        runs=study_path(RUNS),
    output:
        quench=QUENCHED,
    log:
        "logs/structure/quench/delta0_{delta0}/seed_{seed}.log",
    benchmark:
        "results/benchmarks/structure/quench/delta0_{delta0}/seed_{seed}.tsv"
    priority: PRIORITY["run"]
    conda:
        "envs/jamshock.yaml"
    threads: THREADS
    resources:
        mem_mb=memory_mb,
        runtime=10,
    params:
        args=quench_params,
        code=code_version("quench"),
    shell:
        job_command("quench", ["packing", "runs"], ["quench"])


rule structure:
    input:
        shocks="results/shocks.nc",
        hugoniot="results/hugoniot.nc",
        paths=[f for *_, f in structure_path_cases()],
        quenched=expand(QUENCHED, delta0=DELTA0, seed=SEEDS),
    output:
        structure="results/structure.nc",
    log:
        "logs/structure.log",
    benchmark:
        "results/benchmarks/structure/structure.tsv"
    priority: PRIORITY["aggregate"]
    conda:
        "envs/jamshock.yaml"
    threads: 1
    resources:
        mem_mb=memory_mb,
        runtime=10,
    params:
        args=structure_params,
        code=code_version("structure"),
    shell:
        job_command("structure", ["shocks", "hugoniot"], ["structure"])

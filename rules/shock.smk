rule shock:
    input:
        packing=study_path(PACKING),
    output:
        runs=study_path(RUNS),
    log:
        log_path("shock/delta0_{delta0}/seed_{seed}.log"),
    benchmark:
        study_path("benchmarks/shock/delta0_{delta0}/seed_{seed}.tsv")
    priority: PRIORITY["run"]
    conda:
        "envs/jamshock.yaml"
    threads: THREADS
    resources:
        mem_mb=shock_memory_mb,
        runtime=shock_runtime,
    params:
        args=shock_params,
        code=code_version("shock"),
    shell:
        job_command("shock", ["packing"], ["runs"])

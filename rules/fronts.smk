rule fronts:
    input:
        runs=study_path(RUNS),
    output:
        fronts=study_path(FRONTS),
    log:
        log_path("fronts/delta0_{delta0}/seed_{seed}.log"),
    benchmark:
        study_path("benchmarks/fronts/delta0_{delta0}/seed_{seed}.tsv")
    priority: PRIORITY["front"]
    conda:
        "envs/jamshock.yaml"
    threads: 1
    resources:
        mem_mb=shock_memory_mb,
        runtime=10,
    params:
        args=fronts_params,
        code=code_version("fronts"),
    shell:
        job_command("fronts", ["runs"], ["fronts"])

rule shock:
    input:
        packing="results/packings/delta0_{delta0}/seed_{seed}.nc",
    output:
        runs="results/shocks/delta0_{delta0}/seed_{seed}.nc",
    log:
        "logs/shock/delta0_{delta0}/seed_{seed}.log",
    benchmark:
        "results/benchmarks/shock/delta0_{delta0}/seed_{seed}.tsv"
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

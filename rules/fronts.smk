rule fronts:
    input:
        runs="results/shocks/delta0_{delta0}/seed_{seed}.nc",
    output:
        fronts="results/fronts/delta0_{delta0}/seed_{seed}.nc",
    log:
        "logs/fronts/delta0_{delta0}/seed_{seed}.log",
    benchmark:
        "results/benchmarks/fronts/delta0_{delta0}/seed_{seed}.tsv"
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

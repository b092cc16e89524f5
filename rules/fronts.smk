rule fronts:
    input:
        run="results/shocks/delta0_{delta0}/seed_{seed}/up_{up_ratio}.nc",
    output:
        front="results/fronts/delta0_{delta0}/seed_{seed}/up_{up_ratio}.nc",
    log:
        "logs/fronts/delta0_{delta0}/seed_{seed}/up_{up_ratio}.log",
    benchmark:
        "results/benchmarks/fronts/delta0_{delta0}/seed_{seed}/up_{up_ratio}.tsv"
    conda:
        "envs/jamshock.yaml"
    threads: 1
    resources:
        mem_mb=memory_mb,
        runtime=10,
    params:
        args=fronts_params,
        code=code_version("fronts"),
    shell:
        stage_command("fronts", ["run"], ["front"])

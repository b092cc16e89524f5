rule collect:
    input:
        fronts=front_files,
        packings=packing_files,
    output:
        shocks="results/shocks.nc",
    log:
        "logs/collect.log",
    benchmark:
        "results/benchmarks/collect/collect.tsv"
    conda:
        "envs/jamshock.yaml"
    threads: 1
    resources:
        mem_mb=memory_mb,
        runtime=10,
    params:
        args=collect_params,
        code=code_version("collect"),
    shell:
        job_command("collect", outputs=["shocks"])

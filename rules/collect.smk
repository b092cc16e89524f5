rule collect:
    input:
        fronts=front_files,
        packings=packing_files,
    output:
        shocks="results/shocks.nc",
    log:
        "logs/collect.log",
    params:
        args=collect_params,
        code=CODE_VERSION,
    threads: 1
    resources:
        mem_mb=memory_mb,
        runtime=10,
    conda:
        "envs/jamshock.yaml"
    shell:
        stage_command("collect")

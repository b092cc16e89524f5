rule collect:
    input:
        fronts=front_files,
        packings=packing_files,
    output:
        shocks=study_path("shocks.nc"),
    log:
        log_path("collect.log"),
    benchmark:
        study_path("benchmarks/collect/collect.tsv")
    priority: PRIORITY["aggregate"]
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

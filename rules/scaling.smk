rule scaling:
    input:
        shocks=study_path("shocks.nc"),
        hugoniot=study_path("hugoniot.nc"),
    output:
        scaling=study_path("scaling.nc"),
    log:
        log_path("scaling.log"),
    benchmark:
        study_path("benchmarks/scaling/scaling.tsv")
    priority: PRIORITY["aggregate"]
    conda:
        "envs/jamshock.yaml"
    threads: 1
    resources:
        mem_mb=memory_mb,
        runtime=10,
    params:
        args=scaling_params,
        code=code_version("scaling"),
    shell:
        job_command("scaling", ["shocks", "hugoniot"], ["scaling"])

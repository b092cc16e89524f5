rule scaling:
    input:
        shocks="results/shocks.nc",
        hugoniot="results/hugoniot.nc",
    output:
        scaling="results/scaling.nc",
    log:
        "logs/scaling.log",
    benchmark:
        "results/benchmarks/scaling/scaling.tsv"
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

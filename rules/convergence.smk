rule convergence:
    input:
        packings=convergence_packings,
        fronts=convergence_fronts,
    output:
        convergence="results/convergence.nc",
    log:
        "logs/convergence.log",
    benchmark:
        "results/benchmarks/convergence/convergence.tsv"
    priority: PRIORITY["study"]
    conda:
        "envs/jamshock.yaml"
    threads: THREADS
    resources:
        mem_mb=shock_memory_mb,
        runtime=convergence_runtime,
    params:
        args=convergence_params,
        code=code_version("convergence"),
    shell:
        job_command("convergence", outputs=["convergence"])

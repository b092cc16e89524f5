rule curved:
    output:
        curved="results/curved.nc",
    log:
        "logs/curved.log",
    benchmark:
        "results/benchmarks/curved/curved.tsv"
    priority: PRIORITY["run"]
    conda:
        "envs/jamshock.yaml"
    threads: THREADS
    resources:
        mem_mb=lambda wildcards: sizing.memory_mb(config["curved"]["n"]),
        runtime=curved_runtime,
    params:
        args=lambda wildcards: to_json(dict(config["curved"], **MODEL)),
        code=code_version("curved"),
    shell:
        job_command("curved", outputs=["curved"])

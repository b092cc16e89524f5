rule ordered:
    input:
        packing=packing_file(label(min(DELTA0.values())), FIG_SEED),
    output:
        ordered="results/ordered.nc",
    log:
        "logs/ordered.log",
    benchmark:
        "results/benchmarks/ordered/ordered.tsv"
    priority: PRIORITY["run"]
    conda:
        "envs/jamshock.yaml"
    threads: THREADS
    resources:
        mem_mb=memory_mb,
        runtime=ordered_runtime,
    params:
        args=lambda wildcards: to_json(config["ordered"]),
        code=code_version("ordered"),
    shell:
        job_command("ordered", ["packing"], ["ordered"])

rule chain:
    output:
        chain="results/chain.nc",
    log:
        "logs/chain.log",
    benchmark:
        "results/benchmarks/chain/chain.tsv"
    priority: PRIORITY["run"]
    conda:
        "envs/jamshock.yaml"
    threads: 1
    resources:
        mem_mb=memory_mb,
        runtime=chain_runtime,
    params:
        args=lambda wildcards: to_json(config["chain"]),
        code=code_version("chain"),
    shell:
        job_command("chain", outputs=["chain"])

rule chain:
    output:
        chain="results/chain.nc",
    log:
        "logs/chain.log",
    benchmark:
        "results/benchmarks/chain/chain.tsv"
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
        stage_command("chain", outputs=["chain"])


rule ordered:
    input:
        packing=f"results/packings/delta0_{label(min(config['packing']['delta0']))}/seed_{FIG_SEED}.nc",
    output:
        ordered="results/ordered.nc",
    log:
        "logs/ordered.log",
    benchmark:
        "results/benchmarks/ordered/ordered.tsv"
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
        stage_command("ordered", ["packing"], ["ordered"])


rule curved:
    output:
        curved="results/curved.nc",
    log:
        "logs/curved.log",
    benchmark:
        "results/benchmarks/curved/curved.tsv"
    conda:
        "envs/jamshock.yaml"
    threads: THREADS
    resources:
        mem_mb=lambda wildcards: sizing.memory_mb(config["curved"]["n"]),
        runtime=curved_runtime,
    params:
        args=lambda wildcards: to_json(dict(config["curved"], **config["model"])),
        code=code_version("curved"),
    shell:
        stage_command("curved", outputs=["curved"])

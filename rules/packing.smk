rule packing:
    output:
        packing="results/packings/delta0_{delta0}/seed_{seed}.nc",
    log:
        "logs/packing/delta0_{delta0}/seed_{seed}.log",
    benchmark:
        "results/benchmarks/packing/delta0_{delta0}/seed_{seed}.tsv"
    conda:
        "envs/jamshock.yaml"
    threads: THREADS
    resources:
        mem_mb=memory_mb,
        runtime=packing_runtime,
    params:
        args=packing_params,
        code=code_version("packing"),
    shell:
        job_command("packing", outputs=["packing"])

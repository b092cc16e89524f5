rule packing:
    output:
        packing="results/packings/delta0_{delta0}/seed_{seed}.nc",
    log:
        "logs/packing/delta0_{delta0}/seed_{seed}.log",
    params:
        args=packing_params,
        code=CODE_VERSION,
    threads: THREADS
    resources:
        mem_mb=memory_mb,
        runtime=packing_runtime,
    conda:
        "envs/jamshock.yaml"
    shell:
        stage_command("packing")

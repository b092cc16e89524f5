rule packing:
    output:
        packing=study_path(PACKING),
    log:
        log_path("packing/delta0_{delta0}/seed_{seed}.log"),
    benchmark:
        study_path("benchmarks/packing/delta0_{delta0}/seed_{seed}.tsv")
    priority: PRIORITY["packing"]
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

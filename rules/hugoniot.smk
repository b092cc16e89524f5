rule hugoniot_case:
    input:
        packing="results/packings/delta0_{delta0}/seed_{seed}.nc",
    output:
        path="results/hugoniot/delta0_{delta0}/seed_{seed}.nc",
    log:
        "logs/hugoniot/delta0_{delta0}/seed_{seed}.log",
    benchmark:
        "results/benchmarks/hugoniot/delta0_{delta0}/seed_{seed}.tsv"
    conda:
        "envs/jamshock.yaml"
    threads: THREADS
    resources:
        mem_mb=memory_mb,
        runtime=hugoniot_runtime,
    params:
        args=hugoniot_case_params,
        code=code_version("hugoniot_case"),
    shell:
        job_command("hugoniot_case", ["packing"], ["path"])


rule hugoniot:
    input:
        paths=hugoniot_files,
    output:
        hugoniot="results/hugoniot.nc",
    log:
        "logs/hugoniot.log",
    benchmark:
        "results/benchmarks/hugoniot/hugoniot.tsv"
    conda:
        "envs/jamshock.yaml"
    threads: 1
    resources:
        mem_mb=memory_mb,
        runtime=10,
    params:
        args=hugoniot_params,
        code=code_version("hugoniot"),
    shell:
        job_command("hugoniot", outputs=["hugoniot"])

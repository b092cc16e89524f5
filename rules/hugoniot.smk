rule hugoniot_case:
    input:
        packing=study_path(PACKING),
    output:
        path=study_path(QUASISTATIC_PATH),
    log:
        log_path("hugoniot/delta0_{delta0}/seed_{seed}.log"),
    benchmark:
        study_path("benchmarks/hugoniot/delta0_{delta0}/seed_{seed}.tsv")
    priority: PRIORITY["run"]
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
        hugoniot=study_path("hugoniot.nc"),
    log:
        log_path("hugoniot.log"),
    benchmark:
        study_path("benchmarks/hugoniot/hugoniot.tsv")
    priority: PRIORITY["aggregate"]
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

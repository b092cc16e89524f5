include: "finite_size_helpers.smk"


rule finite_size_packing:
    output:
        packing=study_path(
            "finite_size/packings/delta0_{fs_delta0}/width_x{width}/seed_{fs_seed}.nc"
        ),
    log:
        log_path(
            "finite_size/packings/delta0_{fs_delta0}/width_x{width}/seed_{fs_seed}.log"
        ),
    benchmark:
        study_path(
            "benchmarks/finite_size/packings/delta0_{fs_delta0}/width_x{width}/seed_{fs_seed}.tsv"
        )
    priority: PRIORITY["packing"]
    conda:
        "envs/jamshock.yaml"
    threads: THREADS
    resources:
        mem_mb=finite_size_memory_mb,
        runtime=finite_size_packing_runtime,
    params:
        args=finite_size_packing_params,
        code=code_version("packing"),
    shell:
        job_command("packing", outputs=["packing"])


rule finite_size_case:
    input:
        packing=finite_size_packing_file,
    output:
        case=study_path(
            "finite_size/delta0_{fs_delta0}/width_x{width}/seed_{fs_seed}.nc"
        ),
    log:
        log_path("finite_size/delta0_{fs_delta0}/width_x{width}/seed_{fs_seed}.log"),
    benchmark:
        study_path(
            "benchmarks/finite_size/delta0_{fs_delta0}/width_x{width}/seed_{fs_seed}.tsv"
        )
    priority: PRIORITY["run"]
    conda:
        "envs/jamshock.yaml"
    threads: THREADS
    resources:
        mem_mb=finite_size_memory_mb,
        runtime=finite_size_runtime,
    params:
        args=finite_size_case_params,
        code=code_version("finite_size_case"),
    shell:
        job_command("finite_size_case", ["packing"], ["case"])


rule finite_size:
    input:
        cases=finite_size_files,
    output:
        finite_size=study_path("finite_size.nc"),
    log:
        log_path("finite_size.log"),
    benchmark:
        study_path("benchmarks/finite_size/finite_size.tsv")
    priority: PRIORITY["aggregate"]
    conda:
        "envs/jamshock.yaml"
    threads: 1
    resources:
        mem_mb=memory_mb,
        runtime=10,
    params:
        args=finite_size_params,
        code=code_version("finite_size"),
    shell:
        job_command("finite_size", outputs=["finite_size"])

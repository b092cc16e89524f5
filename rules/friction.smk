include: "friction_helpers.smk"


rule friction_case:
    input:
        packing=friction_packing_file,
    output:
        case=study_path("friction/mu_{mu}/delta0_{fr_delta0}/seed_{fr_seed}.nc"),
    log:
        log_path("friction/mu_{mu}/delta0_{fr_delta0}/seed_{fr_seed}.log"),
    benchmark:
        study_path("benchmarks/friction/mu_{mu}/delta0_{fr_delta0}/seed_{fr_seed}.tsv")
    priority: PRIORITY["run"]
    conda:
        "envs/jamshock.yaml"
    threads: THREADS
    resources:
        mem_mb=shock_memory_mb,
        runtime=friction_runtime,
    params:
        args=friction_case_params,
        code=code_version("friction_case"),
    shell:
        job_command("friction_case", ["packing"], ["case"])


rule friction:
    input:
        cases=friction_files,
    output:
        friction=study_path("friction/friction.nc"),
    log:
        log_path("friction/friction.log"),
    benchmark:
        study_path("benchmarks/friction/friction.tsv")
    priority: PRIORITY["aggregate"]
    conda:
        "envs/jamshock.yaml"
    threads: 1
    resources:
        mem_mb=memory_mb,
        runtime=10,
    params:
        args=friction_params,
        code=code_version("friction"),
    shell:
        job_command("friction", outputs=["friction"])


rule friction_report:
    input:
        friction=study_path("friction/friction.nc"),
        template="report/templates/friction.html.j2",
        tables="report/templates/tables.html.j2",
    output:
        **{
            name: report(
                study_path(f"friction/figures/{name}.png"),
                caption=f"../report/captions/friction_{name}.rst",
                category="Friction",
            )
            for name in ("speed_ratio", "shares")
        },
        html=study_path("friction/index.html"),
    log:
        log_path("friction/report.log"),
    priority: PRIORITY["aggregate"]
    conda:
        "envs/jamshock.yaml"
    threads: 1
    resources:
        mem_mb=memory_mb,
        runtime=10,
    params:
        args=friction_report_params,
        code=code_version("friction_report"),
    shell:
        job_command("friction_report", ["friction"], ["html"])

include: "friction_helpers.smk"


rule friction_packing:
    output:
        packings=MADE_PACKINGS,
    log:
        log_path("friction/made_with_friction/packings/mu_{mu}/seed_{fr_seed}.log"),
    benchmark:
        study_path(
            "benchmarks/friction/made_with_friction/packings/mu_{mu}/seed_{fr_seed}.tsv"
        )
    priority: PRIORITY["packing"]
    conda:
        "envs/jamshock.yaml"
    threads: THREADS
    resources:
        mem_mb=memory_mb,
        runtime=friction_packing_runtime,
    params:
        args=friction_packing_params,
        code=code_version("friction_packing"),
    shell:
        job_command("friction_packing", outputs=["packings"])


rule friction_case:
    input:
        packing=friction_packing_file,
        reference=friction_reference_file,
    output:
        case=study_path(
            "friction/{fr_protocol}/mu_{mu}/delta0_{fr_delta0}/seed_{fr_seed}.nc"
        ),
    log:
        log_path("friction/{fr_protocol}/mu_{mu}/delta0_{fr_delta0}/seed_{fr_seed}.log"),
    benchmark:
        study_path(
            "benchmarks/friction/{fr_protocol}/mu_{mu}/delta0_{fr_delta0}/seed_{fr_seed}.tsv"
        )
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
        job_command("friction_case", ["packing", "reference"], ["case"])


rule friction_scaling:
    input:
        cases=friction_mu_files,
    output:
        scaling=study_path("friction/{fr_protocol}/mu_{mu}/scaling.nc"),
    log:
        log_path("friction/{fr_protocol}/mu_{mu}/scaling.log"),
    benchmark:
        study_path("benchmarks/friction/{fr_protocol}/mu_{mu}/scaling.tsv")
    priority: PRIORITY["aggregate"]
    conda:
        "envs/jamshock.yaml"
    threads: 1
    resources:
        mem_mb=memory_mb,
        runtime=10,
    params:
        args=friction_scaling_params,
        code=code_version("friction_scaling"),
    shell:
        job_command("friction_scaling", outputs=["scaling"])


rule friction:
    input:
        cases=friction_files,
        scalings=friction_scaling_files,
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


rule friction_coast:
    input:
        packing=coasting_packing_file,
    output:
        case=study_path(
            "friction/coasting/mu_{mu}/delta0_{co_delta0}/seed_{co_seed}.nc"
        ),
    log:
        log_path("friction/coasting/mu_{mu}/delta0_{co_delta0}/seed_{co_seed}.log"),
    benchmark:
        study_path(
            "benchmarks/friction/coasting/mu_{mu}/delta0_{co_delta0}/seed_{co_seed}.tsv"
        )
    priority: PRIORITY["run"]
    conda:
        "envs/jamshock.yaml"
    threads: THREADS
    resources:
        mem_mb=shock_memory_mb,
        runtime=coasting_runtime,
    params:
        args=coasting_case_params,
        code=code_version("friction_coast"),
    shell:
        job_command("friction_coast", ["packing"], ["case"])


rule friction_coasting:
    input:
        cases=coasting_files,
    output:
        coasting=study_path("friction/coasting.nc"),
    log:
        log_path("friction/coasting.log"),
    benchmark:
        study_path("benchmarks/friction/coasting.tsv")
    priority: PRIORITY["aggregate"]
    conda:
        "envs/jamshock.yaml"
    threads: 1
    resources:
        mem_mb=memory_mb,
        runtime=10,
    params:
        args=coasting_params,
        code=code_version("friction_coasting"),
    shell:
        job_command("friction_coasting", outputs=["coasting"])


rule friction_report:
    input:
        friction=study_path("friction/friction.nc"),
        scalings=friction_scaling_files,
        coasting=coasting_study_files,
        template="report/templates/friction.html.j2",
        tables="report/templates/tables.html.j2",
    output:
        **{
            name: report(
                study_path(f"friction/figures/{name}.png"),
                caption=f"../report/captions/friction_{caption}.rst",
                category="Friction",
            )
            for name, caption in FRICTION_FIGURES.items()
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

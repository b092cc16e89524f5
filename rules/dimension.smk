# The run of spheres (packing.dimension 3): its figures, GSD trajectory and report, with the
# 2D run's results beside it (results/*.nc of the same project) where they exist.


include: "dimension_helpers.smk"


rule dimension_figures:
    input:
        scaling=study_path("scaling.nc"),
        scaling_2d=two_d_results("scaling.nc"),
        snapshot=FIGURE_RUNS,
    output:
        **{
            name: report(
                study_path(f"figures/{name}.png"),
                caption=f"../report/captions/{name}.rst",
                category="Three dimensions",
            )
            for name in DIMENSION_FIGURES
        },
        vector=expand(study_path("figures/{name}.svg"), name=DIMENSION_FIGURES),
    log:
        log_path("figures.log"),
    benchmark:
        study_path("benchmarks/figures/figures.tsv")
    priority: PRIORITY["aggregate"]
    conda:
        "envs/jamshock.yaml"
    threads: 1
    resources:
        mem_mb=memory_mb,
        runtime=10,
    params:
        args=trajectories_params,
        code=code_version("dimension_figures"),
    shell:
        job_command(
            "dimension_figures",
            ["scaling", "scaling_2d", "snapshot"],
            [f"figures={study_path('figures')}"],
        )


rule dimension_trajectory:
    input:
        snapshot=FIGURE_RUNS,
    output:
        fig1=study_path("trajectories/fig1.gsd"),
    log:
        log_path("trajectories.log"),
    priority: PRIORITY["study"]
    conda:
        "envs/jamshock.yaml"
    threads: 1
    resources:
        mem_mb=memory_mb,
        runtime=10,
    params:
        args=trajectories_params,
        code=code_version("dimension_trajectory"),
    shell:
        job_command("dimension_trajectory", ["snapshot"], ["fig1"])


rule dimension_report:
    input:
        shocks=study_path("shocks.nc"),
        scaling=study_path("scaling.nc"),
        hugoniot=study_path("hugoniot.nc"),
        finite_size=study_path("finite_size.nc"),
        packings=packing_files,
        shocks_2d=two_d_results("shocks.nc"),
        scaling_2d=two_d_results("scaling.nc"),
        hugoniot_2d=two_d_results("hugoniot.nc"),
        figures=expand(study_path("figures/{name}.png"), name=DIMENSION_FIGURES),
        template="report/templates/dimension.html.j2",
        tables="report/templates/tables.html.j2",
    output:
        html=study_path("report/index.html"),
    log:
        log_path("report.log"),
    priority: PRIORITY["aggregate"]
    conda:
        "envs/jamshock.yaml"
    threads: 1
    resources:
        mem_mb=memory_mb,
        runtime=10,
    params:
        args=dimension_report_params,
        code=code_version("dimension_report"),
    shell:
        job_command(
            "dimension_report",
            [
                "shocks",
                "scaling",
                "hugoniot",
                "finite_size",
                "shocks_2d",
                "scaling_2d",
                "hugoniot_2d",
                f"figures={study_path('figures')}",
            ],
            ["html"],
        )

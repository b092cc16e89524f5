rule report:
    input:
        shocks="results/shocks.nc",
        scaling="results/scaling.nc",
        chain="results/chain.nc",
        ordered="results/ordered.nc",
        curved="results/curved.nc",
        convergence="results/convergence.nc",
        finite_size="results/finite_size.nc",
        hugoniot="results/hugoniot.nc",
        structure="results/structure.nc",
        figures=expand("results/figures/{name}.png", name=FIGURES),
        widths="results/figures/fig2a_widths.json",
        animation="results/figures/fig1_animation.webm",
        template="report/templates/index.html.j2",
        tables="report/templates/tables.html.j2",
    output:
        html="results/report/index.html",
        summary="results/report/summary.json",
    log:
        "logs/report.log",
    priority: PRIORITY["aggregate"]
    conda:
        "envs/jamshock.yaml"
    threads: 1
    resources:
        mem_mb=memory_mb,
        runtime=10,
    params:
        args=report_params,
        code=code_version("report"),
    shell:
        job_command(
            "report",
            [
                "shocks",
                "scaling",
                "chain",
                "ordered",
                "curved",
                "convergence",
                "finite_size",
                "hugoniot",
                "structure",
                "figures=results/figures",
            ],
            ["html"],
        )

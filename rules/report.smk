rule report:
    input:
        shocks="results/shocks.nc",
        scaling="results/scaling.nc",
        chain="results/chain.nc",
        ordered="results/ordered.nc",
        curved="results/curved.nc",
        convergence="results/convergence.nc",
        figures=expand("results/figures/{name}.png", name=FIGURES),
        widths="results/figures/fig2a_widths.json",
        template="report/templates/index.html.j2",
    output:
        html="results/report/index.html",
        summary="results/report/summary.json",
    log:
        "logs/report.log",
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
        stage_command(
            "report",
            "{input.shocks} {input.scaling} {input.chain} {input.ordered} {input.curved} {input.convergence} results/figures",
            "{output.html}",
        )

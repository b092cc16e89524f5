rule figures:
    input:
        shocks="results/shocks.nc",
        scaling="results/scaling.nc",
        snapshot=FIGURE_RUNS,
        profile=FIGURE_RUNS,
        chain="results/chain.nc",
        ordered="results/ordered.nc",
        curved="results/curved.nc",
        finite_size="results/finite_size.nc",
        hugoniot="results/hugoniot.nc",
        structure="results/structure.nc",
        steady=steady_front_files,
    output:
        **{
            name: report(
                f"results/figures/{name}.png",
                caption=f"../report/captions/{name}.rst",
                category="Figures",
            )
            for name in FIGURES
        },
        vector=expand("results/figures/{name}.svg", name=FIGURES),
        animation="results/figures/fig1_animation.webm",
        widths="results/figures/fig2a_widths.json",
    log:
        "logs/figures.log",
    benchmark:
        "results/benchmarks/figures/figures.tsv"
    priority: PRIORITY["aggregate"]
    conda:
        "envs/jamshock.yaml"
    threads: 1
    resources:
        mem_mb=memory_mb,
        runtime=10,
    params:
        args=figures_params,
        code=code_version("figures"),
    shell:
        job_command(
            "figures",
            [
                "shocks",
                "scaling",
                "snapshot",
                "profile",
                "chain",
                "ordered",
                "curved",
                "finite_size",
                "hugoniot",
                "structure",
                "steady",
            ],
            ["figures=results/figures"],
        )

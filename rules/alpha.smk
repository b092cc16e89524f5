# The alpha study (model.alpha a list): every alpha's scaling side by side, its figures and report.


include: "alpha_helpers.smk"


rule alpha:
    input:
        scalings=alpha_files("scaling.nc"),
    output:
        alpha="results/alpha/alpha.nc",
    log:
        "logs/alpha/alpha.log",
    benchmark:
        "results/alpha/benchmarks/alpha.tsv"
    priority: PRIORITY["aggregate"]
    conda:
        "envs/jamshock.yaml"
    threads: 1
    resources:
        mem_mb=memory_mb,
        runtime=10,
    params:
        args=alpha_params,
        code=code_version("alpha"),
    shell:
        job_command("alpha", outputs=["alpha"])


rule alpha_figures:
    input:
        alpha="results/alpha/alpha.nc",
        scalings=alpha_files("scaling.nc"),
    output:
        **{
            name: report(
                f"results/alpha/figures/{name}.png",
                caption=f"../report/captions/{name}.rst",
                category="The alpha study",
            )
            for name in ALPHA_FIGURES
        },
        vector=expand("results/alpha/figures/{name}.svg", name=ALPHA_FIGURES),
    log:
        "logs/alpha/figures.log",
    benchmark:
        "results/alpha/benchmarks/figures.tsv"
    priority: PRIORITY["aggregate"]
    conda:
        "envs/jamshock.yaml"
    threads: 1
    resources:
        mem_mb=memory_mb,
        runtime=10,
    params:
        args=alpha_params,
        code=code_version("alpha_figures"),
    shell:
        job_command("alpha_figures", ["alpha"], ["figures=results/alpha/figures"])


rule alpha_report:
    input:
        alpha="results/alpha/alpha.nc",
        scalings=alpha_files("scaling.nc"),
        hugoniots=alpha_files("hugoniot.nc"),
        figures=expand("results/alpha/figures/{name}.png", name=ALPHA_FIGURES),
        template="report/templates/alpha.html.j2",
        tables="report/templates/tables.html.j2",
    output:
        html="results/alpha/index.html",
    log:
        "logs/alpha/report.log",
    priority: PRIORITY["aggregate"]
    conda:
        "envs/jamshock.yaml"
    threads: 1
    resources:
        mem_mb=memory_mb,
        runtime=10,
    params:
        args=alpha_report_params,
        code=code_version("alpha_report"),
    shell:
        job_command(
            "alpha_report", ["alpha", "figures=results/alpha/figures"], ["html"]
        )

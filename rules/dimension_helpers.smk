# Helpers of the 3D rules (rules/dimension.smk): the 3D report's figures, and the 2D run's
# results beside it (results/*.nc of the same project) where they exist.

#: the 3D report's figures
DIMENSION_FIGURES = ["dimension_collapse", "fig1"]


def two_d_results(name):
    """The 2D run's results/<name> in this project, as an input list: empty where the 2D run
    has not been made (the report then has no comparison)."""
    path = f"results/{name}"
    return [path] if os.path.exists(path) else []


def dimension_report_params(wildcards):
    return to_json(
        dict(
            config=config,
            figures=DIMENSION_FIGURES,
            packings=per_packing_files(PACKING, wildcards),
            templates=os.path.relpath(Path(workflow.basedir) / "report" / "templates"),
        )
    )

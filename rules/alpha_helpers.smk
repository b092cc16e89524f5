# Helpers of rules/alpha.smk: the alpha study (model.alpha a list).

ALPHA_FIGURES = ["alpha_exponents", "alpha_crossover", "alpha_collapses"]


def per_alpha_files(name):
    """(alpha, results/alpha_<alpha>/<name>) of each alpha, in the order of model.alpha."""
    return [(ALPHAS[a], study_path(name, a)) for a in ALPHAS]


def alpha_files(name):
    return [path for _, path in per_alpha_files(name)]


def alpha_params(wildcards):
    return to_json(dict(scalings=per_alpha_files("scaling.nc")))


def alpha_report_params(wildcards):
    return to_json(
        dict(
            scalings=per_alpha_files("scaling.nc"),
            hugoniots=per_alpha_files("hugoniot.nc"),
            figures=ALPHA_FIGURES,
            config=config,
            templates=os.path.relpath(Path(workflow.basedir) / "report" / "templates"),
        )
    )

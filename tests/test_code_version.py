"""Each rule's code version follows the modules its job imports, and only those."""

import ast
import shutil
from pathlib import Path

import pytest

import jamshock
from jamshock.workflow.code_version import imported_modules, job_code_version, job_dependencies

PACKAGE = Path(jamshock.__file__).parent
MD = {"md.forces", "md.neighbors", "md.fire", "md.contact", "piston.run", "systems.packing"}


def test_analysis_jobs_do_not_depend_on_the_md_kernels():
    for rule in ("figures", "report", "scaling", "collect", "fronts"):
        _, modules = job_dependencies(rule, PACKAGE)
        assert not MD & set(modules), (rule, MD & set(modules))
    assert {"output.figures", "analysis.scaling"} <= set(job_dependencies("figures", PACKAGE)[1])
    assert {"md.forces", "piston.run", "md.neighbors"} <= set(job_dependencies("shock", PACKAGE)[1])
    # `from .. import __version__` (output.io's provenance) reads the package's __init__
    assert "__init__" in job_dependencies("scaling", PACKAGE)[1]
    # a jobs.py helper the job calls is part of it
    assert "piston_parameters" in job_dependencies("shock", PACKAGE)[0]


def test_a_module_edit_changes_the_versions_of_the_jobs_importing_it(tmp_path):
    package = shutil.copytree(PACKAGE, tmp_path / "jamshock", ignore=shutil.ignore_patterns("__pycache__"))
    rules = ("packing", "shock", "fronts", "scaling", "figures", "report")
    before = {r: job_code_version(r, package) for r in rules}
    assert before == {r: job_code_version(r, PACKAGE) for r in rules}  # contents, not paths
    for module, changed in (("output/figures.py", {"figures"}),
                            ("analysis/scaling.py", {"scaling", "figures", "report"}),
                            ("md/forces.py", {"packing", "shock"})):
        path = package / module
        original = path.read_text()
        path.write_text(original + "\n# an edit\n")
        after = {r: job_code_version(r, package) for r in rules}
        path.write_text(original)
        assert {r for r in rules if after[r] != before[r]} == changed, module


def test_unknown_rule_is_refused():
    with pytest.raises(ValueError, match="nonsense"):
        job_code_version("nonsense", PACKAGE)


@pytest.mark.parametrize("source, here, expected", [
    ("from .forces import compute_forces", "md", {"md.forces"}),
    ("from ..md.forces import compute_forces", "piston", {"md.forces"}),
    ("from ..md import forces, neighbors", "piston", {"md.forces", "md.neighbors"}),
    ("from ..output import figures", "workflow", {"output.figures"}),
    ("from .. import __version__", "output", {"__init__"}),
    ("from .. import md", "workflow", {"md.__init__"}),
    ("from jamshock.md.forces import compute_forces", "", {"md.forces"}),
    ("from jamshock import units", "", {"units"}),
    ("import jamshock.md.forces", "", {"md.forces"}),
    ("import jamshock.md", "", {"md.__init__"}),
    ("import numpy\nfrom scipy import stats", "analysis", set()),
    ("def f():\n    from ..units import cf_attrs", "analysis", {"units"}),
])
def test_imports_resolve_to_module_files(source, here, expected):
    assert imported_modules(ast.parse(source), here, PACKAGE) == expected

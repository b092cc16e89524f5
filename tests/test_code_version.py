"""Each rule's code version follows the modules its stage imports, and only those."""

import shutil
from pathlib import Path

import pytest

import jamshock
from jamshock.code_version import stage_code_version, stage_dependencies

PACKAGE = Path(jamshock.__file__).parent
MD = {"forces", "neighbors", "fire", "piston", "packing", "contact"}


def test_analysis_stages_do_not_depend_on_the_md_kernels():
    for stage in ("figures", "report", "scaling", "collect", "fronts"):
        _, modules = stage_dependencies(stage, PACKAGE)
        assert not MD & set(modules), (stage, MD & set(modules))
    assert {"figures", "scaling"} <= set(stage_dependencies("figures", PACKAGE)[1])
    assert {"forces", "piston", "neighbors"} <= set(stage_dependencies("shock", PACKAGE)[1])
    # a stages.py helper the stage calls is part of it
    assert "piston_parameters" in stage_dependencies("shock", PACKAGE)[0]


def test_a_module_edit_changes_the_versions_of_the_stages_importing_it(tmp_path):
    package = shutil.copytree(PACKAGE, tmp_path / "jamshock", ignore=shutil.ignore_patterns("__pycache__"))
    stages = ("packing", "shock", "fronts", "scaling", "figures", "report")
    before = {s: stage_code_version(s, package) for s in stages}
    assert before == {s: stage_code_version(s, PACKAGE) for s in stages}  # contents, not paths
    for module, changed in (("figures.py", {"figures"}), ("scaling.py", {"scaling", "figures", "report"}),
                            ("forces.py", {"packing", "shock"})):
        path = package / module
        original = path.read_text()
        path.write_text(original + "\n# an edit\n")
        after = {s: stage_code_version(s, package) for s in stages}
        path.write_text(original)
        assert {s for s in stages if after[s] != before[s]} == changed, module


def test_unknown_stage_is_refused():
    with pytest.raises(ValueError, match="nonsense"):
        stage_code_version("nonsense", PACKAGE)

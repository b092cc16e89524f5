"""Config validation: a bad value fails before any job runs, naming the key and what is allowed."""

import pytest
import yaml

from tests.rules.conftest import copy_workflow, snakemake


def _with(config, path, value):
    node = config
    for key in path[:-1]:
        node = node[key]
    if value is KeyError:
        node[path[-1] + "_typo"] = node.pop(path[-1])
    else:
        node[path[-1]] = value
    return config


@pytest.mark.parametrize(
    "path, value, expected",
    [
        (("packing", "n"), "many", ["n", "integer"]),
        (("packing", "n"), 0, ["n", "minimum"]),
        (("packing", "delta0"), [0.001, -0.002], ["delta0", "exclusiveMinimum"]),
        (("packing", "delta0"), [0.0], ["delta0", "exclusiveMinimum"]),
        (("shock", "up_ratios"), [0.0, 1.0], ["up_ratios", "exclusiveMinimum"]),
        (("packing", "seeds"), KeyError, ["seeds_typo", "was unexpected"]),
        (("model", "alpha"), 4.5, ["alpha", "maximum"]),
        (("model", "prefactor_form"), "hooke", ["prefactor_form", "paper", "textbook"]),
    ],
)
def test_bad_config_fails_before_any_job(tmp_path, path, value, expected):
    workdir = copy_workflow(tmp_path)
    config = yaml.safe_load((workdir / "config" / "smoke.yaml").read_text())
    (workdir / "bad.yaml").write_text(yaml.safe_dump(_with(config, path, value)))
    result = snakemake(workdir, "--configfile", "bad.yaml", check=False)
    message = result.stdout + result.stderr
    assert result.returncode != 0
    for word in expected:
        assert word in message, message
    assert not (workdir / "results").exists()

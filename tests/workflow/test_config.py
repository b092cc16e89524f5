"""Config validation: a bad value fails before any job runs, naming the key and what is allowed."""

import pytest
import yaml

from tests.workflow.conftest import copy_workflow, snakemake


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
        (("model", "alpha"), 1.5, ["alpha", "minimum"]),
        (("model", "alpha"), [2.5, 4.5], ["alpha", "maximum"]),
        (("model", "alpha"), [], ["alpha", "minItems"]),
        (("model", "prefactor_form"), "hooke", ["prefactor_form", "paper", "textbook"]),
        (("finite_size", "width_factors"), [0.0, 1.0], ["width_factors", "exclusiveMinimum"]),
        (("hugoniot", "heating", "seeds"), [1, 9], ["hugoniot.heating.seeds", "9", "not allowed", "packing.seeds"]),
        (("hugoniot", "heating", "fractions"), [0.0], ["fractions", "exclusiveMinimum"]),
        (("hugoniot", "protocol"), "sudden", ["protocol", "sudden", "jump", "incremental"]),
        (("structure", "seeds"), [9], ["structure.seeds", "9", "not allowed", "packing.seeds"]),
        (("structure", "paths"), {"jump": [0]}, ["paths", "minimum"]),
        # a quarter of the smoke box (3.9 wide) leaves under 3 grains across
        (("finite_size", "width_factors"), [0.25, 1.0], ["finite_size.width_factors: 0.25", "grains across"]),
        (("packing", "dimension"), 4, ["dimension", "4 is not one of [2, 3]"]),
        # the smoke's 150 grains at L/W = 12 as spheres: a cross-section 2.1 diameters wide
        (("packing", "dimension"), 3, ["config packing", "2.1", "grains across"]),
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


def test_strain_limit_that_leaves_no_run_names_the_key(tmp_path):
    workdir = copy_workflow(tmp_path)
    config = yaml.safe_load((workdir / "config" / "smoke.yaml").read_text())
    config["shock"]["strain_max"] = 1e-6
    (workdir / "bad.yaml").write_text(yaml.safe_dump(config))
    result = snakemake(workdir, "--configfile", "bad.yaml", check=False)
    message = result.stdout + result.stderr
    assert result.returncode != 0
    assert "shock.strain_max=1e-06 leaves no u_P ratio" in message, message
    assert not (workdir / "results").exists()


def test_each_delta0_runs_the_ratios_within_the_strain_limit(tmp_path):
    # smoke at strain_max 0.05: ratio 20 has model strain 0.022 at delta0 = 0.001 and 0.090 at
    # 0.004, so only the packing at 0.001 runs it; the figure run moves to 0.001
    import json

    workdir = copy_workflow(tmp_path)
    config = yaml.safe_load((workdir / "config" / "smoke.yaml").read_text())
    config["shock"]["strain_max"] = 0.05
    config["figures"]["delta0"] = 0.001
    config["convergence"]["up_ratios"] = [0.03, 1.0]
    (workdir / "c.yaml").write_text(yaml.safe_dump(config))
    result = snakemake(workdir, "results/shocks.nc", "-n", "-p", "--configfile", "c.yaml")
    ratios = {}
    for line in result.stdout.splitlines():
        if "jamshock.workflow.jobs shock" in line:
            params = json.loads(line.split("--params '")[1].split("'")[0])
            delta0 = line.split("results/packings/delta0_")[1].split("/")[0]
            ratios.setdefault(delta0, set()).add(tuple(params["up_ratios"]))
    assert ratios == {"0.001": {(0.03, 1.0, 20.0)}, "0.004": {(0.03, 1.0)}}

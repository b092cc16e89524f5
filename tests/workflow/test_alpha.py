"""The alpha study end to end: the smoke config at alpha = 2 (the control: linear contacts, no
sonic vacuum in the model) and 3, each alpha in its own folder and judged against its own claims."""

import json

import numpy as np
import xarray as xr
import yaml

from jamshock.model import claims
from jamshock.model.theory import crossover_factor
from tests.workflow.conftest import copy_workflow, snakemake

ALPHAS = (2.0, 3.0)


def test_alpha_study_on_the_smoke_config(tmp_path):
    workdir = copy_workflow(tmp_path)
    config = yaml.safe_load((workdir / "config" / "smoke.yaml").read_text())
    config["model"]["alpha"] = list(ALPHAS)
    (workdir / "config" / "alpha_smoke.yaml").write_text(yaml.safe_dump(config))
    snakemake(workdir, "--configfile", "config/alpha_smoke.yaml")
    results = workdir / "results"
    # alpha in every path; nothing in the single-alpha layout, no Hertz-only study
    assert sorted(p.name for p in results.iterdir()) == ["alpha", "alpha_2", "alpha_3"]
    for alpha in ALPHAS:
        folder = results / f"alpha_{alpha:g}"
        packing = xr.open_dataset(folder / "packings/delta0_0.004/seed_1.nc")
        assert json.loads(packing.attrs["parameters"])["alpha"] == alpha
        scaling = xr.open_dataset(folder / "scaling.nc")
        assert scaling.attrs["alpha"] == alpha
        expected = claims.exponents(alpha)
        assert scaling.exponent_v_s0.attrs["paper"] == expected["v_s0"]
        assert scaling.exponent_strong.attrs["paper"] == expected["strong"]
        assert scaling.crossover_ratio_mean.attrs["paper"] == crossover_factor(alpha)
        # the quasi-static prediction runs at each alpha
        assert (folder / "hugoniot.nc").exists() and "quasistatic_u_p_star_level_over_u_star" in scaling
    # the time step follows alpha: the contact stiffness at the same overlap differs
    dts = [xr.open_dataset(results / f"alpha_{a:g}/shocks/delta0_0.004/seed_1.nc", group="up_1").attrs["dt"]
           for a in ALPHAS]
    assert dts[0] != dts[1]
    # the control: no verdict on a crossover that the linear contact's model does not have
    linear = xr.open_dataset(results / "alpha_2/scaling.nc")
    assert linear.crossover_level_mean.attrs["verdict"] == "no claim"
    study = xr.open_dataset(results / "alpha/alpha.nc")
    np.testing.assert_array_equal(study.alpha.values, ALPHAS)
    np.testing.assert_allclose(study.exponent_strong_claim.values, [0.0, 1 / 3])
    page = (results / "alpha/index.html").read_text()
    for alpha in ("2", "3"):
        assert f'id="alpha-{alpha}"' in page
    assert page.count("<th>claim at α</th>") == len(ALPHAS)
    for name in ("alpha_exponents", "alpha_crossover", "alpha_collapses"):
        assert (results / f"alpha/figures/{name}.png").stat().st_size > 10_000
    dry = snakemake(workdir, "-n", "--configfile", "config/alpha_smoke.yaml")
    assert "Nothing to be done" in dry.stdout + dry.stderr

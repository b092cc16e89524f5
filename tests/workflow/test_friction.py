"""The friction study end to end: config/smoke_friction.yaml on the smoke config's packings
(made by the study's own run: it does not wait for the smoke run), and its bad input."""

import numba
import numpy as np
import pytest
import xarray as xr
import yaml

from jamshock.analysis.fronts import measure_front
from jamshock.output.io import read_dataset
from jamshock.workflow.jobs import shock_run
from tests.workflow.conftest import copy_workflow, snakemake


#: the tests that read the study's run: on one xdist worker, or each worker makes it again
ON_THE_RUN = pytest.mark.xdist_group("friction")


@pytest.fixture(scope="module")
def friction_run(tmp_path_factory):
    workdir = copy_workflow(tmp_path_factory.mktemp("friction"))
    snakemake(workdir, "--configfile", "config/smoke.yaml", "config/smoke_friction.yaml")
    return workdir


@ON_THE_RUN
def test_friction_study_pairs_every_run_with_the_frictionless_engine(friction_run):
    study = xr.open_dataset(friction_run / "results" / "friction" / "friction.nc")
    assert list(study.protocol.values) == ["made_with_friction", "switched_on"]
    assert list(study.mu.values) == [0.0, 0.3]
    # mu = 0 is the default's engine: its runs equal, to the bit, the default's shock run (the
    # shock rule's shock_run and the fronts rule's measure_front) on the same packing and u_P
    # on the jobs' thread count: the parallel sums' order, and so their last bits, follow it
    config = yaml.safe_load((friction_run / "config" / "smoke.yaml").read_text())
    packing = read_dataset(friction_run / "results" / "packings" / "delta0_0.004" / "seed_2.nc")
    threads = numba.get_num_threads()
    numba.set_num_threads(config["resources"]["threads"])
    try:
        for ratio in (0.03, 20.0):
            run = shock_run(packing, dict(config["shock"], up_ratio=ratio))
            front = measure_front(run, tuple(config["fronts"]["window"]), config["fronts"]["margin"])
            # mu = 0 is the one reference of both protocols
            for protocol in study.protocol.values:
                assert float(study.v_s.sel(protocol=protocol, mu=0.0, up_ratio=ratio, delta0=0.004,
                                           seed=2)) == float(front.v_s)
    finally:
        numba.set_num_threads(threads)
    np.testing.assert_array_equal(study.speed_ratio.sel(mu=0.0), 1.0)
    assert np.all(study.sliding_share.sel(mu=0.0) == 0.0)
    # with friction the contacts slide, the grains spin, and the fronts still travel; both
    # protocols' runs are at mu = 0's u_P
    frictional = study.sel(mu=0.3)
    assert np.all(frictional.sliding_share > 0.0) and np.all(frictional.rotational_share > 0.0)
    assert np.all(frictional.v_s > 5 * frictional.u_p)
    np.testing.assert_array_equal(frictional.u_p, study.u_p.sel(mu=0.0))
    assert study.speed_differs.dims == ("protocol", "mu", "delta0", "up_ratio")
    assert int(study.speed_compared.sel(mu=0.3).sum()) == 2 * study.delta0.size * study.up_ratio.size
    # switched on, the packing is the default's; made with friction, it is looser in contacts,
    # holds its torques, and its c_M is the one measured with friction
    switched, made = frictional.sel(protocol="switched_on"), frictional.sel(protocol="made_with_friction")
    np.testing.assert_array_equal(switched.z, study.z.sel(protocol="switched_on", mu=0.0))
    assert np.all(made.z < switched.z)
    assert np.all(made.torque_residual <= 1e-5) and np.all(made.residual <= 1e-5)
    np.testing.assert_array_equal(made.c_modulus_friction, made.c_modulus)
    assert np.all(switched.c_modulus_friction > switched.c_modulus)
    # each case's quasi-static path with friction reaches the weak runs' u_P (strains up to
    # 0.2 delta0, the weak runs' are 0.07 and 0.14 delta0), and its Rayleigh-line speed is the
    # weak fronts' within the smoke's 150-disk scatter; the strong runs lie beyond it (NaN)
    weak = study.sel(up_ratio=[0.03, 0.06])
    assert np.all(np.isfinite(weak.v_s_quasistatic))
    assert np.all(np.abs(weak.quasistatic_ratio - 1.0) < 0.3)
    assert np.all(np.isnan(study.v_s_quasistatic.sel(up_ratio=20.0)))
    assert study.v_s_path.dims == ("protocol", "mu", "delta0", "seed", "path_point")
    np.testing.assert_array_equal(study.path_point, [0.0125, 0.05, 0.2])
    assert np.all(np.isfinite(study.v_s_path))
    # every state of every path was relaxed to the packings' tolerance
    cases = [case for protocol in study.protocol.values for case in
             (friction_run / "results" / "friction" / str(protocol)).glob("mu_*/delta0_*/seed_*.nc")]
    assert len(cases) == 2 * 2 * 2 + 2 * 2  # mu = 0.3 of both protocols, and mu = 0
    for case in cases:
        assert float(xr.open_dataset(case).residual_path.max()) <= 1e-5, case
    page = (friction_run / "results" / "friction" / "index.html").read_text()
    for words in ("The fronts against the quasi-static path with friction", "path trend",
                  "not on the presence of friction", "differs from the frictionless one in",
                  "Steady fronts", "D<sub>slide</sub>/W", "The paper's claims at each μ",
                  "The packings", "Packings made with friction"):
        assert words in page


@ON_THE_RUN
def test_friction_study_judges_the_claims_at_each_mu(friction_run):
    # each mu's runs get the default's scaling analysis, whose verdicts friction.nc carries over
    # mu; sliding dissipates a share of the work only with friction
    folder = friction_run / "results" / "friction"
    study = xr.open_dataset(folder / "friction.nc")
    for protocol in study.protocol.values:
        for mu in study.mu.values:
            owner = "switched_on" if mu == 0.0 else str(protocol)  # mu = 0: the one reference
            scaling = xr.open_dataset(folder / owner / f"mu_{mu:g}" / "scaling.nc")
            assert scaling.attrs["mu"] == mu and scaling.attrs["protocol"] == owner
            for name in ("exponent_v_s0", "exponent_u_p_star", "exponent_strong"):
                judged = study.sel(protocol=protocol, mu=mu)
                assert scaling[name].attrs["verdict"] == str(judged[name + "_verdict"].values)
                np.testing.assert_array_equal(float(scaling[name]), float(judged[name]))
            share = float(scaling.sliding_share_median)
            assert share == 0.0 if mu == 0.0 else 0.0 < share < 1.0
    # the page's table is the per-mu files' verdicts
    page = (folder / "index.html").read_text()
    for path in ("switched_on/mu_0", "switched_on/mu_0.3", "made_with_friction/mu_0.3"):
        assert f'href="{path}/scaling.nc"' in page


@ON_THE_RUN
def test_fronts_go_on_after_the_piston_stops(friction_run):
    # friction.coasting: the piston stops when the front is expected at 0.3 of the box; without
    # friction (and no dashpot) nothing dissipates, and the pulse goes on at most of its speed
    folder = friction_run / "results" / "friction"
    coasting = xr.open_dataset(folder / "coasting.nc")
    assert list(coasting.mu.values) == [0.0, 0.3]
    assert coasting.distance.dims == ("mu", "delta0", "seed", "up_ratio")
    frictionless = coasting.sel(mu=0.0)
    assert np.all(frictionless.distance > 5.0) and np.all(frictionless.speed_kept > 0.5)
    assert np.all(np.isfinite(coasting.x_stop)) and np.all(np.isfinite(coasting.v_coast))
    assert "After the piston stops" in (folder / "index.html").read_text()


@pytest.mark.parametrize(
    "key, value, expected",
    [
        ("coefficients", [0.3, -0.1], ["coefficients", "minimum"]),
        ("protocols", ["compressed"], ["protocols", "compressed", "made_with_friction"]),
        ("packing", {"tolerance": 0.5, "target_accuracy": 0.02}, ["packing", "tolerance", "0.5"]),
        ("delta0", [0.002, 0.004], ["friction.delta0", "0.002", "not allowed", "packing.delta0"]),
        ("delta0", [0.004], ["'delta0'", "[0.004] is too short", "at least two"]),
        ("path", {"strains": [0.2, 0.05]}, ["friction.path.strains", "[0.2, 0.05]", "increase"]),
        ("coasting", {"drive_fraction": 0.9, "pulse_floor": 0.1, "delta0": [0.004], "seeds": [1, 2],
                      "up_ratios": [1.0]}, ["drive_fraction", "0.9", "stop_fraction"]),
    ],
)
def test_bad_friction_config_fails_before_any_job(tmp_path, key, value, expected):
    workdir = copy_workflow(tmp_path)
    study = yaml.safe_load((workdir / "config" / "smoke_friction.yaml").read_text())
    study["friction"][key] = value
    (workdir / "bad.yaml").write_text(yaml.safe_dump(study))
    result = snakemake(workdir, "--configfile", "config/smoke.yaml", "bad.yaml", check=False)
    message = result.stdout + result.stderr
    assert result.returncode != 0
    for word in expected:
        assert word in message, message
    assert not (workdir / "results").exists()

"""The 3D chain end to end: config/smoke_3d.yaml (spheres) in a project that holds the 2D smoke
run's results, so that its report compares the two."""

import shutil

import gsd.hoomd
import numpy as np
import pytest
import xarray as xr

from tests.workflow.conftest import copy_workflow, snakemake


@pytest.fixture(scope="module")
def sphere_run(smoke_run, tmp_path_factory):
    workdir = copy_workflow(tmp_path_factory.mktemp("spheres"))
    (workdir / "results").mkdir()
    for name in ("scaling.nc", "shocks.nc", "hugoniot.nc"):
        shutil.copy(smoke_run / "results" / name, workdir / "results" / name)
    snakemake(workdir, "--configfile", "config/smoke_3d.yaml")
    return workdir


def test_sphere_packings_runs_and_fronts(sphere_run):
    results = sphere_run / "results" / "3d"
    pk = xr.open_dataset(results / "packings" / "delta0_0.001" / "seed_1.nc")
    assert list(pk.component.values) == ["x", "y", "z"]
    assert pk.attrs["box_depth"] == pk.attrs["box_width"]
    # spheres near jamming: phi near random close packing, Z near the box's isostatic 2d - N_w/N'
    assert 0.62 < float(pk.packing_fraction) < 0.68
    assert 5.5 < float(pk.isostatic_contact_number) <= 6.0
    assert float(pk.contact_number) > float(pk.isostatic_contact_number)
    # no crystal: Q6 far below FCC's 0.575 (a 300-sphere box: a few times the random bonds' value)
    assert float(pk.bond_order_q6) < 0.2
    shocks = xr.open_dataset(results / "shocks.nc")
    assert shocks.attrs["dimension"] == 3
    assert np.isfinite(shocks.v_s).all() and np.all(shocks.v_s > 5 * shocks.u_p)
    # weak fronts near c_M (a 3.4-diameter cross-section: within 20 %, as the 2D smoke's)
    assert np.all(np.abs(shocks.v_s.isel(up_ratio=0) / shocks.c_modulus - 1) < 0.2)
    # momentum across the strongest fronts, as loose as the 2D smoke's plumbing check (35 %)
    strong = shocks.isel(up_ratio=-1)
    np.testing.assert_allclose(strong.piston_stress - strong.stress0_xx,
                               strong.density0 * strong.v_s * strong.u_p, rtol=0.35)


def test_sphere_scaling_and_hugoniot_have_every_verdict(sphere_run):
    results = sphere_run / "results" / "3d"
    scaling = xr.open_dataset(results / "scaling.nc")
    for name in ("exponent_v_s0", "exponent_u_p_star", "exponent_strong", "crossover_ratio_mean",
                 "crossover_level_mean", "slope_energy", "exponent_delta_z"):
        assert scaling[name].attrs["verdict"], name
    hugoniot = xr.open_dataset(results / "hugoniot.nc")
    assert hugoniot.attrs["dimension"] == 3
    assert np.isfinite(hugoniot.stress_xx_quasistatic).any("strain").all()
    # heated in three components: Gamma measured at the heated strains
    assert np.isfinite(hugoniot.gruneisen).any()


def test_sphere_report_compares_with_the_disks_and_the_trajectory_is_3d(sphere_run):
    results = sphere_run / "results" / "3d"
    page = (results / "report" / "index.html").read_text()
    assert "2D against 3D" in page and "No 2D run lies beside" not in page
    assert "disks, 2D" in page and "spheres, 3D" in page
    with gsd.hoomd.open(results / "trajectories" / "fig1.gsd") as frames:
        frame = frames[0]
        assert frame.configuration.dimensions == 3
        assert frame.configuration.box[2] > 0
        assert np.ptp(frame.particles.position[:, 2]) > 2.0

"""GSD trajectories of piston runs: read back exactly by the gsd package, opened by OVITO."""

import gsd.hoomd
import numpy as np
import pytest

from jamshock.output.trajectory import piston_frames, write_gsd
from jamshock.piston.parameters import PistonParameters
from jamshock.piston.run import run_piston


@pytest.fixture(scope="module")
def run_with_snapshots(small_packing):
    packing, report = small_packing
    return run_piston(packing, PistonParameters(u_p=5e-3, frames=30, snapshot_fronts=(0.2, 0.4, 0.6)),
                      delta0=report.state.mean_overlap)


def test_gsd_reads_back_exactly(run_with_snapshots, tmp_path):
    run = run_with_snapshots
    path = write_gsd(piston_frames(run), tmp_path / "run.gsd")
    length, width = run.attrs["box_length"], run.attrs["box_width"]
    with gsd.hoomd.open(path, mode="r") as trajectory:
        assert len(trajectory) == run.sizes["snapshot"] == 3
        for k, frame in enumerate(trajectory):
            assert frame.configuration.dimensions == 2
            np.testing.assert_array_equal(frame.configuration.box, np.float32([length, width, 0, 0, 0, 0]))
            expected = (run.snapshot_position.values[k] - [0.5 * length, 0.5 * width]).astype(np.float32)
            np.testing.assert_array_equal(frame.particles.position[:, :2], expected)
            assert np.all(np.abs(frame.particles.position[:, :2]) <= [0.5 * length, 0.5 * width])
            np.testing.assert_array_equal(frame.particles.velocity[:, :2],
                                          run.snapshot_velocity.values[k].astype(np.float32))
            np.testing.assert_array_equal(frame.particles.diameter, (2 * run.radius.values).astype(np.float32))
            np.testing.assert_array_equal(frame.log["particles/pressure"],
                                          run.snapshot_pressure.values[k].astype(np.float32))


def test_ovito_opens_the_trajectory(run_with_snapshots, tmp_path):
    from ovito.io import import_file

    run = run_with_snapshots
    path = write_gsd(piston_frames(run), tmp_path / "run.gsd")
    pipeline = import_file(str(path))
    assert pipeline.source.num_frames == 3
    data = pipeline.compute(2)
    assert data.particles.count == run.sizes["grain"]
    cell = np.asarray(data.cell[...])
    assert cell[0, 0] == pytest.approx(run.attrs["box_length"], rel=1e-6)
    assert cell[1, 1] == pytest.approx(run.attrs["box_width"], rel=1e-6)
    np.testing.assert_allclose(np.asarray(data.particles["Radius"]), run.radius.values, rtol=1e-6)
    np.testing.assert_allclose(np.asarray(data.particles["pressure"]), run.snapshot_pressure.values[2], rtol=1e-6)


def test_frames_of_a_run_stored_under_a_prefix(run_with_snapshots):
    # results/ordered.nc holds the lattice run's snapshot as lattice_*: the same frames
    run = run_with_snapshots
    names = ["radius", "snapshot_position", "snapshot_velocity", "snapshot_pressure"]
    stored = run[names].rename({n: f"lattice_{n}" for n in names})
    stored.attrs = {f"lattice_{k}": run.attrs[k] for k in ("box_length", "box_width")}
    plain, prefixed = piston_frames(run), piston_frames(stored, prefix="lattice_")
    assert len(prefixed) == len(plain) == 3
    for a, b in zip(plain, prefixed):
        np.testing.assert_array_equal(a.particles.position, b.particles.position)
        np.testing.assert_array_equal(a.log["particles/pressure"], b.log["particles/pressure"])
        assert list(a.configuration.box) == list(b.configuration.box)

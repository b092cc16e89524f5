"""Fronts after the piston stops (`analysis.coasting`): the estimators against synthetic pulses
of known speed and decay, and the engine's stopped piston (its work, the energy budget, the
front that goes on in a frictionless packing)."""

import numpy as np
import pytest
import xarray as xr

from jamshock.analysis.coasting import coasting_front, height_against_distance
from jamshock.piston.parameters import PistonParameters
from jamshock.piston.run import run_piston

U_P = 1e-3


def _synthetic_run(decay_length, v_drive=1.0, v_coast=0.9, t_drive=40.0, t_end=100.0,
                   width=2.0, length=100.0, frame=0.5):
    """u_x(t, x) binned at unit bins: a front u_P (1 - tanh((x - v t) / w)) / 2 until t_drive,
    then a pulse of plateau height u_P exp(-(x_f - x_stop) / l) between a rarefaction 20
    diameters behind its edge and the edge x_f = x_stop + v_coast (t - t_drive)."""
    x = np.arange(0.5, length, 1.0)
    t = np.arange(0.0, t_end + frame / 2, frame)
    x_stop = v_drive * t_drive
    u = np.empty((t.size, x.size))
    online = np.full(t.size, np.nan)
    for k, time in enumerate(t):
        if time <= t_drive:
            edge, height, back = v_drive * time, U_P, -np.inf
            online[k] = edge
        else:
            edge = x_stop + v_coast * (time - t_drive)
            height = U_P * np.exp(-(edge - x_stop) / decay_length)
            back = edge - 20.0
        u[k] = height * 0.5 * (1.0 - np.tanh((x - edge) / width)) * 0.5 * (1.0 + np.tanh((x - back) / width))
    return xr.Dataset(
        {"velocity_x": (("time", "x"), u), "front_position_online": ("time", online)},
        coords={"time": t, "x": x},
        attrs={"u_p": U_P, "drive_time": t_drive, "box_length": length},
    )


def test_coasting_front_recovers_a_pulse_that_reaches_the_end():
    # l = 30: the height stays above 0.1 u_P for 30 ln 10 = 69 diameters, beyond the box's end.
    # Tolerances: the edge is interpolated linearly between bin centres on a tanh of width 2,
    # a bias that varies with the edge's phase in its bin (measured: below 1e-5 of the speeds and
    # lengths): 1e-3.
    front = coasting_front(_synthetic_run(30.0), pulse_floor=0.1, stop_fraction=0.8)
    assert float(front.x_stop) == pytest.approx(40.0, abs=0.05)
    assert float(front.v_drive) == pytest.approx(1.0, rel=1e-3)
    assert float(front.v_coast) == pytest.approx(0.9, rel=1e-3)
    assert float(front.decay_length) == pytest.approx(30.0, rel=1e-3)
    # it is followed until its edge passes the end, 0.8 of the box: 40 diameters after the stop,
    # to within one frame's travel (0.45 diameters)
    assert int(front.reached_end) == 1
    assert float(front.distance) == pytest.approx(40.0, abs=0.5)


def test_coasting_front_recovers_a_pulse_that_dies():
    # l = 10: the height reaches 0.1 u_P after 10 ln 10 = 23.0 diameters, inside the box; the
    # last frame alive is at most one frame (0.45 diameters) before that.
    front = coasting_front(_synthetic_run(10.0), pulse_floor=0.1)
    assert int(front.reached_end) == 0
    assert float(front.distance) == pytest.approx(10.0 * np.log(10.0), abs=0.5)
    assert float(front.decay_length) == pytest.approx(10.0, rel=1e-3)
    assert float(front.peak_end) == pytest.approx(0.1, rel=0.05)
    grid = np.arange(0.0, 60.0, 1.0)
    height = height_against_distance(front, grid)
    alive = np.isfinite(height)
    assert alive[:23].all() and not alive[24:].any()
    np.testing.assert_allclose(height[alive], np.exp(-grid[alive] / 10.0), rtol=2e-2)


def test_stopped_piston_does_no_work_and_the_front_goes_on(small_packing):
    # The piston stops at t_drive: its position and the work stay fixed from the step it stops
    # in, and the energy budget K + U = W (no dashpot, no friction) keeps closing to the run's
    # own tolerance (1e-3 of the energy moved).  Without any dissipation the front, now a
    # pulse, goes on: it keeps most of its speed over the first half of its path.
    packing, report = small_packing
    params = PistonParameters(u_p=2e-3, frames=80, drive_fraction=0.3, snapshot_fronts=())
    run = run_piston(packing, params, delta0=report.state.mean_overlap)
    t_drive = run.attrs["drive_time"]
    after = run.time.values > t_drive
    assert after.sum() > 10
    np.testing.assert_array_equal(run.piston_position.values[after], 2e-3 * t_drive)
    np.testing.assert_array_equal(run.work.values[after], run.work.values[after][0])
    assert np.all(np.abs(run.energy_error.values) < 1e-3)
    front = coasting_front(run, params.pulse_floor, params.stop_fraction)
    assert float(front.v_coast) > 0.7 * float(front.v_drive)
    assert float(front.distance) > 5.0

"""Fronts after the piston stops (`analysis.coasting`): the estimators against synthetic pulses
of known speed and decay, and the engine's stopped piston (its work, the energy budget, the
front that goes on in a frictionless packing)."""

import numba
import numpy as np
import pytest
import xarray as xr

from jamshock.analysis.coasting import coasting_front, height_against_distance
from jamshock.md.contact import PAPER, ContactLaw
from jamshock.md.forces import compute_forces, force_buffers
from jamshock.md.integrator import Grains, Walls, verlet_steps
from jamshock.md.neighbors import VerletList
from jamshock.piston.online_front import pulse_edge
from jamshock.piston.parameters import PistonParameters
from jamshock.piston.run import run_piston
from jamshock.studies.coasting import coasting_case, coasting_dataset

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
    assert float(front.decay_rate) == pytest.approx(1.0 / 30.0, rel=1e-3)
    # it is followed until its edge passes the end, 0.8 of the box: 40 diameters after the stop,
    # to within one frame's travel (0.45 diameters)
    assert int(front.reached_end) == 1 and int(front.died) == 0
    assert float(front.distance) == pytest.approx(40.0, abs=0.5)


def test_coasting_front_recovers_a_pulse_that_dies():
    # l = 10: the height reaches 0.1 u_P after 10 ln 10 = 23.0 diameters, inside the box; the
    # last frame alive is at most one frame (0.45 diameters) before that.
    front = coasting_front(_synthetic_run(10.0), pulse_floor=0.1)
    assert int(front.reached_end) == 0 and int(front.died) == 1
    assert float(front.distance) == pytest.approx(10.0 * np.log(10.0), abs=0.5)
    assert float(front.decay_rate) == pytest.approx(0.1, rel=1e-3)
    assert float(front.peak_end) == pytest.approx(0.1, rel=0.05)
    grid = np.arange(0.0, 60.0, 1.0)
    height = height_against_distance(front, grid)
    alive = np.isfinite(height)
    assert alive[:23].all() and not alive[24:].any()
    np.testing.assert_allclose(height[alive], np.exp(-grid[alive] / 10.0), rtol=2e-2)


def test_pulse_edge_is_not_moved_by_what_lies_behind_the_edge():
    # a plateau of height 1 on bins 5.5..11.5 falls to 0 at 12.5: the edge is the half-height
    # crossing, 12.0 exactly; a noisy bin behind it (1.3 at 3.5) or an empty bin inside it
    # leaves height and edge as they are (the height is a running mean over three bins)
    x = np.arange(0.5, 20.0, 1.0)
    plateau = np.where((x > 5.0) & (x < 12.0), 1.0, 0.0)
    assert pulse_edge(x, plateau)[::2] == (1.0, 12.0)
    noisy = plateau.copy()
    noisy[3] = 1.3
    assert pulse_edge(x, noisy)[::2] == (1.0, 12.0)
    holed = plateau.copy()
    holed[8] = np.nan
    assert pulse_edge(x, holed)[::2] == (1.0, 12.0)
    assert pulse_edge(x, -plateau)[2] == pytest.approx(x[np.argmax(-plateau)])  # nothing moves forward
    assert pulse_edge(x, np.ones_like(x))[2] == x[-1]  # never falls: the last bin


def test_censored_and_shortlived_pulses_are_told_apart():
    # a run that ends while its pulse lives is neither a death nor an arrival; a pulse that is
    # below the floor from the stop on has no path, speed or decay
    run = _synthetic_run(30.0, t_end=60.0)
    front = coasting_front(run, pulse_floor=0.1)
    assert int(front.died) == 0 and int(front.reached_end) == 0
    assert float(front.distance) == pytest.approx(0.9 * 20.0, abs=0.5)
    dead = coasting_front(run, pulse_floor=1.5)
    assert int(dead.died) == 1 and np.isnan(float(dead.distance)) and np.isnan(float(dead.decay_rate))


def test_coasting_dataset_averages_over_seeds():
    # two seeds whose pulses decay at 1/10 and 1/20 per diameter: the mean rate is 0.075 and the
    # decay length 1/0.075; the first dies after 23 diameters, the second reaches the end after
    # 40; a third that does not decay (rate 0, l = inf) averages in as a rate
    cases = [coasting_case({1.0: coasting_front(_synthetic_run(length), 0.1)}, 0.0, 1e-3, seed, 100.0)
             for seed, length in ((1, 10.0), (2, 20.0))]
    study = coasting_dataset(cases)
    assert float(study.decay_rate_mean.squeeze()) == pytest.approx(0.075, rel=1e-3)
    assert float(study.decay_length.squeeze()) == pytest.approx(1 / 0.075, rel=1e-3)
    assert float(study.died_mean.squeeze()) == 0.5 and float(study.reached_end_mean.squeeze()) == 0.5
    runs = study.height_runs.squeeze().values
    assert runs[0] == 2 and runs[30] == 1 and runs[-1] == 0
    flat = _synthetic_run(1e12)
    cases.append(coasting_case({1.0: coasting_front(flat, 0.1)}, 0.0, 1e-3, 3, 100.0))
    assert float(coasting_dataset(cases).decay_rate_mean.squeeze()) == pytest.approx(0.05, rel=1e-3)


def _one_grain_at_the_piston(u_p, drive_time, dt, t0=0.0, steps=1, positions=None):
    """One disk pressed against the piston (overlap 0.01), nothing else: (work of verlet_steps,
    the piston's force before and after, the disk's position after)."""
    radii = np.array([0.5])
    positions = np.array([[0.49, 5.0]]) if positions is None else positions
    velocities = np.zeros_like(positions)
    forces = np.zeros_like(positions)
    nl = VerletList(radii, 10.0, -2.0, 20.0, skin=0.3)
    nl.build(positions)
    piston = u_p * min(t0, drive_time)
    before, _, _ = compute_forces(positions, velocities, radii, nl.pairs, nl.n_pairs, nl.width, None, 2.5,
                                  PAPER, piston, 0.0, 1.0, 20.0, 0.0, forces,
                                  force_buffers(1, 2, nl.pairs.shape[1], numba.get_num_threads()), None, dt)
    _, after, _, _, work, _, _ = verlet_steps(
        Grains(positions, velocities, forces, nl.radii, np.ones(1)), nl.width, None, ContactLaw(2.5, PAPER, 0.0),
        Walls(u_p, 0.0, 1.0, 20.0, drive_time), nl.table(), nl.n_pairs, numba.get_num_threads(), t0, dt, steps,
        before, 0.0, None)
    return work, before, after, positions


def test_piston_work_stops_within_the_step_it_stops_in():
    # The trapezoid rule over the piston's own path: a full step before t_drive, 0.3 of one for
    # the step in which it stops at t0 + 0.3 dt, nothing after.  Exact: the same operations.
    u_p, dt = 1e-2, 1e-2
    work, before, after, _ = _one_grain_at_the_piston(u_p, np.inf, dt)
    assert work == 0.5 * (before + after) * u_p * dt and work > 0.0
    work, before, after, positions = _one_grain_at_the_piston(u_p, 0.3 * dt, dt)
    assert work == 0.5 * (before + after) * u_p * (0.3 * dt)
    later, *_ = _one_grain_at_the_piston(u_p, 0.3 * dt, dt, t0=dt, steps=5, positions=positions)
    assert later == 0.0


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

"""Packings made with friction (`packing.decompression_series` with a `GrainFriction`): their
equilibrium of forces and torques, the tangential springs they keep and hand to a run, their
contact number, c_M with friction, and the stop when a packing misses its tolerance."""

import numpy as np
import pytest

from jamshock.md.friction import GrainFriction, mindlin_ratio, spring_energy
from jamshock.piston.parameters import PistonParameters
from jamshock.piston.run import run_piston
from jamshock.systems import packing as packing_module
from jamshock.systems.compression import uniaxial_path
from jamshock.systems.modulus import strained_along_x, uniaxial_modulus
from jamshock.systems.packing import (
    Packing,
    decompression_series,
    make_packing,
    mechanical_state,
    relax,
    renumbered_tangential,
)
from jamshock.systems.packing_file import packing_dataset, packing_from_dataset

FRICTION = GrainFriction(0.5, mindlin_ratio(0.25))
TOLERANCE = 1e-5


@pytest.fixture(scope="module")
def made_with_friction():
    """A series with friction, and the frictionless one of the same seed."""
    targets = [3e-3, 1e-3]
    made = decompression_series(150, delta0=targets, aspect=1.5, seed=2, tolerance=TOLERANCE,
                                target_accuracy=0.02, friction=FRICTION)
    frictionless = decompression_series(150, delta0=targets, aspect=1.5, seed=2,
                                        tolerance=TOLERANCE)
    return targets, made, frictionless


def test_packings_made_with_friction_hold_forces_and_torques(made_with_friction):
    targets, made, _ = made_with_friction
    for target, (packing, report) in zip(targets, made):
        state = report.state
        assert report.converged
        assert state.mean_overlap == pytest.approx(target, rel=0.02)
        assert state.residual <= TOLERANCE and state.torque_residual <= TOLERANCE
        # the stored springs are what holds it: measured afresh from the packing's own file
        # (the list seeded from its tangential history), the residuals are the same
        again = mechanical_state(packing_from_dataset(packing_dataset(packing, state)),
                                 friction=FRICTION)
        assert again.residual == pytest.approx(state.residual, rel=1e-6, abs=1e-12)
        assert again.torque_residual == pytest.approx(state.torque_residual, rel=1e-6, abs=1e-12)
        # without its springs it is out of equilibrium: the tangential forces carry load
        bare = packing.replaced(packing.positions.copy(), tangential=None)
        assert mechanical_state(bare, friction=FRICTION).torque_residual == 0.0
        assert mechanical_state(bare, friction=FRICTION).residual > 100 * TOLERANCE
        pairs, history = packing.tangential
        assert pairs.shape[1] > 0 and np.all(pairs[0] < pairs[1])
        assert np.all(np.diff(pairs[0].astype(np.int64)) >= 0)  # sorted by i, as the list is
        assert np.all(history[-1] > 0.0)  # every kept spring belongs to a contact


def test_friction_lowers_the_contact_number(made_with_friction):
    # Z falls from 2d = 4 (isostatic without friction) toward d + 1 = 3 as friction holds
    # grains with fewer contacts; the frictionless series of the same seed stays above 4
    _, made, frictionless = made_with_friction
    for (_, with_friction), (_, without) in zip(made, frictionless):
        assert without.state.contact_number > 4.0
        assert 2.0 < with_friction.state.contact_number < without.state.contact_number - 0.2


def test_c_m_with_friction_exceeds_the_frictionless_one(made_with_friction):
    # while they stick, the tangential springs add to the stiffness along x
    _, _, frictionless = made_with_friction
    packing, report = frictionless[-1]
    overlap = report.state.mean_overlap
    _, c_without = uniaxial_modulus(packing, overlap, tolerance=1e-6)
    _, c_with = uniaxial_modulus(packing, overlap, tolerance=1e-6, friction=FRICTION)
    assert 1.05 * c_without < c_with < 2.0 * c_without


def test_a_path_with_friction_starts_at_c_m_with_friction(made_with_friction):
    # the jump path's first state, at a strain of delta0 / 320, is a compression of the same
    # kind as c_M's (affine, springs loaded, relaxed with friction) at a sixteenth of its
    # strain: its secant modulus is c_M's M within 3 % (150 disks: measured 1.0 to 1.5 %),
    # with friction switched on and without, and the springs stiffen it
    _, _, frictionless = made_with_friction
    packing, report = frictionless[-1]
    overlap = report.state.mean_overlap
    strains = overlap * np.array([1 / 320, 1 / 80])
    for friction in (FRICTION, None):
        modulus, _ = uniaxial_modulus(packing, overlap, tolerance=1e-6, friction=friction)
        path = uniaxial_path(packing, strains, 1e-6, protocol="jump", friction=friction)
        secant = (path.stress_xx - path.initial.stress[0]) / strains
        assert secant[0] == pytest.approx(modulus, rel=0.03)
        assert np.all(path.residual <= 1e-6)
        if friction is not None:
            with_friction = secant[0]
    assert with_friction > 1.2 * secant[0]
    assert packing.tangential is None  # the packing itself is left as it was


def test_a_restarted_relaxation_starts_again_from_the_same_state(made_with_friction, monkeypatch):
    # tries cut at 40 steps (the state needs hundreds) and restarted with the same FIRE steps
    # repeat the uncut relaxation: its positions and springs to the bit, so each restart
    # begins from the strained state and its loaded springs; the cut tries' steps count.
    # With another first step on each restart it is another trajectory, relaxed within tolerance.
    _, _, frictionless = made_with_friction
    packing, report = frictionless[-1]
    overlap = report.state.mean_overlap

    def relaxed():
        state, springs = strained_along_x(packing, overlap / 20, FRICTION)
        return state, *relax(state, TOLERANCE, overlap, friction=FRICTION, neighbor_list=springs)

    monkeypatch.setattr(packing_module, "FRICTIONAL_RESTARTS", 0)
    uncut, uncut_state, uncut_steps, _ = relaxed()
    monkeypatch.setattr(packing_module, "FRICTIONAL_RESTARTS", 3)
    monkeypatch.setattr(packing_module, "FRICTIONAL_RESTART_STEPS", 40)
    monkeypatch.setattr(packing_module, "FRICTIONAL_RESTART_DT", 1.0)
    again, again_state, again_steps, converged = relaxed()
    assert uncut_steps > 200 and converged
    assert again_steps == uncut_steps + 3 * 40
    np.testing.assert_array_equal(again.positions, uncut.positions)
    np.testing.assert_array_equal(again.tangential[1], uncut.tangential[1])
    monkeypatch.setattr(packing_module, "FRICTIONAL_RESTART_DT", 0.9)
    other, other_state, other_steps, converged = relaxed()
    assert converged and other_steps > 3 * 40
    assert max(other_state.residual, other_state.torque_residual) <= TOLERANCE
    assert not np.array_equal(other.positions, uncut.positions)


def test_a_run_starts_from_the_packings_springs(made_with_friction):
    # run_piston seeds its list from the packing's tangential history: the run's first frame
    # holds their energy, and its energy budget (checked in the run) closes from there
    _, made, _ = made_with_friction
    packing, report = made[-1]
    nl = packing.neighbor_list(history_rows=packing.dimension + 1)
    held = spring_energy(FRICTION.state(packing.masses, packing.radii, 2, nl.history), nl.n_pairs)
    pairs, history = packing.tangential
    assert held == pytest.approx(0.5 * np.sum(history[-1] * (history[:-1] ** 2).sum(axis=0)))
    run = run_piston(packing, PistonParameters(u_p=1e-3, frames=4, t_max=5.0, friction=0.5),
                     delta0=report.state.mean_overlap)
    assert float(run.spring_total.values[0]) == pytest.approx(held, rel=1e-12)


def test_renumbering_keeps_each_spring_with_its_pair():
    # pairs (0, 1), (0, 2), (1, 2) with xi = 1, 2, 3 (one component) and k_t 10, 20, 30; new
    # grain k is old grain order[k]: old 2 -> new 0, old 0 -> new 1, old 1 -> new 2
    pairs = np.array([[0, 0, 1], [1, 2, 2]], dtype=np.uint32)
    history = np.array([[1.0, 2.0, 3.0], [0.5, 0.0, 0.0], [10.0, 20.0, 30.0]])
    order = np.array([2, 0, 1])
    new_pairs, new_history = renumbered_tangential((pairs, history), order)
    # old (0, 1) -> (1, 2); old (0, 2) -> (1, 0), swapped to (0, 1), xi turned over; old
    # (1, 2) -> (2, 0), swapped to (0, 2), xi turned over
    np.testing.assert_array_equal(new_pairs, [[0, 0, 1], [1, 2, 2]])
    np.testing.assert_array_equal(new_history, [[-2.0, -3.0, 1.0], [-0.0, -0.0, 0.5],
                                                [20.0, 30.0, 10.0]])
    back = renumbered_tangential((new_pairs, new_history), np.argsort(order))
    np.testing.assert_array_equal(back[0], pairs)
    np.testing.assert_array_equal(back[1], history)


def test_a_packing_that_misses_its_tolerance_stops_and_says_so(monkeypatch):
    # relaxations cut short at 40 steps a round (60 grains reach 1e-12 in about 2000): the
    # packing reaches its delta0, but not its force and torque tolerance, and the series
    # refuses to store it
    monkeypatch.setattr(packing_module, "FRICTIONAL_MAX_STEPS", 40)
    with pytest.raises(RuntimeError, match="did not reach its force and torque tolerance"):
        make_packing(60, delta0=1e-2, aspect=1.0, seed=1, tolerance=1e-12, target_accuracy=0.2,
                     friction=FRICTION)


@pytest.mark.parametrize("angle, expected", [(0.0, 0.0), (90.0, 0.0), (45.0, 0.5)])
def test_a_strain_loads_each_stuck_contact_with_its_tangential_displacement(angle, expected):
    # two touching disks whose bond (1 - 1e-3 long) makes `angle` with x: a strain eps along x
    # moves i against j by -eps (x_i - x_j) e_x, whose part across the bond, eps |r| sin cos,
    # is what the spring takes (half eps |r| at 45 degrees, none along x or y); at mu = 0.01 it
    # is capped at mu F_n / k_t = mu delta / (r (alpha - 1))
    bond = 1.0 - 1e-3
    direction = np.array([np.cos(np.radians(angle)), np.sin(np.radians(angle))])
    positions = np.array([[5.0, 5.0], [5.0, 5.0] + bond * direction])
    pair = Packing(positions, np.array([0.5, 0.5]), 10.0, 10.0)
    strain = 1e-4
    strained, _ = strained_along_x(pair, strain, FRICTION)
    (i, j), history = strained.tangential[0][:, 0], strained.tangential[1][:, 0]
    xi = history[:2] * (1.0 if i == 1 else -1.0)  # the displacement of grain 1 against grain 0
    assert np.linalg.norm(xi) == pytest.approx(expected * strain * bond, rel=1e-3, abs=1e-15)
    if expected:
        across = np.array([-direction[1], direction[0]])
        assert xi @ across == pytest.approx(expected * strain * bond, rel=1e-3)
        # k_t = r (alpha - 1) eps delta^(1/2) at the strained overlap, eps = 4/3 R_i R_j / (R_i + R_j)
        overlap = 1.0 - np.hypot(bond * direction[0] * (1.0 - strain), bond * direction[1])
        ratio = mindlin_ratio(0.25)
        assert history[2] == pytest.approx(ratio * 1.5 * (4 / 3 * 0.25) * overlap**0.5, rel=1e-9)
        capped, _ = strained_along_x(pair, strain, GrainFriction(0.01, ratio))
        assert np.linalg.norm(capped.tangential[1][:2, 0]) == pytest.approx(
            0.01 * overlap / (ratio * 1.5), rel=1e-9)


def test_spheres_made_with_friction_hold_forces_and_torques():
    # the same protocol in 3D, with three spin components: Z falls from the frictionless
    # series' (above 2d = 6) toward d + 1 = 4
    made, report = make_packing(150, delta0=3e-3, aspect=1.5, seed=2, tolerance=TOLERANCE,
                                target_accuracy=0.02, friction=FRICTION, dimension=3)
    _, frictionless = make_packing(150, delta0=3e-3, aspect=1.5, seed=2, tolerance=TOLERANCE,
                                   dimension=3)
    state = report.state
    assert state.mean_overlap == pytest.approx(3e-3, rel=0.02)
    assert state.residual <= TOLERANCE and state.torque_residual <= TOLERANCE
    assert made.tangential[1].shape[0] == 4  # xi's three components and k_t
    assert frictionless.state.contact_number > 6.0
    assert 3.0 < state.contact_number < frictionless.state.contact_number - 0.5

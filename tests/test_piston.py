"""Piston MD: NVE conservation, the energy budget, the 1D chain's Rankine-Hugoniot relations,
and loud failures."""

import numba
import numpy as np
import pytest

from jamshock.md.forces import compute_forces, force_buffers
from jamshock.md.integrator import Grains, Walls, verlet_steps
from jamshock.md.observables import contact_observables
from jamshock.model.theory import front_speed_ratio
from jamshock.piston.checks import SimulationError, largest_overlaps
from jamshock.piston.parameters import PistonParameters, time_step
from jamshock.piston.run import run_piston
from jamshock.studies.chain_shocks import SNAPSHOT_FRONTS, arrival_front_speed, chain_run, relaxed_overlap
from jamshock.systems.chain import precompressed_chain


def _energy(packing, positions, velocities, nl):
    potential = contact_observables(positions, packing.radii, nl.pairs, nl.n_pairs,
                                    packing.width, packing.depth, packing.alpha, packing.form,
                                    0.0, 0.0, 1.0, packing.length, None)[0].sum()
    return potential + 0.5 * np.sum(packing.masses * (velocities**2).sum(axis=1))


@pytest.mark.parametrize("fixture", ["small_packing", "small_sphere_packing"])
def test_nve_energy_and_transverse_momentum_conservation(fixture, request):
    packing, report = request.getfixturevalue(fixture)
    rng = np.random.default_rng(1)
    positions = packing.positions.copy()
    # thermal velocities with kinetic energy comparable to the elastic energy of the packing
    velocities = rng.normal(scale=0.3 * report.state.mean_overlap, size=positions.shape)
    nl = packing.neighbor_list(-1.0, packing.length + 1.0)
    forces = np.zeros_like(positions)
    args = (positions, velocities, packing.radii, nl.pairs, nl.n_pairs, packing.width,
            packing.depth, packing.alpha, packing.form, 0.0, 0.0, 1.0, packing.length, 0.0, forces,
            force_buffers(packing.n, packing.dimension, nl.pairs.shape[1], numba.get_num_threads()),
            None, 0.0)
    compute_forces(*args)
    e0 = _energy(packing, positions, velocities, nl)
    momentum0 = packing.masses @ velocities
    dt = time_step(packing.radii, 3 * report.state.mean_overlap, 0.05, packing.alpha, packing.form,
                   packing.dimension)
    energies = []
    for _ in range(20):
        nl.n_pairs, *_ = verlet_steps(
            Grains(positions, velocities, forces, nl.radii, 1.0 / packing.masses), packing.width,
            packing.depth, packing.contact_law(), Walls(0.0, 0.0, 1.0, packing.length), nl.table(),
            nl.n_pairs, numba.get_num_threads(), 0.0, dt, 250, 0.0, 0.0, None,
        )
        assert nl.n_pairs > 0
        energies.append(_energy(packing, positions, velocities, nl))
    drift = np.abs(np.array(energies) - e0).max() / e0
    # Velocity Verlet's energy error is bounded and of order (omega dt)^2 / 8 ~ (0.05)^2 / 8 for
    # the stiffest contact; 5000 steps may not drift beyond that: bound 3e-4.
    assert drift < 3e-4
    # The walls push along x only, so the momentum across (y, and z in 3D) is conserved: pair
    # forces cancel in pairs, leaving round-off of the ~1e4 summed pair forces per step, far
    # below 1e-9 of the momenta's scale (sum of m |v|).
    scale = packing.masses @ np.abs(velocities).sum(axis=1)
    momentum = packing.masses @ velocities
    assert np.all(np.abs(momentum[1:] - momentum0[1:]) < 1e-9 * scale)


def test_energy_budget_with_moving_piston(small_packing):
    packing, report = small_packing
    ds = run_piston(packing, PistonParameters(u_p=2e-3, frames=40), delta0=report.state.mean_overlap)
    assert ds.attrs["stop_reason"] == "front reached stop_fraction"
    assert float(ds.work[-1]) > 0
    # work = dK + dU to the integrator's accuracy (trapezoid rule for W, O(dt^2)): bound 1e-4.
    assert np.abs(ds.energy_error).max() < 1e-4
    # the front moves away from the piston, faster than the piston
    front = ds.front_position_online.values
    ok = np.isfinite(front)
    assert np.all(np.diff(front[ok]) > -1.0)
    assert front[ok][-1] > 2 * float(ds.piston_position[-1])
    # behind the front the material moves with the piston on average (mass conservation)
    last = ds.isel(time=-1)
    behind = (ds.x > float(last.piston_position) + 2) & (ds.x < front[-1] - 4)
    assert float(last.velocity_x.where(behind).mean()) == pytest.approx(2e-3, rel=0.1)


def test_energy_check_fails_a_weak_run_with_a_wrong_piston_force(small_packing, monkeypatch):
    """At u_P ~ 0.01 u_P* the piston's work is ~2 % of the packing's stored energy U0.  With the
    piston force 3 % too large in the work it does (a perturbed wall force), the budget is off
    by 3 % of W: far beyond the tolerance relative to W, but only ~5e-4 of W + U0, which the
    check relative to W + U0 let through."""
    import jamshock.piston.run as piston

    packing, report = small_packing
    delta0 = report.state.mean_overlap
    params = PistonParameters(u_p=3e-5, frames=40, snapshot_fronts=())
    honest = run_piston(packing, params, delta0=delta0)
    u0 = float(honest.potential_total[0])
    assert float(honest.work[-1]) < 0.03 * u0
    assert np.abs(honest.energy_error).max() < 1e-4

    kernel = piston.verlet_steps

    def wrong_piston_force(*args):
        count, force, dissipation, wall, work, dissipated, rebuilds = kernel(*args)
        return count, force, dissipation, wall, 1.03 * work, dissipated, rebuilds

    monkeypatch.setattr(piston, "verlet_steps", wrong_piston_force)
    with pytest.raises(SimulationError, match="energy budget error"):
        run_piston(packing, params, delta0=delta0)
    # what the old normalisation would have seen: below its tolerance
    loose = run_piston(packing, PistonParameters(u_p=3e-5, frames=40, snapshot_fronts=(),
                                                 energy_tolerance=1.0), delta0=delta0)
    error_w = np.abs(loose.energy_error.values[1:])
    old = error_w * loose.work.values[1:] / (loose.work.values[1:] + u0)
    assert error_w.max() > 0.02 and old.max() < 1e-3


@pytest.mark.parametrize("dimension", [2, 3])
@pytest.mark.parametrize("damping", [0.02, 0.3])
@pytest.mark.parametrize("up_ratio", [0.5, 2.0, 5.0])
def test_chain_front_obeys_rankine_hugoniot(damping, up_ratio, dimension):
    # Steady front in an 800-grain chain with dashpots (oscillatory at 0.02, monotonic at 0.3):
    # mass (Eq. 2) and momentum (Eq. 5) across the front are exact.  v_S from ~360 grains'
    # arrival times and delta_S from ~4 x 200 contacts leave a few 1e-4 (measured: at most
    # 5e-4, for the widest front, gamma = 0.3 at u_P = 0.5 u*): bound 1e-3.  A line of spheres
    # (dimension 3) is the same chain with lighter grains: the same bound holds.
    delta0 = 1e-3
    run, u_p, c = chain_run(800, delta0, up_ratio, damping, snapshot_fronts=SNAPSHOT_FRONTS,
                            dimension=dimension)
    v_s, v_s_err = arrival_front_speed(run)
    delta_s = relaxed_overlap(run, v_s, margin=30.0)
    assert v_s_err < 1e-4 * v_s
    assert delta_s > delta0
    assert u_p * (1 - delta0) / (delta_s - delta0) == pytest.approx(v_s, rel=1e-3)  # Eq. 2
    assert c * front_speed_ratio(delta_s / delta0) == pytest.approx(v_s, rel=1e-3)  # Eq. 5


def test_time_step_too_long_is_caught():
    chain = precompressed_chain(100, 1e-3)
    with pytest.raises(SimulationError, match="dt"):
        run_piston(chain, PistonParameters(u_p=1e-3, dt=20.0, frames=20))


def test_overlap_beyond_radius_is_caught():
    chain = precompressed_chain(100, 1e-3)
    with pytest.raises(SimulationError, match="radius"):
        run_piston(chain, PistonParameters(u_p=0.8, frames=20))


@pytest.mark.parametrize(
    "kwargs, name",
    [(dict(u_p=0.0), "u_p"), (dict(u_p=-1e-3), "u_p"), (dict(u_p=1e-3, dt=-1.0), "dt"),
     (dict(u_p=1e-3, dt_factor=0.5), "dt_factor"), (dict(u_p=1e-3, damping=-1.0), "damping")],
)
def test_bad_piston_parameters(kwargs, name):
    with pytest.raises(ValueError, match=name):
        PistonParameters(**kwargs)


def test_box_too_narrow_for_periodic_images():
    chain = precompressed_chain(10, 1e-3, width=1.1)
    with pytest.raises(ValueError, match="width"):
        run_piston(chain, PistonParameters(u_p=1e-3))


def test_curved_piston_runs_and_conserves_energy(small_packing):
    # The face x_w = u_P t + A (sin(2 pi y / lambda) - 1) starts behind the packing; the overlap
    # check follows the real face (no false alarm where the face is recessed).
    packing, report = small_packing
    ds = run_piston(packing, PistonParameters(u_p=5e-3, amplitude=1.0, wavelength=packing.width,
                                              frames=30, snapshot_fronts=()),
                    delta0=report.state.mean_overlap)
    assert ds.attrs["stop_reason"] == "front reached stop_fraction"
    assert np.abs(ds.energy_error).max() < 1e-4
    # no false alarm where the face is recessed: the deepest contact (at the face's slopes,
    # overlap along the normal) stays far below the radius check's 0.4 of a small grain
    assert float(ds.max_overlap.max()) < 0.15


def test_overlap_is_judged_against_the_smaller_grain_of_its_contact():
    # grains 1 and 2 (R = 0.6) overlap by 0.45: deep but geometrically sound (0.75 of a radius);
    # grain 0 (R = 0.4) against the piston face by 0.45: its centre is past the face; the listed
    # pair (0, 2) does not touch and must not count
    radii = np.array([0.4, 0.6, 0.6])
    positions = np.array([[-0.05, 1.0], [3.0, 1.0], [3.75, 1.0]])
    pairs = np.array([[0, 1], [2, 2]], dtype=np.uint32)

    def overlaps():
        return largest_overlaps(positions, radii, pairs, 2, 10.0, None, 0.0, 0.0, 1.0, 10.0)

    largest, relative = overlaps()
    assert largest == pytest.approx(0.45)
    assert relative == pytest.approx(0.45 / 0.4)
    positions[0, 0] = 1.0  # away from the piston: only the deep but sound pair contact is left
    assert overlaps() == pytest.approx((0.45, 0.75))


def test_simple_cubic_block_carries_the_square_lattice_front():
    """Spheres on a simple-cubic lattice and disks on a square one, just touching: each grain
    sits in a chain along x whose transverse contacts carry no force, so the 3D front is the 2D
    one with grains 2/3 as heavy.  With m' = lambda m the chain's motion maps onto itself with
    u_P' = u_P / sqrt(lambda), t' = sqrt(lambda) t and dt' = sqrt(lambda) dt, up to the
    round-off of the rescaled step: the binned velocities (one bin per plane) over u_P agree
    within 1e-9."""
    from jamshock.systems.lattice import cubic_lattice

    u_p, dt, steps, frames = 2e-3, 0.01, 50, 200
    runs = {}
    for dimension in (2, 3):
        block = cubic_lattice(60, 4, dimension)
        scale = np.sqrt(block.masses[0] / cubic_lattice(60, 4, 2).masses[0])
        interval = steps * dt * scale
        runs[dimension] = run_piston(
            block, PistonParameters(u_p=u_p / scale, dt=dt * scale, frame_interval=interval,
                                    t_max=frames * interval, snapshot_fronts=(), stop_fraction=1.0),
            delta0=0.0,
        ).velocity_x.values * scale / u_p
    assert runs[3].shape == runs[2].shape
    np.testing.assert_allclose(runs[3], runs[2], rtol=0, atol=1e-9)
    # the front has crossed part of the block, not all of it
    moving = runs[2][-1] > 0.5
    assert 5 < moving.sum() < runs[2].shape[1] - 5


def test_box_too_shallow_for_periodic_images_and_curved_piston_in_3d():
    chain = precompressed_chain(10, 1e-3, width=1.1, dimension=3)
    with pytest.raises(ValueError, match="width"):
        run_piston(chain, PistonParameters(u_p=1e-3))
    chain = precompressed_chain(10, 1e-3, dimension=3)
    with pytest.raises(ValueError, match="amplitude.*3D"):
        run_piston(chain, PistonParameters(u_p=1e-3, amplitude=0.5, wavelength=1.5))

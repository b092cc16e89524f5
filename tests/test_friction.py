"""The tangential contact model (`md.friction`) against independent references: Mindlin's
oblique loading and Coulomb's cap, rolling of a sliding grain, energy conservation, the
history across Verlet-list rebuilds."""

import json
import math

import numba
import numpy as np
import pytest

from jamshock.md.contact import PAPER, TEXTBOOK, contact_force, contact_stiffness, pair_prefactor
from jamshock.md.forces import compute_forces, force_buffers
from jamshock.md.friction import (
    INERTIA_FACTOR,
    SLIDING,
    STIFFNESS_WORK,
    carry_history,
    frictional_state,
    mindlin_ratio,
    rotational_energies,
    spin_components,
    spring_energy,
)
from jamshock.md.integrator import Grains, Walls, verlet_steps
from jamshock.md.neighbors import VerletList
from jamshock.md.observables import contact_observables, kinetic_energies
from jamshock.piston.parameters import PistonParameters, time_step

from .lammps_collision import CASES, REFERENCE, engine_case, lammps_available, lammps_case

NU = 0.25


def _pair_setup(radii, width, depth, mu, masses=None):
    dimension = 2 if depth is None else 3
    masses = np.ones(len(radii)) if masses is None else masses
    nl = VerletList(radii, width, -width, width, skin=0.3, depth=depth,
                    history_rows=dimension + 1)
    friction = frictional_state(mu, mindlin_ratio(NU), masses, radii, dimension,
                                nl.pairs.shape[1])
    return nl, friction


def _forces(positions, velocities, radii, nl, friction, dt, form=PAPER):
    """Total force and torque on each grain, the walls far away."""
    forces = np.zeros_like(positions)
    state = friction._replace(history=nl.history)
    compute_forces(positions, velocities, radii, nl.pairs, nl.n_pairs, nl.width, nl.depth, 2.5,
                   form, -1e9, 0.0, 1.0, 1e9, 0.0, forces,
                   force_buffers(len(radii), positions.shape[1], nl.pairs.shape[1],
                                 numba.get_num_threads(), spin_components(positions.shape[1])),
                   state, dt)
    return forces, state.torques.copy()


def test_mindlin_ratio_gives_mindlin_stiffness():
    # Mindlin: k_t = 8 G* a and Hertz k_n = 2 E* a for identical grains, with
    # G* = G / (2 (2 - nu)), E* = E / (2 (1 - nu^2)), G = E / (2 (1 + nu)); E* = 1 here.
    e_modulus = 2.0 * (1.0 - NU**2)
    g_star = e_modulus / (2.0 * (1.0 + NU)) / (2.0 * (2.0 - NU))
    radius, delta = 0.5, 1e-3
    a = math.sqrt(radius / 2 * delta)  # contact radius sqrt(R_eff delta)
    k_n = contact_stiffness(pair_prefactor(radius, radius, TEXTBOOK), delta, 2.5)
    assert k_n == pytest.approx(2.0 * a, rel=1e-12)
    assert mindlin_ratio(NU) * k_n == pytest.approx(8.0 * g_star * a, rel=1e-12)
    with pytest.raises(ValueError, match="poisson_ratio"):
        mindlin_ratio(0.5)


def _orbit(depth, delta, mu, angle, steps=400, arc=1e-3):
    """Grain 0 driven along a path around grain 1 (held): its overlap goes from `delta`
    along arc at slope tan(angle) = d delta / ds (angle 0: at fixed overlap), the tangential
    displacement s growing by arc / steps a step.  Returns s, delta, F_n and |F_t| of each step."""
    radii = np.array([0.5, 0.5])
    dimension = 2 if depth is None else 3
    positions = np.zeros((2, dimension))
    positions[:, 0] = 5.0
    positions[:, 1] = 5.0
    if depth is not None:
        positions[:, 2] = 5.0
    nl, friction = _pair_setup(radii, 10.0, depth, mu)
    dt = 1.0
    ds = arc / steps
    eps = pair_prefactor(0.5, 0.5, PAPER)
    out = []
    theta = 0.0
    for k in range(steps + 1):
        overlap = delta + math.tan(angle) * ds * k
        distance = 1.0 - overlap
        # the orbit in the x-y plane (and tilted out of it in 3D, so that all components move)
        direction = np.array([math.cos(theta), math.sin(theta), 0.0][:dimension])
        if depth is not None:
            direction = np.array([math.cos(theta), math.sin(theta) * 0.6, math.sin(theta) * 0.8])
        new = positions[1] + distance * direction
        velocities = np.zeros((2, dimension))
        velocities[0] = (new - positions[0]) / dt
        positions[0] = new
        if k == 0:
            nl.build(positions)
        forces, torques = _forces(positions, velocities, radii, nl, friction, dt)
        n = direction
        normal = forces[0] @ n
        tangential = np.linalg.norm(forces[0] - normal * n)
        out.append((ds * k, overlap, normal, tangential, torques))
        theta += ds / distance
    return out, eps


@pytest.mark.parametrize("depth", [None, 10.0], ids=["2d", "3d"])
def test_shear_at_fixed_overlap_sticks_then_slides_at_coulomb(depth):
    # At fixed delta, Mindlin's spring gives F_t = k_t s, k_t = r k_n(delta), until F_t reaches
    # mu F_n, then F_t = mu F_n.  The orbit keeps delta exact and turns the contact normal
    # (by 2e-3 rad over the run), which the history must follow.  Tolerance 1e-9: the
    # turn-and-rescale keeps |xi| to round-off.
    delta, mu = 1e-3, 0.3
    out, eps = _orbit(depth, delta, mu, 0.0)
    k_t = mindlin_ratio(NU) * contact_stiffness(eps, delta, 2.5)
    f_n = contact_force(eps, delta, 2.5)
    stuck = slid = 0
    for s, _, normal, tangential, _ in out[1:]:
        assert normal == pytest.approx(f_n, rel=1e-9)
        expected = min(k_t * s, mu * f_n)
        assert tangential == pytest.approx(expected, rel=1e-9, abs=1e-15)
        stuck += k_t * s < mu * f_n
        slid += k_t * s > mu * f_n
    assert stuck > 20 and slid > 20


@pytest.mark.parametrize("depth", [None, 10.0], ids=["2d", "3d"])
def test_oblique_loading_gives_mindlin_ratio_of_forces(depth):
    # Loading along a fixed direction, delta = s tan(angle).  The spring acts on the whole
    # displacement, F_t = k_t(delta) xi with xi = s (LAMMPS's `mindlin`, the model the issue
    # asks for), so F_t / F_n = (alpha - 1) r s / delta = 1.5 r / tan(angle) while that is below
    # mu, and mu beyond.  (An incremental spring, dF_t = k_t ds, would give Mindlin and
    # Deresiewicz's r / tan(angle); the difference is the stiffness work S that the energy
    # budget counts.)  Every increment is exact here: tolerance 1e-9.
    r = mindlin_ratio(NU)
    for tan_angle, mu in ((2.0, 0.8), (2.0, 0.3)):
        out, eps = _orbit(depth, 1e-15, mu, math.atan(tan_angle))
        ratios = np.array([t / n for _, _, n, t, _ in out[100:]])
        np.testing.assert_allclose(ratios, min(1.5 * r / tan_angle, mu), rtol=1e-9)


def test_friction_refuses_other_laws_than_undamped_hertz():
    # Mindlin's k_t is a Hertz contact's; the engine compiles one frictional loop, undamped
    # Hertz, and any other law stops at once: in the kernel and in the run's parameters.
    radii = np.array([0.5, 0.5])
    positions = np.array([[5.0, 5.0], [5.999, 5.0]])
    nl, friction = _pair_setup(radii, 10.0, None, 0.3)
    nl.build(positions)
    buffers = force_buffers(2, 2, nl.pairs.shape[1], numba.get_num_threads(), 1)
    state = friction._replace(history=nl.history)
    for alpha, damping in ((2.0, 0.0), (2.5, 0.1)):
        with pytest.raises(ValueError, match="Hertz contacts"):
            compute_forces(positions, np.zeros_like(positions), radii, nl.pairs, nl.n_pairs,
                           nl.width, nl.depth, alpha, PAPER, -1e9, 0.0, 1.0, 1e9, damping,
                           np.zeros_like(positions), buffers, state, 1e-3)
    with pytest.raises(ValueError, match="damping=0.1 .* frictional"):
        PistonParameters(u_p=1e-3, friction=0.3, damping=0.1)
    PistonParameters(u_p=1e-3, friction=0.0, damping=0.1)


def _rolling_run(dimension, mu=0.2, v0=2e-2, gravity=1e-4):
    """A grain of radius 1/2 sliding at v0 (no spin) on a fixed grain of radius 1e4 under a
    gravity g towards that grain's centre (so that its path, a 40-diameter arc, is level):
    velocity Verlet with the engine's forces and torques plus gravity.  Returns time, the
    grain's speed along its path, its slip speed at the contact, the analytic time to rolling
    at l = R, and the lever l = R - delta/2."""
    big = 1e4
    radii = np.array([0.5, big])
    masses = np.array([math.pi * 0.25 if dimension == 2 else math.pi / 6, 1.0])
    depth = None if dimension == 2 else 3e4
    positions = np.zeros((2, dimension))
    positions[:, 1] = 1.5e4
    if dimension == 3:
        positions[:, 2] = 1.5e4
    weight = masses[0] * gravity
    eps = pair_prefactor(0.5, big, PAPER)
    delta = (weight / eps) ** (2 / 3)  # resting overlap: F_n = m g
    positions[1, 0] = 0.0
    positions[0, 0] = big + 0.5 - delta
    nl, friction = _pair_setup(radii, 3e4, depth, mu, masses)
    friction.inv_inertia[1] = 0.0
    nl.build(positions)
    velocities = np.zeros((2, dimension))
    velocities[0, 1] = v0
    dt = 0.02 * math.sqrt(masses[0] / contact_stiffness(eps, delta, 2.5))
    state = friction._replace(history=nl.history)

    def accelerations():
        forces, torques = _forces(positions, velocities, radii, nl, state, dt)
        down = positions[1] - positions[0]
        forces[0] += weight * down / np.linalg.norm(down)
        return forces[0] / masses[0], torques[0] * state.inv_inertia[0]

    t_roll = v0 / (mu * gravity * (1.0 + 1.0 / INERTIA_FACTOR[dimension]))
    steps = int(3.0 * t_roll / dt)
    acc, alpha = accelerations()
    times, speeds, slips = [], [], []
    axis = 0 if dimension == 2 else 2  # spin about z rolls the grain along y
    for k in range(steps):
        velocities[0] += 0.5 * dt * acc
        state.spins[0] += 0.5 * dt * alpha
        positions[0] += dt * velocities[0]
        acc, alpha = accelerations()
        velocities[0] += 0.5 * dt * acc
        state.spins[0] += 0.5 * dt * alpha
        up = positions[0] - positions[1]
        distance = np.linalg.norm(up)
        lever = 0.5 - 0.5 * (0.5 + big - distance)
        along = np.zeros(dimension)  # the path's direction, +y at the start
        along[0], along[1] = -up[1] / distance, up[0] / distance
        times.append((k + 1) * dt)
        speeds.append(velocities[0] @ along)
        # surface speed at the contact point, v + omega x (-l n) along the path: v - omega_z l
        slips.append(velocities[0] @ along - state.spins[0, axis] * lever)
    return np.array(times), np.array(speeds), np.array(slips), t_roll, lever


@pytest.mark.parametrize("dimension", [2, 3], ids=["disk", "sphere"])
def test_sliding_grain_rolls_at_the_analytic_time_and_speed(dimension):
    # Coulomb friction mu m g decelerates the grain and spins it up; the slip v - omega l
    # vanishes at t = v0 / (mu g (1 + c R^2 / l^2)), c = I / (m R^2), leaving
    # v = v0 / (1 + c R^2 / l^2): 2/3 v0 for a disk, 5/7 v0 for a sphere, at l = R (the lever
    # l = R - delta/2 to the contact point is 0.998 R here).  The tangential spring then holds
    # the grain in an elastic oscillation about rolling, of ~1e-2 v0 over a period of ~16: its
    # mean over the last ~30 periods is the final speed, within 1e-3.  The slip's zero is
    # found within 1 % of the analytic time (a step is 2.5e-4 of it).
    times, speeds, slips, t_roll, lever = _rolling_run(dimension)
    v0 = 2e-2
    c = INERTIA_FACTOR[dimension] * 0.25 / lever**2
    assert c * lever**2 / 0.25 == pytest.approx({2: 0.5, 3: 0.4}[dimension])
    last = times > 1.5 * t_roll
    assert speeds[last].mean() == pytest.approx(v0 / (1.0 + c), rel=1e-3)
    stopped = times[np.argmax(np.abs(slips) < 1e-3 * v0)]
    assert stopped == pytest.approx(t_roll * (1 + 1 / INERTIA_FACTOR[dimension]) / (1 + 1 / c),
                                    rel=1e-2)
    # before rolling the grain decelerates at mu g exactly (kinetic friction)
    early = (times < 0.8 * t_roll) & (times > 0.05 * t_roll)
    slope = np.polyfit(times[early], speeds[early], 1)[0]
    assert slope == pytest.approx(-0.2 * 1e-4, rel=1e-3)
    assert speeds[0] == pytest.approx(v0, rel=1e-2)


def _frictional_nve(packing, report, mu, steps=5000, chunk=250, skin=0.2, dt_factor=0.05):
    """NVE of a packing with random velocities and spins, frictional grains of coefficient mu,
    no dashpot.  Returns the energies K + K_rot + U - S + D_slide at each chunk, the ledger,
    the final positions, the springs' energies and the number of list rebuilds."""
    rng = np.random.default_rng(3)
    d = packing.dimension
    positions = packing.positions.copy()
    velocities = rng.normal(scale=0.3 * report.state.mean_overlap, size=positions.shape)
    nl = packing.neighbor_list(-1.0, packing.length + 1.0, skin=skin, history_rows=d + 1)
    friction = frictional_state(mu, mindlin_ratio(NU), packing.masses, packing.radii, d,
                                nl.pairs.shape[1])
    friction.spins[:] = rng.normal(scale=0.3 * report.state.mean_overlap / 0.5,
                                   size=friction.spins.shape)
    forces = np.zeros_like(positions)
    dt = time_step(packing.radii, 3 * report.state.mean_overlap, dt_factor, packing.alpha,
                   packing.form, d)
    state = friction._replace(history=nl.history)
    # dt = 0 here: the forces at t = 0 without a history increment before the first step
    compute_forces(positions, velocities, packing.radii, nl.pairs, nl.n_pairs, packing.width,
                   packing.depth, packing.alpha, packing.form, 0.0, 0.0, 1.0, packing.length,
                   0.0, forces, force_buffers(packing.n, d, nl.pairs.shape[1],
                                              numba.get_num_threads(), spin_components(d)),
                   state, 0.0)

    def energy():
        potential = contact_observables(positions, packing.radii, nl.pairs, nl.n_pairs,
                                        packing.width, packing.depth, packing.alpha,
                                        packing.form, 0.0, 0.0, 1.0, packing.length,
                                        nl.history)[0].sum()
        kinetic = kinetic_energies(packing.masses, velocities).sum()
        return (kinetic + rotational_energies(state).sum() + potential
                - state.ledger[STIFFNESS_WORK] + state.ledger[SLIDING])

    energies = [energy()]
    springs = []
    rebuilds = 0
    scale = round(0.05 / dt_factor)
    for _ in range(steps // chunk):
        nl.n_pairs, *_, done = verlet_steps(
            Grains(positions, velocities, forces, nl.radii, 1.0 / packing.masses), packing.width,
            packing.depth, packing.contact_law(), Walls(0.0, 0.0, 1.0, packing.length),
            nl.table(), nl.n_pairs, numba.get_num_threads(), 0.0, dt, chunk * scale, 0.0, 0.0,
            state,
        )
        assert nl.n_pairs > 0
        rebuilds += done
        energies.append(energy())
        springs.append(spring_energy(state, nl.n_pairs))
    return np.array(energies), state.ledger.copy(), positions, np.array(springs), rebuilds


@pytest.mark.parametrize("fixture", ["small_packing", "small_sphere_packing"])
def test_energy_is_conserved_when_nothing_slides(fixture, request):
    # mu = 1e9: no contact reaches the cap, so nothing is dissipated, and K + K_rot + U - S
    # (S: the springs' stiffness work, `md.friction`) is conserved up to the integration error.
    # Unlike Verlet's for conservative forces, that error is not bounded: the history force
    # is not symplectic, and E drifts, at a rate that falls with the step (measured: 1.2e-3 of
    # E over 5000 steps at the step of the frictionless test, disks; 1.5e-4 at a quarter of
    # it).  Bounds: 2e-3 at that step, and a quarter step must drift at least 4 times less.  The springs and
    # S must matter (above 1e-3 of E), or the test would not see them.
    packing, report = request.getfixturevalue(fixture)
    energies, ledger, _, springs, _ = _frictional_nve(packing, report, 1e9)
    assert ledger[SLIDING] == 0.0
    drift = np.abs(energies - energies[0]).max() / energies[0]
    assert drift < 2e-3
    assert springs.max() > 1e-3 * energies[0]
    assert abs(ledger[STIFFNESS_WORK]) > 1e-4 * energies[0]
    finer, _, _, _, _ = _frictional_nve(packing, report, 1e9, dt_factor=0.0125)
    assert np.abs(finer - finer[0]).max() / finer[0] < drift / 4


@pytest.mark.parametrize("fixture", ["small_packing", "small_sphere_packing"])
def test_energy_budget_closes_with_sliding(fixture, request):
    # mu = 0.1: contacts slide; the sliding loss D_slide closes the budget to the same bound
    packing, report = request.getfixturevalue(fixture)
    energies, ledger, _, _, _ = _frictional_nve(packing, report, 0.1)
    assert ledger[SLIDING] > 1e-2 * energies[0]
    assert np.abs(energies - energies[0]).max() / energies[0] < 2e-3


@pytest.mark.parametrize("fixture", ["small_packing", "small_sphere_packing"])
def test_history_survives_verlet_rebuilds(fixture, request):
    # The same frictional run with a skin of 0.05 (the list is rebuilt every few dozen steps)
    # and of 1 (never rebuilt in 1000 steps): if a rebuild lost or misplaced a pair's
    # history, the first run's forces would jump there.  The two differ only by the order of
    # summation: 1e-10 of a diameter after 1000 steps.
    packing, report = request.getfixturevalue(fixture)
    _, _, first, _, rebuilt = _frictional_nve(packing, report, 0.3, steps=1000, skin=0.05)
    _, _, second, _, kept = _frictional_nve(packing, report, 0.3, steps=1000, skin=1.0)
    assert rebuilt > 5 and kept == 0
    assert np.abs(first - second).max() < 1e-10


def test_carry_history_follows_pair_identity():
    rng = np.random.default_rng(0)
    n = 50
    old = np.array(sorted({(int(i), int(j)) for i, j in rng.integers(0, n, (400, 2)) if i < j}))
    new = np.array(sorted({*map(tuple, old[::2].tolist()),
                           *((int(i), int(j)) for i, j in rng.integers(0, n, (100, 2)) if i < j)}))
    old_history = rng.normal(size=(3, len(old)))
    history = np.full((3, len(new)), np.nan)
    carry_history(old.T.astype(np.uint32), old_history, len(old), new.T.astype(np.uint32),
                  history, len(new), n)
    before = {tuple(p): old_history[:, k] for k, p in enumerate(old.tolist())}
    for k, pair in enumerate(map(tuple, new.tolist())):
        np.testing.assert_array_equal(history[:, k], before.get(pair, np.zeros(3)))


def _lammps_cases():
    if lammps_available():
        return [{"speed": s, "impact": b, "spin": w, **lammps_case(s, b, w)} for s, b, w in CASES]
    return json.loads(REFERENCE.read_text())["cases"]


def test_oblique_collision_matches_lammps_granular():
    # Two spheres collide off-centre (one spinning) under LAMMPS's pair granular (hertz,
    # tangential mindlin, no damping) and the engine, same parameters (tests/lammps_collision.py;
    # LAMMPS is run if installed, else its stored result).  With LAMMPS's lever for the surfaces'
    # velocity (lever_shift 0) the two agree to round-off (measured 1e-13 after 4000 steps, in
    # which the contact sticks and slides): tolerance 1e-10 of the largest velocity and spin.
    # The engine's own lever, R - delta/2, differs by O(delta / R): its spins then differ by a
    # few % at delta/R = 0.09, ten times less at delta/R = 0.014.
    for case in _lammps_cases():
        ours = engine_case(case["speed"], case["impact"], case["spin"])
        for name in ("velocities", "spins"):
            reference = np.array(case[name])
            np.testing.assert_allclose(ours[name], reference, rtol=0,
                                       atol=1e-10 * np.abs(reference).max())
        own = engine_case(case["speed"], case["impact"], case["spin"], lever_shift=0.5)
        difference = np.abs(np.array(own["spins"]) - case["spins"]).max()
        assert 1e-6 < difference / np.abs(case["spins"]).max() < 0.2

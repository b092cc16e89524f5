"""Forces against finite differences of the energy; Newton's third law; wall forces; for disks
(2D) and spheres (3D, depth DEPTH; the curved piston is 2D only)."""

import numba
import numpy as np
import pytest

from jamshock.md.contact import PAPER, TEXTBOOK
from jamshock.md.forces import compute_forces, force_buffers
from jamshock.md.neighbors import VerletList
from jamshock.md.observables import contact_observables
from tests.conftest import random_overlapping

WIDTH, LENGTH, DEPTH = 6.0, 8.0, 5.0
FLAT = (0.0, 0.0, 1.0)
CURVED = (0.1, 0.15, 2 * np.pi / 3.0)


def _system(seed, n=70, depth=None):
    # 3D: twice the grains, for a comparable density of contacts in the 6 x 5 cross-section
    positions, radii = random_overlapping(n if depth is None else 2 * n, WIDTH, LENGTH, seed,
                                          depth=depth)
    positions[:5, 0] = radii[:5] * 0.8  # touching the piston
    positions[5:10, 0] = LENGTH - radii[5:10] * 0.8  # touching the right wall
    nl = VerletList(radii, WIDTH, -1.0, LENGTH + 1.0, skin=0.5, depth=depth)
    nl.build(positions)
    return positions, radii, nl


def _energy(positions, radii, nl, alpha, form, piston):
    return contact_observables(positions, radii, nl.pairs, nl.n_pairs, WIDTH, nl.depth, alpha,
                               form, *piston, LENGTH, None)[0].sum()


def _forces(positions, radii, nl, alpha, form, piston, shares=None):
    forces = np.zeros_like(positions)
    totals = compute_forces(positions, np.zeros_like(positions), radii, nl.pairs, nl.n_pairs,
                            WIDTH, nl.depth, alpha, form, *piston, LENGTH, 0.0, forces,
                            force_buffers(len(radii), positions.shape[1], nl.pairs.shape[1],
                                          shares or numba.get_num_threads()), None, 0.0)
    return forces, totals


@pytest.mark.parametrize("alpha", [2.0, 2.5, 3.5])
@pytest.mark.parametrize("form", [PAPER, TEXTBOOK])
@pytest.mark.parametrize("piston, depth", [(FLAT, None), (CURVED, None), (FLAT, DEPTH)])
def test_forces_are_minus_energy_gradient(alpha, form, piston, depth):
    # Central differences, h = 1e-6: truncation ~ h^2 U''' and round-off ~ 1e-16 U / h, both far
    # below the 1e-6 relative (or 1e-9 absolute) tolerance for these overlaps (~0.1).
    positions, radii, nl = _system(seed=11, depth=depth)
    forces, _ = _forces(positions, radii, nl, alpha, form, piston)
    h = 1e-6
    rng = np.random.default_rng(0)
    for i in list(range(10)) + list(rng.choice(len(radii), 15, replace=False)):
        for a in range(positions.shape[1]):
            plus, minus = positions.copy(), positions.copy()
            plus[i, a] += h
            minus[i, a] -= h
            grad = (_energy(plus, radii, nl, alpha, form, piston)
                    - _energy(minus, radii, nl, alpha, form, piston)) / (2 * h)
            assert forces[i, a] == pytest.approx(-grad, rel=1e-6, abs=1e-9)


@pytest.mark.parametrize("depth", [None, DEPTH])
def test_newtons_third_law_and_wall_totals(depth):
    positions, radii, nl = _system(seed=12, depth=depth)
    forces, (piston_force, wall_force, _) = _forces(positions, radii, nl, 2.5, PAPER, FLAT)
    assert piston_force > 0 and wall_force > 0
    # Pair forces cancel in the sum; only the walls remain, and they push along x only.
    assert forces[:, 0].sum() == pytest.approx(piston_force - wall_force, rel=1e-10, abs=1e-12)
    for a in range(1, positions.shape[1]):
        assert abs(forces[:, a].sum()) < 1e-12 * np.abs(forces).sum()


@pytest.mark.parametrize("depth", [None, DEPTH])
@pytest.mark.parametrize("shares", [2, 3, 7, 500])
def test_shares_of_the_pairs_give_the_same_forces(shares, depth):
    # The pairs are added up in `shares` bands of grains with spill-over to the next band; any
    # number of shares (more than there are threads, or than there are pairs) gives the forces
    # of one share up to the order of the sums.
    positions, radii, nl = _system(seed=13, depth=depth)
    one, totals_one = _forces(positions, radii, nl, 2.5, PAPER, (0.1, 0.0, 1.0), shares=1)
    many, totals_many = _forces(positions, radii, nl, 2.5, PAPER, (0.1, 0.0, 1.0), shares=shares)
    np.testing.assert_allclose(one, many, rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(totals_one, totals_many, rtol=1e-12)


@pytest.mark.parametrize("depth", [None, DEPTH])
def test_damping_dissipates_relative_normal_motion(depth):
    # the pair's normal is along x; the common motion along y (and z) must not be damped
    positions = np.array([[2.0, 3.0, 2.0], [2.9, 3.0, 2.0]])[:, :2 if depth is None else 3]
    radii = np.array([0.5, 0.5])
    nl = VerletList(radii, WIDTH, -1.0, LENGTH + 1.0, skin=0.3, depth=depth)
    nl.build(positions)
    velocities = np.array([[0.1, 0.3, -0.2], [-0.1, 0.3, -0.2]])[:, :positions.shape[1]]
    forces = np.zeros_like(positions)
    _, _, power = compute_forces(positions, velocities, radii, nl.pairs, nl.n_pairs, WIDTH, depth,
                                 2.5, PAPER, -5.0, 0.0, 1.0, LENGTH, 0.7, forces,
                                 force_buffers(2, positions.shape[1], nl.pairs.shape[1],
                                               numba.get_num_threads()), None, 0.0)
    elastic = 4 / 3 * 0.25 * 0.1**1.5
    assert forces[0, 0] == pytest.approx(-(elastic + 0.7 * 0.2))
    assert np.all(forces[:, 1:] == 0.0)
    assert power == pytest.approx(0.7 * 0.2**2)


@pytest.mark.parametrize("amplitude, wavelength", [(0.0, 1.0), (1.0, 30.0), (2.0, 16.6)])
def test_piston_contact_is_the_distance_along_the_face_normal(amplitude, wavelength):
    """Distance and normal against the nearest point of the face found by bounded scalar
    minimisation around the nearest of 30 001 samples; the strongest curvature is that of
    config/paper.yaml (A = 2, lambda = W / 4)."""
    from scipy.optimize import minimize_scalar

    from jamshock.md.forces import piston_contact

    q = 2 * np.pi / wavelength
    rng = np.random.default_rng(3)
    piston_x = 0.7
    s = np.linspace(-wavelength, 2 * wavelength, 30_001)
    step = s[1] - s[0]
    for _ in range(50):
        y = rng.uniform(0.0, wavelength)
        x = piston_x + amplitude * (np.sin(q * y) - 1.0) + rng.uniform(0.01, 0.6)

        def squared(t):
            return (x - piston_x - amplitude * (np.sin(q * t) - 1.0)) ** 2 + (y - t) ** 2

        start = s[np.argmin(squared(s))]
        best = minimize_scalar(squared, bounds=(start - step, start + step), method="bounded",
                               options={"xatol": 1e-12}).x
        distance = np.sqrt(squared(best))
        gap, nx, ny = piston_contact(x, y, piston_x, amplitude, q)
        assert gap == pytest.approx(distance, abs=1e-10)
        face = piston_x + amplitude * (np.sin(q * best) - 1.0)
        assert (nx, ny) == pytest.approx(((x - face) / distance, (y - best) / distance), abs=1e-6)

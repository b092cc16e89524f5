"""Steinhardt's Q_l (analysis.order) against its known values: a crystal's bonds, random bonds,
and a 3D packing's contact bonds."""

import itertools

import numpy as np
import pytest

from jamshock.analysis.order import bond_order, contact_bonds, random_bond_order


def test_crystals_give_their_tabulated_values():
    # Steinhardt, Nelson, Ronchetti (1983): FCC Q4 = 0.19094, Q6 = 0.57452; simple cubic Q6 = 0.35355
    fcc = [v for v in itertools.product((-1, 0, 1), repeat=3) if sum(map(abs, v)) == 2]
    cubic = [v for v in itertools.product((-1, 0, 1), repeat=3) if sum(map(abs, v)) == 1]
    assert len(fcc) == 12 and len(cubic) == 6
    assert bond_order(fcc, 6) == pytest.approx(0.57452, abs=1e-5)
    assert bond_order(fcc, 4) == pytest.approx(0.19094, abs=1e-5)
    assert bond_order(cubic, 6) == pytest.approx(0.35355, abs=1e-5)
    # a rotated crystal has the same Q_l: it is rotationally invariant
    angle = 0.7
    rotation = np.array([[np.cos(angle), -np.sin(angle), 0], [np.sin(angle), np.cos(angle), 0], [0, 0, 1]])
    assert bond_order(np.array(fcc) @ rotation.T, 6) == pytest.approx(0.57452, abs=1e-5)


def test_random_bonds_give_one_over_root_bonds_on_average():
    # the mean of Q6^2 over sets of B isotropic bonds is 1 / B exactly; over 400 sets of 500 its
    # sample mean has a relative standard error of about sqrt(2 / 13 / 400) = 2 %: bound 8 %
    rng = np.random.default_rng(3)
    squares = [bond_order(rng.normal(size=(500, 3))) ** 2 for _ in range(400)]
    assert np.mean(squares) * 500 == pytest.approx(1.0, rel=0.08)
    assert random_bond_order(np.zeros((500, 3))) == pytest.approx(500 ** -0.5)


def test_a_sphere_packing_is_not_a_crystal(small_sphere_packing):
    packing, report = small_sphere_packing
    bonds = contact_bonds(packing)
    # one unit vector per grain-grain contact
    assert bonds.shape[1] == 3 and np.allclose(np.linalg.norm(bonds, axis=1), 1.0)
    # at delta0 = 1e-2, Z - Z_iso is about 1.3 (3D smoke and default packings): Z about 7
    assert 6.0 < 2 * len(bonds) / packing.n < 7.5
    # far from FCC's 0.575; within a few times the random bonds' value (walls order the first layers)
    assert bond_order(bonds) < 4 * random_bond_order(bonds) < 0.2

"""Bond-orientational order of a packing of spheres: Steinhardt's global Q_l (Steinhardt,
Nelson and Ronchetti, PRB 28, 784, 1983) over the contact bonds, to tell a disordered packing
from one that crystallised.

Q_l = sqrt(4 pi / (2 l + 1) sum_m |<Y_lm(r_ij)>|^2), the mean over every contact bond's unit
vector.  A perfect FCC crystal has Q_6 = 0.5745 and Q_4 = 0.1909, simple cubic Q_6 = 0.3536;
bonds of random orientation give Q_l^2 = 1 / N_b on average (the sum of N_b random unit
phasors), so a disordered packing's Q_6 sits near 1 / sqrt(N_b), which `random_bond_order`
states for the packing's own bond count.
"""

import numpy as np
from scipy.special import sph_harm_y


def bond_order(bonds, l=6):
    """Global Q_l of bond vectors (B, 3) (any length; their directions count)."""
    bonds = np.asarray(bonds, dtype=float)
    length = np.linalg.norm(bonds, axis=1)
    polar = np.arccos(np.clip(bonds[:, 2] / length, -1.0, 1.0))
    azimuth = np.arctan2(bonds[:, 1], bonds[:, 0])
    mean = np.array([sph_harm_y(l, m, polar, azimuth).mean() for m in range(-l, l + 1)])
    return float(np.sqrt(4.0 * np.pi / (2 * l + 1) * np.sum(np.abs(mean) ** 2)))


def random_bond_order(bonds):
    """The Q_l that bonds of random orientation give on average, as many as the packing has:
    1 / sqrt(B) (its mean square is exactly 1 / B)."""
    return float(1.0 / np.sqrt(len(bonds)))


def contact_bonds(packing, nl=None):
    """Unit vectors (B, 3) of a 3D packing's grain-grain contacts, minimum images across y, z."""
    from ..md.observables import contact_pairs

    nl = nl or packing.neighbor_list()
    first, second, _, _ = contact_pairs(packing.positions, packing.radii, nl.pairs, nl.n_pairs,
                                        packing.width, packing.depth, packing.alpha, packing.form)
    bonds = packing.positions[first] - packing.positions[second]
    for k, period in ((1, packing.width), (2, packing.depth)):
        bonds[:, k] -= period * np.round(bonds[:, k] / period)
    return bonds / np.linalg.norm(bonds, axis=1)[:, None]

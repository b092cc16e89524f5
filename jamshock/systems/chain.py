"""The 1D chain: equal Hertzian grains on a line, precompressed to delta0 between two walls.

Used as the exact reference for the piston code: a steady front in the chain obeys the
Rankine-Hugoniot relations of Eqs. 2 and 5 exactly (`model.theory`).
"""

import numpy as np

from ..md.contact import contact_force, pair_prefactor, prefactor_form_code, wall_prefactor
from ..units import MEAN_RADIUS
from .packing import Packing


def precompressed_chain(n, delta0, alpha=2.5, prefactor_form="paper", width=1.5, dimension=2):
    """n grains of diameter 1 in equilibrium at pair overlap delta0, in a box of width W (a
    W x W cross-section for spheres, dimension 3).

    The wall overlaps are set so that wall and pair forces balance (a wall is stiffer than a
    grain, eps_wall = 4/3 R against eps_pair = 4/3 R/2), so the chain starts exactly at rest.
    W must exceed a diameter so that no grain touches its own periodic image.  The contact
    law, and so the equilibrium, is the same for disks and spheres; only the masses differ.
    """
    if n < 2:
        raise ValueError(f"n={n!r} is not allowed; a chain needs n >= 2 grains")
    if not 0.0 < delta0 < 0.2:
        raise ValueError(f"delta0={delta0!r} is not allowed; it must lie in (0, 0.2)")
    form = prefactor_form_code(prefactor_form)
    r = MEAN_RADIUS
    pair = contact_force(pair_prefactor(r, r, form), delta0, alpha)
    wall_delta = (pair / wall_prefactor(r, form)) ** (1.0 / (alpha - 1.0))
    spacing = 2.0 * r - delta0
    x = r - wall_delta + spacing * np.arange(n)
    length = x[-1] + r - wall_delta
    positions = np.column_stack([x] + [np.full(n, 0.5 * width)] * (dimension - 1))
    return Packing(positions, np.full(n, r), float(width), float(length), float(alpha), prefactor_form,
                   depth=None if dimension == 2 else float(width))

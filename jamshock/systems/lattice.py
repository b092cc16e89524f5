"""The ordered reference of Fig. 2b: a triangular (hexagonal) lattice of equal grains that just
touch (zero initial overlap), crystal planes perpendicular to the piston's motion."""

import numpy as np

from ..units import MEAN_RADIUS
from .packing import Packing

#: distance between neighbouring crystal planes of grains of diameter 1
PLANE_SPACING = np.sqrt(3.0) / 2.0


def triangular_lattice(planes, rows, alpha=2.5, prefactor_form="paper"):
    """`planes` crystal planes along x, spaced sqrt(3)/2, each of `rows` grains spaced 1 along y
    (every other plane shifted by 1/2); the walls touch the first and last plane.  rows must be
    even for the lattice to be periodic in y."""
    if planes < 2 or rows < 4 or rows % 2:
        raise ValueError(f"planes={planes!r}, rows={rows!r} are not allowed; need planes >= 2 "
                         "and an even rows >= 4")
    r = MEAN_RADIUS
    spacing = PLANE_SPACING
    x = r + spacing * np.repeat(np.arange(planes), rows)
    y = (np.tile(np.arange(rows), planes) + 0.5 * (np.repeat(np.arange(planes), rows) % 2) + 0.25) % rows
    positions = np.column_stack([x, y])
    length = r + spacing * (planes - 1) + r
    return Packing(positions, np.full(positions.shape[0], r), float(rows), float(length), float(alpha),
                   prefactor_form)


def plane_velocities(initial_x, velocity_x, spacing=PLANE_SPACING):
    """Mean x velocity of each crystal plane: grains grouped by the plane their initial x
    position (N,) puts them in; velocity_x (N,) at some later time."""
    index = np.rint((initial_x - MEAN_RADIUS) / spacing).astype(int)
    return np.bincount(index, weights=velocity_x) / np.maximum(np.bincount(index), 1)

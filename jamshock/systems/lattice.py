"""The ordered reference of Fig. 2b: a triangular (hexagonal) lattice of equal grains that just
touch (zero initial overlap), crystal planes perpendicular to the piston's motion; and the cubic
lattices (square in 2D, simple cubic in 3D) whose chains along x carry the same front in either
dimension."""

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


def cubic_lattice(planes, rows, dimension=2, alpha=2.5, prefactor_form="paper"):
    """`planes` planes along x, spaced 1, each a square grid of rows (2D: a line of rows) grains
    spaced 1 across: equal grains of diameter 1 that just touch, the walls touching the first
    and last plane.  Every grain sits in a chain along x that touches its transverse
    neighbours at zero overlap, so a piston drives the chains independently: a front that
    does not depend on the dimension but through the grains' masses."""
    if planes < 2 or rows < 3:
        raise ValueError(f"planes={planes!r}, rows={rows!r} are not allowed; need planes >= 2 "
                         "and rows >= 3")
    r = MEAN_RADIUS
    across = np.stack(np.meshgrid(*[np.arange(rows) + 0.5] * (dimension - 1), indexing="ij"),
                      axis=-1).reshape(-1, dimension - 1)
    x = r + np.repeat(np.arange(planes, dtype=float), across.shape[0])
    positions = np.column_stack([x, np.tile(across, (planes, 1))])
    return Packing(positions, np.full(positions.shape[0], r), float(rows), float(planes),
                   float(alpha), prefactor_form, depth=None if dimension == 2 else float(rows))


def plane_velocities(initial_x, velocity_x, spacing=PLANE_SPACING):
    """Mean x velocity of each crystal plane: grains grouped by the plane their initial x
    position (N,) puts them in; velocity_x (N,) at some later time."""
    index = np.rint((initial_x - MEAN_RADIUS) / spacing).astype(int)
    return np.bincount(index, weights=velocity_x) / np.maximum(np.bincount(index), 1)

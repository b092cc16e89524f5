"""Reduced units and the mean grain: the constants every layer shares.

Lengths are in mean grain diameters (2R = 1), masses in grain density 1 (m_i = pi R_i^2), stress
in the effective Young modulus E* = 1 and speeds in v_g = 1, the sound speed inside a grain.
Radii are uniform in RADIUS_SPREAD x R.  Packings, the chain, the lattice, the sizing of jobs
and the netCDF attributes all take these from here.
"""

import numpy as np

REDUCED_UNITS = (
    "lengths in mean grain diameter 2R = 1; mass in grain density 1 (m_i = pi R_i^2); "
    "pressure and stress in the effective Young modulus E* = 1; speed in v_g = 1, the sound "
    "speed inside a grain; time in diameter / v_g; energy in E* diameter^2 (2D)"
)
MEAN_RADIUS = 0.5
#: radii are uniform in this range times MEAN_RADIUS
RADIUS_SPREAD = (0.8, 1.2)
#: mass (and area) of a grain of the mean radius
MEAN_GRAIN_MASS = np.pi * MEAN_RADIUS**2
#: mean grain area pi <R_i^2> of the uniform radius distribution
MEAN_GRAIN_AREA = MEAN_GRAIN_MASS * (1 + (RADIUS_SPREAD[1] - 1) ** 2 / 3)


def box_size(n, phi, aspect, grain_area=None):
    """(W, L) of a box with aspect ratio L/W holding n grains at packing fraction phi
    (grain_area: their total area, default n MEAN_GRAIN_AREA)."""
    if grain_area is None:
        grain_area = n * MEAN_GRAIN_AREA
    area = grain_area / phi
    length = np.sqrt(area * aspect)
    return area / length, length


def grains_in_box(width, length, phi):
    """Number of grains that fill a width x length box at packing fraction phi (on average)."""
    return int(round(width * length * phi / MEAN_GRAIN_AREA))


def cf_attrs(long_name, units):
    """The CF attributes every variable carries: a long name and its units, in the reduced
    units above ('diameter', 'v_g', 'E*', '1', ...)."""
    return {"long_name": long_name, "units": units}

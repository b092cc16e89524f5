"""Reduced units and the mean grain: the constants every layer shares.

Lengths are in mean grain diameters (2R = 1), masses in grain density 1 (m_i = pi R_i^2 for a
disk, 4/3 pi R_i^3 for a sphere), stress in the effective Young modulus E* = 1 and speeds in
v_g = 1, the sound speed inside a grain.  Radii are uniform in RADIUS_SPREAD x R in 2D and 3D.  Packings, the chain, the lattice, the sizing of jobs
and the netCDF attributes all take these from here.
"""

import numpy as np

REDUCED_UNITS = (
    "lengths in mean grain diameter 2R = 1; mass in grain density 1 (m_i = pi R_i^2 for disks, "
    "4/3 pi R_i^3 for spheres); pressure and stress in the effective Young modulus E* = 1; "
    "speed in v_g = 1, the sound speed inside a grain; time in diameter / v_g; energy in "
    "E* diameter^d (d = 2 for disks, 3 for spheres)"
)
DIMENSIONS = (2, 3)
MEAN_RADIUS = 0.5
#: radii are uniform in this range times MEAN_RADIUS
RADIUS_SPREAD = (0.8, 1.2)
#: mass (and area) of a grain of the mean radius
MEAN_GRAIN_MASS = np.pi * MEAN_RADIUS**2
#: mean grain area pi <R_i^2> of the uniform radius distribution
MEAN_GRAIN_AREA = MEAN_GRAIN_MASS * (1 + (RADIUS_SPREAD[1] - 1) ** 2 / 3)


def grain_masses(radii, dimension=2):
    """Mass (area or volume, density 1) of grains of these radii: pi R^2 (d = 2) or
    4/3 pi R^3 (d = 3)."""
    if dimension == 2:
        return np.pi * radii**2
    return 4.0 / 3.0 * np.pi * radii**3


def mean_grain_mass(dimension=2):
    """Mass of a grain of the mean radius: MEAN_GRAIN_MASS in 2D, pi / 6 in 3D."""
    return float(grain_masses(np.float64(MEAN_RADIUS), dimension))


def mean_grain_volume(dimension=2):
    """Mean grain area (2D) or volume (3D) of the uniform radius distribution: pi <R^2> or
    4/3 pi <R^3>."""
    if dimension == 2:
        return MEAN_GRAIN_AREA
    spread = RADIUS_SPREAD[1] - 1  # <(1 + s u)^3> over u uniform in [-1, 1] is 1 + s^2
    return mean_grain_mass(3) * (1 + spread**2)


def box_size(n, phi, aspect, grain_area=None, dimension=2):
    """(W, L) of a box with aspect ratio L/W holding n grains at packing fraction phi
    (grain_area: their total area, or volume in 3D, default n `mean_grain_volume`).  In 3D the
    cross-section is square, D = W."""
    if grain_area is None:
        grain_area = n * mean_grain_volume(dimension)
    volume = grain_area / phi
    if dimension == 2:
        length = np.sqrt(volume * aspect)
        return volume / length, length
    width = (volume / aspect) ** (1.0 / 3.0)
    return width, aspect * width


def box_cross_section(attrs):
    """The cross-section across the piston's motion of a run or packing file from its
    attributes: box_width in 2D, box_width x box_depth in 3D (forces over it are stresses)."""
    width = float(attrs["box_width"])
    return width * float(attrs["box_depth"]) if "box_depth" in attrs else width


def dimension_of(ds):
    """The dimension (2 or 3) of the grains behind an aggregate dataset (shocks.nc, a path,
    hugoniot.nc), from its attribute `dimension`."""
    return int(ds.attrs["dimension"])


def cf_attrs(long_name, units):
    """The CF attributes every variable carries: a long name and its units, in the reduced
    units above ('diameter', 'v_g', 'E*', '1', ...)."""
    return {"long_name": long_name, "units": units}

"""The parameters of a piston run, and the 1D chain's estimates that size its time step and
its length before the run.

Reduced units: lengths in diameters, grain density 1 (m_i = pi R_i^2, or 4/3 pi R_i^3 for
spheres: `dimension`), E* = 1, speeds in v_g.
"""

import math
from dataclasses import dataclass

import numpy as np

from ..md.contact import PAPER, contact_stiffness, mean_pair_prefactor, wall_prefactor
from ..model.theory import chain_sound_speed, compression_ratio, crossover_speed, front_speed_ratio
from ..units import grain_masses, mean_grain_mass


@dataclass
class PistonParameters:
    """Parameters of a piston run (reduced units: diameter 1, grain density 1, E* = 1).

    u_p               piston speed (units v_g)
    dt                time step; None: dt_factor sqrt(m_min / k_max) with k_max the stiffness of
                      the stiffest contact expected behind the front (`expected_max_overlap`)
    dt_factor         f in the rule above
    frame_interval    time between recorded frames; None: about `frames` over the expected run
    frames            frames aimed at when frame_interval is None
    bin_width         width of the bins along x (diameters)
    stop_fraction     stop when the front passes this fraction of the box length
    t_max             hard stop in time; None: 4 x the expected time to reach stop_fraction
    damping           dashpot coefficient gamma between touching grains (0: none)
    amplitude, wavelength   sinusoidal piston face (amplitude 0: flat)
    energy_tolerance  largest allowed |W - dK - dU - D| / W (`checks.budget_error`,
                      `online_front.past_startup`)
    snapshot_fronts   take full snapshots when the front passes these fractions of the length
    skin              Verlet skin (diameters)
    friction          Coulomb's mu between grains (0: frictionless grains, today's engine;
                      `md.friction`); the walls are frictionless either way
    poisson_ratio     the grains' nu, which sets Mindlin's k_t / k_n (`friction.mindlin_ratio`)
    drive_fraction    the piston stops at t_drive = drive_fraction L / v_S,est, when the front
                      is expected at that fraction of the box length L (None: it never stops)
    pulse_floor       a run whose piston has stopped ends once no bin's mean u_x exceeds
                      pulse_floor u_P (the pulse has died)
    """

    u_p: float
    dt: float | None = None
    dt_factor: float = 0.05
    frame_interval: float | None = None
    frames: int = 200
    bin_width: float = 1.0
    stop_fraction: float = 0.8
    t_max: float | None = None
    damping: float = 0.0
    amplitude: float = 0.0
    wavelength: float = 1.0
    energy_tolerance: float = 1e-3
    snapshot_fronts: tuple = (0.5,)
    skin: float = 0.2
    progress_seconds: float = 10.0
    friction: float = 0.0
    poisson_ratio: float = 0.25
    drive_fraction: float | None = None
    pulse_floor: float = 0.1

    def __post_init__(self):
        checks = [
            ("u_p", self.u_p > 0.0, "> 0"),
            ("dt_factor", 0.0 < self.dt_factor <= 0.2, "in (0, 0.2]"),
            ("bin_width", self.bin_width > 0.0, "> 0"),
            ("stop_fraction", 0.0 < self.stop_fraction <= 1.0, "in (0, 1]"),
            ("damping", self.damping >= 0.0, ">= 0"),
            ("amplitude", self.amplitude >= 0.0, ">= 0"),
            ("wavelength", self.wavelength > 0.0, "> 0"),
            ("energy_tolerance", self.energy_tolerance > 0.0, "> 0"),
            ("frames", self.frames >= 2, ">= 2"),
            ("skin", self.skin > 0.0, "> 0"),
            ("friction", self.friction >= 0.0, ">= 0"),
            ("poisson_ratio", -1.0 < self.poisson_ratio < 0.5, "in (-1, 0.5)"),
        ]
        if self.drive_fraction is not None:
            checks.append(("drive_fraction", 0.0 < self.drive_fraction < self.stop_fraction,
                           f"in (0, stop_fraction = {self.stop_fraction:g}), or None"))
            checks.append(("pulse_floor", 0.0 < self.pulse_floor < 1.0, "in (0, 1)"))
        if self.friction > 0.0:  # see md.forces.FRICTIONAL_LAW
            checks.append(("damping", self.damping == 0.0, "0 for frictional grains (friction > 0)"))
        if self.dt is not None:
            checks.append(("dt", self.dt > 0.0, "> 0 (or None for the automatic rule)"))
        for name, ok, allowed in checks:
            if not ok:
                raise ValueError(f"{name}={getattr(self, name)!r} is not allowed; it must be {allowed}")


def expected_front(delta0, u_p, alpha=2.5, form=PAPER, dimension=2):
    """1D-chain estimates (speed, overlap behind) of the front a piston at u_p drives into a
    packing of mean overlap delta0 (Eqs. 2 and 5 with the sound speed of a chain of mean disks,
    or spheres in dimension 3)."""
    # Zero precompression (the lattice of Fig. 2b) is the sonic vacuum: the strong limit, which
    # a vanishing but positive delta0 reproduces.
    delta0 = max(delta0, 1e-9)
    c = chain_sound_speed(delta0, mean_pair_prefactor(form), mean_grain_mass(dimension), alpha)
    x = compression_ratio(u_p / crossover_speed(c, delta0), alpha)
    return c * float(front_speed_ratio(x, alpha)), x * delta0


def expected_max_overlap(delta0, u_p, initial_max, alpha=2.5, form=PAPER, dimension=2):
    """Largest overlap to size the time step for: three times the chain's delta_S (contact
    forces are broadly distributed), and never less than the packing's own largest overlap."""
    return max(3.0 * expected_front(delta0, u_p, alpha, form, dimension)[1], initial_max)


def time_step(radii, overlap, dt_factor, alpha=2.5, form=PAPER, dimension=2):
    """dt = f sqrt(m_min / k_max) for grains (disks, or spheres in dimension 3) of these radii:
    k_max is the wall stiffness of the largest grain at `overlap`, the stiffest contact there
    is (a wall's eps = 4/3 R_i exceeds any pair's)."""
    k_max = contact_stiffness(wall_prefactor(np.max(radii), form), overlap, alpha)
    return dt_factor * math.sqrt(grain_masses(np.min(radii), dimension) / k_max)

"""Per-grain and per-contact quantities of a disk (2D) or sphere (3D) system between two walls,
for measurement (not the hot path): energies, virials, contact counts and overlaps, and the
touching pairs.

The box and the contacts are those of `forces` (same walls, same piston face, same pair
table from `neighbors.VerletList`, `depth` None in 2D); units: lengths in diameters, E* = 1.
"""

import math

import numba as nb
import numpy as np

from .contact import contact_energy, contact_force, pair_prefactor, wall_prefactor
from .forces import piston_contact
from .neighbors import separation, squared_distance

#: Cartesian components of positions and velocities, per dimension
COMPONENTS = {2: ("x", "y"), 3: ("x", "y", "z")}
#: the virial's components: (xx, yy, xy) in 2D, zz added in 3D
VIRIAL_COMPONENTS = {2: ("xx", "yy", "xy"), 3: ("xx", "yy", "xy", "zz")}


def virial_trace(virial):
    """xx + yy (+ zz in 3D) of virials or stresses (..., 3) or (..., 4) laid out as
    VIRIAL_COMPONENTS."""
    trace = virial[..., 0] + virial[..., 1]
    if virial.shape[-1] == 4:
        trace = trace + virial[..., 3]
    return trace


@nb.njit(cache=True)
def contact_observables(
    positions, radii, pairs, count, width, depth, alpha, form,
    piston_x, amplitude, wavenumber, wall_x, tangential,
):
    """Per-grain contact quantities.  tangential: None (frictionless grains), or the pairs'
    tangential history (`friction.Friction.history`, (d + 1, capacity)), whose springs' force
    F_t = -k_t xi on i adds to the virial (symmetrised: (r_a F_b + r_b F_a) / 2 in xy) and
    whose energy k_t |xi|^2 / 2 adds to the energy, half to each grain.

    Returns
      energy (N,)      potential energy: half of each pair's V plus the whole wall V
      virial (N, 3) or (N, 4) in 3D: `VIRIAL_COMPONENTS` (xx, yy, xy, and zz in 3D) of
                       sum_j (1/2) r_ij (x) f_ij plus (x_i - x_contact) (x) f_wall
                       (units energy; divided by an area it is the contact stress, positive in
                       compression)
      contacts (N,)    number of grain-grain contacts
      wall_contacts (N,) number of wall contacts
      overlap_sum (N,) sum of the grain-grain overlaps delta_ij of the grain's contacts
    """
    n = positions.shape[0]
    energy = np.zeros(n)
    virial = np.zeros((n, 3 if depth is None else 4))
    contacts = np.zeros(n, dtype=np.int64)
    wall_contacts = np.zeros(n, dtype=np.int64)
    overlap_sum = np.zeros(n)
    for p in range(count):
        i = pairs[0, p]
        j = pairs[1, p]
        dx, dy, dz = separation(positions, i, positions, j, width, depth)
        dist = math.sqrt(squared_distance(dx, dy, dz, depth))
        delta = radii[i] + radii[j] - dist
        if delta > 0.0:
            eps = pair_prefactor(radii[i], radii[j], form)
            f = contact_force(eps, delta, alpha) / dist
            half_energy = 0.5 * contact_energy(eps, delta, alpha)
            for side in range(2):
                a = i if side == 0 else j
                energy[a] += half_energy
                virial[a, 0] += 0.5 * dx * dx * f
                virial[a, 1] += 0.5 * dy * dy * f
                virial[a, 2] += 0.5 * dx * dy * f
                if depth is not None:
                    virial[a, 3] += 0.5 * dz * dz * f
                contacts[a] += 1
                overlap_sum[a] += delta
            if tangential is not None:
                k_t = tangential[-1, p]
                fx = -k_t * tangential[0, p]
                fy = -k_t * tangential[1, p]
                fz = -k_t * tangential[2, p] if depth is not None else 0.0
                spring = 0.25 * k_t * (tangential[0, p] ** 2 + tangential[1, p] ** 2
                                       + (tangential[2, p] ** 2 if depth is not None else 0.0))
                for side in range(2):
                    a = i if side == 0 else j
                    energy[a] += spring
                    virial[a, 0] += 0.5 * dx * fx
                    virial[a, 1] += 0.5 * dy * fy
                    virial[a, 2] += 0.25 * (dx * fy + dy * fx)
                    if depth is not None:
                        virial[a, 3] += 0.5 * dz * fz
    for i in range(n):
        xi = positions[i, 0]
        ri = radii[i]
        gap, nx, ny = xi - piston_x, 1.0, 0.0
        if xi - ri < piston_x:
            gap, nx, ny = piston_contact(xi, positions[i, 1], piston_x, amplitude, wavenumber)
        delta = ri - gap
        if delta > 0.0:
            eps = wall_prefactor(ri, form)
            f = contact_force(eps, delta, alpha)
            energy[i] += contact_energy(eps, delta, alpha)
            # arm gap n (centre minus contact point) times the force f n
            virial[i, 0] += gap * f * nx * nx
            virial[i, 1] += gap * f * ny * ny
            virial[i, 2] += gap * f * nx * ny
            wall_contacts[i] += 1
        delta = ri - (wall_x - xi)
        if delta > 0.0:
            eps = wall_prefactor(ri, form)
            f = contact_force(eps, delta, alpha)
            energy[i] += contact_energy(eps, delta, alpha)
            virial[i, 0] += (wall_x - xi) * f
            wall_contacts[i] += 1
    return energy, virial, contacts, wall_contacts, overlap_sum


def kinetic_energies(masses, velocities):
    """Kinetic energy of each grain, m v^2 / 2 (N,), from masses (N,) and velocities (N, d).
    Written out per component: NumPy's sum along the short axis of an (N, 2) array took
    20 times as long at N = 4400, for the same numbers (one addition per grain)."""
    squared = velocities[:, 0] * velocities[:, 0] + velocities[:, 1] * velocities[:, 1]
    for k in range(2, velocities.shape[1]):
        squared += velocities[:, k] * velocities[:, k]
    return 0.5 * masses * squared


@nb.njit(cache=True, inline="always")
def pair_overlap(positions, radii, pairs, p, width, depth):
    """(i, j, delta_ij) of column p of a Verlet pair table (2, capacity): the overlap
    R_i + R_j - |r_ij| (minimum image in y and z), positive when the two grains touch."""
    i = pairs[0, p]
    j = pairs[1, p]
    dx, dy, dz = separation(positions, i, positions, j, width, depth)
    return i, j, radii[i] + radii[j] - math.sqrt(squared_distance(dx, dy, dz, depth))


@nb.njit(cache=True)
def contact_pairs(positions, radii, pairs, count, width, depth, alpha, form):
    """Touching grain pairs i < j: arrays (i, j, overlap delta_ij, normal force magnitude)."""
    first = np.empty(count, dtype=np.int64)
    second = np.empty(count, dtype=np.int64)
    overlap = np.empty(count)
    force = np.empty(count)
    m = 0
    for p in range(count):
        i, j, delta = pair_overlap(positions, radii, pairs, p, width, depth)
        if delta > 0.0:
            first[m] = i
            second[m] = j
            overlap[m] = delta
            force[m] = contact_force(pair_prefactor(radii[i], radii[j], form), delta, alpha)
            m += 1
    return first[:m], second[:m], overlap[:m], force[:m]

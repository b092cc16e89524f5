"""Forces and per-particle contact observables of a disk system between two walls.

The box: a left wall (the piston) whose face sits at x_w(y) = piston_x + A (sin(q y) - 1), a flat right
wall at x = wall_x, periodic y of width W.  A grain touching the left wall has overlap
delta = R_i - (x_i - x_w(y_i)); its energy eps/alpha delta**alpha is differentiated in both x and
y, so a curved piston pushes sideways too and the force stays conservative.  A = 0 gives the
flat piston.

Viscous damping (optional, coefficient gamma) acts along the normal between touching grains,
F_i = -gamma ((v_i - v_j) . n) n; it is what makes the 1D chain's front steady.

Arrays: positions, velocities, forces (N, 2); radii (N,); neighbours from `neighbors.VerletList`.
"""

import math

import numba as nb
import numpy as np

from .contact import (
    _power,
    contact_energy,
    contact_force,
    pair_prefactor,
    wall_prefactor,
)
from .neighbors import minimum_image


@nb.njit(cache=True, inline="always")
def piston_face(y, piston_x, amplitude, wavenumber):
    """x position of the piston face at height y, and its slope dx_w/dy.

    The face is piston_x + A (sin(q y) - 1): its most advanced point sits at piston_x, so a
    curved piston starts behind a packing made against a flat wall instead of inside it.
    Written with numpy functions so that `piston_face.py_func` also takes arrays of y."""
    if amplitude == 0.0:
        return piston_x, 0.0
    return (
        piston_x + amplitude * (np.sin(wavenumber * y) - 1.0),
        amplitude * wavenumber * np.cos(wavenumber * y),
    )


def force_buffer(n, threads=None):
    """Accumulation buffers (threads - 1, N, 2) for `compute_forces`: thread 0 accumulates
    straight into the force array, every other thread into its own slice."""
    return np.zeros(((threads or nb.get_num_threads()) - 1, n, 2))


@nb.njit(cache=True, inline="always")
def _chunk(t, parts, n):
    return t * n // parts, (t + 1) * n // parts


@nb.njit(cache=True, parallel=True, fastmath=True)
def compute_forces(
    positions, velocities, radii, neighbors, counts, width, alpha, form,
    piston_x, amplitude, wavenumber, wall_x, damping, forces, buffer,
):
    """Total force on every grain, written into `forces` (N, 2).

    Each pair of the half Verlet list is evaluated once, by the thread that owns row i, and
    accumulated into `forces` (thread 0) or that thread's slice of `buffer` (threads - 1, N, 2);
    a second parallel pass sums the slices and adds the wall forces.

    velocities=None compiles the undamped kernel: the dashpot code is then pruned away, which
    keeps the hot loop lean (passing damping=0 with an array works too, but runs slower).

    Returns (piston_force, wall_force, dissipation): the x force the piston exerts on the grains
    (>= 0), the x force the grains exert on the right wall (>= 0), and the power dissipated by
    the dashpots (>= 0).
    """
    n = positions.shape[0]
    parts = buffer.shape[0] + 1
    partial = np.zeros((parts, 3))
    for t in nb.prange(parts):
        acc = forces if t == 0 else buffer[t - 1]
        acc[:, :] = 0.0
        lo, hi = _chunk(t, parts, n)
        dissipation = 0.0
        for i in range(lo, hi):
            xi = positions[i, 0]
            yi = positions[i, 1]
            ri = radii[i]
            fx = 0.0
            fy = 0.0
            for k in range(counts[i]):
                j = neighbors[i, k]
                dx = xi - positions[j, 0]
                dy = minimum_image(yi - positions[j, 1], width)
                reach = ri + radii[j]
                # one division per pair: 1/r, from which r and the unit vector follow
                inv_dist = 1.0 / math.sqrt(dx * dx + dy * dy)
                dist = (dx * dx + dy * dy) * inv_dist
                # Branch-free for grains out of contact (delta <= 0 gives f = 0): the contact
                # test is a coin toss for Verlet neighbours and mispredicts cost more than sqrt.
                delta = max(reach - dist, 0.0)
                f = pair_prefactor(ri, radii[j], form) * _power(delta, alpha - 1.0)
                if velocities is not None:
                    if delta > 0.0 and damping > 0.0:
                        vn = (
                            (velocities[i, 0] - velocities[j, 0]) * dx
                            + (velocities[i, 1] - velocities[j, 1]) * dy
                        ) * inv_dist
                        f -= damping * vn
                        dissipation += damping * vn * vn
                f *= inv_dist
                fx += f * dx
                fy += f * dy
                acc[j, 0] -= f * dx
                acc[j, 1] -= f * dy
            acc[i, 0] += fx
            acc[i, 1] += fy
        partial[t, 2] = dissipation
    for t in nb.prange(parts):
        lo, hi = _chunk(t, parts, n)
        pushed = 0.0
        resisted = 0.0
        for i in range(lo, hi):
            fx = forces[i, 0]
            fy = forces[i, 1]
            for s in range(parts - 1):
                fx += buffer[s, i, 0]
                fy += buffer[s, i, 1]
            ri = radii[i]
            face, slope = piston_face(positions[i, 1], piston_x, amplitude, wavenumber)
            delta = ri - (positions[i, 0] - face)
            if delta > 0.0:
                f = contact_force(wall_prefactor(ri, form), delta, alpha)
                fx += f
                fy -= f * slope
                pushed += f
            delta = ri - (wall_x - positions[i, 0])
            if delta > 0.0:
                f = contact_force(wall_prefactor(ri, form), delta, alpha)
                fx -= f
                resisted += f
            forces[i, 0] = fx
            forces[i, 1] = fy
        partial[t, 0] = pushed
        partial[t, 1] = resisted
    return partial[:, 0].sum(), partial[:, 1].sum(), partial[:, 2].sum()


@nb.njit(cache=True)
def contact_observables(
    positions, radii, neighbors, counts, width, alpha, form,
    piston_x, amplitude, wavenumber, wall_x,
):
    """Per-grain contact quantities.

    Returns
      energy (N,)      potential energy: half of each pair's V plus the whole wall V
      virial (N, 3)    xx, yy, xy of sum_j (1/2) r_ij (x) f_ij plus (x_i - x_contact) (x) f_wall
                       (units energy; divided by an area it is the contact stress, positive in
                       compression)
      contacts (N,)    number of grain-grain contacts
      wall_contacts (N,) number of wall contacts
      overlap_sum (N,) sum of the grain-grain overlaps delta_ij of the grain's contacts
    """
    n = positions.shape[0]
    energy = np.zeros(n)
    virial = np.zeros((n, 3))
    contacts = np.zeros(n, dtype=np.int64)
    wall_contacts = np.zeros(n, dtype=np.int64)
    overlap_sum = np.zeros(n)
    for i in range(n):
        xi = positions[i, 0]
        yi = positions[i, 1]
        ri = radii[i]
        for k in range(counts[i]):
            j = neighbors[i, k]
            dx = xi - positions[j, 0]
            dy = minimum_image(yi - positions[j, 1], width)
            dist = math.sqrt(dx * dx + dy * dy)
            delta = ri + radii[j] - dist
            if delta > 0.0:
                eps = pair_prefactor(ri, radii[j], form)
                f = contact_force(eps, delta, alpha) / dist
                half_energy = 0.5 * contact_energy(eps, delta, alpha)
                for side in range(2):
                    a = i if side == 0 else j
                    energy[a] += half_energy
                    virial[a, 0] += 0.5 * dx * dx * f
                    virial[a, 1] += 0.5 * dy * dy * f
                    virial[a, 2] += 0.5 * dx * dy * f
                    contacts[a] += 1
                    overlap_sum[a] += delta
        face, slope = piston_face(yi, piston_x, amplitude, wavenumber)
        delta = ri - (xi - face)
        if delta > 0.0:
            eps = wall_prefactor(ri, form)
            f = contact_force(eps, delta, alpha)
            arm = xi - face
            energy[i] += contact_energy(eps, delta, alpha)
            virial[i, 0] += arm * f
            virial[i, 2] -= arm * f * slope
            wall_contacts[i] += 1
        delta = ri - (wall_x - xi)
        if delta > 0.0:
            eps = wall_prefactor(ri, form)
            f = contact_force(eps, delta, alpha)
            energy[i] += contact_energy(eps, delta, alpha)
            virial[i, 0] += (wall_x - xi) * f
            wall_contacts[i] += 1
    return energy, virial, contacts, wall_contacts, overlap_sum


@nb.njit(cache=True)
def contact_pairs(positions, radii, neighbors, counts, width, alpha, form):
    """Touching grain pairs i < j: arrays (i, j, overlap delta_ij, normal force magnitude)."""
    n = positions.shape[0]
    total = 0
    for i in range(n):
        total += counts[i]
    first = np.empty(total, dtype=np.int64)
    second = np.empty(total, dtype=np.int64)
    overlap = np.empty(total)
    force = np.empty(total)
    m = 0
    for i in range(n):
        for k in range(counts[i]):
            j = neighbors[i, k]
            dx = positions[i, 0] - positions[j, 0]
            dy = minimum_image(positions[i, 1] - positions[j, 1], width)
            delta = radii[i] + radii[j] - math.sqrt(dx * dx + dy * dy)
            if delta > 0.0:
                first[m] = i
                second[m] = j
                overlap[m] = delta
                force[m] = contact_force(pair_prefactor(radii[i], radii[j], form), delta, alpha)
                m += 1
    return first[:m], second[:m], overlap[:m], force[:m]

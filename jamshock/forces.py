"""Forces and per-particle contact observables of a disk system between two walls.

The box: a left wall (the piston) whose face sits at x_w(y) = piston_x + A (sin(q y) - 1), a flat right
wall at x = wall_x, periodic y of width W.  A grain touching the left wall has overlap
delta = R_i - (x_i - x_w(y_i)); its energy eps/alpha delta**alpha is differentiated in both x and
y, so a curved piston pushes sideways too and the force stays conservative.  A = 0 gives the
flat piston.

Viscous damping (optional, coefficient gamma) acts along the normal between touching grains,
F_i = -gamma ((v_i - v_j) . n) n; it is what makes the 1D chain's front steady.

Arrays: positions, velocities, forces (N, 2); radii (N,); pairs (2, capacity) and their count
from `neighbors.VerletList`.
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


@nb.njit(cache=True, inline="always")
def _chunk(t, parts, n):
    return t * n // parts, (t + 1) * n // parts


@nb.njit(inline="always")
def _pair_forces(positions, velocities, radii, pairs, count, width, alpha, form, damping,
                 pair_force, hertz):
    """Force on i of every listed pair (i, j) into pair_force (2, count); returns the dashpot
    power.  One iteration per pair with no writes shared between pairs, so that the parallel
    loop is also a SIMD loop; `hertz` (a constant where this is inlined) makes the exponent a
    constant 3/2, so that no pow is left in the loop for alpha = 5/2."""
    dissipation = 0.0
    for p in nb.prange(count):
        i = pairs[0, p]
        j = pairs[1, p]
        dx = positions[i, 0] - positions[j, 0]
        dy = minimum_image(positions[i, 1] - positions[j, 1], width)
        # one division per pair: 1/r, from which r and the unit vector follow
        inv_dist = 1.0 / math.sqrt(dx * dx + dy * dy)
        # Branch-free for grains out of contact (delta <= 0 gives f = 0): the contact test is a
        # coin toss for Verlet neighbours, and a branch would stop the loop being vectorised.
        delta = max(radii[i] + radii[j] - (dx * dx + dy * dy) * inv_dist, 0.0)
        f = pair_prefactor(radii[i], radii[j], form) * _power(delta, 1.5 if hertz else alpha - 1.0)
        if velocities is not None:
            if delta > 0.0:
                vn = (
                    (velocities[i, 0] - velocities[j, 0]) * dx
                    + (velocities[i, 1] - velocities[j, 1]) * dy
                ) * inv_dist
                f -= damping * vn
                dissipation += damping * vn * vn
        f *= inv_dist
        pair_force[0, p] = f * dx
        pair_force[1, p] = f * dy
    return dissipation


@nb.njit(cache=True, inline="always")
def _scatter(pairs, lo, hi, pair_force, acc):
    """Add pairs lo..hi to acc (N, 2): +f on i, -f on j (Newton's third law).  Only the grains
    from the first i to the last j are zeroed and written; returns that range."""
    first = pairs[0, lo]
    last = first
    for p in range(lo, hi):
        last = max(last, pairs[1, p])
    acc[first : last + 1, :] = 0.0
    for p in range(lo, hi):
        i = pairs[0, p]
        j = pairs[1, p]
        acc[i, 0] += pair_force[0, p]
        acc[i, 1] += pair_force[1, p]
        acc[j, 0] -= pair_force[0, p]
        acc[j, 1] -= pair_force[1, p]
    return first, last + 1


@nb.njit(cache=True, parallel=True, fastmath=True)
def pair_forces(positions, velocities, radii, pairs, count, width, alpha, form, damping, threads):
    """Grain-grain force on every grain: returns (pair_total (N, 2), dissipation), the sum of
    the listed pairs' forces on each grain and the power dissipated by the dashpots.

    Parallel passes: the force of each of the `count` listed pairs (vectorised); each of
    `threads` parts adds the forces of its share of the pairs to both grains in its own buffer;
    with more than one part, a pass over the grains sums the buffers.  Parts follow the pair
    order, which follows the grain order, so each touches one band of grains and a thread
    mostly reads back what it wrote itself.  `threads` is numba.get_num_threads() of the caller
    (asking for it in here would keep Numba from caching the kernel).

    velocities=None compiles the undamped kernel: the dashpot code is then pruned away, which
    keeps the hot loop lean (passing damping=0 with an array works too, but runs slower).
    """
    n = positions.shape[0]
    pair_force = np.empty((2, count))
    if alpha == 2.5:
        dissipation = _pair_forces(positions, velocities, radii, pairs, count, width, alpha,
                                   form, damping, pair_force, True)
    else:
        dissipation = _pair_forces(positions, velocities, radii, pairs, count, width, alpha,
                                   form, damping, pair_force, False)
    partial = np.empty((threads, n, 2))
    touched = np.zeros((threads, 2), dtype=np.int64)  # part t wrote grains [touched[t, 0], touched[t, 1])
    for t in nb.prange(threads):
        lo, hi = _chunk(t, threads, count)
        if lo < hi:
            touched[t, 0], touched[t, 1] = _scatter(pairs, lo, hi, pair_force, partial[t])
    total = partial[0]
    if threads == 1:
        total[: touched[0, 0]] = 0.0
        total[touched[0, 1] :] = 0.0
        return total, dissipation
    for i in nb.prange(n):
        fx = 0.0
        fy = 0.0
        for t in range(threads):
            if touched[t, 0] <= i < touched[t, 1]:
                fx += partial[t, i, 0]
                fy += partial[t, i, 1]
        total[i, 0] = fx
        total[i, 1] = fy
    return total, dissipation


@nb.njit(cache=True, inline="always")
def grain_force(i, pair_total, positions, radii, alpha, form, piston_x, amplitude, wavenumber,
                wall_x):
    """Total force (fx, fy) on grain i: the pairs' (`pair_forces`) plus the walls'.  Also
    returns the x force of the piston on it and its x force on the right wall (both >= 0)."""
    fx = pair_total[i, 0]
    fy = pair_total[i, 1]
    ri = radii[i]
    pushed = 0.0
    resisted = 0.0
    face, slope = piston_face(positions[i, 1], piston_x, amplitude, wavenumber)
    delta = ri - (positions[i, 0] - face)
    if delta > 0.0:
        pushed = contact_force(wall_prefactor(ri, form), delta, alpha)
        fx += pushed
        fy -= pushed * slope
    delta = ri - (wall_x - positions[i, 0])
    if delta > 0.0:
        resisted = contact_force(wall_prefactor(ri, form), delta, alpha)
        fx -= resisted
    return fx, fy, pushed, resisted


@nb.njit(cache=True, parallel=True, fastmath=True)
def compute_forces(
    positions, velocities, radii, pairs, count, width, alpha, form,
    piston_x, amplitude, wavenumber, wall_x, damping, forces, threads,
):
    """Total force on every grain, written into `forces` (N, 2): `pair_forces` (see there for
    velocities and threads), then `grain_force` for each grain.

    Returns (piston_force, wall_force, dissipation): the x force the piston exerts on the grains
    (>= 0), the x force the grains exert on the right wall (>= 0), and the power dissipated by
    the dashpots (>= 0).
    """
    pair_total, dissipation = pair_forces(
        positions, velocities, radii, pairs, count, width, alpha, form, damping, threads
    )
    pushed = 0.0
    resisted = 0.0
    for i in nb.prange(positions.shape[0]):
        fx, fy, on_piston, on_wall = grain_force(
            i, pair_total, positions, radii, alpha, form, piston_x, amplitude, wavenumber, wall_x
        )
        forces[i, 0] = fx
        forces[i, 1] = fy
        pushed += on_piston
        resisted += on_wall
    return pushed, resisted, dissipation


@nb.njit(cache=True)
def contact_observables(
    positions, radii, pairs, count, width, alpha, form,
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
    for p in range(count):
        i = pairs[0, p]
        j = pairs[1, p]
        dx = positions[i, 0] - positions[j, 0]
        dy = minimum_image(positions[i, 1] - positions[j, 1], width)
        dist = math.sqrt(dx * dx + dy * dy)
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
                contacts[a] += 1
                overlap_sum[a] += delta
    for i in range(n):
        xi = positions[i, 0]
        ri = radii[i]
        face, slope = piston_face(positions[i, 1], piston_x, amplitude, wavenumber)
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
def contact_pairs(positions, radii, pairs, count, width, alpha, form):
    """Touching grain pairs i < j: arrays (i, j, overlap delta_ij, normal force magnitude)."""
    first = np.empty(count, dtype=np.int64)
    second = np.empty(count, dtype=np.int64)
    overlap = np.empty(count)
    force = np.empty(count)
    m = 0
    for p in range(count):
        i = pairs[0, p]
        j = pairs[1, p]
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

"""Forces on the grains of a disk (2D) or sphere (3D) system between two walls: the hot path of
FIRE and of the piston runs (what is measured of the contacts is in `observables`).

The box: a left wall (the piston) whose face sits at x_w(y) = piston_x + A (sin(q y) - 1), a flat right
wall at x = wall_x, periodic y of width W and, in 3D, periodic z of depth D (`depth`: None in 2D,
see `neighbors`; the curved face is 2D only).  A grain touching the left wall has overlap
delta = R_i - d_i, d_i its centre's distance to the face along the face's normal
(`piston_contact`); the force eps delta**(alpha - 1) acts along that normal, so a curved piston
pushes sideways too and the force stays conservative.  A = 0 gives the flat piston.

Viscous damping (optional, coefficient gamma) acts along the normal between touching grains,
F_i = -gamma ((v_i - v_j) . n) n; it is what makes the 1D chain's front steady.

Arrays: positions, velocities, forces (N, d); radii (N,); pairs (2, capacity) and their count
from `neighbors.VerletList`.
"""

import math

import numba as nb
import numpy as np

from .contact import _power, contact_force, pair_prefactor, wall_prefactor
from .friction import SLIDING, STIFFNESS_WORK, kick_spins, tangential_force
from .neighbors import separation, squared_distance

FRICTIONAL_LAW = ("frictional grains need Hertz contacts (alpha = 5/2) and no dashpot (damping "
                  "= 0): Mindlin's tangential stiffness is a Hertz contact's")


@nb.njit(cache=True, inline="always")
def piston_contact(x, y, piston_x, amplitude, wavenumber):
    """Signed distance from a grain centre (x, y) to the piston face along the face's normal,
    and that unit normal (n_x, n_y), pointing from the face into the packing.

    The face is X(s) = piston_x + A (sin(q s) - 1): its most advanced point sits at piston_x,
    so a curved piston starts behind a packing made against a flat wall instead of inside it.
    A Hertz contact acts along the normal at the face's point nearest the centre, found by
    Newton's method on d/ds |(x, y) - (X(s), s)|^2 = 0 from s = y (quadratic convergence: the
    faces' radii of curvature 1 / (A q^2) exceed a grain's radius).  Valid for centres closer
    to the face than its radius of curvature: callers ask only for grains that can touch it,
    x - R < piston_x.  Measuring the overlap along x instead would be off by
    sqrt(1 + (X')^2).
    Scalars in, scalars out."""
    if amplitude == 0.0:
        return x - piston_x, 1.0, 0.0
    s = y
    for _ in range(6):
        offset = x - (piston_x + amplitude * (np.sin(wavenumber * s) - 1.0))
        slope = amplitude * wavenumber * np.cos(wavenumber * s)
        curvature = -amplitude * wavenumber * wavenumber * np.sin(wavenumber * s)
        s = s - (s - y - offset * slope) / (1.0 + slope * slope - offset * curvature)
    offset = x - (piston_x + amplitude * (np.sin(wavenumber * s) - 1.0))
    # The distance to any point of the face bounds the nearest one from above, so a Newton
    # iterate that went astray (a centre beyond the face's centre of curvature, which no
    # touching grain is) can only understate an overlap, never invent one; the point level
    # with the centre, (x_w(y), y), is such a bound too.
    level = x - (piston_x + amplitude * (np.sin(wavenumber * y) - 1.0))
    if offset * offset + (y - s) * (y - s) > level * level:
        s = y
        offset = level
    gap = math.copysign(math.sqrt(offset * offset + (y - s) * (y - s)), offset)
    return gap, offset / gap, (y - s) / gap


@nb.njit(inline="always")
def _pair_forces(positions, velocities, radii, pairs, count, width, depth, alpha, form, damping,
                 pair_force, hertz, history, spins, moving, mu, ratio, shift, dt):
    """Force on i of every listed pair (i, j) into pair_force (d, count); returns the dashpot
    power, and the step's sliding loss and stiffness work.  One iteration per pair with no
    writes shared between pairs, so that the parallel loop is also a SIMD loop; `hertz` (a
    constant where this is inlined) makes the exponent a constant 3/2, so that no pow is left
    in the loop for alpha = 5/2.  velocities: the dashpot's (None: undamped, and its code is
    pruned).

    history, spins, moving, mu, ratio, shift: a `friction.Friction`'s history, spins,
    velocities (N, d), coefficient, stiffness ratio and lever shift, as arguments (see
    `friction.tangential_force`); history None: frictionless grains, and this code is pruned.
    Each pair's tangential force is then added, its history advanced by dt, and the torques on
    i and on j written to pair_force's rows d..d+s-1 and d+s..d+2s-1."""
    dissipation = 0.0
    sliding = 0.0
    stiffness_work = 0.0
    for p in nb.prange(count):
        i = pairs[0, p]
        j = pairs[1, p]
        dx, dy, dz = separation(positions, i, positions, j, width, depth)
        r2 = squared_distance(dx, dy, dz, depth)
        # one division per pair: 1/r, from which r and the unit vector follow
        inv_dist = 1.0 / math.sqrt(r2)
        # Branch-free for grains out of contact (delta <= 0 gives f = 0): the contact test is a
        # coin toss for Verlet neighbours, and a branch would stop the loop being vectorised.
        delta = max(radii[i] + radii[j] - r2 * inv_dist, 0.0)
        eps = pair_prefactor(radii[i], radii[j], form)
        f = eps * _power(delta, 1.5 if hertz else alpha - 1.0)
        if history is not None:
            fx, fy, fz, tx, ty, tz, li, lj, slid, work = tangential_force(
                history, spins, mu, ratio, shift, p, i, j, dx * inv_dist, dy * inv_dist,
                dz * inv_dist, delta, eps, alpha, hertz, f, moving, radii, dt, depth,
            )
            sliding += slid
            stiffness_work += work
        if velocities is not None:
            if delta > 0.0:
                vn = (
                    (velocities[i, 0] - velocities[j, 0]) * dx
                    + (velocities[i, 1] - velocities[j, 1]) * dy
                )
                if depth is not None:
                    vn += (velocities[i, 2] - velocities[j, 2]) * dz
                vn *= inv_dist
                f -= damping * vn
                dissipation += damping * vn * vn
        f *= inv_dist
        pair_force[0, p] = f * dx
        pair_force[1, p] = f * dy
        if depth is not None:
            pair_force[2, p] = f * dz
        if history is not None:
            pair_force[0, p] += fx
            pair_force[1, p] += fy
            if depth is None:
                pair_force[2, p] = -li * tz
                pair_force[3, p] = -lj * tz
            else:
                pair_force[2, p] += fz
                pair_force[3, p] = -li * tx
                pair_force[4, p] = -li * ty
                pair_force[5, p] = -li * tz
                pair_force[6, p] = -lj * tx
                pair_force[7, p] = -lj * ty
                pair_force[8, p] = -lj * tz
    return dissipation, sliding, stiffness_work


@nb.njit(inline="always")
def _forces_of_pairs(positions, velocities, radii, pairs, count, width, depth, alpha, form,
                     damping, pair_force):
    """`_pair_forces` of frictionless grains, with `hertz` set from alpha, as a constant in
    each inlined copy; returns the dashpot power."""
    if alpha == 2.5:
        dissipation, _, _ = _pair_forces(positions, velocities, radii, pairs, count, width, depth,
                                         alpha, form, damping, pair_force, True, None, None, None,
                                         0.0, 0.0, 0.0, 0.0)
    else:
        dissipation, _, _ = _pair_forces(positions, velocities, radii, pairs, count, width, depth,
                                         alpha, form, damping, pair_force, False, None, None,
                                         None, 0.0, 0.0, 0.0, 0.0)
    return dissipation


@nb.njit(cache=True)
def _bands(pairs, count, n, parts):
    """Split the pairs (sorted by i) into `parts` shares of about equal size that start at the
    first pair of a row.  Returns (pair_start, band) (parts + 1,): share t holds the pairs
    pair_start[t] <= p < pair_start[t + 1], whose first grains i lie in the band of grains
    band[t] <= i < band[t + 1]."""
    pair_start = np.empty(parts + 1, dtype=np.int64)
    band = np.empty(parts + 1, dtype=np.int64)
    pair_start[0] = 0
    band[0] = 0
    for t in range(1, parts):
        p = max(t * count // parts, pair_start[t - 1])
        while p > pair_start[t - 1] and pairs[0, p - 1] == pairs[0, p]:
            p -= 1
        pair_start[t] = p
        band[t] = pairs[0, p] if p < count else n
    pair_start[parts] = count
    band[parts] = n
    return pair_start, band


@nb.njit(cache=True, inline="always")
def _scatter(pairs, lo, hi, pair_force, first, end, total, spill, depth, spinning):
    """Add the pairs lo..hi, whose first grains lie in [first, end), to the grains: +f on i and
    -f on j (Newton's third law), and, if `spinning` (None: frictionless), each grain's own
    torque (pair_force's rows after the forces).  Grains of the band [first, end) are zeroed
    and summed in `total`, grains j >= end in `spill`; returns one past the last grain written
    in `spill`."""
    last = end
    for p in range(lo, hi):
        last = max(last, pairs[1, p] + 1)
    total[first:end, :] = 0.0
    spill[end:last, :] = 0.0
    for p in range(lo, hi):
        i = pairs[0, p]
        j = pairs[1, p]
        total[i, 0] += pair_force[0, p]
        total[i, 1] += pair_force[1, p]
        if depth is not None:
            total[i, 2] += pair_force[2, p]
        if j < end:
            total[j, 0] -= pair_force[0, p]
            total[j, 1] -= pair_force[1, p]
            if depth is not None:
                total[j, 2] -= pair_force[2, p]
        else:
            spill[j, 0] -= pair_force[0, p]
            spill[j, 1] -= pair_force[1, p]
            if depth is not None:
                spill[j, 2] -= pair_force[2, p]
        if spinning is not None:
            d = 2 if depth is None else 3
            s = 1 if depth is None else 3  # constants, so that the loop is unrolled
            for k in range(s):
                total[i, d + k] += pair_force[d + k, p]
                if j < end:
                    total[j, d + k] += pair_force[d + s + k, p]
                else:
                    spill[j, d + k] += pair_force[d + s + k, p]
    return last


@nb.njit(cache=True)
def force_buffers(n, dimension, capacity, threads, spins=0):
    """Work arrays of `pair_forces` for n grains in `dimension` (2 or 3), a pair table of
    `capacity` columns and `threads` shares (numba.get_num_threads() of the caller: asking for
    it inside a jitted kernel would keep Numba from caching it): (pair_force (d + 2s, capacity),
    pair_total (n, d + s), spill (threads, n, d + s)), s = `spins`, the spin components of a
    frictional system (0 without friction).  Loops allocate them once, not at every step:
    arrays this large come fresh from the kernel each time, and at N = 100 000 their page faults took all of the
    second thread's gain (47 ns per particle-step on 2 threads as on 1; 27 ns with the buffers
    kept)."""
    return (np.empty((dimension + 2 * spins, capacity)), np.empty((n, dimension + spins)),
            np.empty((threads, n, dimension + spins)))


@nb.njit(cache=True, parallel=True, fastmath=True)
def pair_forces(positions, velocities, radii, pairs, count, width, depth, alpha, form, damping,
                buffers, friction, dt):
    """Grain-grain force on every grain: returns (pair_total (N, d), dissipation), the sum of
    the listed pairs' forces on each grain and the power dissipated by the dashpots;
    pair_total is a view of `buffers` (`force_buffers`), valid until the next call.

    friction: None, or a `friction.Friction` whose tangential forces are added (its history
    advanced by one step dt, velocities needed); pair_total's columns d.. are then each grain's
    torque, and the ledger gains the step's sliding loss and stiffness work.

    Two parallel passes: the force of each of the `count` listed pairs (vectorised); then each
    of the buffers' shares of the pairs adds its forces to both grains of each pair.  A share
    owns the band of grains that are first grains of its pairs and writes them straight into
    pair_total; the few second grains beyond its band go to a spill buffer, added up after.

    Frictional grains need alpha = 5/2 and damping = 0 (`FRICTIONAL_LAW`).

    velocities=None compiles the undamped kernel: the dashpot code is then pruned away, which
    keeps the hot loop lean (passing damping=0 with an array works too, but runs slower).
    """
    n = positions.shape[0]
    pair_force, pair_total, spill = buffers
    threads = spill.shape[0]  # share t spills into spill[t, j], band[t + 1] <= j < spilled[t]
    if friction is None:
        dissipation = _forces_of_pairs(positions, velocities, radii, pairs, count, width, depth,
                                       alpha, form, damping, pair_force)
    else:
        # Mindlin's spring is a Hertz contact's (k_t = r dF_n/d delta), and undamped: so one
        # copy of the frictional loop is compiled, not one per exponent and dashpot (each copy
        # took a minute or more to compile)
        if alpha != 2.5 or damping > 0.0:
            raise ValueError(FRICTIONAL_LAW)
        history, spins = friction.history, friction.spins
        mu, ratio, shift = friction.coefficient, friction.stiffness_ratio, friction.lever_shift
        dissipation, sliding, stiffness_work = _pair_forces(
            positions, None, radii, pairs, count, width, depth, alpha, form, 0.0, pair_force,
            True, history, spins, velocities, mu, ratio, shift, dt,
        )
        friction.ledger[SLIDING] += sliding
        friction.ledger[STIFFNESS_WORK] += stiffness_work
    pair_start, band = _bands(pairs, count, n, threads)
    spilled = np.empty(threads, dtype=np.int64)
    for t in nb.prange(threads):
        spilled[t] = _scatter(pairs, pair_start[t], pair_start[t + 1], pair_force, band[t],
                              band[t + 1], pair_total, spill[t], depth, friction)
    for t in range(threads - 1):
        for j in range(band[t + 1], spilled[t]):
            pair_total[j, 0] += spill[t, j, 0]
            pair_total[j, 1] += spill[t, j, 1]
            if depth is not None:
                pair_total[j, 2] += spill[t, j, 2]
            if friction is not None:
                for k in range(positions.shape[1], pair_total.shape[1]):
                    pair_total[j, k] += spill[t, j, k]
    return pair_total, dissipation


@nb.njit(cache=True)
def wall_forces(i, positions, radii, alpha, form, piston_x, amplitude, wavenumber, wall_x):
    """Force (fx, fy) of both walls on grain i, the x force of the piston on it and its x
    force on the right wall (both >= 0)."""
    ri = radii[i]
    pushed = 0.0
    resisted = 0.0
    gap, nx, ny = piston_contact(positions[i, 0], positions[i, 1], piston_x, amplitude, wavenumber)
    delta = ri - gap
    push_y = 0.0
    if delta > 0.0:
        force = contact_force(wall_prefactor(ri, form), delta, alpha)
        pushed = force * nx
        push_y = force * ny
    delta = ri - (wall_x - positions[i, 0])
    if delta > 0.0:
        resisted = contact_force(wall_prefactor(ri, form), delta, alpha)
    return pushed - resisted, push_y, pushed, resisted


@nb.njit(cache=True, inline="always")
def grain_force(i, pair_total, positions, radii, alpha, form, piston_x, amplitude, wavenumber,
                wall_x, forces, depth):
    """Total force (fx, fy) on grain i, the pairs' (`pair_forces`) plus the walls', written to
    forces[i] and returned with the x force of the piston on it and its x force on the right
    wall (both >= 0).  In 3D forces[i, 2] is the pairs' z force (the walls push along x and y
    only) and is not returned."""
    fx = pair_total[i, 0]
    fy = pair_total[i, 1]
    pushed = 0.0
    resisted = 0.0
    # The piston face never passes piston_x, so only grains this close can touch a wall: the
    # test keeps the full wall code (a call, and pow for alpha != 5/2) out of the common path.
    if positions[i, 0] - radii[i] < piston_x or positions[i, 0] + radii[i] > wall_x:
        wall_x_force, wall_y_force, pushed, resisted = wall_forces(
            i, positions, radii, alpha, form, piston_x, amplitude, wavenumber, wall_x
        )
        fx += wall_x_force
        fy += wall_y_force
    forces[i, 0] = fx
    forces[i, 1] = fy
    if depth is not None:
        forces[i, 2] = pair_total[i, 2]
    return fx, fy, pushed, resisted


@nb.njit(cache=True, parallel=True, fastmath=True)
def compute_forces(
    positions, velocities, radii, pairs, count, width, depth, alpha, form,
    piston_x, amplitude, wavenumber, wall_x, damping, forces, buffers, friction, dt,
):
    """Total force on every grain, written into `forces` (N, d): `pair_forces` (see there for
    velocities, depth, buffers, friction and dt), then the walls' by `grain_force`; with
    friction the torques go to friction.torques (the walls are frictionless).

    Returns (piston_force, wall_force, dissipation): the x force the piston exerts on the grains
    (>= 0), the x force the grains exert on the right wall (>= 0), and the power dissipated by
    the dashpots (>= 0).
    """
    pair_total, dissipation = pair_forces(
        positions, velocities, radii, pairs, count, width, depth, alpha, form, damping, buffers,
        friction, dt,
    )
    pushed = 0.0
    resisted = 0.0
    for i in nb.prange(positions.shape[0]):
        _, _, on_piston, on_wall = grain_force(
            i, pair_total, positions, radii, alpha, form, piston_x, amplitude, wavenumber, wall_x,
            forces, depth,
        )
        pushed += on_piston
        resisted += on_wall
    if friction is not None:  # the torques, and no kick
        kick_spins(friction.spins, friction.torques, friction.inv_inertia, pair_total,
                   positions.shape[1], 0.0, 0)
    return pushed, resisted, dissipation

"""Tangential contact model: Mindlin's elastic spring on each contact's tangential
displacement, capped by Coulomb's law, and the grains' rotation it drives.

The model is LAMMPS's `pair granular ... tangential mindlin` (src/GRANULAR: read for this
module), which LIGGGHTS, MercuryDPM and yade share:

  xi      the tangential displacement of a contact (d components, in the tangent plane);
          each step it is turned into the current tangent plane with its length kept, then
          grows by v_t dt, v_t the relative velocity of the two surfaces at the contact point
          (taken at the half step, as velocity Verlet has it when forces are computed)
  F_t     = -k_t xi on grain i (+k_t xi on j), k_t = r k_n, k_n = dF_n/d delta of the normal
          law (`contact.contact_stiffness`: proportional to delta**(1/2) for Hertz, in either
          prefactor form); r = 2 (1 - nu) / (2 - nu) is Mindlin's ratio for a Poisson ratio nu
  Coulomb |F_t| <= mu F_n, F_n the elastic normal force; on sliding F_t is cut to mu F_n and
          xi set to the cut force's elastic part, -F_t / k_t
  torques tau_i = -l_i n x F_t and tau_j = -l_j n x F_t, with n the unit vector from j to i and
          l = R - delta / 2 the distance from a centre to the contact point
  history xi is kept across Verlet-list rebuilds by pair identity (`carry_history`) and zeroed
          when the contact opens (its spring's last energy counts as stiffness work: k_t -> 0)

The surfaces' relative velocity uses the same lever arms l as the torques, so the tangential
forces' power on the grains, F_t . v_t, is exactly the rate of work on the springs.  LAMMPS
takes the full radii there (and l in the torques), a difference of order delta / R:
`Friction.lever_shift` = 0 reproduces it (tests: to 1e-13 over a collision), 1/2 is ours.
The walls (the piston and the far wall)
are frictionless.  No tangential dashpot.

Energy.  A contact's spring holds U_t = k_t |xi|^2 / 2, and a cut dissipates D_slide.  Because
k_t follows the normal overlap, the model is not conservative even when nothing slides: a change
of k_t at fixed xi changes U_t by S = (k_t,new - k_t,old) |xi|^2 / 2 with no work done (LAMMPS's
`mindlin` has the same term).  Per step both are defined so that the springs' work is the
trapezoid rule's, as velocity Verlet's kinetic energy change is (`tangential_force`).  The
kernels add D_slide and S up in `Friction.ledger`, so the
energy budget closes: W = dK + dK_rot + dU + D_slide + D_dashpot - S.

Rotation: disks spin about z (one component, I = m R^2 / 2); spheres have three
(I = 2 m R^2 / 5).  Reduced units as everywhere (lengths in diameters, E* = 1).
"""

import math
from dataclasses import dataclass
from typing import NamedTuple

import numba as nb
import numpy as np

from .contact import _power

#: I / (m R^2): a uniform disk about its axis, a uniform sphere
INERTIA_FACTOR = {2: 0.5, 3: 0.4}
#: rows of the ledger: energy dissipated by sliding, work of the stiffness changes S
SLIDING, STIFFNESS_WORK = 0, 1


class Friction(NamedTuple):
    """The tangential model's parameters and state, as the compiled loops take them; the
    arrays change in place.  s = 1 spin component in 2D, 3 in 3D."""

    coefficient: float        # Coulomb's mu
    stiffness_ratio: float    # k_t / k_n, Mindlin's r
    spins: np.ndarray         # (N, s) angular velocities, v_g / diameter
    torques: np.ndarray       # (N, s) torques at the current time, E* diameter^2
    inv_inertia: np.ndarray   # (N,) 1 / I_i
    history: np.ndarray       # (d + 1, capacity): xi of each listed pair (rows 0..d-1) and the
                              # k_t it last had (row d), aligned with the Verlet table's pairs
    ledger: np.ndarray        # (2,) D_slide and S accumulated (SLIDING, STIFFNESS_WORK)
    lever_shift: float = 0.5  # the relative velocity's lever R - lever_shift delta (1/2: the
                              # contact point, as in the torques; 0: LAMMPS's R)


@dataclass(frozen=True)
class GrainFriction:
    """The grains' Coulomb coefficient mu and Mindlin ratio k_t / k_n (`mindlin_ratio`): what a
    packing's relaxation needs to make its `Friction`."""

    coefficient: float
    stiffness_ratio: float

    def state(self, masses, radii, dimension, history):
        """A `Friction` for grains at rest whose tangential history is `history` (a Verlet
        list's, (d + 1, capacity))."""
        return frictional_state(self.coefficient, self.stiffness_ratio, masses, radii, dimension,
                                history.shape[1])._replace(history=history)


def mindlin_ratio(poisson_ratio):
    """Mindlin's k_t / k_n = 2 (1 - nu) / (2 - nu) for grains of Poisson ratio nu."""
    nu = float(poisson_ratio)
    if not -1.0 < nu < 0.5:
        raise ValueError(f"poisson_ratio={poisson_ratio!r} is not allowed; use -1 < nu < 0.5")
    return 2.0 * (1.0 - nu) / (2.0 - nu)


def spin_components(dimension):
    """Components of a grain's angular velocity: 1 (about z) in 2D, 3 in 3D."""
    return 1 if dimension == 2 else 3


def moments_of_inertia(masses, radii, dimension):
    """I_i = c m_i R_i^2 (N,), c = 1/2 for disks and 2/5 for spheres."""
    return INERTIA_FACTOR[dimension] * np.asarray(masses) * np.asarray(radii) ** 2


def history_table(dimension, capacity):
    """A zeroed tangential history for a pair table of `capacity` columns (`Friction.history`)."""
    return np.zeros((dimension + 1, capacity))


def frictional_state(coefficient, stiffness_ratio, masses, radii, dimension, capacity,
                     lever_shift=0.5):
    """A `Friction` for grains at rest with no tangential history."""
    n = len(radii)
    s = spin_components(dimension)
    return Friction(float(coefficient), float(stiffness_ratio), np.zeros((n, s)),
                    np.zeros((n, s)), 1.0 / moments_of_inertia(masses, radii, dimension),
                    history_table(dimension, capacity), np.zeros(2), float(lever_shift))


def rotational_energies(friction):
    """I omega^2 / 2 of each grain (N,)."""
    return 0.5 * (friction.spins**2).sum(axis=1) / friction.inv_inertia


def spring_energy(friction, count):
    """U_t: the energy held by the `count` listed pairs' tangential springs, sum k_t |xi|^2 / 2."""
    history = friction.history[:, :count]
    return float(0.5 * np.sum(history[-1] * (history[:-1] ** 2).sum(axis=0)))


@nb.njit(cache=True, inline="always")
def tangential_force(history, spins, coefficient, stiffness_ratio, lever_shift, p, i, j, nx, ny,
                     nz, delta, eps, alpha, hertz, normal_force, velocities, radii, dt, depth):
    """Advance listed pair p's history xi (`Friction.history`) by one step and return (F_t (3
    components, z = 0 in 2D), the torque's n x F_t (3 components; only z in 2D), l_i, l_j,
    sliding loss, stiffness work S).  A pair out of contact (delta <= 0) gets F_t = 0 and its
    history zeroed, its spring's last energy counted in S (k_t -> 0).

    spins: `Friction.spins`; coefficient, stiffness_ratio, lever_shift: the `Friction`'s;
    (nx, ny, nz): unit vector from j to i; delta the overlap; eps the pair's prefactor;
    hertz: alpha = 5/2 (a constant where this is inlined: then no pow is left); normal_force
    the pair's elastic normal force; velocities (N, d) at the half step.  The arrays come
    as arguments, not in the `Friction`: a parallel loop's writes to arrays held in a tuple are
    lost (Numba 0.6x).  Branch-free (selects and min instead of ifs), so that the loop over
    pairs that calls it stays a SIMD loop."""
    touching = 1.0 if delta > 0.0 else 0.0
    overlap = max(delta, 0.0)
    li = radii[i] - 0.5 * overlap
    lj = radii[j] - 0.5 * overlap
    ai = radii[i] - lever_shift * overlap
    aj = radii[j] - lever_shift * overlap
    vx = velocities[i, 0] - velocities[j, 0]
    vy = velocities[i, 1] - velocities[j, 1]
    vz = 0.0
    # contact-point velocity: v_i - v_j - (a_i omega_i + a_j omega_j) x n, a = l by default
    if depth is None:
        w = ai * spins[i, 0] + aj * spins[j, 0]
        vx += w * ny
        vy -= w * nx
        xz = 0.0
    else:
        vz = velocities[i, 2] - velocities[j, 2]
        wx = ai * spins[i, 0] + aj * spins[j, 0]
        wy = ai * spins[i, 1] + aj * spins[j, 1]
        wz = ai * spins[i, 2] + aj * spins[j, 2]
        vx -= wy * nz - wz * ny
        vy -= wz * nx - wx * nz
        vz -= wx * ny - wy * nx
        xz = history[2, p]
    vn = vx * nx + vy * ny + vz * nz
    step = touching * dt
    vx = (vx - vn * nx) * step  # the increment v_t dt (0 out of contact)
    vy = (vy - vn * ny) * step
    vz = (vz - vn * nz) * step
    xx = history[0, p]
    xy = history[1, p]
    # turn xi into the tangent plane, keeping its length (LAMMPS's rotate_rescale_vec); the
    # rescale is capped, for a xi that the normal turned onto itself (a quarter turn in a step)
    along = xx * nx + xy * ny + xz * nz
    length2 = xx * xx + xy * xy + xz * xz
    xx -= along * nx
    xy -= along * ny
    xz -= along * nz
    projected2 = xx * xx + xy * xy + xz * xz
    rescale = min(math.sqrt(length2 / max(projected2, 1e-300)), 2.0)
    xx *= rescale
    xy *= rescale
    xz *= rescale
    k_old = history[-1, p]
    k_t = touching * stiffness_ratio * (alpha - 1.0) * eps * _power(overlap, 0.5 if hertz else alpha - 2.0)
    ox, oy, oz = xx, xy, xz
    xx += vx
    xy += vy
    xz += vz
    # The step's energy, split so that the springs' work is the trapezoid rule's,
    # (F_old + F_new) . v_t dt / 2, as velocity Verlet's kinetic energy change is:
    # S = (k_new - k_old) (|xi_old|^2 + xi_old . v_t dt) / 2, and on a cut
    # D_slide = k_new (xi_trial - xi_cut) . (xi_old + xi_cut) / 2 (0 when nothing slides).
    stiffness_work = 0.5 * (k_t - k_old) * (length2 + ox * vx + oy * vy + oz * vz)
    trial2 = xx * xx + xy * xy + xz * xz
    cap = coefficient * normal_force
    # the share of the trial force that Coulomb's cap leaves (1: stuck; 0 out of contact)
    cut = touching * min(1.0, cap / max(k_t * math.sqrt(trial2), 1e-300))
    sliding = 0.5 * k_t * (1.0 - cut) * (xx * ox + xy * oy + xz * oz + cut * trial2)
    xx *= cut
    xy *= cut
    xz *= cut
    fx = -k_t * xx
    fy = -k_t * xy
    fz = -k_t * xz
    history[0, p] = xx
    history[1, p] = xy
    if depth is not None:
        history[2, p] = xz
    history[-1, p] = k_t
    # n x F_t
    tx = ny * fz - nz * fy
    ty = nz * fx - nx * fz
    tz = nx * fy - ny * fx
    return fx, fy, fz, tx, ty, tz, li, lj, sliding, stiffness_work


@nb.njit(cache=True, parallel=True, fastmath=True)
def kick_spins(spins, torques, inv_inertia, pair_total, d, h, kicks):
    """omega_i += kicks h tau_i / I_i for every grain, after taking the torques from the pairs'
    totals (`forces.pair_forces`: columns d..) when pair_total is not None.  The `Friction`'s
    arrays come as arguments: a parallel loop's writes to arrays held in a tuple are lost
    (Numba 0.6x)."""
    for i in nb.prange(spins.shape[0]):
        for k in range(spins.shape[1]):
            if pair_total is not None:
                torques[i, k] = pair_total[i, d + k]
            spins[i, k] += kicks * h * torques[i, k] * inv_inertia[i]


@nb.njit(cache=True)
def _row_starts(pairs, count, n):
    """Start of each grain's row in a pair table sorted by its first grain (n + 1,)."""
    start = np.zeros(n + 1, dtype=np.int64)
    for p in range(count):
        start[pairs[0, p] + 1] += 1
    for i in range(n):
        start[i + 1] += start[i]
    return start


@nb.njit(cache=True, parallel=True)
def carry_history(old_pairs, old_history, old_count, pairs, history, count, n):
    """Give each of the `count` pairs of a rebuilt table the history its pair (i, j) had in the
    old table (old_pairs (2, >= old_count), old_history (rows, >= old_count)), or zero if the
    pair is new.  Both tables are sorted by i, so each pair is looked for in its own row only:
    O(N) in all."""
    start = _row_starts(old_pairs, old_count, n)
    rows = history.shape[0]
    for p in nb.prange(count):
        i = pairs[0, p]
        j = pairs[1, p]
        found = -1
        for q in range(start[i], start[i + 1]):
            if old_pairs[1, q] == j:
                found = q
                break
        for r in range(rows):
            history[r, p] = old_history[r, found] if found >= 0 else 0.0

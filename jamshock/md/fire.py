"""FIRE energy minimiser: FIRE 2.0's integrator (Guénolé et al., Comput. Mater. Sci. 175,
109584, 2020) with the original FIRE's mixing (Bitzek et al., PRL 97, 170201, 2006).

Semi-implicit Euler steps with unit masses, velocity mixing towards the force, a delay of
N_delay downhill steps before the time step grows, and half a step back on every uphill move
(P = F . v <= 0).  The box is static: flat walls at x = 0 and x = length, periodic y (and z in
3D: `depth`, see `neighbors`).  No grain
moves more than `max_step` in one iteration, which keeps the first steps from a random
configuration (overlaps of order a radius) from throwing grains through each other.  Grains
can be held in place (`frozen`): their forces are zeroed, so they neither move nor count in
max |F_i|, and act on the others as a rough wall.
"""

import math
import time
from dataclasses import dataclass
from typing import NamedTuple

import numba as nb
import numpy as np

from .forces import compute_forces, force_buffers
from .integrator import Grains, Walls, verlet_steps
from .neighbors import (
    VerletList,
    rebuild_verlet_lists,
    squared_displacement,
    squared_distance,
    wrap_transverse,
)

CONVERGED = 0
NOT_CONVERGED = 1
LIST_OVERFLOW = 2


@dataclass(frozen=True)
class FireParameters:
    """Parameters of FIRE.

    The scheme is FIRE 2.0's (semi-implicit Euler, half step back when uphill); the mixing and
    delay are the original FIRE values (alpha_start = 0.1, N_delay = 5): near jamming these
    converged in 2 to 10 times fewer iterations than FIRE 2.0's alpha_start = 0.25,
    N_delay = 20 (2000- and 4000-grain packings at delta0 = 1e-3).  dt_max = 6 dt_start: on
    the decompression protocol (`systems.packing`), N = 4000 at delta0 = 1e-4, seed 1 took
    129 000 iterations with dt_max = 3 dt_start, 34 000 with 6, 282 000 with 10 and 1.9
    million with 15.  dt_start is set by the stiffest kind of contact (a wall), so 6 dt_start
    is about half the stability limit 2 / omega_max of the bulk's grain-grain contacts; beyond
    it the stiffest contacts are overstepped and the uphill resets dominate.
    """

    dt_start: float
    dt_max_factor: float = 6.0
    dt_min_factor: float = 0.02
    n_delay: int = 5
    f_inc: float = 1.1
    f_dec: float = 0.5
    alpha_start: float = 0.1
    f_alpha: float = 0.99
    max_step: float = 0.05

    def settings(self):
        """These parameters as the compiled loop takes them (`FireSettings`)."""
        return FireSettings(float(self.dt_start), float(self.dt_max_factor * self.dt_start),
                            float(self.dt_min_factor * self.dt_start), int(self.n_delay),
                            float(self.f_inc), float(self.f_dec), float(self.alpha_start),
                            float(self.f_alpha), float(self.max_step))


class FireSettings(NamedTuple):
    """FIRE's parameters with the time steps in units of time (`FireParameters.settings`)."""

    dt_start: float
    dt_max: float
    dt_min: float
    n_delay: int
    f_inc: float
    f_dec: float
    alpha_start: float
    f_alpha: float
    max_step: float       # largest displacement of a grain in one iteration, diameters


# The shares' partial results are combined by the two helpers below, outside the parallel
# kernels: an array expression there (np.zeros, partial.max()) is a parallel loop of its own,
# and their start-up took 40 % of an iteration at N = 1100 on one thread.
@nb.njit(cache=True)
def _largest(partial):
    """max of the shares' partial maxima (P,) of `_step`."""
    largest = partial[0]
    for t in range(1, partial.shape[0]):
        largest = max(largest, partial[t])
    return largest


@nb.njit(cache=True)
def _combined(partial):
    """The shares' (max, sum, sum, sum) of `_reductions`, added in order of the shares."""
    largest, power, v2, f2 = partial[0, 0], partial[0, 1], partial[0, 2], partial[0, 3]
    for t in range(1, partial.shape[0]):
        largest = max(largest, partial[t, 0])
        power += partial[t, 1]
        v2 += partial[t, 2]
        f2 += partial[t, 3]
    return largest, power, v2, f2


@nb.njit(cache=True, parallel=True)
def _reductions(forces, velocities, parts, depth):
    """(max_i |F_i|^2, P = F . v, |v|^2, |F|^2) in one pass."""
    n = forces.shape[0]
    partial = np.empty((parts, 4))
    for t in nb.prange(parts):
        largest = 0.0
        power = 0.0
        v2 = 0.0
        f2 = 0.0
        for i in range(t * n // parts, (t + 1) * n // parts):
            fx, fy = forces[i, 0], forces[i, 1]
            vx, vy = velocities[i, 0], velocities[i, 1]
            ff = fx * fx + fy * fy
            fv = fx * vx + fy * vy
            vv = vx * vx + vy * vy
            if depth is not None:
                fz, vz = forces[i, 2], velocities[i, 2]
                ff += fz * fz
                fv += fz * vz
                vv += vz * vz
            largest = max(largest, ff)
            power += fv
            v2 += vv
            f2 += ff
        partial[t, 0] = largest
        partial[t, 1] = power
        partial[t, 2] = v2
        partial[t, 3] = f2
    return _combined(partial)


@nb.njit(cache=True, parallel=True)
def _step(positions, velocities, forces, reference, width, depth, dt, keep, scale, max_step,
          retreat, parts):
    """One FIRE 2.0 move for every grain: optional half step back (uphill), semi-implicit Euler
    kick, mixing v <- keep v + scale F, and a drift capped at max_step per grain.

    Returns the largest displacement from `reference` (for the Verlet-list test)."""
    n = positions.shape[0]
    partial = np.empty(parts)
    for t in nb.prange(parts):
        largest = 0.0
        for i in range(t * n // parts, (t + 1) * n // parts):
            vx, vy = velocities[i, 0], velocities[i, 1]
            vz = velocities[i, 2] if depth is not None else 0.0
            if retreat:
                positions[i, 0] -= 0.5 * dt * vx
                positions[i, 1] -= 0.5 * dt * vy
                vx = 0.0
                vy = 0.0
                if depth is not None:
                    positions[i, 2] -= 0.5 * dt * vz
                    vz = 0.0
            vx = keep * (vx + dt * forces[i, 0]) + scale * forces[i, 0]
            vy = keep * (vy + dt * forces[i, 1]) + scale * forces[i, 1]
            velocities[i, 0] = vx
            velocities[i, 1] = vy
            dx, dy = dt * vx, dt * vy
            dz = 0.0
            if depth is not None:
                vz = keep * (vz + dt * forces[i, 2]) + scale * forces[i, 2]
                velocities[i, 2] = vz
                dz = dt * vz
            squared = squared_distance(dx, dy, dz, depth)
            if squared > max_step * max_step:  # the square root only for grains that may be capped
                length = math.sqrt(squared)
                if length > max_step:
                    dx *= max_step / length
                    dy *= max_step / length
                    dz *= max_step / length
            positions[i, 0] += dx
            positions[i, 1] += dy
            if depth is not None:
                positions[i, 2] += dz
            wrap_transverse(positions, i, width, depth)
            largest = max(largest, squared_displacement(positions, reference, i, width, depth))
        partial[t] = largest
    return math.sqrt(_largest(partial))


@nb.njit(cache=True)
def _hold(forces, frozen):
    """Zero the forces of the grains `frozen` (indices (F,))."""
    for k in range(frozen.shape[0]):
        forces[frozen[k], :] = 0.0


@nb.njit(cache=True)
def fire_loop(positions, radii, width, depth, length, law, table, count, threads,
              force_tolerance, max_iterations, settings, frozen):
    """Minimise the energy in place until max_i |F_i| < force_tolerance.

    positions (N, d), radii (N,) in a W x length (x D in 3D) box (flat walls at x = 0 and
    x = length; depth: None in 2D, see `neighbors`);
    law: `contact.ContactLaw` (its damping plays no part: FIRE follows the energy); table,
    count: the Verlet list (`neighbors.VerletTable` and its number of pairs), rebuilt here as
    grains move; threads: see `forces.force_buffers`; settings: `FireSettings`; frozen: indices
    (F,) of grains held in place (empty: none).
    Returns (status, iterations, max_force, count).  Status LIST_OVERFLOW asks the caller to
    enlarge the list and call again (the positions are then a valid intermediate state).
    """
    alpha, form = law.alpha, law.form
    dt_max, dt_min, n_delay = settings.dt_max, settings.dt_min, settings.n_delay
    f_inc, f_dec, f_alpha = settings.f_inc, settings.f_dec, settings.f_alpha
    alpha_start = settings.alpha_start
    pairs = table.pairs
    n = positions.shape[0]
    d = positions.shape[1]
    buffers = force_buffers(n, d, pairs.shape[1], threads)
    velocities = np.zeros((n, d))
    forces = np.zeros((n, d))
    dt = settings.dt_start
    mix = alpha_start
    downhill = 0
    compute_forces(
        positions, None, radii, pairs, count, width, depth, alpha, form,
        0.0, 0.0, 0.0, length, 0.0, forces, buffers, None, 0.0,
    )
    _hold(forces, frozen)
    fmax2 = 0.0
    for it in range(max_iterations):
        fmax2, power, v2, f2 = _reductions(forces, velocities, threads, depth)
        if fmax2 < force_tolerance * force_tolerance:
            return CONVERGED, it, math.sqrt(fmax2), count
        retreat = power <= 0.0
        if not retreat:
            downhill += 1
            if downhill > n_delay:
                dt = min(dt * f_inc, dt_max)
                mix *= f_alpha
        else:
            downhill = 0
            if it >= n_delay:
                dt = max(dt * f_dec, dt_min)
                mix = alpha_start
        # |v + dt F|^2 from the reductions, so the mixing needs no extra pass
        kicked2 = dt * dt * f2 if retreat else v2 + 2.0 * dt * power + dt * dt * f2
        scale = mix * math.sqrt(kicked2 / f2) if f2 > 0.0 else 0.0
        moved = _step(positions, velocities, forces, table.reference, width, depth, dt, 1.0 - mix,
                      scale, settings.max_step, retreat, threads)
        if moved > 0.5 * table.skin:
            count = rebuild_verlet_lists(positions, radii, width, depth, table, count)
            if count < 0:
                return LIST_OVERFLOW, it + 1, math.sqrt(fmax2), count
        compute_forces(
            positions, None, radii, pairs, count, width, depth, alpha, form,
            0.0, 0.0, 0.0, length, 0.0, forces, buffers, None, 0.0,
        )
        _hold(forces, frozen)
    fmax = math.sqrt(_reductions(forces, velocities, threads, depth)[0])
    return NOT_CONVERGED, max_iterations, fmax, count


@dataclass
class MinimisationResult:
    """Outcome of `minimise`: whether it converged, iterations, final max |F_i|, wall time (s)."""

    converged: bool
    iterations: int
    max_force: float
    wall_time: float


def minimise(positions, radii, width, length, law, force_tolerance, params,
             max_iterations=2_000_000, neighbor_list=None, frozen=None, depth=None):
    """Relax `positions` (N, d) in place between walls at x = 0 and x = length, for grains
    of the `contact.ContactLaw` law; params: `FireParameters`; frozen: indices of grains held
    in place (default none); depth: the periodic z extent of a 3D box (None: 2D).

    Returns a MinimisationResult; positions are left at the last iterate either way.
    """
    nl = neighbor_list or VerletList(radii, width, 0.0, length, depth=depth)
    nl.build(positions)
    frozen = np.zeros(0, dtype=np.int64) if frozen is None else np.asarray(frozen, dtype=np.int64)
    start = time.perf_counter()
    done = 0
    while True:
        status, iterations, fmax, count = fire_loop(
            positions, nl.radii, width, depth, length, law, nl.table(), nl.n_pairs,
            nb.get_num_threads(), force_tolerance, max_iterations - done, params.settings(), frozen,
        )
        done += iterations
        if status != LIST_OVERFLOW:
            nl.n_pairs = count
            break
        nl.build(positions)  # enlarges the list
    return MinimisationResult(
        converged=status == CONVERGED,
        iterations=done,
        max_force=float(fmax),
        wall_time=time.perf_counter() - start,
    )


#: velocity-Verlet steps between two of `minimise_frictional`'s FIRE updates
FRICTIONAL_CHUNK = 4


def minimise_frictional(positions, masses, width, length, law, force_tolerance, params,
                        friction, neighbor_list, max_steps, depth=None):
    """Relax frictional grains, positions (N, d) in place between walls at x = 0 and x =
    length, until max_i |F_i| and max_i |tau_i| / R_i are both below force_tolerance.

    A tangential spring's force depends on the path its contact took (`friction`), so there is
    no energy to minimise: this is FIRE as Bitzek et al. first wrote it, damping the true
    dynamics.  The engine's own velocity-Verlet steps (`integrator.verlet_steps`, the walls at
    rest, masses `masses` (N,) and the spins' inertia) move the grains and their springs, which
    stick and slide as in a run; every FRICTIONAL_CHUNK steps the power P = sum F.v + tau.omega
    decides: P > 0 mixes the velocities toward the forces (translations and R omega with F and
    tau / R, as one vector) and, after N_delay such updates, lengthens the step; P <= 0 stops
    every grain and spin and halves the step.  params: `FireParameters`, their time steps in
    units of time for these masses; friction: `friction.Friction` whose history is
    neighbor_list's (kept in the list as it is rebuilt and enlarged); max_steps: the most
    velocity-Verlet steps it may take.

    Returns a MinimisationResult whose iterations count velocity-Verlet steps.
    """
    radii = neighbor_list.radii
    threads = nb.get_num_threads()
    velocities = np.zeros_like(positions)
    forces = np.zeros_like(positions)
    spins, torques = friction.spins, friction.torques
    spins[:] = 0.0
    grains = Grains(positions, velocities, forces, radii, 1.0 / masses)
    walls = Walls(0.0, 0.0, 0.0, float(length))
    lever = radii[:, None]

    def with_history():  # the list's history array is replaced when its table grows
        return friction._replace(history=neighbor_list.history)

    def unbalanced():  # max_i |F_i| and |tau_i| / R_i, whichever is larger
        return max(np.sqrt((forces**2).sum(axis=1).max()),
                   np.sqrt((torques**2).sum(axis=1) / radii**2).max())

    compute_forces(positions, velocities, radii, neighbor_list.pairs, neighbor_list.n_pairs,
                   width, depth, law.alpha, law.form, 0.0, 0.0, 0.0, length, 0.0, forces,
                   force_buffers(positions.shape[0], positions.shape[1],
                                 neighbor_list.pairs.shape[1], threads, spins.shape[1]),
                   with_history(), 0.0)
    settings = params.settings()
    dt, mix, downhill = settings.dt_start, settings.alpha_start, 0
    start = time.perf_counter()
    steps = 0
    largest = unbalanced()
    while steps < max_steps and largest >= force_tolerance:
        power = float((forces * velocities).sum() + (torques * spins).sum())
        if power > 0.0 or steps == 0:  # from rest P = 0: a start, not an uphill step
            downhill += 1
            if downhill > settings.n_delay:
                dt = min(dt * settings.f_inc, settings.dt_max)
                mix *= settings.f_alpha
            speed = np.sqrt((velocities**2).sum() + ((lever * spins) ** 2).sum())
            push = np.sqrt((forces**2).sum() + ((torques / lever) ** 2).sum())
            scale = mix * speed / push if push > 0.0 else 0.0
            velocities *= 1.0 - mix
            velocities += scale * forces
            spins *= 1.0 - mix
            spins += scale * torques / lever**2
        else:
            velocities[:] = 0.0
            spins[:] = 0.0
            downhill = 0
            dt = max(dt * settings.f_dec, settings.dt_min)
            mix = settings.alpha_start
        count = verlet_steps(grains, width, depth, law, walls, neighbor_list.table(),
                             neighbor_list.n_pairs, threads, 0.0, dt, FRICTIONAL_CHUNK, 0.0, 0.0,
                             with_history())[0]
        if count < 0:
            raise RuntimeError("the Verlet list overflowed while relaxing frictional grains: "
                               "they were packed far denser than their box allows")
        neighbor_list.n_pairs = count
        neighbor_list.ensure_room(positions)
        steps += FRICTIONAL_CHUNK
        largest = unbalanced()
    if not np.all(np.isfinite(positions)):
        raise RuntimeError(f"the frictional relaxation blew up (non-finite positions after "
                           f"{steps} steps); lower its time step (FireParameters.dt_start)")
    velocities[:] = 0.0
    spins[:] = 0.0
    return MinimisationResult(converged=largest < force_tolerance, iterations=steps,
                              max_force=float(largest), wall_time=time.perf_counter() - start)

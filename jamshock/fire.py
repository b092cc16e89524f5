"""FIRE 2.0 energy minimiser (Guénolé et al., Comput. Mater. Sci. 175, 109584, 2020).

Semi-implicit Euler steps with unit masses, velocity mixing towards the force, a delay of
N_delay downhill steps before the time step grows, and half a step back on every uphill move
(P = F . v <= 0).  The box is static: flat walls at x = 0 and x = length, periodic y.  No grain
moves more than `max_step` in one iteration, which keeps the first steps from a random
configuration (overlaps of order a radius) from throwing grains through each other.
"""

import math
import time
from dataclasses import dataclass

import numba as nb
import numpy as np

from .forces import compute_forces, force_buffer
from .neighbors import VerletList, refresh_verlet_lists

CONVERGED = 0
NOT_CONVERGED = 1
LIST_OVERFLOW = 2


@dataclass(frozen=True)
class FireParameters:
    """Parameters of FIRE 2.0 (defaults from Guénolé et al. 2020, Table 1)."""

    dt_start: float
    dt_max_factor: float = 10.0
    dt_min_factor: float = 0.02
    n_delay: int = 20
    f_inc: float = 1.1
    f_dec: float = 0.5
    alpha_start: float = 0.25
    f_alpha: float = 0.99
    max_step: float = 0.05


@nb.njit(cache=True)
def _max_norm(forces):
    largest = 0.0
    for i in range(forces.shape[0]):
        f2 = forces[i, 0] ** 2 + forces[i, 1] ** 2
        if f2 > largest:
            largest = f2
    return math.sqrt(largest)


@nb.njit(cache=True)
def fire_loop(
    positions, radii, width, length, alpha, form,
    reference, skin, cell_size, neighbors, counts, buffer,
    force_tolerance, max_iterations,
    dt_start, dt_max, dt_min, n_delay, f_inc, f_dec, alpha_start, f_alpha, max_step,
):
    """Minimise the energy in place until max_i |F_i| < force_tolerance.

    buffer is the per-thread force buffer of `forces.force_buffer`.
    Returns (status, iterations, max_force).  Status LIST_OVERFLOW asks the caller to enlarge
    the neighbour table and call again (the positions are then a valid intermediate state).
    """
    n = positions.shape[0]
    velocities = np.zeros((n, 2))
    forces = np.zeros((n, 2))
    dt = dt_start
    mix = alpha_start
    downhill = 0
    compute_forces(
        positions, velocities, radii, neighbors, counts, width, alpha, form,
        0.0, 0.0, 0.0, length, 0.0, forces, buffer,
    )
    for it in range(max_iterations):
        fmax = _max_norm(forces)
        if fmax < force_tolerance:
            return CONVERGED, it, fmax
        power = 0.0
        for i in range(n):
            power += forces[i, 0] * velocities[i, 0] + forces[i, 1] * velocities[i, 1]
        if power > 0.0:
            downhill += 1
            if downhill > n_delay:
                dt = min(dt * f_inc, dt_max)
                mix *= f_alpha
        else:
            downhill = 0
            if it >= n_delay:
                dt = max(dt * f_dec, dt_min)
                mix = alpha_start
            for i in range(n):
                positions[i, 0] -= 0.5 * dt * velocities[i, 0]
                positions[i, 1] -= 0.5 * dt * velocities[i, 1]
                velocities[i, 0] = 0.0
                velocities[i, 1] = 0.0
        vnorm2 = 0.0
        fnorm2 = 0.0
        for i in range(n):
            velocities[i, 0] += dt * forces[i, 0]
            velocities[i, 1] += dt * forces[i, 1]
            vnorm2 += velocities[i, 0] ** 2 + velocities[i, 1] ** 2
            fnorm2 += forces[i, 0] ** 2 + forces[i, 1] ** 2
        scale = mix * math.sqrt(vnorm2 / fnorm2) if fnorm2 > 0.0 else 0.0
        vmax = 0.0
        for i in range(n):
            velocities[i, 0] = (1.0 - mix) * velocities[i, 0] + scale * forces[i, 0]
            velocities[i, 1] = (1.0 - mix) * velocities[i, 1] + scale * forces[i, 1]
            vmax = max(vmax, velocities[i, 0] ** 2 + velocities[i, 1] ** 2)
        shrink = 1.0
        if math.sqrt(vmax) * dt > max_step:
            shrink = max_step / (math.sqrt(vmax) * dt)
        for i in range(n):
            positions[i, 0] += shrink * dt * velocities[i, 0]
            positions[i, 1] = (positions[i, 1] + shrink * dt * velocities[i, 1]) % width
        status = refresh_verlet_lists(
            positions, reference, radii, width, skin, 0.0, length, cell_size, neighbors, counts
        )
        if status < 0:
            return LIST_OVERFLOW, it + 1, fmax
        compute_forces(
            positions, velocities, radii, neighbors, counts, width, alpha, form,
            0.0, 0.0, 0.0, length, 0.0, forces, buffer,
        )
    return NOT_CONVERGED, max_iterations, _max_norm(forces)


@dataclass
class MinimisationResult:
    """Outcome of `minimise`: whether it converged, iterations, final max |F_i|, wall time (s)."""

    converged: bool
    iterations: int
    max_force: float
    wall_time: float


def minimise(positions, radii, width, length, alpha, form, force_tolerance, params,
             max_iterations=2_000_000, neighbor_list=None):
    """Relax `positions` (N, 2) in place between walls at x = 0 and x = length.

    Returns a MinimisationResult; positions are left at the last iterate either way.
    """
    nl = neighbor_list or VerletList(radii, width, 0.0, length)
    nl.build(positions)
    buffer = force_buffer(radii.size)
    start = time.perf_counter()
    done = 0
    while True:
        status, iterations, fmax = fire_loop(
            positions, nl.radii, width, length, alpha, form,
            nl.reference, nl.skin, nl.cell_size, nl.neighbors, nl.counts, buffer,
            force_tolerance, max_iterations - done,
            params.dt_start, params.dt_max_factor * params.dt_start,
            params.dt_min_factor * params.dt_start, params.n_delay, params.f_inc,
            params.f_dec, params.alpha_start, params.f_alpha, params.max_step,
        )
        done += iterations
        if status != LIST_OVERFLOW:
            break
        nl.build(positions)
    return MinimisationResult(
        converged=status == CONVERGED,
        iterations=done,
        max_force=float(fmax),
        wall_time=time.perf_counter() - start,
    )

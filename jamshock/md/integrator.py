"""Velocity Verlet for grains between a moving piston and a fixed wall (periodic y, and z in 3D:
`depth`, see `neighbors`), as compiled loops over many steps: `verlet_steps` and the passes it
makes over the grains.

Each step is one pass for the pairs' forces (`forces.pair_forces`) and one that adds the
walls' forces, closes the step's kick and opens the next step's kick and drift (`_close_step`),
so a step reads the grains twice instead of four times.  Reduced units as everywhere: lengths
in diameters, masses pi R_i^2 (disks) or 4/3 pi R_i^3 (spheres), E* = 1, times in diameter / v_g.
"""

import math
from typing import NamedTuple

import numba as nb
import numpy as np

from .forces import force_buffers, grain_force, pair_forces
from .friction import kick_spins
from .neighbors import rebuild_verlet_lists, squared_displacement, wrap_transverse


class Grains(NamedTuple):
    """The grains' state as the integrator takes it; the arrays change in place."""

    positions: np.ndarray     # (N, d), diameters; y in [0, W) (and z in [0, D))
    velocities: np.ndarray    # (N, d), v_g
    forces: np.ndarray        # (N, d), E* diameter: F at the current time
    radii: np.ndarray         # (N,), diameters
    inv_masses: np.ndarray    # (N,), 1 / m_i


class Walls(NamedTuple):
    """The piston face x_w(y, t) = u_p min(t, t_drive) + A (sin(q y) - 1) and the fixed right
    wall: the piston moves at u_p until t_drive, then stands still."""

    u_p: float            # piston speed, v_g
    amplitude: float      # A, diameters (0: a flat piston)
    wavenumber: float     # q = 2 pi / lambda, 1 / diameter
    wall_x: float         # position of the right wall, diameters
    drive_time: float = math.inf  # t_drive, diameter / v_g (inf: the piston never stops)


@nb.njit(cache=True, inline="always")
def _kick_drift_grain(i, positions, velocities, forces, fx, fy, inv_masses, h, dt, width, depth,
                      reference):
    """v_i += h F_i / m_i, then x_i += dt v_i (y, z wrapped); returns |x_i - reference_i|^2.
    (fx, fy): F_i's x and y; its z is read from forces[i, 2] in 3D."""
    velocities[i, 0] += h * fx * inv_masses[i]
    velocities[i, 1] += h * fy * inv_masses[i]
    positions[i, 0] += dt * velocities[i, 0]
    positions[i, 1] += dt * velocities[i, 1]
    if depth is not None:
        velocities[i, 2] += h * forces[i, 2] * inv_masses[i]
        positions[i, 2] += dt * velocities[i, 2]
    wrap_transverse(positions, i, width, depth)
    return squared_displacement(positions, reference, i, width, depth)


@nb.njit(cache=True, parallel=True, fastmath=True)
def _kick_drift(positions, velocities, forces, inv_masses, h, dt, width, depth, reference):
    """The opening half kick and drift of a step, for all grains; returns the largest
    displacement from `reference`."""
    largest = 0.0
    for i in nb.prange(positions.shape[0]):
        moved = _kick_drift_grain(i, positions, velocities, forces, forces[i, 0], forces[i, 1],
                                  inv_masses, h, dt, width, depth, reference)
        largest = max(largest, moved)
    return math.sqrt(largest)


@nb.njit(cache=True, parallel=True, fastmath=True)
def _close_step(
    positions, velocities, forces, inv_masses, radii, pair_total, alpha, form,
    piston_x, amplitude, wavenumber, wall_x, h, dt, width, depth, reference, go_on,
    spins, torques, inv_inertia,
):
    """End a step and, if go_on, open the next one, in one pass over the grains: forces =
    F(t + dt) from the pairs' forces (`forces.pair_forces`) and the walls, the closing half
    kick, and then the next step's half kick and drift (velocity Verlet as leapfrog: one pass
    instead of three).  spins, torques, inv_inertia: a `friction.Friction`'s (None:
    frictionless, and the code is pruned), whose torques are taken from the pairs' totals and
    whose spins take the same kicks as the velocities (as arguments: see
    `friction.tangential_force`).  Returns (piston_force, wall_force, largest displacement from `reference`)."""
    pushed = 0.0
    resisted = 0.0
    largest = 0.0
    for i in nb.prange(positions.shape[0]):
        fx, fy, on_piston, on_wall = grain_force(
            i, pair_total, positions, radii, alpha, form, piston_x, amplitude, wavenumber, wall_x,
            forces, depth,
        )
        pushed += on_piston
        resisted += on_wall
        velocities[i, 0] += h * fx * inv_masses[i]
        velocities[i, 1] += h * fy * inv_masses[i]
        if depth is not None:
            velocities[i, 2] += h * forces[i, 2] * inv_masses[i]
        if spins is not None:
            d = 2 if depth is None else 3
            for k in range(1 if depth is None else 3):
                torques[i, k] = pair_total[i, d + k]
                spins[i, k] += (2.0 if go_on else 1.0) * h * torques[i, k] * inv_inertia[i]
        if go_on:
            moved = _kick_drift_grain(i, positions, velocities, forces, fx, fy, inv_masses, h,
                                      dt, width, depth, reference)
            largest = max(largest, moved)
    return pushed, resisted, math.sqrt(largest)


@nb.njit(cache=True)
def verlet_steps(grains, width, depth, law, walls, table, count, threads, t0, dt, steps,
                 piston_force, dissipation, friction):
    """Advance `steps` velocity-Verlet steps from time t0; grains.forces must hold F(t0) on
    entry, and hold F(t0 + steps dt) on return, with the velocities at that time.

    grains: `Grains` (changed in place); width: the periodic box width W; depth: its periodic
    depth D in 3D (None: 2D); law: `ContactLaw`;
    walls: `Walls`, the piston face at u_P min(t, t_drive); table, count: the Verlet list
    (`neighbors.VerletTable` and its number of pairs), rebuilt here as grains move; threads:
    see `forces.force_buffers`; friction: None (frictionless grains: its code is pruned), or a
    `friction.Friction` whose history is the table's, whose spins and torques are advanced with
    the velocities and forces, and whose ledger gains the steps' sliding loss and stiffness
    work.  Returns (count, piston_force, dissipation, wall_force, work,
    dissipated, rebuilds): the number of listed pairs after the last rebuild, or -1 if they
    overflowed the table (the state is then mid-step and the run cannot go on); piston_force,
    dissipation and wall_force at the last step (the first two carry the trapezoid rule into
    the next call); the work done by the piston and the energy dissipated over these steps
    (trapezoid rule).
    """
    # by name, not by position: the records' field order is free to change
    positions, velocities, forces = grains.positions, grains.velocities, grains.forces
    radii, inv_masses = grains.radii, grains.inv_masses
    alpha, form, damping = law.alpha, law.form, law.damping
    u_p, amplitude, wavenumber, wall_x = walls.u_p, walls.amplitude, walls.wavenumber, walls.wall_x
    drive_time = walls.drive_time
    reference, skin = table.reference, table.skin
    spin_components = 0 if friction is None else friction.spins.shape[1]
    buffers = force_buffers(positions.shape[0], positions.shape[1], table.pairs.shape[1], threads,
                            spin_components)
    h = 0.5 * dt
    wall_force = 0.0
    work = 0.0
    dissipated = 0.0
    rebuilds = 0
    moved = _kick_drift(positions, velocities, forces, inv_masses, h, dt, width, depth, reference)
    if friction is not None:
        kick_spins(friction.spins, friction.torques, friction.inv_inertia, None, 0, h, 1)
    for s in range(steps):
        if moved > 0.5 * skin:
            count = rebuild_verlet_lists(positions, radii, width, depth, table, count)
            if count < 0:
                return -1, piston_force, dissipation, wall_force, work, dissipated, rebuilds
            rebuilds += 1
        if friction is not None:
            pair_total, new_dissipation = pair_forces(
                positions, velocities, radii, table.pairs, count, width, depth, alpha, form,
                damping, buffers, friction, dt,
            )
        elif damping > 0.0:
            pair_total, new_dissipation = pair_forces(
                positions, velocities, radii, table.pairs, count, width, depth, alpha, form,
                damping, buffers, None, dt,
            )
        else:
            pair_total, new_dissipation = pair_forces(
                positions, None, radii, table.pairs, count, width, depth, alpha, form, 0.0,
                buffers, None, dt,
            )
        # (the spins' arrays are passed in each branch: a variable that is None in one and an
        # array in the other would not compile to the pruned frictionless loop)
        t = t0 + (s + 1) * dt
        piston_x = u_p * min(t, drive_time)
        if friction is None:
            new_force, wall_force, moved = _close_step(
                positions, velocities, forces, inv_masses, radii, pair_total, alpha, form,
                piston_x, amplitude, wavenumber, wall_x, h, dt, width, depth, reference,
                s + 1 < steps, None, None, None,
            )
        else:
            new_force, wall_force, moved = _close_step(
                positions, velocities, forces, inv_masses, radii, pair_total, alpha, form,
                piston_x, amplitude, wavenumber, wall_x, h, dt, width, depth, reference,
                s + 1 < steps, friction.spins, friction.torques, friction.inv_inertia,
            )
        if t <= drive_time:
            work += 0.5 * (piston_force + new_force) * u_p * dt
        else:  # the piston's path over the step it stops in (none after it)
            work += 0.5 * (piston_force + new_force) * u_p * max(drive_time - (t - dt), 0.0)
        dissipated += 0.5 * (dissipation + new_dissipation) * dt
        piston_force = new_force
        dissipation = new_dissipation
    return count, piston_force, dissipation, wall_force, work, dissipated, rebuilds

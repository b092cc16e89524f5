"""The checks that stop a piston run that went numerically wrong: non-finite positions, an
overlap beyond the radius of the smaller body of its contact, an energy budget that does not
close.  Each raises a `SimulationError` that says what happened and what to change.
"""

import numba as nb
import numpy as np

from ..md.forces import piston_contact
from ..md.observables import pair_overlap
from .online_front import past_startup


class SimulationError(RuntimeError):
    """A run went numerically wrong; the message says what happened and what to change."""


def budget_error(kinetic_change, potential_change, dissipated, work):
    """Energy budget error dK + dU + D - W, relative to the energy that changed hands: the
    larger of W and |dK| + |dU| (0 when nothing has moved).

    Not relative to W + U0: a weak wave's W is a few percent of the packing's stored energy U0,
    and an error measured against U0 would hide a budget that is wrong by as much as the wave's
    own energy.  |dK| + |dU| takes over where grains move before the piston does work (a curved
    face starts recessed, releasing the grains that touched the flat wall)."""
    error = kinetic_change + potential_change + dissipated - work
    scale = max(work, abs(kinetic_change) + abs(potential_change))
    return error / scale if scale > 0.0 else 0.0


@nb.njit(cache=True)
def largest_overlaps(positions, radii, pairs, count, width, depth, piston_x, amplitude,
                     wavenumber, wall_x):
    """Largest overlap of any contact, grain-grain (the `count` listed pairs (2, capacity) of a
    `neighbors.VerletList`) or with either wall, and the largest overlap relative to the radius
    of the smaller body in its contact (a wall counts as infinitely large): above 1 a grain's
    centre has passed into the other body.  The piston face is that of `forces.piston_contact`
    at piston_x; lengths in diameters.  Compiled: it runs every frame, and as NumPy over the
    touching pairs it took a third of a frame's bookkeeping at N = 4400."""
    largest = 0.0
    relative = 0.0
    for p in range(count):
        i, j, delta = pair_overlap(positions, radii, pairs, p, width, depth)
        if delta > 0.0:
            largest = max(largest, delta)
            relative = max(relative, delta / min(radii[i], radii[j]))
    wall_largest = -np.inf
    wall_relative = -np.inf
    for i in range(positions.shape[0]):
        gap = positions[i, 0] - piston_x
        if gap < radii[i]:  # only these can touch the face
            gap = piston_contact(positions[i, 0], positions[i, 1], piston_x, amplitude,
                                 wavenumber)[0]
        wall = max(radii[i] - gap, radii[i] - (wall_x - positions[i, 0]))
        wall_largest = max(wall_largest, wall)
        wall_relative = max(wall_relative, wall / radii[i])
    return max(largest, wall_largest), max(relative, wall_relative)


def check_finite(positions, velocities, step, t, dt, dt_factor):
    """A NaN or an infinity in the positions or velocities stops the run."""
    if not np.all(np.isfinite(positions)) or not np.all(np.isfinite(velocities)):
        raise SimulationError(
            f"NaN or infinite positions at step {step} (t={t:.4g}); the integration blew "
            f"up: lower dt_factor (now {dt_factor}) or set a smaller dt (now {dt:.3g})"
        )


def check_overlaps(largest, relative, step, t, dt):
    """`largest_overlaps`' results: a relative overlap above 1 stops the run."""
    if relative > 1.0:
        raise SimulationError(
            f"an overlap reached {relative:.3g} times the radius of the smaller grain of its "
            f"contact at step {step} (t={t:.4g}; largest overlap {largest:.3g}): a grain's "
            f"centre passed into its neighbour; the piston is too fast for the contact law or "
            f"the time step too long: lower u_p, or dt (now {dt:.3g})"
        )


def check_energy(error, scale, initial_energy, work, front, length, tolerance, step, t, dt,
                 dt_factor):
    """The budget error (`budget_error`, relative to `scale`) against `tolerance`.  Until the
    front is past its start-up (`online_front.past_startup`) it is judged relative to W + U0
    instead: a fixed O(dt) start-up error of the trapezoid rules dominates the little energy
    that has changed hands by then."""
    judged = error if past_startup(front, length) else error * scale / (work + initial_energy)
    if abs(judged) > tolerance:
        raise SimulationError(
            f"energy budget error {error:.3g} exceeds energy_tolerance="
            f"{tolerance:g} at step {step} (t={t:.4g}); lower dt_factor "
            f"(now {dt_factor}) or dt (now {dt:.3g})"
        )

"""The run's own view of its front, found while it runs: the u_P / 2 crossing of the
y-averaged velocity u(x), which stops the run, times its snapshots and ends its start-up.

The measured front (`analysis.locate.fitted_front`) takes it as its first guess.
"""

import numpy as np

#: the start-up ends when the front has crossed this fraction of the box length
STARTUP_FRACTION = 0.05


def past_startup(front, length):
    """Whether the front has left the start-up: past STARTUP_FRACTION of the box length.

    Until then the energy that changed hands is tiny and a fixed O(dt) start-up error of the
    trapezoid rules (visible with strong dashpots) dominates it, so `piston.checks.check_energy`
    judges the budget relative to W + U0 there and relative to the energy moved after."""
    return bool(np.isfinite(front) and front >= STARTUP_FRACTION * length)


def front_position(x, velocity, u_p):
    """Position where the y-averaged velocity profile u(x) last crosses u_P / 2 (from the piston
    side towards the far wall), interpolated linearly between bins.

    x (M,) bin centres (ascending), velocity (M,) bin means (NaN for empty bins).  Returns NaN
    when no bin moves faster than u_P / 2.
    """
    u = np.asarray(velocity, dtype=float)
    above = np.flatnonzero(np.nan_to_num(u, nan=-np.inf) > 0.5 * u_p)
    if above.size == 0:
        return np.nan
    k = above[-1]
    if k + 1 >= u.size or not np.isfinite(u[k + 1]):
        return float(x[k])
    u0, u1 = u[k], u[k + 1]
    return float(x[k] + (x[k + 1] - x[k]) * (u0 - 0.5 * u_p) / (u0 - u1))


def pulse_edge(x, velocity):
    """Height of a pulse and its leading edge in one frame: the largest bin mean u_peak of u_x,
    and the first place beyond its bin where u_x falls to u_peak / 2, interpolated linearly
    between bins (the last bin's centre where it never does; the peak's where nothing moves
    forward, u_peak <= 0; the last occupied bin's where an empty one comes first).

    x (M,) bin centres (ascending), velocity (M,) bin means (NaN for empty bins).  Returns
    (u_peak, x_peak, x_edge).  Once a piston stops, its front becomes such a pulse, whose
    height falls below u_P and with it the u_P / 2 crossing of `front_position`."""
    u = np.nan_to_num(np.asarray(velocity, dtype=float), nan=-np.inf)
    peak = int(np.argmax(u))
    height = float(u[peak])
    if height <= 0.0:
        return height, float(x[peak]), float(x[peak])
    below = np.flatnonzero(u[peak:] < 0.5 * height)
    if below.size == 0:
        return height, float(x[peak]), float(x[-1])
    j = peak + int(below[0])
    u0, u1 = u[j - 1], u[j]
    if not np.isfinite(u1):
        return height, float(x[peak]), float(x[j - 1])
    return height, float(x[peak]), float(x[j - 1] + (x[j] - x[j - 1]) * (u0 - 0.5 * height) / (u0 - u1))

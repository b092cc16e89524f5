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
    return last_crossing(x, velocity, 0.5 * u_p)


def last_crossing(x, velocity, level):
    """Where u(x) last falls through `level`, from the piston's side: the last bin above it,
    interpolated linearly towards the next (that bin's centre where the next is empty or there
    is none); NaN when no bin is above it.  x (M,) ascending, velocity (M,) with NaN for empty
    bins."""
    u = np.asarray(velocity, dtype=float)
    above = np.flatnonzero(np.nan_to_num(u, nan=-np.inf) > level)
    if above.size == 0:
        return np.nan
    k = above[-1]
    if k + 1 >= u.size or not np.isfinite(u[k + 1]):
        return float(x[k])
    u0, u1 = u[k], u[k + 1]
    return float(x[k] + (x[k + 1] - x[k]) * (u0 - level) / (u0 - u1))


#: bins of the running mean that gives a pulse's height (one noisy bin does not set it)
PULSE_BINS = 3


def pulse_edge(x, velocity):
    """Height of a pulse and its leading edge in one frame: u_peak, the largest running mean of
    u_x over PULSE_BINS bins (empty bins left out), the centre of that window, and the edge, the
    `last_crossing` of u_peak / 2 (searched from the far side, so that noise or an empty bin
    behind the edge does not move it).  Once a piston stops its front becomes such a pulse,
    whose height falls below u_P and with it the u_P / 2 crossing of `front_position`.

    x (M,) bin centres (ascending), velocity (M,) bin means (NaN for empty bins).  Returns
    (u_peak, x_peak, x_edge); x_edge is x_peak where nothing moves forward (u_peak <= 0)."""
    u = np.asarray(velocity, dtype=float)
    kernel = np.ones(PULSE_BINS)
    sums = np.convolve(np.nan_to_num(u), kernel, mode="same")
    counts = np.convolve(np.isfinite(u).astype(float), kernel, mode="same")
    with np.errstate(invalid="ignore", divide="ignore"):
        smooth = np.where(counts > 0, sums / counts, -np.inf)
    peak = int(np.argmax(smooth))
    height = float(smooth[peak])
    if height <= 0.0:
        return height, float(x[peak]), float(x[peak])
    return height, float(x[peak]), last_crossing(x, u, 0.5 * height)

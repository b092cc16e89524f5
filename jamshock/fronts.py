"""Locating a compression front in y-averaged profiles."""

import numpy as np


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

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


def integral_front_position(x, velocity, piston_position, u_p):
    """Front position from the displaced mass: x_p + int u dx / u_P over the box.

    For a step profile (u = u_P behind, 0 ahead) it equals the u_P / 2 crossing; for a broad
    front it is the centre of the velocity rise.  Empty bins (behind the piston) count as zero.
    """
    u = np.nan_to_num(np.asarray(velocity, dtype=float), nan=0.0)
    dx = float(x[1] - x[0])
    return float(piston_position + u.sum() * dx / u_p)


def fit_speed(t, position):
    """Least-squares speed of position(t): (speed, standard error, intercept)."""
    t = np.asarray(t, dtype=float)
    position = np.asarray(position, dtype=float)
    if t.size < 3:
        return np.nan, np.nan, np.nan
    coeffs, cov = np.polyfit(t, position, 1, cov=True)
    return float(coeffs[0]), float(np.sqrt(cov[0, 0])), float(coeffs[1])


def steady_window(front, length, window):
    """Frames whose front lies in [window[0] L, window[1] L]: after the start-up transient near
    the piston and before the far wall."""
    front = np.asarray(front, dtype=float)
    return np.isfinite(front) & (front >= window[0] * length) & (front <= window[1] * length)


def material_origin(x, t, u_p, v_s):
    """Initial position x0 of the material at x, time t, behind a front at speed v_S.

    A grain at x0 is reached at t0 = x0 / v_S and moves with u_P after, so
    x = x0 + u_P (t - x0 / v_S)."""
    return (np.asarray(x) - u_p * t) / (1.0 - u_p / v_s)

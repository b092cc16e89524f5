"""Locating a compression front in y-averaged profiles, and its speed over a window of frames.

The front's position is the centre of a fitted front shape (`fitted_front`).  The u_P / 2
crossing (`piston.online_front.front_position`) is the cheap on-line locator that stops a run,
the fit's first guess, and a diagnostic: the most advanced noisy bin above u_P / 2 is biased
forward for broad fronts, and a level fixed at u_P / 2 follows the rear of a front whose
plateau lies below u_P (rattlers are left behind by weak waves).
"""

import warnings

import numpy as np
from scipy.optimize import OptimizeWarning, curve_fit

from ..piston.online_front import front_position

#: sub-windows of the steady window whose spread of speeds gives the speed's error
BLOCKS = 6
#: a front speed that changes by less than this fraction across the steady window is steady
#: even where the blocks resolve the change (the seed-to-seed scatter of v_S is ~3 %)
PLATEAU_TOLERANCE = 0.01
#: a front advances: its speed over the window is this many standard errors above zero.  A
#: locator that stands still or runs backward (packings made with mu = 1 near jamming,
#: docs/friction.md) follows no front, and its drift, relative to a speed near 0, means nothing
ADVANCE_SIGMAS = 3.0


def integral_front_position(x, velocity, piston_position, u_p):
    """Front position from the displaced mass: x_p + int u dx / u_P over the box.

    For a step profile (u = u_P behind, 0 ahead) it equals the u_P / 2 crossing; grains that
    lag behind the piston's speed (rattlers) pull it back.  Empty bins count as zero.
    """
    u = np.nan_to_num(np.asarray(velocity, dtype=float), nan=0.0)
    dx = float(x[1] - x[0])
    return float(piston_position + u.sum() * dx / u_p)


def front_shape(x, centre, width, plateau):
    """u(x) = plateau / 2 [1 - tanh((x - centre) / width)]: the empirical front shape (Fig. 2a).

    x (diameters); centre and width in diameters, plateau in units of u."""
    return 0.5 * plateau * (1.0 - np.tanh((x - centre) / width))


def fitted_front(x, velocity, piston_position, u_p):
    """(centre, width, plateau) of `front_shape` fitted by least squares to u(x) from one
    diameter ahead of the piston to the far wall.

    The centre is where u is half the fitted plateau: a symmetric broadening of the front or
    zero-mean noise in the bins leaves it in place, and a plateau below u_P does not move it.
    Returns NaNs when there is no front yet (no bin above u_P / 2) or the fit fails.
    """
    x = np.asarray(x, dtype=float)
    u = np.asarray(velocity, dtype=float)
    guess = front_position(x, u, u_p)
    good = np.isfinite(u) & (x > piston_position + 1.0)
    if not np.isfinite(guess) or good.sum() < 4:
        return np.nan, np.nan, np.nan
    try:
        with warnings.catch_warnings():
            # the parameters' covariance is not used: the speed's error comes from the frames
            warnings.simplefilter("ignore", OptimizeWarning)
            (centre, width, plateau), _ = curve_fit(front_shape, x[good], u[good],
                                                    p0=(guess, 3.0, u_p), maxfev=2000)
    except RuntimeError:
        return np.nan, np.nan, np.nan
    if not (piston_position < centre < x[-1] and plateau > 0.0):
        return np.nan, np.nan, np.nan
    return float(centre), float(abs(width)), float(plateau)


def fit_speed(t, position):
    """Least-squares speed of position(t): (speed, standard error, intercept); NaN with fewer
    than 3 points or no spread in t."""
    t = np.asarray(t, dtype=float)
    position = np.asarray(position, dtype=float)
    if t.size < 3 or np.ptp(t) == 0.0:
        return np.nan, np.nan, np.nan
    coeffs, cov = np.polyfit(t, position, 1, cov=True)
    return float(coeffs[0]), float(np.sqrt(cov[0, 0])), float(coeffs[1])


def blocks_of(frames, blocks=BLOCKS):
    """`frames` (indices) split into `blocks` contiguous sub-windows of near-equal length."""
    return np.array_split(np.asarray(frames), blocks)


def block_error(block_means):
    """Standard error of a mean over a window from the means of its contiguous blocks:
    std / sqrt(n_blocks).  Frames a correlation time apart are not independent; blocks longer
    than that are, which the least-squares error over frames ignores."""
    values = np.asarray(block_means, dtype=float)
    values = values[np.isfinite(values)]
    if values.size < 2:
        return np.nan
    return float(np.std(values, ddof=1) / np.sqrt(values.size))


def steady_speed(t, position, blocks=BLOCKS):
    """Front speed over a window of frames with an error that accounts for correlated frames.

    t, position (F,): times and front positions of the window's frames.  Returns a dict:
      speed        least-squares slope over the whole window
      error        std / sqrt(blocks) of the slopes of `blocks` contiguous sub-windows
      block_speeds the sub-windows' slopes
      drift        change of the speed across the window (a line through the blocks' slopes
                   against their mid times, first to last block) / speed
      drift_error  its standard error, from the blocks' scatter about that line
      advancing    whether the position advances: speed above ADVANCE_SIGMAS errors
      plateau      whether the speed is steady: advancing, and |drift| within 3 drift_error
                   or below PLATEAU_TOLERANCE
    """
    t = np.asarray(t, dtype=float)
    position = np.asarray(position, dtype=float)
    speed = fit_speed(t, position)[0]
    parts = blocks_of(np.arange(t.size), blocks)
    slopes = np.array([fit_speed(t[b], position[b])[0] for b in parts])
    error = block_error(slopes)
    drift, drift_error, plateau = np.nan, np.nan, False
    advancing = bool(speed > ADVANCE_SIGMAS * error)  # False where either is NaN
    if np.isfinite(slopes).all() and np.isfinite(speed) and slopes.size >= 3:
        centres = np.array([t[b].mean() for b in parts])
        line = np.polyfit(centres, slopes, 1)
        trend = line[0]
        residual = slopes - np.polyval(line, centres)
        trend_error = np.sqrt(np.sum(residual**2) / (slopes.size - 2)
                              / np.sum((centres - centres.mean()) ** 2))
        span = centres[-1] - centres[0]
        drift = float(trend * span / speed)
        drift_error = float(trend_error * span / abs(speed))
        plateau = advancing and abs(drift) <= max(3.0 * drift_error, PLATEAU_TOLERANCE)
    return {"speed": speed, "error": error, "block_speeds": slopes, "drift": drift,
            "drift_error": drift_error, "advancing": advancing, "plateau": bool(plateau)}


def running_speed(t, position, span=15):
    """Slope of position(t) over a sliding window of `span` frames, centred (NaN where the
    window leaves the finite data).  t, position (F,); returns (F,)."""
    t = np.asarray(t, dtype=float)
    position = np.asarray(position, dtype=float)
    half = span // 2
    speed = np.full(t.size, np.nan)
    for k in range(half, t.size - half):
        part = slice(k - half, k + half + 1)
        if np.isfinite(position[part]).all():
            speed[k] = fit_speed(t[part], position[part])[0]
    return speed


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

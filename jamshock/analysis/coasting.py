"""Fronts after the driving stops: a piston run whose piston stood still from t_drive on
(`PistonParameters.drive_fraction`).

The paper contrasts its shocks, which "continue to propagate even after the driving stops", with
plowing fronts in frictional media, which "stop almost immediately".  Once the piston stops, the
front becomes a pulse: a rarefaction from the piston eats its back and, with dissipation, its
height falls.  The pulse is followed by its height u_peak(t), the largest bin mean of u_x, and
by its leading edge x_edge(t), where u_x falls to u_peak / 2 ahead of the peak (the level
follows the pulse as it decays; while the piston drives, u_peak ~ u_P and this is the u_P / 2
crossing the runs' fronts use).

Measured: the front position x_stop at t_drive; the front speed just before the stop and of
the coasting pulse after it; how far the edge travels while the pulse stays above
pulse_floor u_P, and whether it reached the end of the run's box first; and the decay of the
height with the distance travelled, u_peak / u_P = A exp(-(x_edge - x_stop) / l), fitted for the
decay length l.  Lengths in diameters, speeds in v_g.
"""

import numpy as np
import xarray as xr

from ..piston.online_front import pulse_edge


def pulse_track(velocity, x):
    """`piston.online_front.pulse_edge` of each frame: (u_peak, x_peak, x_edge), each (T,),
    from velocity (T, M), the bin means of u_x, and x (M,), the bin centres."""
    return tuple(np.array(column) for column in zip(*(pulse_edge(x, frame) for frame in velocity)))


def _alive(t, t_drive, height, floor, edge, end):
    """Frames from the stop up to the first whose pulse height (T,) is below floor, or up to
    the first whose edge (T,) has passed `end` (the pulse reached the end of the run's box);
    returns (alive (T,) bool, reached_end)."""
    after = t >= t_drive
    alive = after & (height >= floor)
    dead = np.flatnonzero(after & ~alive)
    if dead.size:
        alive &= np.arange(t.size) < dead[0]
    arrived = np.flatnonzero(alive & (edge >= end))
    if arrived.size:
        alive &= np.arange(t.size) <= arrived[0]
    return alive, bool(arrived.size)


def _slope(t, x):
    """Least-squares slope of x on t and its standard error (NaN with fewer than 3 points)."""
    if t.size < 3:
        return np.nan, np.nan
    design = np.vstack([t, np.ones_like(t)]).T
    coef, *_ = np.linalg.lstsq(design, x, rcond=None)
    residual = x - design @ coef
    dof = t.size - 2
    var = residual @ residual / dof / np.sum((t - t.mean()) ** 2)
    return float(coef[0]), float(np.sqrt(var))


def coasting_front(run, pulse_floor=0.1, stop_fraction=0.8):
    """The front of a run whose piston stopped at run.attrs["drive_time"], before and after.

    run: a piston run Dataset (`piston.run.run_piston`) with velocity_x (time, x), the series
    front_position_online, and the attributes u_p, drive_time and box_length.  Returns a
    Dataset: the track over the run's frames (u_peak, x_edge, x_peak: `pulse_track`) and
    x_stop (the edge at t_drive), v_drive (the front speed over the second half of the drive),
    v_coast and v_coast_err (the edge's speed over the first half of its coasting distance),
    distance (how far the edge went after t_drive while u_peak >= pulse_floor u_P),
    reached_end (1 if the edge passed stop_fraction of the box before the pulse died), peak_end
    (u_peak / u_P at the last frame it was alive), decay_length and decay_length_err (l of
    u_peak / u_P = A exp(-(x_edge - x_stop) / l) over the coasting frames; inf where the height
    does not fall)."""
    t = run.time.values
    x = run.x.values
    u_p = float(run.attrs["u_p"])
    t_drive = float(run.attrs["drive_time"])
    length = float(run.attrs["box_length"])
    u_peak, x_peak, x_edge = pulse_track(run.velocity_x.values, x)
    front = run.front_position_online.values
    driven = (t >= 0.5 * t_drive) & (t <= t_drive) & np.isfinite(front)
    v_drive, _ = _slope(t[driven], front[driven])
    after = t >= t_drive
    first = int(np.flatnonzero(after)[0])
    x_stop = float(x_edge[first])
    alive, reached_end = _alive(t, t_drive, u_peak, pulse_floor * u_p, x_edge, stop_fraction * length)
    last = int(np.flatnonzero(alive)[-1]) if alive.any() else first
    travelled = x_edge[last] - x_stop
    early = alive & (x_edge - x_stop <= 0.5 * max(travelled, 0.0))
    v_coast, v_coast_err = _slope(t[early], x_edge[early])
    decay, decay_err = np.nan, np.nan
    if alive.sum() >= 3:
        slope, slope_err = _slope(x_edge[alive] - x_stop, np.log(u_peak[alive] / u_p))
        decay = np.inf if slope >= 0.0 else -1.0 / slope
        decay_err = slope_err / slope**2 if slope < 0.0 else np.nan
    scalar = {
        "x_stop": (x_stop, "front position (the pulse's leading edge) when the piston stops", "diameter"),
        "v_drive": (v_drive, "front speed over the second half of the drive", "v_g"),
        "v_coast": (v_coast, "speed of the pulse's edge over the first half of its coasting distance", "v_g"),
        "v_coast_err": (v_coast_err, "standard error of v_coast", "v_g"),
        "distance": (travelled, "distance the edge travels after the stop while u_peak >= pulse_floor u_P",
                     "diameter"),
        "reached_end": (int(reached_end), "1 if the edge passed stop_fraction of the box before the pulse died", "1"),
        "peak_end": (u_peak[last] / u_p, "u_peak / u_P at the last frame the pulse was alive", "1"),
        "decay_length": (decay, "l of u_peak / u_P = A exp(-(x_edge - x_stop) / l) after the stop (inf: no decay)",
                         "diameter"),
        "decay_length_err": (decay_err, "standard error of decay_length", "diameter"),
    }
    data = {name: ((), value, {"long_name": long, "units": units}) for name, (value, long, units) in scalar.items()}
    data.update({
        "u_peak": ("time", u_peak / u_p, {"long_name": "height of the pulse, the largest bin mean of u_x, over u_P",
                                          "units": "1"}),
        "x_edge": ("time", x_edge, {"long_name": "leading edge of the pulse, where u_x falls to u_peak / 2",
                                    "units": "diameter"}),
        "x_peak": ("time", x_peak, {"long_name": "bin centre of the pulse's peak", "units": "diameter"}),
    })
    ds = xr.Dataset(data, coords={"time": run.time})
    ds.attrs.update(drive_time=t_drive, u_p=u_p, pulse_floor=pulse_floor, end=stop_fraction * length)
    return ds


def height_against_distance(front, grid):
    """The coasting pulse's height u_peak / u_P against the distance its edge has travelled
    since the stop, x_edge - x_stop, interpolated onto `grid` (diameters, ascending): NaN beyond
    the distance it reached alive.  front: a `coasting_front` Dataset."""
    alive, _ = _alive(front.time.values, front.attrs["drive_time"], front.u_peak.values,
                      front.attrs["pulse_floor"], front.x_edge.values, front.attrs["end"])
    travelled = np.maximum.accumulate(front.x_edge.values[alive] - float(front.x_stop))
    height = front.u_peak.values[alive]
    out = np.interp(grid, travelled, height) if travelled.size else np.full(grid.size, np.nan)
    out[(grid > float(front.distance)) | (grid < 0.0)] = np.nan
    return out

"""Fronts after the driving stops: a piston run whose piston stood still from t_drive on
(`PistonParameters.drive_fraction`).

The paper contrasts its shocks, which "continue to propagate even after the driving stops", with
plowing fronts in frictional media, which "stop almost immediately".  Once the piston stops, the
front becomes a pulse: a rarefaction from the piston eats its back and, with dissipation, its
height falls.  The pulse is followed by its height u_peak(t), the largest running mean of u_x over three bins, and
by its leading edge x_edge(t), where u_x last falls to u_peak / 2 (the level follows the pulse
as it decays; while the piston drives, u_peak ~ u_P and this is the u_P / 2 crossing the runs'
fronts use): `piston.online_front.pulse_edge`.

Measured: the front position x_stop at t_drive; the front speed just before the stop and of
the coasting pulse after it; how far the edge travels while the pulse stays above
pulse_floor u_P, and whether it died or reached the end of the run's box first; and the decay
of the height with the distance travelled, u_peak / u_P = A exp(-k (x_edge - x_stop)), fitted
for the rate k (a rate, so that seeds whose height does not fall, k <= 0, average with the
rest).  Lengths in diameters, speeds in v_g.
"""

import numpy as np
import xarray as xr

from ..piston.online_front import pulse_edge
from .locate import fit_speed


def pulse_track(velocity, x):
    """`piston.online_front.pulse_edge` of each frame: (u_peak, x_peak, x_edge), each (T,),
    from velocity (T, M), the bin means of u_x, and x (M,), the bin centres."""
    return tuple(np.array(column) for column in zip(*(pulse_edge(x, frame) for frame in velocity)))


def _alive(t, t_drive, height, floor, edge, end):
    """Frames from the stop up to the first whose pulse height (T,) is below floor (it died),
    or up to the first whose edge (T,) has passed `end` (it reached the end of the run's box).
    Returns (alive (T,) bool, died, reached_end); neither: the run ended first (censored)."""
    after = t >= t_drive
    alive = after & (height >= floor)
    dead = np.flatnonzero(after & ~alive)
    if dead.size:
        alive &= np.arange(t.size) < dead[0]
    arrived = np.flatnonzero(alive & (edge >= end))
    if arrived.size:
        alive &= np.arange(t.size) <= arrived[0]
    return alive, bool(dead.size) and not arrived.size, bool(arrived.size)


#: coasting_front's scalars: name -> (long name, units)
MEASURES = {
    "x_stop": ("front position (the pulse's leading edge) when the piston stops", "diameter"),
    "v_drive": ("front speed over the second half of the drive", "v_g"),
    "v_coast": ("speed of the pulse's edge over the first half of its path after the stop", "v_g"),
    "v_coast_err": ("standard error of v_coast", "v_g"),
    "distance": ("furthest the edge got after the stop while the pulse lived (a lower bound unless it died)",
                 "diameter"),
    "died": ("1 if the pulse's height fell below pulse_floor u_P before its edge reached the end", "1"),
    "reached_end": ("1 if the edge passed stop_fraction of the box while the pulse lived", "1"),
    "peak_end": ("u_peak / u_P at the last frame the pulse was alive", "1"),
    "decay_rate": ("k of u_peak / u_P = A exp(-k (x_edge - x_stop)) after the stop (0 or below: no decay)",
                   "1 / diameter"),
    "decay_rate_err": ("standard error of decay_rate", "1 / diameter"),
}


def coasting_front(run, pulse_floor=0.1, stop_fraction=0.8):
    """The front of a run whose piston stopped at run.attrs["drive_time"], before and after.

    run: a piston run Dataset (`piston.run.run_piston`) with velocity_x (time, x), the series
    front_position_online, and the attributes u_p, drive_time and box_length.  Returns a
    Dataset: the track over the run's frames (u_peak, x_edge, x_peak: `pulse_track`) and the
    scalars of MEASURES: the edge at t_drive; the front's speed over the second half of the
    drive (v_drive) and the edge's over the first half of its path after the stop (v_coast);
    how far the edge got while the pulse lived, and whether it died (height below pulse_floor
    u_P) or reached stop_fraction of the box first (neither: the run ended before, and distance
    is a lower bound); the height at its last frame alive; and the decay rate k of its height
    with the distance travelled (1 / k is a decay length).  All NaN where no frame follows the
    stop."""
    t = run.time.values
    x = run.x.values
    u_p = float(run.attrs["u_p"])
    t_drive = float(run.attrs["drive_time"])
    length = float(run.attrs["box_length"])
    u_peak, x_peak, x_edge = pulse_track(run.velocity_x.values, x)
    front = run.front_position_online.values
    driven = (t >= 0.5 * t_drive) & (t <= t_drive) & np.isfinite(front)
    values = dict.fromkeys(MEASURES, np.nan)
    values["v_drive"] = fit_speed(t[driven], front[driven])[0]
    after = np.flatnonzero(t >= t_drive)
    if after.size:
        x_stop = float(x_edge[after[0]])
        alive, died, reached_end = _alive(t, t_drive, u_peak, pulse_floor * u_p, x_edge, stop_fraction * length)
        # how far the edge has got: its furthest position so far, so that a frame whose edge
        # falls back (noise as the pulse dies) neither shortens the path nor reorders it
        reach = np.fmax.accumulate(np.where(alive, x_edge, np.nan)) - x_stop
        values.update(x_stop=x_stop, died=float(died), reached_end=float(reached_end))
        if alive.any():
            travelled = float(np.nanmax(reach))
            early = alive & (reach <= 0.5 * travelled)
            values["v_coast"], values["v_coast_err"], _ = fit_speed(t[early], x_edge[early])
            slope, slope_err, _ = fit_speed(reach[alive], np.log(u_peak[alive] / u_p))
            values.update(distance=travelled, peak_end=float(u_peak[alive][-1] / u_p),
                          decay_rate=-slope, decay_rate_err=slope_err)
    data = {name: ((), float(values[name]), {"long_name": long, "units": units})
            for name, (long, units) in MEASURES.items()}
    data.update({
        "u_peak": ("time", u_peak / u_p, {"long_name": "height of the pulse, the largest running mean of u_x "
                                                       "over three bins, over u_P", "units": "1"}),
        "x_edge": ("time", x_edge, {"long_name": "leading edge of the pulse, where u_x last falls to u_peak / 2",
                                    "units": "diameter"}),
        "x_peak": ("time", x_peak, {"long_name": "centre of the pulse's highest window of bins", "units": "diameter"}),
    })
    ds = xr.Dataset(data, coords={"time": run.time})
    ds.attrs.update(drive_time=t_drive, u_p=u_p, pulse_floor=pulse_floor, end=stop_fraction * length)
    return ds


def height_against_distance(front, grid):
    """The coasting pulse's height u_peak / u_P against the distance its edge has travelled
    since the stop, x_edge - x_stop, interpolated onto `grid` (diameters, ascending): NaN beyond
    the distance it reached alive.  front: a `coasting_front` Dataset."""
    alive, _, _ = _alive(front.time.values, front.attrs["drive_time"], front.u_peak.values,
                         front.attrs["pulse_floor"], front.x_edge.values, front.attrs["end"])
    travelled = np.maximum.accumulate(front.x_edge.values[alive] - float(front.x_stop))
    height = front.u_peak.values[alive]
    out = np.interp(grid, travelled, height) if travelled.size else np.full(grid.size, np.nan)
    out[(grid > float(front.distance)) | (grid < 0.0)] = np.nan
    return out

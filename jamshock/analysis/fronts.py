"""Front measurements from a piston run's y-averaged profiles (the `fronts` rule).

From the fields u(x, t), delta(x, t), sigma_xx(x, t) and energies per grain recorded by
`piston.run.run_piston`:
  front_position(t), front_width(t), front_plateau(t)
                              centre, width and plateau of the fitted front shape
                              (`locate.fitted_front`)
  front_speed(t)              running slope of front_position over 15 frames
  v_s, v_s_err                speed of the fitted centre over the steady window; the error from
                              the spread over sub-windows (`locate.steady_speed`); v_s is NaN
                              where the centre does not advance (no front)
  plateau                     whether v_S(t) is steady over the window (`locate.steady_speed`)
  v_s_crossing, v_s_integral  the same fit for the u_P / 2 crossing and the integral front
  delta_s                     mean contact overlap of the material shocked inside the steady
                              window, `margin` front widths behind the front: delta0 plus its
                              rise over the same material's overlap at t = 0
  piston_stress               mean piston force / W over the steady window
  kinetic_energy, potential_energy  per grain, same material (the potential energy as its rise
                              over the same material's value at t = 0)
  contact_stress, kinetic_stress  sigma_xx of the same material split into the contacts' virial
                              and the velocity fluctuations' rho <dv_x^2>: their sum is the
                              momentum flux the Rankine-Hugoniot balance holds
  fluctuation_kinetic_energy  per grain, about each bin's mass-weighted mean velocity: the part
                              of the piston's work that went into random motion
"""

import numpy as np
import xarray as xr

from ..piston.online_front import front_position, past_startup
from ..units import box_cross_section
from .locate import (
    block_error,
    blocks_of,
    fitted_front,
    integral_front_position,
    material_origin,
    running_speed,
    steady_speed,
    steady_window,
)


def fitted_fronts(run):
    """(centre, width, plateau) of the fitted front shape at every frame of a run, each (T,)."""
    x = run.x.values
    u_p = float(run.attrs["u_p"])
    fits = [fitted_front(x, u, xp, u_p)
            for u, xp in zip(run.velocity_x.values, run.piston_position.values)]
    return tuple(np.array(column) for column in zip(*fits))


def shocked_in_window(x, t, steady, centre, width, u_p, margin):
    """(T, M) mask of the bins holding material that the front passed inside the steady window
    and that lies more than `margin` front widths behind it.

    The material at the front's centre when the window opens (t_a) moves with u_P after, so at
    t it sits at centre(t_a) + u_P (t - t_a); the front is `margin` widths ahead of its own
    rear."""
    mask = np.zeros((t.size, x.size), dtype=bool)
    frames = np.flatnonzero(steady)
    if frames.size == 0:
        return mask
    first = frames[0]
    for k in frames:
        rear = centre[first] + u_p * (t[k] - t[first])
        mask[k] = (x > rear) & (x < centre[k] - margin * width[k])
    return mask


#: behind-front means of recorded fields, by the name they get
STRESS_SPLIT = {"contact_stress": "stress_xx", "kinetic_stress": "kinetic_stress_xx",
                "fluctuation_kinetic_energy": "fluctuation_kinetic_energy"}


def _window_mean(values, mask, frames):
    """Mean of values[mask] pooled over `frames`, and its error from contiguous blocks."""
    def pooled(part):
        chosen = values[part][mask[part]]
        chosen = chosen[np.isfinite(chosen)]
        return float(chosen.mean()) if chosen.size else np.nan
    return pooled(frames), block_error([pooled(b) for b in blocks_of(frames)])


def _rise(field, x, t, u_p, v_s):
    """field(x, t) minus the same material's value at t = 0, (T, M)."""
    origin = material_origin(x[None, :], t[:, None], u_p, v_s)
    return field - np.interp(origin, x, field[0])


def measure_front(run, window=(0.3, 0.75), margin=2.0):
    """Front measurements of one run (an xarray Dataset from `run_piston`), as a Dataset.

    window: fractions of the box length the fitted front centre lies in (the steady window);
    margin: front widths kept between the averaged material and the front's centre."""
    x = run.x.values
    t = run.time.values
    u_p = float(run.attrs["u_p"])
    length = float(run.attrs["box_length"])
    width = float(run.attrs["box_width"])
    cross_section = box_cross_section(run.attrs)
    velocity = run.velocity_x.values
    piston = run.piston_position.values
    centre, front_width, plateau = fitted_fronts(run)
    crossing = np.array([front_position(x, u, u_p) for u in velocity])
    integral = np.array([integral_front_position(x, u, xp, u_p) for u, xp in zip(velocity, piston)])
    steady = steady_window(centre, length, window)
    frames = np.flatnonzero(steady)
    after_startup = np.array([past_startup(f, length) for f in run.front_position_online.values])
    speed = steady_speed(t[steady], centre[steady])
    v_s = speed["speed"] if speed["advancing"] else np.nan  # a centre that stands still is no front's
    crossing_speed = steady_speed(t[steady], crossing[steady])
    integral_speed = steady_speed(t[steady], integral[steady])
    delta0 = float(run.attrs["delta0"])
    behind = shocked_in_window(x, t, steady, centre, front_width, u_p, margin)
    if np.isfinite(v_s) and behind.any():
        rise, rise_err = _window_mean(_rise(run.overlap.values, x, t, u_p, v_s), behind, frames)
        kinetic = _window_mean(run.kinetic_energy.values, behind, frames)
        potential = _window_mean(_rise(run.potential_energy.values, x, t, u_p, v_s), behind, frames)
        split = {name: _window_mean(run[field].values, behind, frames) for name, field in STRESS_SPLIT.items()}
    else:
        rise, rise_err = np.nan, np.nan
        kinetic = potential = (np.nan, np.nan)
        split = {name: (np.nan, np.nan) for name in STRESS_SPLIT}
    stress = (float(np.mean(run.piston_force.values[steady]) / cross_section) if steady.any() else np.nan,
              block_error([np.mean(run.piston_force.values[b]) / cross_section for b in blocks_of(frames)])
              if frames.size else np.nan)

    scalars = {
        "u_p": (u_p, "piston speed u_P", "v_g"),
        "v_s": (v_s, "front speed v_S: fit of the fitted front centre over the steady window (NaN "
                "where it is not 3 standard errors above 0: no front advances)", "v_g"),
        "v_s_err": (speed["error"], "standard error of v_S from the spread of the speeds of "
                    "contiguous sub-windows", "v_g"),
        "v_s_drift": (speed["drift"], "change of v_S(t) across the steady window (a line through "
                      "the sub-windows' speeds, first to last) over v_S", "1"),
        "v_s_drift_err": (speed["drift_error"], "standard error of v_s_drift", "1"),
        "plateau": (int(speed["plateau"]), "v_S(t) steady over the window: 1, else 0", "1"),
        "v_s_crossing": (crossing_speed["speed"], "front speed from the u_P/2 crossing of u(x)", "v_g"),
        "v_s_crossing_err": (crossing_speed["error"], "standard error of v_s_crossing (sub-windows)", "v_g"),
        "v_s_integral": (integral_speed["speed"], "front speed from the integral front position", "v_g"),
        "v_s_integral_err": (integral_speed["error"], "standard error of v_s_integral (sub-windows)", "v_g"),
        "front_width_mean": (float(np.mean(front_width[steady])) if steady.any() else np.nan,
                             "mean fitted front width over the steady window", "diameter"),
        "delta_s": (delta0 + rise,
                    "mean contact overlap of the material shocked inside the steady window: "
                    "delta0 plus its rise over the same material at t = 0", "diameter"),
        "delta_s_err": (rise_err, "standard error of delta_s (sub-windows)", "diameter"),
        "piston_stress": (stress[0], "mean piston force per width over the steady window", "E*"),
        "piston_stress_err": (stress[1], "standard error of piston_stress (sub-windows)", "E*"),
        "kinetic_energy": (kinetic[0], "kinetic energy per grain behind the front", "E* diameter^2"),
        "kinetic_energy_err": (kinetic[1], "standard error of kinetic_energy (sub-windows)",
                               "E* diameter^2"),
        "potential_energy": (potential[0],
                             "potential energy per grain behind the front, rise over t = 0",
                             "E* diameter^2"),
        "potential_energy_err": (potential[1], "standard error of potential_energy (sub-windows)",
                                 "E* diameter^2"),
        "contact_stress": (split["contact_stress"][0], "contact (virial) stress sigma_xx behind the front", "E*"),
        "contact_stress_err": (split["contact_stress"][1], "standard error of contact_stress (sub-windows)", "E*"),
        "kinetic_stress": (split["kinetic_stress"][0], "kinetic stress rho <dv_x^2> of the velocity fluctuations "
                           "behind the front", "E*"),
        "kinetic_stress_err": (split["kinetic_stress"][1], "standard error of kinetic_stress (sub-windows)", "E*"),
        "fluctuation_kinetic_energy": (split["fluctuation_kinetic_energy"][0], "kinetic energy per grain of the "
                                       "velocity fluctuations behind the front", "E* diameter^2"),
        "fluctuation_kinetic_energy_err": (split["fluctuation_kinetic_energy"][1],
                                           "standard error of fluctuation_kinetic_energy (sub-windows)", "E* diameter^2"),
        "averaged_bins": (int(behind.sum()), "(frame, bin) samples averaged for delta_s and the "
                          "energies", "1"),
        "steady_frames": (int(steady.sum()), "frames in the steady window", "1"),
        "energy_error_max": (float(np.abs(run.energy_error.values[after_startup]).max(initial=0.0)),
                             "largest energy budget error of the run after the start-up, "
                             "relative to the energy moved (piston.checks.budget_error)", "1"),
    }
    ds = xr.Dataset(
        {name: ((), value, {"long_name": ln, "units": units}) for name, (value, ln, units) in scalars.items()},
    )
    series = {
        "front_position": (centre, "centre of the fitted front shape", "diameter"),
        "front_width": (front_width, "width of the fitted front shape", "diameter"),
        "front_plateau": (plateau, "plateau of the fitted front shape", "v_g"),
        "front_speed": (running_speed(t, centre), "running front speed v_S(t): slope of "
                        "front_position over 15 frames", "v_g"),
        "front_position_crossing": (crossing, "u_P/2 crossing of u(x)", "diameter"),
        "front_position_integral": (integral, "x_p + int u dx / u_P", "diameter"),
        "steady": (steady.astype(np.int8), "frame in the steady window (1) or not (0)", "1"),
    }
    for name, (values, ln, units) in series.items():
        ds[name] = ("time", values, {"long_name": ln, "units": units})
    ds = ds.assign_coords(time=("time", t, dict(run.time.attrs)))
    ds.attrs.update({"window": np.asarray(window, dtype=float), "margin": margin,
                     "delta0": delta0, "box_length": length, "box_width": width,
                     **{k: run.attrs[k] for k in ("box_depth",) if k in run.attrs}})
    return ds


def comoving_profile(run, window=(0.3, 0.75), behind=40.0, spacing=0.25):
    """u/u_P against xi = x - x_front, averaged over the frames of the steady window.

    Averaging in the front's frame keeps what moves with the front (the coherent oscillation of
    a lattice's planes) and washes out grain-scale noise.  Returns (xi, mean u/u_P); xi spans
    [-behind, 5] diameters.
    """
    x = run.x.values
    u_p = float(run.attrs["u_p"])
    velocity = run.velocity_x.values
    crossing = np.array([front_position(x, u, u_p) for u in velocity])
    steady = steady_window(crossing, float(run.attrs["box_length"]), window)
    xi = np.arange(-behind, 5.0 + spacing, spacing)
    rows = []
    for k in np.flatnonzero(steady):
        ok = np.isfinite(velocity[k]) & (x > run.piston_position.values[k])
        rows.append(np.interp(xi + crossing[k], x[ok], velocity[k][ok] / u_p, left=np.nan, right=0.0))
    return xi, (np.nanmean(rows, axis=0) if rows else np.full(xi.size, np.nan))


def velocity_overshoot(run, window=(0.3, 0.75), margin=1.0, behind=40.0):
    """Peak of the co-moving mean u/u_P behind the front, minus 1 (0 for a monotonic front)."""
    xi, mean = comoving_profile(run, window, behind)
    rear = xi < -margin
    return float(np.nanmax(mean[rear]) - 1.0) if np.isfinite(mean[rear]).any() else np.nan

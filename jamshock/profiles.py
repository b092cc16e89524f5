"""Front measurements from a piston run's y-averaged profiles (the `fronts` stage).

From the fields u(x, t), delta(x, t), sigma_xx(x, t) and energies per grain recorded by
`piston.run_piston`:
  front_position(t)           u_P / 2 crossing of u(x)
  front_position_integral(t)  x_p + int u dx / u_P
  v_s, v_s_err                least-squares speed of the crossing over the steady window
  delta_s                     mean contact overlap behind the front, measured as delta0 plus its
                              rise over the same material's overlap at t = 0
  piston_stress               mean piston force / W over the steady window
  kinetic_energy, potential_energy  per grain behind the front (the potential energy as its
                              rise over the same material's value at t = 0), window average
"""

import numpy as np
import xarray as xr

from .fronts import (
    fit_speed,
    front_position,
    integral_front_position,
    material_origin,
    steady_window,
)


def _behind(x, piston, front, margin):
    return (x > piston + margin) & (x < front - margin)


def _baseline(initial, x, mask, t, u_p, v_s):
    """Mean of the t = 0 profile over where the material in `mask` came from."""
    origin = material_origin(x[mask], t, u_p, v_s)
    return float(np.nanmean(np.interp(origin, x, initial)))


def measure_front(run, window=(0.3, 0.75), margin=3.0):
    """Front measurements of one run (an xarray Dataset from `run_piston`), as a Dataset."""
    x = run.x.values
    t = run.time.values
    u_p = float(run.attrs["u_p"])
    length = float(run.attrs["box_length"])
    width = float(run.attrs["box_width"])
    velocity = run.velocity_x.values
    piston = run.piston_position.values
    crossing = np.array([front_position(x, u, u_p) for u in velocity])
    integral = np.array([integral_front_position(x, u, xp, u_p) for u, xp in zip(velocity, piston)])
    steady = steady_window(crossing, length, window)
    v_s, v_s_err, _ = fit_speed(t[steady], crossing[steady])
    v_int, v_int_err, _ = fit_speed(t[steady], integral[steady])
    overlap0 = run.overlap.values[0]
    potential0 = run.potential_energy.values[0]
    rise, kinetic, potential = [], [], []
    for k in np.flatnonzero(steady) if np.isfinite(v_s) else []:
        mask = _behind(x, piston[k], crossing[k], margin)
        if mask.sum() < 2:
            continue
        rise.append(np.nanmean(run.overlap.values[k][mask]) - _baseline(overlap0, x, mask, t[k], u_p, v_s))
        kinetic.append(np.nanmean(run.kinetic_energy.values[k][mask]))
        potential.append(np.nanmean(run.potential_energy.values[k][mask])
                         - _baseline(potential0, x, mask, t[k], u_p, v_s))
    delta0 = float(run.attrs["delta0"])

    def mean(values):
        return float(np.mean(values)) if len(values) else np.nan

    scalars = {
        "u_p": (u_p, "piston speed u_P", "v_g"),
        "v_s": (v_s, "front speed v_S: fit of the u_P/2 crossing over the steady window", "v_g"),
        "v_s_err": (v_s_err, "standard error of v_S from the fit", "v_g"),
        "v_s_integral": (v_int, "front speed from the integral front position", "v_g"),
        "v_s_integral_err": (v_int_err, "standard error of v_s_integral", "v_g"),
        "delta_s": (delta0 + mean(rise),
                    "mean contact overlap behind the front: delta0 plus its rise over the same "
                    "material at t = 0", "diameter"),
        "piston_stress": (float(np.mean(run.piston_force.values[steady]) / width) if steady.any() else np.nan,
                          "mean piston force per width over the steady window", "E*"),
        "kinetic_energy": (mean(kinetic), "kinetic energy per grain behind the front", "E* diameter^2"),
        "potential_energy": (mean(potential),
                             "potential energy per grain behind the front, rise over t = 0",
                             "E* diameter^2"),
        "steady_frames": (int(steady.sum()), "frames in the steady window", "1"),
        "energy_error_max": (float(np.abs(run.energy_error.values).max()),
                             "largest relative energy budget error of the run", "1"),
    }
    ds = xr.Dataset(
        {name: ((), value, {"long_name": ln, "units": units}) for name, (value, ln, units) in scalars.items()},
    )
    ds["front_position"] = ("time", crossing, {"long_name": "u_P/2 crossing of u(x)", "units": "diameter"})
    ds["front_position_integral"] = ("time", integral,
                                     {"long_name": "x_p + int u dx / u_P", "units": "diameter"})
    ds["steady"] = ("time", steady.astype(np.int8),
                    {"long_name": "frame in the steady window (1) or not (0)", "units": "1"})
    ds = ds.assign_coords(time=("time", t, dict(run.time.attrs)))
    ds.attrs.update({"window": np.asarray(window, dtype=float), "margin": margin,
                     "delta0": delta0, "box_length": length, "box_width": width})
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

"""Checks of the runs behind the verdicts: steady fronts, the front locators, the energy budget,
the momentum balance and the rattlers.

A weak wave does not set the rattlers moving: they sit in their cages until a cage wall
reaches them.  So the wave carries the load-bearing mass rho_lb = (1 - f_m) rho0 (f_m: the
rattlers' mass fraction), not rho0, and
  v_S(0) = sqrt(M / rho_lb) = c_M sqrt(rho0 / rho_lb)            (c_M = sqrt(M / rho0))
  (sigma_piston - sigma_xx,0) / (rho0 v_S u_P) = rho_lb / rho0   (Rankine-Hugoniot momentum)
at weak u_P.  `run_validity` sets these corrections beside the measured values.
"""

import warnings

import numpy as np
import xarray as xr

from .scaling import weak_ratios

#: what became of each run the config asked for (`run_status`), as CF flags
RUN_STATUS = {
    "not_run": "its model strain exceeds shock.strain_max: never run",
    "no_front": "run, but no front speed measured",
    "outside_hertz": "strain u_P/v_S above scaling.strain_max: kept, left out of every fit",
    "no_plateau": "v_S(t) without a plateau: left out of the fits (a weak run still enters v_S(0))",
    "used": "used by the fits",
}
NO_PLATEAU = list(RUN_STATUS).index("no_plateau")


def run_status(shocks, strain_max):
    """The RUN_STATUS code (its index) of every run over (delta0, seed, up_ratio): each run
    the config lists has exactly one."""
    run = np.isfinite(shocks.u_p.values)
    measured = run & np.isfinite(shocks.v_s.values)
    with np.errstate(invalid="ignore", divide="ignore"):
        inside = measured & (shocks.u_p.values / shocks.v_s.values <= strain_max)
    steady = shocks.plateau.values == 1
    return np.select([~run, ~measured, ~inside, ~steady], [0, 1, 2, 3], default=4).astype(np.int8)


def momentum_ratio(shocks, density):
    """(sigma_piston - sigma_xx,0) / (density v_S u_P) per run: 1 if the front carries
    `density` (delta0, seed) at u_P (momentum balance across a steady front)."""
    return ((shocks.piston_stress - shocks.stress0_xx) / (density * shocks.v_s * shocks.u_p)).values


def run_validity(shocks, weak_max, strain_max):
    """A Dataset of the run checks over (delta0, seed, up_ratio) of a collected shocks dataset
    (the `collect` rule's), for the scaling file and the report."""
    ratios = shocks.up_ratio.values
    weak = weak_ratios(ratios, weak_max)
    status = run_status(shocks, strain_max)
    steady = shocks.plateau.values == 1
    load_bearing = (shocks.density_load_bearing / shocks.density0).values
    correction = np.sqrt(1.0 / load_bearing)
    # every measured weak run, as v_S(0) takes them (analysis.scaling.weak_limit)
    weak_speed = np.nanmean(shocks.v_s.values[:, :, weak], axis=2)
    momentum = np.where(steady, momentum_ratio(shocks, shocks.density0), np.nan)
    momentum_lb = np.where(steady, momentum_ratio(shocks, shocks.density_load_bearing), np.nan)

    def per_ratio(values):
        return np.nanmedian(values.reshape(-1, ratios.size), axis=0)

    crossing = shocks.v_s_crossing.values / shocks.v_s.values
    integral = shocks.v_s_integral.values / shocks.v_s.values
    d2, d3 = ("delta0", "seed"), ("delta0", "seed", "up_ratio")
    v = {
        "run_status": (d3, status, "what became of the run (flag_meanings)", "1"),
        "runs_not_steady": ((), int((status == NO_PLATEAU).sum()),
                            "runs in Hertz's range whose v_S(t) has no plateau over the steady "
                            "window (left out of the fits)", "1"),
        "v_s_drift_abs_median": ((), float(np.nanmedian(np.abs(shocks.v_s_drift.values))),
                                 "median |change of v_S(t) across the steady window| / v_S", "1"),
        "v_s_err_relative_median": ((), float(np.nanmedian(shocks.v_s_err.values / shocks.v_s.values)),
                                    "median error of v_S over v_S (sub-window spread)", "1"),
        "energy_error_max_per_ratio": ("up_ratio", np.nanmax(
            shocks.energy_error_max.values.reshape(-1, ratios.size), axis=0),
            "largest energy budget error after the start-up, relative to the energy moved", "1"),
        "v_s_crossing_over_v_s": ("up_ratio", per_ratio(crossing),
                                  "median v_S of the u_P/2 crossing over v_S of the fitted centre", "1"),
        "v_s_integral_over_v_s": ("up_ratio", per_ratio(integral),
                                  "median v_S of the integral front over v_S of the fitted centre", "1"),
        "locator_difference_over_error": ("up_ratio", per_ratio(
            np.abs(shocks.v_s_crossing.values - shocks.v_s.values) / shocks.v_s_err.values),
            "median |v_S(crossing) - v_S(centre)| over the error of v_S", "1"),
        "front_width_median": ("up_ratio", per_ratio(shocks.front_width_mean.values),
                               "median fitted front width over the steady window", "diameter"),
        "momentum_ratio": (d3, momentum, "(sigma_piston - sigma_xx,0) / (rho0 v_S u_P)", "1"),
        "momentum_ratio_load_bearing": (d3, momentum_lb,
                                        "(sigma_piston - sigma_xx,0) / (rho_lb v_S u_P): load-bearing mass", "1"),
        "momentum_ratio_median": ("up_ratio", per_ratio(momentum), "median momentum ratio over packings", "1"),
        "momentum_ratio_load_bearing_median": ("up_ratio", per_ratio(momentum_lb),
                                               "median momentum ratio with the load-bearing mass", "1"),
        "rattler_fraction_mean": ("delta0", np.nanmean(shocks.rattler_fraction.values, axis=1),
                                  "rattler fraction, mean over seeds", "1"),
        "load_bearing_density_ratio": (d2, load_bearing, "rho_lb / rho0: the predicted weak momentum ratio", "1"),
        "rattler_speed_correction": (d2, correction, "sqrt(rho0 / rho_lb): predicted v_S(0) / c_M", "1"),
        "v_s_weak_over_c_modulus": (d2, weak_speed / shocks.c_modulus.values,
                                    f"mean v_S of the runs with u_P/u_P*_est <= {weak_max:g}, over c_M", "1"),
        "v_s_weak_over_c_load_bearing": (d2, weak_speed / (shocks.c_modulus.values * correction),
                                         "the same over c_M sqrt(rho0 / rho_lb)", "1"),
        "delta0_load_bearing_over_delta0": (d2, (shocks.delta0_load_bearing / shocks.delta0_measured).values,
                                            "mean overlap of load-bearing contacts over delta0", "1"),
    }
    for k, (name, meaning) in enumerate(RUN_STATUS.items()):
        flagged = status == k
        v[f"runs_{name}"] = ((), int(flagged.sum()), f"runs: {meaning}", "1")
        v[f"runs_{name}_per_ratio"] = ("up_ratio", flagged.sum(axis=(0, 1)), f"runs per u_P ratio: {meaning}", "1")
        v[f"runs_{name}_per_seed"] = ("seed", flagged.sum(axis=(0, 2)), f"runs per seed: {meaning}", "1")
    # the weak fronts' v_S(t) across packings: a systematic trend of linear waves (broadening,
    # attenuation) would give the drifts one sign; a path through the disorder, both
    weak_drift = np.where(np.isfinite(shocks.v_s.values), shocks.v_s_drift.values, np.nan)[:, :, weak]
    finite = weak_drift[np.isfinite(weak_drift)]
    with np.errstate(invalid="ignore"), warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        per_packing = np.nanmean(weak_drift, axis=2)
    per_packing = per_packing[np.isfinite(per_packing)]
    v["weak_drift_mean"] = ((), float(per_packing.mean()) if per_packing.size else np.nan,
                            "change of v_S(t) across the window over v_S, weak runs, mean over packings", "1")
    v["weak_drift_mean_err"] = ((), float(per_packing.std(ddof=1) / np.sqrt(per_packing.size))
                                if per_packing.size > 1 else np.nan, "standard error of weak_drift_mean", "1")
    v["weak_drift_rms"] = ((), float(np.sqrt(np.mean(finite**2))) if finite.size else np.nan,
                           "root mean square of the weak runs' change of v_S(t) across the window", "1")
    v["weak_drift_error_median"] = ((), float(np.nanmedian(shocks.v_s_drift_err.values[:, :, weak])),
                                    "median error of that change that the plateau test assumes (one run's sub-windows)", "1")
    ds = xr.Dataset({name: (dims, value, {"long_name": ln, "units": units})
                     for name, (dims, value, ln, units) in v.items()},
                    coords={name: shocks[name] for name in ("delta0", "seed", "up_ratio")})
    ds.run_status.attrs.update(flag_values=np.arange(len(RUN_STATUS), dtype=np.int8),
                               flag_meanings=" ".join(RUN_STATUS))
    return ds

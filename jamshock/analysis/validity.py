"""Checks of the runs behind the verdicts: steady fronts, the front locators, the energy budget,
the momentum balance and the rattlers.

A weak wave does not set the rattlers moving: they sit in their cages until a cage wall
reaches them.  So the wave carries the load-bearing mass rho_lb = (1 - f_m) rho0 (f_m: the
rattlers' mass fraction), not rho0, and
  v_S(0) = sqrt(M / rho_lb) = c_M sqrt(rho0 / rho_lb)            (c_M = sqrt(M / rho0))
  (sigma_piston - sigma_xx,0) / (rho0 v_S u_P) = rho_lb / rho0   (Rankine-Hugoniot momentum)
at weak u_P.  `run_validity` sets these corrections beside the measured values.
"""

import numpy as np
import xarray as xr


def momentum_ratio(shocks, density):
    """(sigma_piston - sigma_xx,0) / (density v_S u_P) per run: 1 if the front carries
    `density` (delta0, seed) at u_P (momentum balance across a steady front)."""
    return ((shocks.piston_stress - shocks.stress0_xx) / (density * shocks.v_s * shocks.u_p)).values


def run_validity(shocks, weak_max):
    """A Dataset of the run checks over (delta0, seed, up_ratio) of a collected shocks dataset
    (the `collect` rule's), for the scaling file and the report."""
    ratios = shocks.up_ratio.values
    weak = ratios <= weak_max
    if not weak.any():
        weak = ratios == ratios.min()
    steady = shocks.plateau.values == 1
    load_bearing = (shocks.density_load_bearing / shocks.density0).values
    correction = np.sqrt(1.0 / load_bearing)
    weak_speed = np.nanmean(np.where(steady, shocks.v_s.values, np.nan)[:, :, weak], axis=2)
    momentum = np.where(steady, momentum_ratio(shocks, shocks.density0), np.nan)
    momentum_lb = np.where(steady, momentum_ratio(shocks, shocks.density_load_bearing), np.nan)

    def per_ratio(values):
        return np.nanmedian(values.reshape(-1, ratios.size), axis=0)

    crossing = shocks.v_s_crossing.values / shocks.v_s.values
    integral = shocks.v_s_integral.values / shocks.v_s.values
    d2, d3 = ("delta0", "seed"), ("delta0", "seed", "up_ratio")
    v = {
        "runs_not_steady": ((), int((~steady).sum()),
                            "runs whose v_S(t) has no plateau over the steady window (left out)", "1"),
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
    return xr.Dataset({name: (dims, value, {"long_name": ln, "units": units})
                       for name, (dims, value, ln, units) in v.items()},
                      coords={name: shocks[name] for name in ("delta0", "seed", "up_ratio")})

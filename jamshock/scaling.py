"""Scaling analysis of the collected shocks (`results/shocks.nc` -> `results/scaling.nc`).

  v_s0        low-u_P limit of v_S: linear extrapolation of v_S(u_P) to u_P = 0 over the weak
              runs (u_P ratio <= weak_max), per seed
  u_p_star    crossover speed from matching v_S(0) to the strong asymptote v_S = A u_P^(1/5)
              fitted (A only) over the strong runs (u_P ratio >= strong_min): u_P* = (v_S(0)/A)^5
  exponents   power-law fits with 95 % intervals from a bootstrap over seeds:
              v_S(0) ~ delta0^a (paper 1/4), u_P* ~ delta0^b (paper 5/4), free slope of
              log v_S vs log u_P over strong runs (paper 1/5), slope of log K vs log U behind
              strong fronts (paper: linear, 1)
  master curve  Eqs. 2 + 5 as v_S/v_S(0) against u_P/u_P* with u_P* = 2.25 u*, no fitted
              parameter; the data over the model per run and its summary per range
"""

import numpy as np
import xarray as xr

from .theory import crossover_factor, front_speed_ratio, piston_speed_ratio

PAPER_EXPONENTS = {"v_s0": 0.25, "u_p_star": 1.25, "strong": 0.2, "energy": 1.0}
RANGES = {"weak": (0.0, 0.3), "crossover": (0.3, 3.0), "strong": (3.0, np.inf)}


def low_speed_limit(u_p, v_s):
    """v_S(0): intercept of a straight line through (u_P, v_S); the single value if only one."""
    ok = np.isfinite(u_p) & np.isfinite(v_s)
    if ok.sum() == 0:
        return np.nan
    if ok.sum() == 1:
        return float(v_s[ok][0])
    return float(np.polyfit(u_p[ok], v_s[ok], 1)[1])


def strong_prefactor(u_p, v_s, exponent=0.2):
    """A of v_S = A u_P^exponent: geometric mean of v_S / u_P^exponent."""
    ok = np.isfinite(u_p) & np.isfinite(v_s) & (u_p > 0)
    return float(np.exp(np.mean(np.log(v_s[ok] / u_p[ok] ** exponent)))) if ok.any() else np.nan


def power_law(x, y):
    """Slope and prefactor of log y = slope log x + log prefactor (least squares)."""
    ok = np.isfinite(x) & np.isfinite(y) & (x > 0) & (y > 0)
    if ok.sum() < 2:
        return np.nan, np.nan
    slope, intercept = np.polyfit(np.log(x[ok]), np.log(y[ok]), 1)
    return float(slope), float(np.exp(intercept))


def per_seed(shocks, weak_max, strong_min):
    """v_S(0), A and u_P* over (delta0, seed)."""
    ratios = shocks.up_ratio.values
    weak = ratios <= weak_max
    if weak.sum() == 0:
        weak = ratios == ratios.min()
    strong = ratios >= strong_min
    shape = shocks.delta0_measured.shape
    v_s0, prefactor = np.full(shape, np.nan), np.full(shape, np.nan)
    for i in range(shape[0]):
        for j in range(shape[1]):
            u = shocks.u_p.values[i, j]
            v = shocks.v_s.values[i, j]
            v_s0[i, j] = low_speed_limit(u[weak], v[weak])
            prefactor[i, j] = strong_prefactor(u[strong], v[strong])
    return v_s0, prefactor, (v_s0 / prefactor) ** 5


def exponents(shocks, v_s0, u_p_star, strong_min):
    """The four fitted exponents from per-seed arrays (seeds may repeat: bootstrap samples)."""
    delta0 = np.broadcast_to(shocks.delta0_measured.values, v_s0.shape)
    strong = shocks.up_ratio.values >= strong_min
    u = shocks.u_p.values[:, :, strong]
    return {
        "v_s0": power_law(delta0.ravel(), v_s0.ravel())[0],
        "u_p_star": power_law(delta0.ravel(), u_p_star.ravel())[0],
        "strong": power_law(u.ravel(), shocks.v_s.values[:, :, strong].ravel())[0],
        "energy": power_law(shocks.potential_energy.values[:, :, strong].ravel(),
                            shocks.kinetic_energy.values[:, :, strong].ravel())[0],
    }


def bootstrap_exponents(shocks, weak_max, strong_min, samples=1000, seed=0):
    """Exponents of the data and their 95 % percentile intervals, resampling seeds."""
    rng = np.random.default_rng(seed)
    v_s0, _, u_p_star = per_seed(shocks, weak_max, strong_min)
    best = exponents(shocks, v_s0, u_p_star, strong_min)
    n_seeds = shocks.sizes["seed"]
    draws = {name: [] for name in best}
    for _ in range(samples):
        pick = rng.integers(0, n_seeds, n_seeds)
        resampled = shocks.isel(seed=pick)
        values = exponents(resampled, v_s0[:, pick], u_p_star[:, pick], strong_min)
        for name, value in values.items():
            draws[name].append(value)
    return {name: (best[name], *np.nanpercentile(draws[name], [2.5, 97.5])) for name in best}


def master_curve(alpha=2.5, points=400):
    """(u_P/u_P*, v_S/v_S(0)) of Eqs. 2 + 5 with u_P* = (alpha-1)^(1/(alpha-2)) u*, v_S(0) = c."""
    x = 1.0 + np.logspace(-4, 3, points)
    return piston_speed_ratio(x, alpha) / crossover_factor(alpha), front_speed_ratio(x, alpha)


def model_ratio(up_over_star, alpha=2.5):
    """Model v_S/v_S(0) at given u_P/u_P* (interpolated on the master curve in log space)."""
    grid_u, grid_v = master_curve(alpha, 2000)
    return np.exp(np.interp(np.log(up_over_star), np.log(grid_u), np.log(grid_v)))


def mean_and_error(values, axis=1):
    """Mean over seeds (axis) and its standard error (0 with a single seed), NaNs ignored."""
    n = np.isfinite(values).sum(axis=axis)
    mean = np.nanmean(values, axis=axis)
    err = np.nanstd(values, axis=axis, ddof=1) / np.sqrt(np.maximum(n, 1)) if values.shape[axis] > 1 else np.zeros_like(mean)
    return mean, err


def scaling_dataset(shocks, weak_max=0.1, strong_min=10.0, samples=1000, alpha=2.5):
    """Everything `results/scaling.nc` holds, as a Dataset."""
    v_s0, prefactor, u_p_star = per_seed(shocks, weak_max, strong_min)
    v_s0_mean, v_s0_err = mean_and_error(v_s0)
    star_mean, star_err = mean_and_error(u_p_star)
    fits = bootstrap_exponents(shocks, weak_max, strong_min, samples)
    # data against the model, run by run, with each seed's own v_S(0) and u_P*
    up_ratio = shocks.u_p.values / u_p_star[:, :, None]
    vs_ratio = shocks.v_s.values / v_s0[:, :, None]
    deviation = vs_ratio / model_ratio(up_ratio, alpha)
    dims3 = ("delta0", "seed", "up_ratio")
    data = {
        "v_s0_seed": (("delta0", "seed"), v_s0, "v_S(0) per seed: weak-branch extrapolation to u_P = 0", "v_g"),
        "strong_prefactor": (("delta0", "seed"), prefactor, "A in v_S = A u_P^(1/5) over the strong runs", "v_g^(4/5)"),
        "u_p_star_seed": (("delta0", "seed"), u_p_star, "u_P* per seed: (v_S(0) / A)^5", "v_g"),
        "v_s0": ("delta0", v_s0_mean, "v_S(0), mean over seeds", "v_g"),
        "v_s0_err": ("delta0", v_s0_err, "standard error of v_S(0) over seeds", "v_g"),
        "u_p_star": ("delta0", star_mean, "crossover speed u_P*, mean over seeds", "v_g"),
        "u_p_star_err": ("delta0", star_err, "standard error of u_P* over seeds", "v_g"),
        "c_modulus_mean": ("delta0", np.nanmean(shocks.c_modulus.values, axis=1), "c_M from the uniaxial modulus, mean over seeds", "v_g"),
        "v_s0_over_c_modulus": ("delta0", v_s0_mean / np.nanmean(shocks.c_modulus.values, axis=1), "v_S(0) / c_M", "1"),
        "data_u_p_ratio": (dims3, up_ratio, "u_P / u_P* (each seed's own u_P*)", "1"),
        "data_v_s_ratio": (dims3, vs_ratio, "v_S / v_S(0) (each seed's own v_S(0))", "1"),
        "model_deviation": (dims3, deviation, "data over model: (v_S/v_S(0)) / Eqs. 2+5 at the same u_P/u_P*", "1"),
        "delta_s_eq2": (dims3, shocks.delta0_measured.values[:, :, None] + shocks.u_p.values * (1 - shocks.delta0_measured.values[:, :, None]) / shocks.v_s.values,
                        "delta_S predicted by Eq. 2 from the measured v_S and u_P", "diameter"),
        "delta_s_over_eq2": (dims3, None, "measured delta_S over Eq. 2's prediction", "1"),
    }
    data["delta_s_over_eq2"] = (dims3, shocks.delta_s.values / data["delta_s_eq2"][1], *data["delta_s_over_eq2"][2:])
    ds = xr.Dataset({name: (dims, value, {"long_name": ln, "units": units})
                     for name, (dims, value, ln, units) in data.items()},
                    coords={name: shocks[name] for name in ("delta0", "seed", "up_ratio")})
    theory_u, theory_v = master_curve(alpha)
    ds["theory_v_s_ratio"] = ("theory_u_p_ratio", theory_v, {"long_name": "model v_S / v_S(0), Eqs. 2 and 5", "units": "1"})
    ds = ds.assign_coords(theory_u_p_ratio=("theory_u_p_ratio", theory_u, {"long_name": "model u_P / u_P*", "units": "1"}))
    names = {"v_s0": "exponent_v_s0", "u_p_star": "exponent_u_p_star", "strong": "exponent_strong", "energy": "slope_energy"}
    for key, name in names.items():
        best, low, high = fits[key]
        long = {"v_s0": "exponent of v_S(0) ~ delta0^a", "u_p_star": "exponent of u_P* ~ delta0^b",
                "strong": "free slope of log v_S vs log u_P, strong runs", "energy": "slope of log K vs log U behind strong fronts"}[key]
        ds[name] = ((), best, {"long_name": long, "units": "1", "paper": PAPER_EXPONENTS[key]})
        ds[name + "_low"] = ((), low, {"long_name": long + ", 2.5 % bootstrap quantile", "units": "1"})
        ds[name + "_high"] = ((), high, {"long_name": long + ", 97.5 % bootstrap quantile", "units": "1"})
    for label, (lo, hi) in RANGES.items():
        sel = (up_ratio >= lo) & (up_ratio < hi) & np.isfinite(deviation)
        dev = deviation[sel]
        ds[f"deviation_median_{label}"] = ((), float(np.median(dev)) if dev.size else np.nan,
                                           {"long_name": f"median data/model, u_P/u_P* in [{lo}, {hi})", "units": "1"})
        ds[f"deviation_worst_{label}"] = ((), float(dev[np.argmax(np.abs(np.log(dev)))]) if dev.size else np.nan,
                                          {"long_name": f"worst data/model, u_P/u_P* in [{lo}, {hi})", "units": "1"})
        ds[f"runs_{label}"] = ((), int(sel.sum()), {"long_name": f"runs with u_P/u_P* in [{lo}, {hi})", "units": "1"})
    ds.attrs.update({"weak_max": weak_max, "strong_min": strong_min, "bootstrap_samples": samples})
    return ds

"""The shocks against each packing's own Hugoniot, with no parameter fitted to any shock.

`results/hugoniot.nc` holds every packing's quasi-static path and the front speeds of its
Rayleigh line (`studies.hugoniot`).  Here each run's v_S is set against that prediction at the
run's own u_P, next to the 1D model (Eqs. 2 + 5); and the data's own estimators (u_P*/u*, the
strong slope) are run on the prediction, so that data, prediction and model sit side by side
with intervals from the same jackknife over seeds.  Two paths: relaxed (quasi-static) and
affine (the initial packing compressed uniformly, the chain-like reference).
"""

from functools import partial

import numpy as np
import xarray as xr

from ..model.hugoniot import gruneisen_at, speed_at, speed_at_strain
from ..units import dimension_of, mean_grain_mass, mean_grain_volume
from .scaling import RANGES, jackknife, per_packing, range_coordinate, statistics

KINDS = {"quasistatic": "relaxed quasi-static path", "affine": "affine path (no relaxation)",
         "shock": "shock Hugoniot (relaxed cold curve, measured Grueneisen parameter, energy jump)"}
#: the data's estimators set against the prediction's
COMPARED = {
    "crossover_ratio_mean": ("u_p_star_over_u_star", "u_P*/u*, mean over packings (master-curve fit)"),
    "crossover_level_mean": ("u_p_star_level_over_u_star", "u_P*/u*, mean over packings (level crossing, "
                             "scaling.level_crossover)"),
    "strong": ("exponent_strong", "slope of log v_S on log u_P over the strong runs in Hertz's range"),
}


def packing_paths(shocks, hugoniot):
    """Yield (i, j, path Dataset) for every (delta0, seed) of `shocks`."""
    for i, d in enumerate(shocks.delta0.values):
        for j, s in enumerate(shocks.seed.values):
            yield i, j, hugoniot.sel(delta0=d, seed=s)


def predicted_speeds(shocks, hugoniot, kind):
    """v_S of each packing's Hugoniot (`kind` path) at each run's measured u_P, shape
    (delta0, seed, up_ratio), v_g, and where that speed is below the packing's c_M (a
    sub-sonic "shock", which no compressive front is: the path has softened, usually by a
    rearrangement; NaN in the speeds, True in the mask).  NaN where the run has no u_P or lies
    beyond the path."""
    u_p = shocks.u_p.values
    out = np.full(u_p.shape, np.nan)
    for i, j, path in packing_paths(shocks, hugoniot):
        out[i, j] = speed_at(u_p[i, j], path.strain.values, path[f"v_s_{kind}"].values, float(path.c_modulus))
    subsonic = out < shocks.c_modulus.values[:, :, None]
    return np.where(subsonic, np.nan, out), subsonic


def stress_drops(path):
    """How many strains of a path Dataset its relaxed stress did not rise at (a rearrangement
    that gave way), counted along its last axis, strain: per packing of a combined path
    Dataset (delta0, seed), or per seed of one delta0's."""
    rise = np.diff(path.stress_xx_quasistatic.values, axis=-1)
    return (np.isfinite(rise) & (rise <= 0)).sum(axis=-1)


def past_a_stress_drop(shocks, hugoniot, strain):
    """Whether the relaxed path's stress fell (a rearrangement that gave way) at or below each
    run's strain (delta0, seed, up_ratio): the Rayleigh line to such a state crosses a softened
    path, so its prediction rests on the path's steps there."""
    out = np.zeros(strain.shape, dtype=bool)
    for i, j, path in packing_paths(shocks, hugoniot):
        stress = path.stress_xx_quasistatic.values
        keep = np.isfinite(stress)
        falls = path.strain.values[keep][1:][np.diff(stress[keep]) <= 0]
        if falls.size:
            out[i, j] = strain[i, j] >= falls.min()
    return out


def path_value_at(shocks, hugoniot, name, strain):
    """The relaxed path's `name` (a variable over strain) at each run's measured strain
    (delta0, seed, up_ratio), interpolated in log strain; NaN outside the path's strains."""
    out = np.full(strain.shape, np.nan)
    for i, j, path in packing_paths(shocks, hugoniot):
        keep = np.isfinite(path[name].values)
        with np.errstate(invalid="ignore", divide="ignore"):
            out[i, j] = np.interp(np.log(strain[i, j]), np.log(path.strain.values[keep]), path[name].values[keep],
                                  left=np.nan, right=np.nan)
    return out


def path_rise_at(shocks, values, strain):
    """A positive quantity of each packing's path, `values` (a DataArray over delta0, seed and
    the paths' strain), at each run's strain (delta0, seed, up_ratio), interpolated in log-log:
    such quantities (an energy rise, a heat) grow as a power of the strain, which a linear
    interpolation between the path's strains, a factor 10^(1/per_decade) apart, overestimates.
    NaN outside the path's strains and where the quantity is not positive."""
    out = np.full(strain.shape, np.nan)
    log_grid = np.log(values.strain.values)
    for i, j, row in packing_paths(shocks, values):
        row = row.values
        keep = np.isfinite(row) & (row > 0)
        if keep.sum() >= 2:
            with np.errstate(invalid="ignore", divide="ignore"):
                out[i, j] = np.exp(np.interp(np.log(strain[i, j]), log_grid[keep], np.log(row[keep]),
                                             left=np.nan, right=np.nan))
    return out


def path_speed_at_strain(shocks, hugoniot, strain):
    """The relaxed path's Rayleigh-line v_S at each run's measured strain (`speed_at_strain`),
    so that rho0 strain v_S^2 is the path's stress rise there (delta0, seed, up_ratio)."""
    out = np.full(strain.shape, np.nan)
    for i, j, path in packing_paths(shocks, hugoniot):
        out[i, j] = speed_at_strain(strain[i, j], path.strain.values, path.v_s_quasistatic.values,
                                    float(path.c_modulus))
    return out


def shocked_heat(shocks, hugoniot, strain):
    """The heat behind each front and its thermal stress, at each run's strain (arrays over
    (delta0, seed, up_ratio)): (heat, thermal, static, rankine).  heat: fluctuation kinetic
    energy plus the potential energy above the relaxed path's at the same strain, per grain;
    thermal: its stress Gamma heat / v, with the delta0's Gamma at that strain and heat
    (`gruneisen_at`; the heat counted in 1/2 m u_P^2 of the relaxed path there, as the heated
    states' was); static: the relaxed path's stress rise rho0 strain v^2 of its Rayleigh line
    (continued to c_M below it); rankine: the stress rise the front carries, rho0 v_S u_P."""
    density = shocks.density0.values[:, :, None]
    relaxed_speed = path_speed_at_strain(shocks, hugoniot, strain)
    cold = path_rise_at(shocks, hugoniot.energy_quasistatic - hugoniot.energy_initial, strain)
    heat = shocks.fluctuation_kinetic_energy.values + shocks.potential_energy.values - cold
    area = hugoniot.area_per_grain.sel(delta0=shocks.delta0, seed=shocks.seed).values[:, :, None] * (1.0 - strain)
    with np.errstate(invalid="ignore", divide="ignore"):
        thermal = heated_gruneisen(shocks, hugoniot, strain, heat, relaxed_speed) * heat / area
    return heat, thermal, density * strain * relaxed_speed**2, density * shocks.v_s.values * shocks.u_p.values


def heated_gruneisen(shocks, hugoniot, strain, heat, relaxed_speed):
    """The heated relaxed states' Gamma at each run's `strain` and `heat` per grain (arrays over
    (delta0, seed, up_ratio)): the delta0's Gamma at each heat read at that strain, and between
    the heats at this one (`gruneisen_at`), the heat counted in 1/2 m u_P^2 of the relaxed path
    there, as the heated states' heats were (relaxed_speed: its Rayleigh speed at that strain,
    `path_speed_at_strain`)."""
    u_p = strain * relaxed_speed
    by_heat = [path_rise_at(shocks, hugoniot.gruneisen_heat.isel(heat_fraction=k).broadcast_like(hugoniot.energy_quasistatic),
                            strain) for k in range(hugoniot.sizes["heat_fraction"])]
    with np.errstate(invalid="ignore", divide="ignore"):
        return gruneisen_at(np.array(by_heat), hugoniot.heat_fraction.values,
                            heat / (0.5 * mean_grain_mass(dimension_of(hugoniot)) * u_p**2))


def shocked_state(shocks, hugoniot, strain):
    """The state behind each front taken apart (arrays over (delta0, seed, up_ratio)):
      kinetic_stress_share   rho <dv_x^2> over the stress rise, contact plus kinetic minus sigma_xx,0
      contact_over_quasistatic  the contact stress rise over the relaxed path's at the same strain
                             (rho0 strain v_S^2 of its Rayleigh line, continued to c_M below it)
      stress_balance         (contact + kinetic - sigma_xx,0) / (rho0 v_S u_P): 1 where the two
                             parts carry the momentum the front brings (Rankine-Hugoniot)
      fluctuation_share      fluctuation kinetic energy per grain over the mean flow's, 1/2 m u_P^2
                             (m the mean grain's mass): the disorder's "effective viscosity"
      heat_over_shock        the heat measured behind the front (`shocked_heat`) over the shock
                             Hugoniot's predicted heat at that strain
      thermal_over_excess    the heat's thermal stress (`shocked_heat`) over the excess of the
                             stress the front carries, rho0 v_S u_P, above the relaxed path's at
                             the same strain: the part of the excess that heat accounts for.
                             The excess is taken from momentum, not from the measured stress
                             behind the front (stress_balance: the measured one is a few per
                             cent short), as the structure study takes it
    """
    sigma0 = shocks.stress0_xx.values[:, :, None]
    contact = shocks.contact_stress.values - sigma0
    total = contact + shocks.kinetic_stress.values
    heat, thermal, static, rankine = shocked_heat(shocks, hugoniot, strain)
    with np.errstate(invalid="ignore", divide="ignore"):
        return {
            "heat_over_shock": heat / path_rise_at(shocks, hugoniot.heat_shock, strain),
            "thermal_over_excess": thermal / (rankine - static),
            "kinetic_stress_share": shocks.kinetic_stress.values / total,
            "contact_over_quasistatic": contact / static,
            "stress_balance": total / rankine,
            "fluctuation_share": shocks.fluctuation_kinetic_energy.values
            / (0.5 * mean_grain_volume(dimension_of(shocks)) * shocks.u_p.values**2),
        }


SHOCKED_STATE = {
    "kinetic_stress_share": "kinetic stress of the velocity fluctuations over the stress rise behind the front",
    "contact_over_quasistatic": "contact stress rise behind the front over the relaxed path's at the same strain",
    "stress_balance": "(contact + kinetic stress - sigma_xx,0) / (rho0 v_S u_P), the momentum balance of the split",
    "fluctuation_share": "fluctuation kinetic energy per grain over the mean flow's 1/2 m u_P^2",
    "heat_over_shock": "heat per grain measured behind the front over the shock Hugoniot's at the same strain",
    "thermal_over_excess": "thermal stress Gamma heat / v of the measured heat over the excess of rho0 v_S u_P above "
                           "the relaxed path's stress rise at the same strain",
}


def as_data(shocks, v_s):
    """`shocks` with v_S replaced by `v_s` (delta0, seed, up_ratio), every other field and the
    plateau flags kept, so that the data's estimators run on the same runs."""
    return shocks.assign(v_s=(shocks.v_s.dims, v_s))


def _side_by_side(p, q, seeds):
    """The compared estimates on the prediction q, and data p minus prediction (the jackknife's
    statistic: the difference gets its own interval, as data and prediction share each seed)."""
    data, predicted = statistics(p, seeds), statistics(q, seeds)
    return {name: predicted[name] for name in COMPARED} | {
        f"{name}_difference": data[name] - predicted[name] for name in COMPARED}


def range_medians(values, up_ratio, used):
    """Medians of `values` (delta0, seed, up_ratio) over the used runs of each range of
    u_P/u_P* (`scaling.RANGES`): (all delta0 (R,), per delta0 (delta0, R), run counts (R,))."""
    pooled, per_delta0, counts = [], [], []
    for lo, hi in RANGES.values():
        sel = used & (up_ratio >= lo) & (up_ratio < hi) & np.isfinite(values)
        pooled.append(np.median(values[sel]) if sel.any() else np.nan)
        per_delta0.append([np.median(values[i][sel[i]]) if sel[i].any() else np.nan for i in range(values.shape[0])])
        counts.append(int(sel.sum()))
    return np.array(pooled), np.array(per_delta0).T, np.array(counts)


def _medians(name, up_ratio, used, values, long_name):
    pooled, per_delta0, counts = range_medians(values, up_ratio, used)
    where = "u_P/u_P* range (u_p_range), runs in Hertz's range with a v_S"
    return {
        f"{name}_median": (("u_p_range",), pooled, f"median {long_name} per {where}", "1"),
        f"{name}_median_per_delta0": (("delta0", "u_p_range"), per_delta0, f"median {long_name} per delta0 and {where}", "1"),
        f"{name}_runs": (("u_p_range",), counts, f"runs behind {name}_median", "1"),
    }


def prediction_dataset(shocks, hugoniot, weak_max=0.1, strong_min=10.0, strain_max=0.05, alpha=2.5,
                       model_deviation=None):
    """Everything `scaling.nc` holds about the prediction, as a Dataset over (delta0, seed,
    up_ratio), u_p_range and scalars (see the variables' long names).  model_deviation (delta0,
    seed, up_ratio), the data over the 1D model with no fitted parameter, gets the same range
    medians beside it."""
    dims3 = ("delta0", "seed", "up_ratio")
    p = per_packing(shocks, weak_max, strong_min, strain_max, alpha)
    used = p["hertz"] & np.isfinite(p["v"])
    up_ratio = p["position"]
    n_seeds = shocks.sizes["seed"]
    v = {}
    for kind, what in KINDS.items():
        predicted, subsonic = predicted_speeds(shocks, hugoniot, kind)
        v[f"v_s_{kind}_run"] = (dims3, predicted, f"v_S of the packing's Hugoniot ({what}) at the run's u_P; NaN where "
                                "it is below c_M (a sub-sonic prediction, counted apart)", "v_g")
        v[f"{kind}_subsonic_run"] = (dims3, subsonic.astype(np.int8), f"1 where the {what}'s Rayleigh line at the run's u_P "
                                     "is slower than c_M: no prediction there", "1")
        v[f"{kind}_runs_subsonic"] = ((), int((used & subsonic).sum()), f"runs the fits use whose {what} gives a "
                                      "sub-sonic v_S (below c_M), left without a prediction", "1")
        ratio = p["v"] / predicted
        v[f"{kind}_runs_without_prediction"] = ((), int((used & ~np.isfinite(predicted) & ~subsonic).sum()),
                                                f"runs the fits use that the {what} gives no v_S (beyond the path's "
                                                "last strain, or a Hugoniot that folds back)", "1")
        v[f"data_over_{kind}"] = (dims3, ratio, f"measured v_S over the {what}'s prediction", "1")
        v |= _medians(f"data_over_{kind}", up_ratio, used, ratio, f"v_S over the {what}'s prediction")
        # the runs the data's estimators use: measured (steady or not, as the plateau flags say)
        # and inside Hertz's range by their measured strain
        q = per_packing(as_data(shocks, np.where(np.isfinite(shocks.v_s.values) & p["hertz"], predicted, np.nan)),
                        weak_max, strong_min, strain_max, alpha)
        v[f"{kind}_u_p_star_over_u_star_seed"] = (("delta0", "seed"), q["crossover_ratio"],
                                                  f"u_P*/u* of the {what}'s prediction at the runs' u_P", "1")
        fits = jackknife(partial(_side_by_side, p, q), n_seeds)
        for name, (stem, long_name) in COMPARED.items():
            for prefix, key, whose in ((f"{kind}_", name, f"{what}'s prediction"),
                                       (f"data_minus_{kind}_", f"{name}_difference", f"data minus the {what}'s prediction")):
                for suffix, value, bound in zip(("", "_low", "_high"), fits[key], ("", ", lower 95 % bound", ", upper 95 % bound")):
                    v[f"{prefix}{stem}{suffix}"] = ((), float(value), f"{long_name}, {whose}{bound}", "1")
    for name, value in shocked_state(shocks, hugoniot, p["strain"]).items():
        v[name] = (dims3, value, SHOCKED_STATE[name], "1")
        v |= _medians(name, up_ratio, used, value, SHOCKED_STATE[name])
    dropped = past_a_stress_drop(shocks, hugoniot, p["strain"])
    v["quasistatic_past_stress_drop_run"] = (dims3, dropped.astype(np.int8), "1 where the relaxed path's stress fell at or "
                                             "below the run's strain (a rearrangement)", "1")
    v["quasistatic_runs_past_stress_drop"] = ((), int((used & dropped).sum()), "runs the fits use at or past a strain "
                                              "where their relaxed path's stress fell", "1")
    kappa = path_value_at(shocks, hugoniot, "overlap_rise_quasistatic", p["strain"])
    v["overlap_rise_quasistatic_run"] = (dims3, kappa, "kappa of the relaxed path at the run's strain", "1")
    v |= _medians("overlap_rise_quasistatic", up_ratio, used, kappa, "kappa of the relaxed path")
    if model_deviation is not None:
        v |= _medians("model_deviation_unfitted", up_ratio, used, model_deviation,
                      "v_S over the 1D model with no fitted parameter")
    coords = {name: shocks[name] for name in dims3} | {"u_p_range": range_coordinate()}
    return xr.Dataset({name: (dims, value, {"long_name": ln, "units": units})
                       for name, (dims, value, ln, units) in v.items()}, coords=coords)

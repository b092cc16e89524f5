"""The structure a front leaves behind it, `results/structure.nc`: two tests of what the relaxed
Hugoniot (`studies.hugoniot`) takes for the shocked state.

The path's protocol.  A few packings per delta0 get more quasi-static paths (`compression`,
other protocols and strains per decade) beside the default's own.  Each path predicts every run
of its packing through its Rayleigh line (`analysis.prediction.predicted_speeds`); the paths are
compared by how well they predict the runs, by their rearrangements (stress drops, sub-sonic
states) and by how far one protocol's prediction moves with its step, against the error the
step is stated to leave (`model.hugoniot.speed_error_at`).  That stated error is also checked
on every packing's own path by leaving each state out and predicting it from the others.

The shocked structure.  The shocked material of every strong run is quenched at its own volume
behind the front, and so is its control, the same grains brought from rest in one affine step
(`systems.quench`).  The quenched stress over the control's is the part of the front's excess
stress that is structure; the rest is heat, set beside the heated relaxed states' Gamma.
"""

import numpy as np
import xarray as xr

from ..analysis.prediction import (heated_gruneisen, packing_paths, path_rise_at, path_speed_at_strain,
                                   predicted_speeds, range_medians, shocked_heat, stress_drops)
from ..analysis.scaling import mean_and_error, per_packing, range_coordinate
from ..model.hugoniot import speed_at, speed_error_at
from ..units import cf_attrs
from .hugoniot import combined_paths
from .quench import QUENCHED_VARIABLES


def path_label(protocol, per_decade):
    """The name of a path: its protocol and strains per decade, e.g. "incremental_12"."""
    return f"{protocol}_{per_decade}"


def subsonic_states(path):
    """States of a combined path Dataset whose Rayleigh speed is below the packing's c_M,
    (delta0, seed) counts."""
    return (path.v_s_quasistatic.values < path.c_modulus.values[..., None]).sum(axis=-1)


def step_errors(shocks, path):
    """The relative error (delta0, seed, up_ratio) that the step of each packing's `path`
    leaves in its prediction at each run's u_P (`speed_error_at`)."""
    out = np.full(shocks.u_p.shape, np.nan)
    for i, j, one in packing_paths(shocks, path):
        out[i, j] = speed_error_at(shocks.u_p.values[i, j], one.strain.values, one.v_s_quasistatic.values,
                                   float(one.c_modulus))
    return out


def left_out_check(hugoniot):
    """The stated step error checked on the packings' own paths: each interior state at a
    strain of at least the packing's delta0 (below it the path is nearly linear, and easy to
    read between its states) predicted from the path without it, at its own u_P as a run's
    prediction is read (`speed_at`, across a step twice as wide), against the error stated for
    that prediction (`speed_error_at`).  Returns (actual |log| error, stated error), flat over
    every such state."""
    actual, stated = [], []
    for d in hugoniot.delta0.values:
        for s in hugoniot.seed.values:
            one = hugoniot.sel(delta0=d, seed=s)
            keep = np.isfinite(one.v_s_quasistatic.values)
            strain, v_s = one.strain.values[keep], one.v_s_quasistatic.values[keep]
            c = float(one.c_modulus)
            for k in range(1, strain.size - 1):
                if strain[k] < float(one.delta0_measured):
                    continue
                others = np.delete(np.arange(strain.size), k)
                u = np.array([strain[k] * v_s[k]])
                guess = speed_at(u, strain[others], v_s[others], c)[0]
                if np.isfinite(guess):
                    actual.append(abs(np.log(guess / v_s[k])))
                    stated.append(float(speed_error_at(u, strain[others], v_s[others], c)[0]))
    return np.array(actual), np.array(stated)


def structure_dataset(shocks, hugoniot, paths, quenched, default_label, weak_max=0.1, strong_min=10.0,
                      strain_max=0.05, alpha=2.5):
    """results/structure.nc.

    shocks, hugoniot: results/shocks.nc and results/hugoniot.nc; paths: {label: [(delta0, seed,
    path Dataset), ...]}, the study's other paths (their packings' seeds are the coordinate
    path_seed); quenched: [(delta0, seed, quench Dataset)]; default_label: the label of the
    hugoniot's own paths (its protocol and step), which joins the compared paths."""
    seeds = sorted({s for cases in paths.values() for _, s, _ in cases})
    combined = {label: combined_paths(cases) for label, cases in paths.items()}
    combined[default_label] = hugoniot.sel(seed=seeds)
    labels = sorted(combined)
    sub = shocks.sel(seed=seeds)
    v = _path_variables(sub, combined, labels, weak_max, strong_min, strain_max, alpha)
    v |= _quench_variables(shocks, hugoniot, quenched, weak_max, strong_min, strain_max, alpha)
    v |= _quench_against_paths(sub, combined, labels, default_label, v["quenched_strain"][1],
                               np.isin(shocks.seed.values, seeds), np.isfinite(v["structural_excess"][1]))
    actual, stated = left_out_check(hugoniot)
    v["left_out_error"] = (("left_out",), actual, cf_attrs(
        "|ln| error of a relaxed state's Rayleigh speed predicted from its path without it", "1"))
    v["left_out_stated_error"] = (("left_out",), stated, cf_attrs("the step error stated for that prediction", "1"))
    coords = {name: shocks[name] for name in ("delta0", "seed", "up_ratio")} | {
        "path": ("path", labels, cf_attrs("quasi-static path: protocol and strains per decade", "1")),
        "path_seed": ("path_seed", seeds, cf_attrs("seeds of the packings with the study's paths", "1")),
        "u_p_range": range_coordinate()}
    coords["step_pair"] = ("step_pair", v.pop("step_pair_names"), cf_attrs("coarse and fine path of one protocol", "1"))
    out = xr.Dataset({name: (dims, value, attrs) for name, (dims, value, attrs) in v.items()}, coords=coords)
    out.attrs["default_path"] = default_label
    return out


def _path_variables(sub, combined, labels, weak_max, strong_min, strain_max, alpha):
    """The paths' predictions of the runs `sub` (the study's packings), their rearrangements and
    the step's effect (see `structure_dataset`)."""
    p = per_packing(sub, weak_max, strong_min, strain_max, alpha)
    used = p["hertz"] & np.isfinite(p["v"])
    dims3 = ("delta0", "path_seed", "up_ratio")
    dims4 = ("path",) + dims3
    v = {}

    def put(name, dims, value, long_name, units="1"):
        v[name] = (dims, value, cf_attrs(long_name, units))

    predicted, subsonic, drops, slow, errors = [], [], [], [], []
    for label in labels:
        path = combined[label]
        speeds, below = predicted_speeds(sub, path, "quasistatic")
        predicted.append(speeds)
        subsonic.append(below)
        drops.append(stress_drops(path.sel(delta0=sub.delta0)))
        slow.append(subsonic_states(path.sel(delta0=sub.delta0)))
        errors.append(step_errors(sub, path))
    predicted, subsonic, errors = np.array(predicted), np.array(subsonic), np.array(errors)
    put("v_s_path_run", dims4, predicted, "v_S of the path's Rayleigh line at the run's u_P (NaN where sub-sonic)", "v_g")
    put("step_error_run", dims4, errors, "relative error that the path's step leaves in v_s_path_run")
    put("path_subsonic_run", dims4, subsonic.astype(np.int8), "1 where the path's Rayleigh line at the run's u_P is "
        "slower than c_M")
    put("stress_drops", ("path", "delta0", "path_seed"), np.array(drops), "strains at which the path's relaxed stress "
        "did not rise")
    put("subsonic_states", ("path", "delta0", "path_seed"), np.array(slow), "states of the path whose Rayleigh speed "
        "is below c_M")
    ratio = p["v"][None] / predicted
    put("data_over_path", dims4, ratio, "measured v_S over the path's prediction")
    medians = [range_medians(r, p["position"], used) for r in ratio]
    put("data_over_path_median", ("path", "u_p_range"), np.array([m[0] for m in medians]),
        "median v_S over the path's prediction per u_P/u_P* range")
    put("data_over_path_median_per_delta0", ("path", "delta0", "u_p_range"), np.array([m[1] for m in medians]),
        "median v_S over the path's prediction per delta0 and u_P/u_P* range")
    put("data_over_path_runs", ("path", "u_p_range"), np.array([m[2] for m in medians]),
        "runs behind data_over_path_median")
    put("path_miss_median", ("path", "u_p_range"),
        np.array([range_medians(np.abs(np.log(r)), p["position"], used)[0] for r in ratio]),
        "median |ln(v_S / prediction)| per u_P/u_P* range")
    put("path_runs_subsonic", ("path",), (subsonic & used[None]).sum(axis=(1, 2, 3)),
        "runs the fits use that the path predicts sub-sonic")
    # the step: each protocol's prediction at its coarsest step against its finest
    split = [label.rsplit("_", 1) for label in labels]
    pairs = []
    for protocol in sorted({name for name, _ in split}):
        steps = sorted(int(step) for name, step in split if name == protocol)
        if len(steps) > 1:
            pairs.append((labels.index(path_label(protocol, steps[0])), labels.index(path_label(protocol, steps[-1]))))
    shift = np.array([np.abs(np.log(predicted[a] / predicted[b])) for a, b in pairs]).reshape((len(pairs),) + ratio.shape[1:])
    both = used[None] & np.isfinite(shift)
    beyond = both & (shift > np.array([errors[a] for a, _ in pairs]).reshape(shift.shape))
    put("step_shift_run", ("step_pair",) + dims3, shift, "|ln| of the coarse path's prediction over the fine path's of "
        "the same protocol")
    put("step_shift_runs", ("step_pair",), both.sum(axis=(1, 2, 3)), "runs the fits use with both predictions")
    put("step_shift_runs_beyond_error", ("step_pair",), beyond.sum(axis=(1, 2, 3)),
        "of those, runs whose step shift exceeds the coarse path's stated step error")
    put("step_shift_median", ("step_pair",), np.array([np.median(s[b]) if b.any() else np.nan for s, b in zip(shift, both)]),
        "median step shift over those runs")
    put("step_shift_max", ("step_pair",), np.array([s[b].max() if b.any() else np.nan for s, b in zip(shift, both)]),
        "largest step shift over those runs")
    v["step_pair_names"] = [f"{labels[a]} / {labels[b]}" for a, b in pairs]
    return v


def ratio_of_means(numerator, denominator):
    """mean(numerator) / mean(denominator) over the entries where both are finite, and its
    standard error by the delta method (the ratio of two correlated means)."""
    keep = np.isfinite(numerator) & np.isfinite(denominator)
    a, b = numerator[keep], denominator[keep]
    if a.size < 2:
        return np.nan, np.nan
    ratio = a.mean() / b.mean()
    return float(ratio), float((a - ratio * b).std(ddof=1) / (np.sqrt(a.size) * abs(b.mean())))


def _quench_variables(shocks, hugoniot, quenched, weak_max, strong_min, strain_max, alpha):
    """The quenched shocked material against its control and the relaxed path, and the split
    of the strong fronts' excess stress into structure and heat (see `structure_dataset`).
    Every excess is relative to the relaxed path's stress rise at the strain it is taken at:
    the front's, rho0 v_S u_P (momentum) at the run's strain; the structure's, the quenched
    stress over its control's, at the quenched strain (the same grains, volume and walls)."""
    q = xr.combine_by_coords([ds.expand_dims(delta0=[d], seed=[s]) for d, s, ds in quenched],
                             combine_attrs="drop_conflicts").reindex_like(shocks[["delta0", "seed", "up_ratio"]])
    dims3 = ("delta0", "seed", "up_ratio")
    v = {name: (dims3, q[name].values, dict(q[name].attrs)) for _, (name, _, _) in QUENCHED_VARIABLES.items()}
    p = per_packing(shocks, weak_max, strong_min, strain_max, alpha)
    strong = (p["hertz"] & np.isfinite(p["v"]) & np.isfinite(q.quenched_stress_xx.values)
              & (shocks.up_ratio.values >= strong_min))
    sigma0 = shocks.stress0_xx.values[:, :, None]
    rise = hugoniot.stress_xx_quasistatic - hugoniot.stress_xx_initial
    heat, thermal, static, rankine = shocked_heat(shocks, hugoniot, p["strain"])
    with np.errstate(invalid="ignore", divide="ignore"):
        control = q.control_stress_xx.values - sigma0
        relaxed_at_quench = path_rise_at(shocks, rise, q.quenched_strain.values)
        parts = {
            "run_excess": (rankine / static - 1.0, "stress rise the front carries, rho0 v_S u_P, over the relaxed path's "
                           "at the run's strain, less 1"),
            "structural_excess": ((q.quenched_stress_xx.values - sigma0) / control - 1.0, "quenched stress rise over its "
                                  "control's (the same grains from rest in one step), less 1"),
            "thermal_excess": (thermal / static, "thermal stress Gamma heat / v of the heat measured behind the front over "
                               "the relaxed path's stress rise at the run's strain"),
            "control_excess": (control / relaxed_at_quench - 1.0, "the control's stress rise over the whole packing's "
                               "relaxed path's at the quenched strain, less 1 (the sample and the frozen grains' wall)"),
            "quench_over_relaxed": ((q.quenched_stress_xx.values - sigma0) / relaxed_at_quench - 1.0,
                                    "quenched stress rise over the whole packing's relaxed path's at the quenched "
                                    "strain, less 1"),
        }

    def summarised(name, value, long_name, per_delta0):
        """A per-run quantity of the strong runs, its mean and standard error over them (per
        delta0 too, or the median instead)."""
        value = np.where(strong, value, np.nan)
        v[name] = (dims3, value, cf_attrs(f"{long_name}; strong runs only", "1"))
        mean, error = mean_and_error(value.reshape(1, -1))
        v[f"{name}_mean"] = ((), float(mean[0]), cf_attrs(f"mean {name} over the quenched strong runs", "1"))
        v[f"{name}_error"] = ((), float(error[0]), cf_attrs(f"standard error of {name}_mean", "1"))
        if per_delta0:
            mean, error = mean_and_error(value.reshape(value.shape[0], -1))
            v[f"{name}_mean_per_delta0"] = (("delta0",), mean, cf_attrs(
                f"mean {name} per delta0 over its quenched strong runs", "1"))
            v[f"{name}_error_per_delta0"] = (("delta0",), error, cf_attrs(
                f"standard error of {name}_mean_per_delta0", "1"))
        else:
            v[f"{name}_median"] = ((), float(np.nanmedian(value)) if np.isfinite(value).any() else np.nan,
                                   cf_attrs(f"median {name} over the quenched strong runs", "1"))

    for name, (value, long_name) in parts.items():
        summarised(name, value, long_name, per_delta0=True)
    for share, numerator, what in (("structural_share", "structural_excess", "the quenched structure keeps"),
                                   ("thermal_share", "thermal_excess", "the heat's thermal stress (Gamma) carries")):
        per = [ratio_of_means(v[numerator][1][i], v["run_excess"][1][i]) for i in range(shocks.sizes["delta0"])]
        v[f"{share}_per_delta0"] = (("delta0",), np.array([m for m, _ in per]), cf_attrs(
            f"the part of the strong fronts' excess that {what}: mean {numerator} over mean run_excess, per delta0", "1"))
        v[f"{share}_error_per_delta0"] = (("delta0",), np.array([e for _, e in per]),
                                          cf_attrs(f"standard error of {share}_per_delta0 (delta method)", "1"))
        ratio, error = ratio_of_means(v[numerator][1], v["run_excess"][1])
        v[share] = ((), ratio, cf_attrs(f"the part of the strong fronts' excess that {what}: mean {numerator} over "
                                        "mean run_excess", "1"))
        v[f"{share}_error"] = ((), error, cf_attrs(f"standard error of {share} (delta method)", "1"))
    # the quenched material's own Gamma: the stress the quench took out per heat it took out
    heat_q = q.quenched_fluctuation_energy.values + q.quench_released_energy.values
    with np.errstate(invalid="ignore", divide="ignore"):
        gamma_q = (q.snapshot_piston_stress.values - q.quenched_stress_xx.values) * q.quenched_area.values / heat_q
        gamma_ratio = gamma_q / heated_gruneisen(shocks, hugoniot, q.quenched_strain.values, heat_q,
                                                 path_speed_at_strain(shocks, hugoniot, q.quenched_strain.values))
    for name, value, long_name in (
        ("quench_heat", heat_q, "heat per grain the quench took out (snapshot fluctuation energy plus released contact "
         "energy)"),
        ("quench_heat_over_fields", heat_q / heat, "quench_heat over the heat the fronts' fields measure behind the "
         "front"),
        ("quench_gruneisen_ratio", gamma_ratio, "the quenched material's own Gamma, (snapshot - quenched stress) area / "
         "quench_heat, over the heated relaxed states' at its strain and heat"),
    ):
        summarised(name, value, long_name, per_delta0=False)
    v["run_strain"] = (dims3, p["strain"], cf_attrs("the run's strain u_P / v_S", "1"))
    with np.errstate(invalid="ignore", divide="ignore"):
        kinetic = np.where(strong, shocks.fluctuation_kinetic_energy.values / heat, np.nan)
        heated = (hugoniot.heated_kinetic_energy / hugoniot.heat).values
    v["heat_kinetic_share"] = (dims3, kinetic, cf_attrs("fluctuation kinetic energy over the heat behind the front; "
                                                        "strong runs only", "1"))
    v["heated_kinetic_share"] = ((), float(np.nanmedian(heated)) if np.isfinite(heated).any() else np.nan, cf_attrs(
        "median kinetic energy over the heat of the heated relaxed states (hugoniot.nc)", "1"))
    v["quenched_runs"] = ((), int(strong.sum()), cf_attrs("strong runs quenched (in Hertz's range, with a v_S)", "1"))
    return v


def _quench_against_paths(sub, combined, labels, default_label, quenched_strain, in_study, strong):
    """Each path's stress rise at the quenched strains of the study's packings over the default
    path's: how much stiffer the quenched structure would look against another protocol."""
    strain = quenched_strain[:, in_study]
    keep = strong[:, in_study]
    default = path_rise_at(sub, combined[default_label].stress_xx_quasistatic
                           - combined[default_label].stress_xx_initial, strain)
    out = []
    for label in labels:
        rise = combined[label].stress_xx_quasistatic - combined[label].stress_xx_initial
        with np.errstate(invalid="ignore", divide="ignore"):
            out.append(np.where(keep, path_rise_at(sub, rise, strain) / default - 1.0, np.nan))
    return {"path_excess_at_quench": (("path", "delta0", "path_seed", "up_ratio"), np.array(out), cf_attrs(
        "the path's stress rise over the default path's at the quenched strain of each strong run, less 1", "1"))}

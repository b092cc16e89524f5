"""The static HTML report: jinja2 over `report/templates/index.html.j2`, from the scaling and
shock datasets, the figures, the config and the provenance.  Works offline from the file system."""

import base64
import csv
import json
import os
from pathlib import Path

import jinja2
import markupsafe
import numpy as np
import yaml

from ..analysis.prediction import KINDS, stress_drops
from ..analysis.scaling import NO_CLAIM, RANGES, format_interval, model_ratio
from ..analysis.stability import HUGONIOTS
from ..model import claims
from ..model.stability import STABILITY, VERDICTS
from ..model.theory import crossover_factor
from ..units import MEAN_GRAIN_AREA
from .io import provenance, write_atomically
from .structure_report import structure_summary

def _interval(scaling, name):
    return format_interval(*(float(scaling[name + suffix]) for suffix in ("", "_low", "_high")))


def _per_delta0(scaling, values, coordinate="delta0"):
    return ", ".join(f"{float(d):.0e}: {float(v):.3f}" for d, v in zip(scaling[coordinate].values, values))


def exponent_table(scaling):
    """The headline table: per claim, the free fit, its local values, the corrected or
    like-for-like value, and the verdict with its reason (all from results/scaling.nc, claims
    included: they are the ones at the run's alpha, `jamshock.model.claims`)."""
    def claim(name, note=""):
        return claims.fraction(scaling[name].attrs["paper"]) + note

    sound = claim("exponent_v_s0")
    rows = [
        ("exponent_v_s0", "v_S(0) ~ δ0^a", sound,
         "between neighbouring δ0 (at their geometric mean): " + _per_delta0(scaling, scaling.local_exponent_v_s0.values, "delta0_mid"),
         "corrections fit, a of A δ0^a (1 + b δ0^1/2)^1/2: " + _interval(scaling, "exponent_v_s0_asymptotic")
         + f", b = {float(scaling.correction_v_s0):.3g}"),
        ("exponent_u_p_star", "u_P* ~ δ0^b", claim("exponent_u_p_star"),
         "u_P*/u* per δ0: " + _per_delta0(scaling, scaling.u_p_star_over_u_star.values),
         "exponent of u_P*/u* (model 0): " + _interval(scaling, "exponent_crossover_ratio")),
        ("crossover_ratio_mean", "u_P*/u*, the crossover of the master curve",
         f"{float(scaling.crossover_ratio_mean.attrs['paper']):.3g} (model)",
         "per δ0: " + _per_delta0(scaling, scaling.u_p_star_over_u_star.values), "(the model's value itself)"),
        ("exponent_strong", "v_S ~ u_P^s, strong runs, one slope with an intercept per packing", claim("exponent_strong"),
         "per δ0 (model in brackets): " + ", ".join(
             f"{float(d):.0e}: {float(v):.3f} ({float(m):.3f})" for d, v, m in zip(
                 scaling.delta0.values, scaling.exponent_strong_per_delta0.values,
                 scaling.model_slope_strong_per_delta0.values)),
         f"the model's slope over the same u_P/u_P*: {float(scaling.model_slope_strong):.3f}"),
        ("exponent_strong_prefactor", "strong prefactor A(δ0) ~ δ0^p at that slope", claim("exponent_strong_prefactor"), "",
         f"the model at the same u_P/u_P* with c ~ δ0^{sound}: {float(scaling.model_strong_prefactor):.3f}"),
        ("slope_energy", "K ~ U^k behind strong fronts", claim("slope_energy", " (linear)"), "",
         f"the 1D model at the same δ_S/δ0: {float(scaling.model_energy):.3f}"),
        ("exponent_delta_z", "Δz = Z − Z_iso ~ δ0^z (load-bearing grains)", claim("exponent_delta_z", " (jamming)"),
         "Δz per δ0: " + _per_delta0(scaling, scaling.delta_z.values), ""),
        ("exponent_v_s0_asymptotic", "asymptotic a of v_S(0) (corrections fit)", sound, "", ""),
    ]
    return [dict(name=name, law=law, paper=paper, value=float(scaling[name]), low=float(scaling[name + "_low"]),
                 high=float(scaling[name + "_high"]), local=local, like=like,
                 verdict=scaling[name].attrs["verdict"], reason=_reason(scaling[name].attrs))
            for name, law, paper, local, like in rows]


#: how far from 1 a half of the model's median ratio may be and still be said to hold
HALF_TOLERANCE = 0.05


def findings(exponents, halves):
    """The report's opening: the claims that reproduce, those that do not, and what the two
    halves of the model say about why (rows of `exponent_table` and `deviation_table`)."""
    def rows_where(test):
        return [dict(law=r["law"], paper=r["paper"], value=format_interval(r["value"], r["low"], r["high"]),
                     verdict=r["verdict"]) for r in exponents if test(r["verdict"])]
    return dict(reproduced=rows_where(lambda v: v.startswith("agrees")), failed=rows_where(lambda v: v == "disagrees"),
                undecided=rows_where(lambda v: v == "undecided"),
                **{name: {row["range"]: row["median"] for row in rows} for name, rows in halves.items()},
                # a half holds where its median ratio is within HALF_TOLERANCE of 1 in every range
                **{f"{name}_holds": all(abs(row["median"] - 1.0) <= HALF_TOLERANCE for row in rows)
                   for name, rows in halves.items()})


def _reason(attrs):
    if "verdict_asymptotic" in attrs:
        return (f"{attrs['verdict_reason']}. Against the asymptotic value alone: "
                f"{attrs['verdict_asymptotic']} ({attrs['verdict_asymptotic_reason']})")
    return attrs["verdict_reason"]


def deviation_table(scaling, name="deviation"):
    """Median and worst data/model of `name` (a per-run ratio of `analysis.scaling`'s
    summaries) per range of u_P/u_P*."""
    rows = []
    for label in ("weak", "crossover", "strong"):
        rows.append(dict(range=label, runs=int(scaling[f"runs_{label}"]),
                         median=float(scaling[f"{name}_median_{label}"]),
                         worst=float(scaling[f"{name}_worst_{label}"])))
    return rows


def rule_times(benchmark_dir):
    """Total and largest wall time per rule from Snakemake's benchmark files."""
    times = {}
    for path in sorted(Path(benchmark_dir).rglob("*.tsv")):
        rule = path.relative_to(benchmark_dir).parts[0]
        with open(path) as f:
            row = next(csv.DictReader(f, delimiter="\t"))
        times.setdefault(rule, []).append(float(row["s"]))
    return [dict(rule=r, jobs=len(v), total=sum(v), largest=max(v)) for r, v in times.items()]


def curved_summary(curved):
    """Rows of the Fig. 2c table: one per (delta0, amplitude, mode)."""
    rows = []
    for d0 in curved.delta0.values:
        for a in curved.amplitude.values:
            for m in curved["mode"].values:
                for drive in curved.drive.values:
                    case = curved.sel(drive=drive, delta0=d0, amplitude=a, mode=m)
                    rows.append({name: float(case[name]) for name in (
                        "wavelength", "u_p", "v_s", "face_amplitude", "initial_modulation",
                        "final_modulation", "roughness", "decay_rate", "decay_rate_err",
                        "flattening_distance", "stable")}
                                | dict(delta0=float(d0), amplitude=float(a), drive=str(drive)))
    shock = curved.stable.sel(drive="shock")
    control = curved.stable.sel(drive="weak")
    return dict(rows=rows, stable=int(shock.sum()), cases=int(shock.size),
                control_stable=int(control.sum()),
                up_ratio=curved.attrs["up_ratio"], control_up_ratio=curved.attrs["control_up_ratio"],
                stable_fraction=curved.attrs["stable_fraction"], slab_width=curved.attrs["slab_width"])


def validity_summary(scaling):
    """The run checks of `analysis.validity.run_validity` (stored in the scaling file) as
    table rows."""
    per_ratio = [dict(up_ratio=float(r), **{name: float(scaling[name].sel(up_ratio=r)) for name in (
        "v_s_crossing_over_v_s", "v_s_integral_over_v_s", "locator_difference_over_error",
        "front_width_median", "momentum_ratio_median", "momentum_ratio_load_bearing_median",
        "energy_error_max_per_ratio")}) for r in scaling.up_ratio.values]
    per_delta0 = [dict(
        delta0=float(d), rattlers=float(scaling.rattler_fraction_mean.sel(delta0=d)),
        predicted=float(scaling.rattler_speed_correction.sel(delta0=d).mean()),
        measured=float(scaling.v_s_weak_over_c_modulus.sel(delta0=d).mean()),
        corrected=float(scaling.v_s_weak_over_c_load_bearing.sel(delta0=d).mean()),
        momentum_predicted=float(scaling.load_bearing_density_ratio.sel(delta0=d).mean()),
    ) for d in scaling.delta0.values]
    per_seed = [dict(seed=int(s), measured=float(scaling.v_s_weak_over_c_modulus.sel(seed=s).mean()),
                     corrected=float(scaling.v_s_weak_over_c_load_bearing.sel(seed=s).mean()))
                for s in scaling.seed.values]
    return dict(per_ratio=per_ratio, per_delta0=per_delta0, per_seed=per_seed,
                not_steady=int(scaling.runs_not_steady),
                drift=float(scaling.v_s_drift_abs_median),
                **{name: float(scaling[name]) for name in ("weak_drift_mean", "weak_drift_mean_err", "weak_drift_rms",
                                                           "weak_drift_error_median")},
                v_s_err=float(scaling.v_s_err_relative_median))


def run_accounting(scaling):
    """What became of every run the config listed (`analysis.validity.RUN_STATUS`): totals,
    per u_P ratio and per seed, each row adding up to the runs listed; and the selection check,
    the estimates with and without the packings that lost runs to the plateau test."""
    from ..analysis.scaling import EXPONENTS, SELECTION_CHECKED
    from ..analysis.validity import RUN_STATUS

    def counts(suffix, coordinate):
        return [dict(key=float(k) if coordinate == "up_ratio" else int(k),
                     counts=[int(scaling[f"runs_{name}_{suffix}"].sel({coordinate: k})) for name in RUN_STATUS])
                for k in scaling[coordinate].values]

    names = {"v_s0": "exponent of v_S(0), free fit", "v_s0_asymptotic": "exponent of v_S(0), corrections fit",
             "u_p_star": "exponent of u_P*", "crossover_ratio_mean": "u_P*/u*, mean",
             "strong": "strong slope", "energy": "slope of log K on log U"}
    # each statistic's name in scaling.nc
    keys = {statistic: name for name, (statistic, *_) in EXPONENTS.items()} | {"crossover_ratio_mean": "crossover_ratio_mean"}
    selection = [dict(name=names[n], all=_interval(scaling, keys[n]), complete=_interval(scaling, f"selection_{n}"))
                 for n in SELECTION_CHECKED]
    return dict(statuses=[dict(name=name.replace("_", " "), meaning=meaning, total=int(scaling[f"runs_{name}"]))
                          for name, meaning in RUN_STATUS.items()],
                listed=int(scaling.run_status.size), per_ratio=counts("per_ratio", "up_ratio"),
                per_seed=counts("per_seed", "seed"), selection=selection,
                packings=int(scaling.sizes["delta0"] * scaling.sizes["seed"]),
                complete=int(scaling.packings_complete),
                v_s0_packings=int(np.isfinite(scaling.v_s0_seed).sum()))


def convergence_summary(convergence, shocks, strain_max):
    """Rows of the convergence table, and the tighter packings against the workflow's."""
    rows = [dict(variant=str(v), delta0=float(d), up_ratio=float(r),
                 strain=float(convergence.strain.sel(delta0=d, up_ratio=r)),
                 **{name: float(convergence[name].sel(variant=v, delta0=d, up_ratio=r)) for name in (
                     "v_s_base", "v_s_change", "v_s_base_err", "v_s_change_over_err", "delta_s_base",
                     "delta_s_change", "delta_s_base_err", "delta_s_change_over_err")})
            for v in convergence.variant.values for d in convergence.delta0.values
            for r in convergence.up_ratio.values]
    seed = int(convergence.attrs["seed"])
    packings = [dict(delta0=float(d),
                     c_base=float(shocks.c_modulus.sel(delta0=d, seed=seed)),
                     c_tight=float(convergence.c_modulus_tight.sel(delta0=d)),
                     z_base=float(shocks.z.sel(delta0=d, seed=seed)),
                     z_tight=float(convergence.z_tight.sel(delta0=d)),
                     d_base=float(shocks.delta0_measured.sel(delta0=d, seed=seed)),
                     d_tight=float(convergence.delta0_tight.sel(delta0=d)))
                for d in convergence.delta0.values]
    inside = convergence.strain <= strain_max
    worst = {name: float(np.nanmax(np.abs(convergence[f"{name}_change_over_err"].where(inside))))
             for name in ("v_s", "delta_s")}
    worst_outside = {name: float(np.nanmax(np.abs(convergence[f"{name}_change_over_err"].where(~inside))))
                     if (~inside).any() else np.nan for name in ("v_s", "delta_s")}
    return dict(rows=rows, packings=packings, worst=worst, worst_outside=worst_outside,
                strain_max=strain_max, dt_divisor=convergence.attrs["dt_divisor"],
                tolerance=convergence.attrs["tolerance"],
                tolerance_divisor=convergence.attrs["tolerance_divisor"], seed=seed)


def embedded(path, kind="image/png"):
    """A file as a data URI: the page carries its figures and animation, so the report
    folder works copied alone, archived or mailed."""
    return f"data:{kind};base64," + base64.b64encode(Path(path).read_bytes()).decode("ascii")


def crossover_agreement(scaling, study):
    """The default's u_P*/u* against the finite-size study's at each delta0 they share, in the
    study's widest box (its box as wide as the default's holds the default's own packings): the
    master-curve fit, which moves with the runs' range, and the level crossing, which does not
    (`analysis.scaling.level_crossover`).  z is the difference over the combined standard error;
    the two are said to agree when |z| <= 2."""
    widest = float(study.width.max())
    rows = []
    for d in study.delta0.values:
        if d not in scaling.delta0.values:
            continue
        for what, ours, theirs in (("master-curve fit", "u_p_star_over_u_star", "crossover_ratio"),
                                   ("level crossing", "u_p_star_level_over_u_star", "crossover_level")):
            a, ea = float(scaling[ours].sel(delta0=d)), float(scaling[ours + "_err"].sel(delta0=d))
            b = float(study[theirs + "_mean"].sel(delta0=d, width=widest))
            eb = float(study[theirs + "_err"].sel(delta0=d, width=widest))
            z = (a - b) / np.hypot(ea, eb)
            rows.append(dict(delta0=float(d), what=what, default=(a, ea), width=widest, study=(b, eb), z=z,
                             agree=bool(abs(z) <= 2.0)))
    return rows


def finite_size_summary(study):
    """Rows of the finite-size table (delta0, width), with v_S/c_M per u_P ratio (mean, error), and
    each delta0's free width."""
    rows = []
    for d in study.delta0.values:
        for w in study.width.values:
            case = study.sel(delta0=d, width=w)
            rows.append(dict(delta0=float(d), width=float(w), **{
                name: (float(case[name + "_mean"]), float(case[name + "_err"]))
                for name in ("width_over_rigidity", "v_s0_over_c", "crossover_ratio", "crossover_level", "delta_z",
                             "c_modulus")},
                speeds=list(zip(case.v_s_over_c_mean.values.tolist(), case.v_s_over_c_err.values.tolist()))))
    free = [dict(delta0=float(d), width=float(study.free_width.sel(delta0=d)),
                 largest=float(study.width.max())) for d in study.delta0.values]
    return dict(rows=rows, free=free, family_level=study.attrs["family_level"],
                length=study.attrs["box_length"], seeds=int(study.seed.size),
                up_ratios=[float(r) for r in study.up_ratio.values])


def _admits(low, high, value):
    """Whether [low, high] holds value; None where the interval is not known (too few seeds)."""
    if not (np.isfinite(low) and np.isfinite(high)):
        return None
    return bool(low <= value <= high)


def prediction_summary(scaling, hugoniot):
    """The shocks against each packing's own Hugoniot (`analysis.prediction`, in scaling.nc)
    and what its quasi-static paths show (hugoniot.nc): range medians, per delta0, the data's
    estimators on data, predictions and model, and which of them the data's intervals admit."""
    ranges = [str(r) for r in scaling.u_p_range.values]
    kinds = ("model_deviation_unfitted", *(f"data_over_{kind}" for kind in KINDS))
    rows = [dict(range=r, runs=int(scaling.data_over_quasistatic_runs.sel(u_p_range=r)),
                 **{k: float(scaling[f"{k}_median"].sel(u_p_range=r)) for k in kinds},
                 kappa_shock=float(scaling[f"overlap_rise_ratio_median_{r}"]),
                 kappa_path=float(scaling.overlap_rise_quasistatic_median.sel(u_p_range=r))) for r in ranges]
    per_delta0 = [dict(delta0=float(d), **{f"{k}_{r}": float(scaling[f"{k}_median_per_delta0"].sel(delta0=d, u_p_range=r))
                                           for k in kinds for r in ranges}) for d in scaling.delta0.values]
    factor = float(scaling.crossover_ratio_mean.attrs["paper"])
    model = {"u_p_star_over_u_star": factor, "u_p_star_level_over_u_star": factor,
             "exponent_strong": float(scaling.model_slope_strong)}
    data_names = {"u_p_star_over_u_star": "crossover_ratio_mean", "u_p_star_level_over_u_star": "crossover_level_mean",
                  "exponent_strong": "exponent_strong"}
    estimates = []
    for stem, label in (("u_p_star_over_u_star", "u<sub>P</sub>*/u*, master-curve fit, mean over packings"),
                        ("u_p_star_level_over_u_star", "u<sub>P</sub>*/u*, level crossing, mean over packings"),
                        ("exponent_strong", "strong slope of log v<sub>S</sub> on log u<sub>P</sub>")):
        label = markupsafe.Markup(label)
        data = [float(scaling[data_names[stem] + suffix]) for suffix in ("", "_low", "_high")]
        row = dict(stem=stem, label=label, data=format_interval(*data), model=model[stem],
                   model_admitted=_admits(data[1], data[2], model[stem]))
        for kind in KINDS:
            row[kind] = _interval(scaling, f"{kind}_{stem}")
            row[f"{kind}_difference"] = _interval(scaling, f"data_minus_{kind}_{stem}")
            row[f"{kind}_admitted"] = _admits(float(scaling[f"data_minus_{kind}_{stem}_low"]),
                                              float(scaling[f"data_minus_{kind}_{stem}_high"]), 0.0)
        estimates.append(row)
    residual = hugoniot.residual_quasistatic.values
    bulk = hugoniot.stress_xx_quasistatic.values
    with np.errstate(invalid="ignore", divide="ignore"):
        equilibrium = np.abs(hugoniot.wall_stress_quasistatic.values - bulk) / np.abs(bulk)
    return dict(rows=rows, per_delta0=per_delta0, estimates=estimates, ranges=ranges, paths=path_summary(hugoniot),
                estimate={row["stem"]: row for row in estimates},
                state=[dict(range=r, **{name: float(scaling[f"{name}_median"].sel(u_p_range=r)) for name in (
                    "contact_over_quasistatic", "kinetic_stress_share", "stress_balance", "fluctuation_share",
                    "heat_over_shock", "thermal_over_excess")})
                       for r in ranges],
                heating=heating_summary(hugoniot),
                states=int(np.isfinite(residual).sum()), packings=int(np.isfinite(hugoniot.stress_xx_initial.values).sum()),
                residual_max=float(np.nanmax(residual)), tolerance=float(hugoniot.attrs["tolerance"]),
                equilibrium_max=float(np.nanmax(equilibrium)),
                predicted=int(scaling.data_over_quasistatic_runs.sum()),
                without={kind: int(scaling[f"{kind}_runs_without_prediction"]) for kind in KINDS},
                subsonic={kind: int(scaling[f"{kind}_runs_subsonic"]) for kind in KINDS},
                past_stress_drop=int(scaling.quasistatic_runs_past_stress_drop))


def heating_summary(hugoniot):
    """The heated states per delta0 (hugoniot.nc): how many, the Grueneisen parameter at each
    heated strain (mean over packings and heats), how much it changes between the smallest and
    the largest heat, the kinetic share of the heat, and what the quench found."""
    rows = []
    fractions = hugoniot.heat_fraction.values
    for d in hugoniot.delta0.values:
        one = hugoniot.sel(delta0=d)
        heated = np.isfinite(one.gruneisen.values).any(axis=(0, 2))
        if not heated.any():
            continue
        gamma = one.gruneisen.isel(strain=np.flatnonzero(heated))
        by_heat = gamma.mean("seed")
        rows.append(dict(
            delta0=float(d), states=int(np.isfinite(gamma.values).sum()),
            packings=int(np.isfinite(one.gruneisen.values).any(axis=(1, 2)).sum()),
            gamma=list(zip([float(e) for e in gamma.strain.values],
                           [float(g) for g in gamma.mean(["seed", "heat_fraction"]).values])),
            heat_ratio=float(np.nanmedian(by_heat.isel(heat_fraction=-1).values / by_heat.isel(heat_fraction=0).values)),
            kinetic_share=float(np.nanmedian(one.heated_kinetic_energy.values / one.heat.values)),
            contacts_changed=float(np.nanmedian(one.quenched_contacts_changed.values)),
            quench_change=float(np.nanmedian(((one.quenched_stress_xx - one.stress_xx_initial)
                                              / (one.stress_xx_quasistatic - one.stress_xx_initial) - 1.0).values)),
        ))
    return dict(rows=rows, fractions=[float(f) for f in fractions])


def stability_summary(scaling, curved=None):
    """Every run's D'yakov-Kontorovich verdict (`analysis.stability`, in scaling.nc) on each
    Hugoniot: runs per range and verdict, how many keep their verdict within h's error, the
    median h per range; and, where the curved-piston study ran, how its fronts fared."""
    used = scaling.in_hertz_range.values.astype(bool)
    position = scaling.data_u_p_ratio.values
    kinds = []
    for kind, what in HUGONIOTS.items():
        h = scaling[f"dyakov_{kind}"].values
        counts = scaling[f"stability_{kind}_count"]
        have = used & np.isfinite(h)
        rows = []
        for r, (lo, hi) in RANGES.items():
            sel = have & (position >= lo) & (position < hi)
            rows.append(dict(range=r, counts=[int(c) for c in counts.sel(u_p_range=r).values],
                             median=float(np.median(h[sel])) if sel.any() else np.nan,
                             error=float(np.median(scaling[f"dyakov_{kind}_error"].values[sel])) if sel.any() else np.nan))
        verdict = scaling[f"stability_{kind}"].values
        settled = scaling[f"stability_{kind}_settled"].values.astype(bool)
        unstable = have & (verdict != VERDICTS.index("stable")) & (verdict != VERDICTS.index("neutral"))
        kinds.append(dict(kind=kind, what=what, rows=rows, runs=int(have.sum()), total=int(counts.sum()),
                          per_verdict={name: int(counts.sel(stability=name).sum()) for name in VERDICTS},
                          unstable=int(unstable.sum()), unstable_settled=int((unstable & settled).sum()),
                          low=float(np.min(h[have])) if have.any() else np.nan,
                          high=float(np.max(h[have])) if have.any() else np.nan))
    out = dict(kinds=kinds, by_kind={k["kind"]: k for k in kinds}, verdicts=[STABILITY[name] for name in VERDICTS],
               runs=int(np.isfinite(scaling.strain.values).sum()))
    if curved is not None:
        shock, weak = curved.stable.sel(drive="shock"), curved.stable.sel(drive="weak")
        out["curved"] = dict(stable=int(shock.sum()), cases=int(shock.size), up_ratio=float(curved.attrs["up_ratio"]),
                             control_stable=int(weak.sum()), control_up_ratio=float(curved.attrs["control_up_ratio"]),
                             weak_h=next(r["median"] for r in out["by_kind"]["runs"]["rows"] if r["range"] == "weak"),
                             delta0=[float(d) for d in curved.delta0.values],
                             decay=(float(curved.decay_rate.sel(drive="shock").min()),
                                    float(curved.decay_rate.sel(drive="shock").max())))
    return out


def path_summary(hugoniot):
    """Per delta0, medians over seeds along the quasi-static paths: the relaxed path's stress
    rise and energy over the affine path's at its first and last strain, and the contacts
    made plus broken in the first step and along the whole path, and the steps at which the
    relaxed stress fell (a rearrangement that gives way)."""
    rows = []
    for d in hugoniot.delta0.values:
        path = hugoniot.sel(delta0=d)
        strains = path.strain.values[np.isfinite(path.stress_xx_quasistatic.values).any(axis=0)]
        path = path.sel(strain=strains)
        stress = (path.stress_xx_quasistatic - path.stress_xx_initial) / (path.stress_xx_affine - path.stress_xx_initial)
        energy = (path.energy_quasistatic - path.energy_initial) / (path.energy_affine - path.energy_initial)
        changes = path.contacts_made + path.contacts_broken
        rows.append(dict(
            stress_drops=int(stress_drops(path).sum()), steps=int(np.isfinite(path.stress_xx_quasistatic.values).sum()),
            delta0=float(d), first=float(strains[0]), last=float(strains[-1]), states=int(strains.size),
            stress_first=float(stress.isel(strain=0).median()), stress_last=float(stress.isel(strain=-1).median()),
            energy_first=float(energy.isel(strain=0).median()), energy_last=float(energy.isel(strain=-1).median()),
            changes_first=float(changes.isel(strain=0).median()), changes_total=float(changes.sum("strain").median()),
            changes_last=float(changes.isel(strain=-1).median()),
            contact_number=float(path.contact_number_initial.median()),
            contact_number_last=float(path.contact_number_quasistatic.isel(strain=-1).median()),
        ))
    return rows


def _environment(template_dir):
    """The templates' jinja2 environment: escaped, strict, and the filter g (a number to
    `digits` significant digits, "n/a" when missing)."""
    env = jinja2.Environment(loader=jinja2.FileSystemLoader(template_dir), autoescape=True,
                             undefined=jinja2.StrictUndefined)
    env.filters["g"] = lambda v, digits=3: "n/a" if v is None or not np.isfinite(v) else f"{v:.{digits}g}"
    return env


def verdict_counts(exponents):
    """{verdict: claims} over the rows of `exponent_table`, in a fixed order, every row counted
    once."""
    order = ("agrees", "agrees with corrections", "disagrees", "undecided", NO_CLAIM)
    counts = {v: sum(r["verdict"] == v for r in exponents) for v in order}
    return {v: n for v, n in counts.items() if n}


#: the claims set side by side across a study's parameter (alpha, mu), in the pages' order
ACROSS = ("exponent_v_s0", "exponent_u_p_star", "exponent_strong", "crossover_ratio_mean",
          "crossover_level_mean", "slope_energy")


def judged_cells(study, coordinate, names=ACROSS):
    """Per value of `coordinate` of a study Dataset holding `studies.verdicts.judged_estimates`
    over it: {name: dict(value, low, high, claim, verdict)} for each of `names`."""
    def cell(name, key):
        sel = {coordinate: key}
        return dict(value=float(study[name].sel(sel)), low=float(study[name + "_low"].sel(sel)),
                    high=float(study[name + "_high"].sel(sel)), claim=float(study[name + "_claim"].sel(sel)),
                    verdict=str(study[name + "_verdict"].sel(sel).values))
    return [{name: cell(name, key) for name in names} for key in study[coordinate].values]


def render_alpha(study, scalings, hugoniots, figures, config, output, data_files, template_dir):
    """The alpha study's report (`report/templates/alpha.html.j2`): its findings across alpha,
    then per alpha the verdict table against the claims at that alpha and the packings' own
    quasi-static prediction; the figures embedded.  scalings, hugoniots: {alpha: dataset}."""
    output = Path(output)
    rel = lambda p: os.path.relpath(p, output.parent)  # noqa: E731
    per_alpha = []
    for alpha in sorted(scalings):
        scaling = scalings[alpha]
        exponents = exponent_table(scaling)
        per_alpha.append(dict(
            alpha=alpha, exponents=exponents, counts=verdict_counts(exponents),
            prediction=prediction_summary(scaling, hugoniots[alpha]), stability=stability_summary(scaling),
            crossover=claims.has_crossover(alpha), factor=crossover_factor(alpha),
            packings=int(scaling.sizes["delta0"] * scaling.sizes["seed"]), packings_measured=int(np.isfinite(scaling.v_s0_seed).sum()),
            runs=int(scaling.in_hertz_range.sum()), runs_outside=int(scaling.runs_outside_hertz),
            delta0=[float(d) for d in scaling.delta0.values], n_seeds=int(scaling.attrs["n_seeds"]),
            claims={key: claims.fraction(value) for key, value in claims.exponents(alpha).items()}))
    across = [dict(alpha=float(a), **cells,
                   quasistatic_level=float(study.quasistatic_u_p_star_level_over_u_star.sel(alpha=a)),
                   model_strong=float(study.model_slope_strong.sel(alpha=a)))
              for a, cells in zip(study.alpha.values, judged_cells(study, "alpha"))]
    context = dict(
        per_alpha=per_alpha, across=across, no_crossover=claims.NO_CROSSOVER,
        figures={k: embedded(v) for k, v in figures.items()},
        data_files=[dict(name=str(Path(p).relative_to(Path(p).parents[1])), path=rel(p)) for p in data_files],
        config_yaml=yaml.safe_dump(config, sort_keys=False), provenance=provenance(),
        interval_method=scalings[min(scalings)].attrs["interval_method"],
        n_grains=config["packing"]["n"], aspect=config["packing"]["aspect"],
    )
    html = _environment(template_dir).get_template("alpha.html.j2").render(**context)
    write_atomically(output, lambda tmp: Path(tmp).write_text(html))
    return output


def render(scaling, shocks, chain, ordered, curved, convergence, finite_size, hugoniot, structure, figures, animation,
           widths, config, output, benchmark_dir, data_files, template_dir):
    """Write the report to `output` (index.html), the figures embedded; data paths are made
    relative."""
    output = Path(output)
    out_dir = output.parent
    rel = lambda p: os.path.relpath(p, out_dir)  # noqa: E731
    env = _environment(template_dir)
    exponents = exponent_table(scaling)
    prediction = prediction_summary(scaling, hugoniot)
    # the default's box: N grains at the packings' mean phi, L / W = aspect
    default_width = float(np.sqrt(config["packing"]["n"] * MEAN_GRAIN_AREA / np.nanmean(shocks.phi.values)
                                  / config["packing"]["aspect"]))
    halves = dict(eq2=deviation_table(scaling, "overlap_rise_ratio"), eq5=deviation_table(scaling, "eq5_speed_ratio"))
    context = dict(
        exponents=exponents, halves=halves, findings=findings(exponents, halves), prediction=prediction,
        stability=stability_summary(scaling, curved), heating=config["hugoniot"]["heating"],
        structure=structure_summary(structure), protocol=hugoniot.attrs["protocol"],
        per_decade=config["hugoniot"]["per_decade"], structure_margin=config["structure"]["margin"],
        deviations=deviation_table(scaling),
        delta0=[float(d) for d in scaling.delta0.values],
        v_s0=scaling.v_s0.values.tolist(), v_s0_err=scaling.v_s0_err.values.tolist(),
        u_p_star=scaling.u_p_star.values.tolist(), u_p_star_err=scaling.u_p_star_err.values.tolist(),
        c_modulus=scaling.c_modulus_mean.values.tolist(),
        v_s0_over_c=scaling.v_s0_over_c_modulus.values.tolist(),
        delta_s_over_eq2=[dict(up_ratio=float(r), median=float(np.nanmedian(scaling.delta_s_over_eq2.sel(up_ratio=r))))
                          for r in scaling.up_ratio.values],
        momentum=scaling.momentum_ratio_median.values.tolist(),
        energy_error=float(np.nanmax(shocks.energy_error_max)),
        validity=validity_summary(scaling),
        accounting=run_accounting(scaling),
        convergence=convergence_summary(convergence, shocks, scaling.attrs["strain_max"]),
        finite_size=finite_size_summary(finite_size),
        crossover_agreement=crossover_agreement(scaling, finite_size),
        default_width=default_width, level=float(model_ratio(1.0, config["model"]["alpha"])),
        front_widths=widths,
        figures={k: embedded(v) for k, v in figures.items()},
        animation=embedded(animation, "video/webm"),
        data_files=[dict(name=Path(p).name, path=rel(p)) for p in data_files],
        config_yaml=yaml.safe_dump(config, sort_keys=False),
        provenance=provenance(),
        rule_times=rule_times(benchmark_dir) if benchmark_dir and Path(benchmark_dir).exists() else [],
        runs=int(np.isfinite(shocks.v_s.values).sum()), runs_total=int(np.isfinite(shocks.u_p.values).sum()),
        weak_max=scaling.attrs["weak_max"], strong_min=scaling.attrs["strong_min"],
        strain_max=scaling.attrs["strain_max"], interval_method=scaling.attrs["interval_method"],
        coverage=[dict(name=name[len("coverage_"):], value=float(scaling[name]))
                  for name in scaling.data_vars if name.startswith("coverage_")],
        coverage_replicas=int(scaling.attrs.get("coverage_replicas", 0)),
        coverage_noise=scaling.attrs.get("coverage_noise", "not measured"),
        n_seeds=int(scaling.attrs["n_seeds"]), runs_outside_hertz=int(scaling.runs_outside_hertz),
        unfitted=[dict(range=label, median=float(scaling[f"deviation_unfitted_median_{label}"]),
                       worst=float(scaling[f"deviation_unfitted_worst_{label}"]))
                  for label in ("weak", "crossover", "strong")],
        n_grains=config["packing"]["n"], aspect=config["packing"]["aspect"],
        alpha=config["model"]["alpha"], prefactor_form=config["model"]["prefactor_form"],
        dt_factor=config["shock"]["dt_factor"], margin=config["fronts"]["margin"],
        chain=dict(
            eq2_max=float(np.nanmax(np.abs(chain.eq2_error))), eq5_max=float(np.nanmax(np.abs(chain.eq5_error))),
            rows=[dict(damping=float(g), up_ratio=float(r), v_s=float(chain.v_s.sel(damping=g, up_ratio=r)),
                       eq2=float(chain.eq2_error.sel(damping=g, up_ratio=r)),
                       eq5=float(chain.eq5_error.sel(damping=g, up_ratio=r)),
                       overshoot=float(chain.overshoot.sel(damping=g, up_ratio=r)))
                  for g in chain.damping.values for r in chain.up_ratio.values],
            gamma_critical=float(chain.gamma_critical), gamma_model=float(chain.gamma_critical_model),
            scan=list(zip(chain.scan_damping.values.tolist(), chain.scan_overshoot.values.tolist())),
            delta0=chain.attrs["delta0"], n=int(chain.attrs["n_grains"]), threshold=chain.attrs["overshoot_threshold"],
        ),
        ordered=dict(lattice=float(ordered.lattice_overshoot), disordered=float(ordered.disordered_overshoot),
                     u_p=ordered.attrs["u_p"], delta0=ordered.attrs["disordered_delta0"]),
        curved=curved_summary(curved),
    )
    html = env.get_template("index.html.j2").render(**context)
    write_atomically(output, lambda tmp: Path(tmp).write_text(html))
    summary = json.dumps({"exponents": context["exponents"], "deviations": context["deviations"],
                          "prediction": {k: prediction[k] for k in ("rows", "per_delta0", "paths")} | {
                              "estimates": [{k: str(v) if k == "label" else v for k, v in row.items()}
                                            for row in prediction["estimates"]]}}, indent=1)
    write_atomically(out_dir / "summary.json", lambda tmp: Path(tmp).write_text(summary))
    return output

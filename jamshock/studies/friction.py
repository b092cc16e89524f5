"""Friction study: the paper's claim that its shocks do "not [rely] on the presence of friction"
(the `friction_case` and `friction` rules; config section `friction`).

Two protocols, as issue 36 asks.  "switched_on": the default's frictionless packings, with
Coulomb friction mu between grains switched on for the piston runs (`md.friction`: Mindlin's
tangential spring, Coulomb's cap), so that the structure is the same and only the dynamics
differ.  "made_with_friction": packings decompressed toward jamming with friction at mu on from
the default's dense start of the same seed (`systems.packing.decompression_series`), which
keep their contacts' tangential history, run at the u_P of the default's packing of the same
delta0 and seed.  mu = 0 is the default's engine on the default's packings, the reference of
both: each run at mu > 0 is set against the run at mu = 0 of the same delta0, seed and u_P
(the ratio of front speeds is paired; for switched_on on the same packing, so that
packing-to-packing scatter cancels).

Measured per mu: v_S / v_S(mu = 0) at each u_P ratio (seed means and standard errors), v_S(0) /
c_M and u_P*/u* by level crossing (`analysis.scaling.per_packing`, as the default measures
them), the front width, the share of the piston's work that sliding dissipates and the share
held by the grains' spins, and whether the weak regime's speed falls with amplitude: the
ratio v_S(largest weak u_P) / v_S(smallest weak u_P), against the same ratio at mu = 0.
Per packing: phi, Z and the rattlers (fewer than 2 contacts with friction, d + 1 without), the
force and torque residuals, and c_M with friction at mu (`modulus.uniaxial_modulus`; NaN where
no strain gives a linear response).

The relaxed Hugoniot with friction: each packing's quasi-static path at mu through strains
around its weak fronts' (the jump protocol of `systems.compression`: each strain applied in one
affine step that loads the springs with the contacts' tangential displacement, then relaxed
with friction), the Rayleigh-line speed v_S(eps) of each of its states, and v_S along that line
at each run's u_P (`model.hugoniot.speed_at`), the model of the weak fronts with no fitted
parameter.
The path's own trend, v_S(eps) / v_S(eps_1), says whether the packing's static response
softens (falls) or stiffens (rises) with the strain.
"""

import numpy as np
import xarray as xr

from ..analysis.scaling import mean_and_error, per_packing
from .verdicts import judged_estimates

#: |seed mean - 1| above this many standard errors counts as a difference from mu = 0
SIGMAS = 2.0

RUN_VARIABLES = {
    "v_s": ("front speed v_S", "v_g"),
    "u_p": ("piston speed u_P", "v_g"),
    "front_width_mean": ("front width, mean over the steady window", "diameter"),
    "sliding_share": ("energy dissipated by sliding over the piston's work, D_slide / W", "1"),
    "rotational_share": ("rotational kinetic energy over the piston's work, K_rot / W", "1"),
    "plateau": ("1 where the front speed has a plateau over the steady window (a steady front)", "1"),
    "v_s_quasistatic": ("front speed at the run's u_P along the Rayleigh line of the packing's "
                        "quasi-static path with friction", "v_g"),
}
#: each case's packing: (long_name, units)
PACKING_VARIABLES = {
    "phi": ("packing fraction phi", "1"),
    "z": ("contact number Z of non-rattlers", "1"),
    "rattler_fraction": ("fraction of rattlers", "1"),
    "delta0_measured": ("measured mean contact overlap delta0", "diameter"),
    "residual": ("max |F_i| of non-rattlers over the mean contact force", "1"),
    "torque_residual": ("max |tau_i| / R_i of non-rattlers over the mean contact force", "1"),
    "c_modulus": ("linear sound speed c_M of the packing without friction (the default's "
                  "packings) or with the friction it was made with", "v_g"),
    "c_modulus_friction": ("linear sound speed c_M of the packing with friction at mu", "v_g"),
}


def run_shares(run):
    """(D_slide / W, K_rot / W) at the end of a piston run (0, 0 for frictionless grains)."""
    work = float(run.work.values[-1])
    if "sliding_dissipated" not in run or work <= 0.0:
        return 0.0, 0.0
    return (float(run.sliding_dissipated.values[-1]) / work,
            float(run.rotational_total.values[-1]) / work)


def share_summaries(shocks, in_range):
    """The runs' shares of the piston's work (sliding_share and rotational_share of `shocks`,
    (delta0, seed, up_ratio)) with their medians and largest values over the runs that the
    scaling fits use (`in_range`, 1 where a run's strain is within scaling.strain_max)."""
    used = in_range.values.astype(bool)
    out = xr.Dataset()
    for name in ("sliding_share", "rotational_share"):
        values = shocks[name].values
        kept = values[used & np.isfinite(values)]
        out[name] = shocks[name]
        for statistic, reduce in (("median", np.median), ("max", np.max)):
            out[f"{name}_{statistic}"] = ((), float(reduce(kept)) if kept.size else np.nan, {
                "long_name": f"{statistic} of {name} over the runs the fits use",
                "units": "1"})
    return out


def weak_trend(v_s, ratios, weak_max):
    """v_S at the largest weak u_P ratio over v_S at the smallest (..., up_ratio) -> (...):
    below 1 where the weak regime's speed falls with amplitude."""
    weak = np.flatnonzero(ratios <= weak_max)
    if weak.size < 2:
        return np.full(v_s.shape[:-1], np.nan)
    return v_s[..., weak[-1]] / v_s[..., weak[0]]


def friction_dataset(cases, scalings, weak_max, strong_min, strain_max, alpha=2.5,
                     protocol="switched_on"):
    """cases: {mu: Dataset over (delta0, seed, up_ratio) laid out as results/shocks.nc, with
    sliding_share, rotational_share and the packing's `PACKING_VARIABLES`}; mu = 0 must be
    among them.  scalings: {mu: that mu's scaling Dataset} (`friction_scaling`).  Returns the
    study's Dataset of one protocol over (mu, delta0, seed[, up_ratio]) with seed means,
    errors, whether each cell differs from mu = 0, and the claims' verdicts per mu
    (`verdicts.judged_estimates`)."""
    coefficients = sorted(cases)
    if sorted(scalings) != coefficients:
        raise ValueError(f"scalings for mu = {sorted(scalings)}, cases for mu = {coefficients}")
    if coefficients[0] != 0.0:
        raise ValueError(f"the friction study needs mu = 0 as its reference; got {coefficients}")
    first = cases[0.0]
    delta0, seeds, ratios = first.delta0.values, first.seed.values, first.up_ratio.values
    runs = {name: np.stack([cases[mu][name].values for mu in coefficients]) for name in RUN_VARIABLES}
    measures = [per_packing(cases[mu], weak_max, np.inf, strain_max, alpha) for mu in coefficients]
    packings = {name: np.stack([cases[mu][name].values for mu in coefficients])
                for name in PACKING_VARIABLES}
    v_s0_over_c = np.stack([m["v_s0"] for m in measures]) / packings["c_modulus_friction"]
    crossover = np.stack([m["crossover_level"] for m in measures])
    speed_ratio = runs["v_s"] / runs["v_s"][0]
    quasistatic_ratio = runs["v_s"] / runs["v_s_quasistatic"]
    v_s_path = np.stack([cases[mu]["v_s_path"].values for mu in coefficients])
    path_trend = v_s_path / v_s_path[..., :1]
    trend = weak_trend(runs["v_s"], ratios, weak_max)
    dims = ("mu", "delta0", "seed")
    data = {name: (dims + ("up_ratio",), runs[name], {"long_name": long, "units": units})
            for name, (long, units) in RUN_VARIABLES.items()}
    data["speed_ratio"] = (dims + ("up_ratio",), speed_ratio,
                           {"long_name": "v_S over v_S at mu = 0, same packing and u_P", "units": "1"})
    data["quasistatic_ratio"] = (dims + ("up_ratio",), quasistatic_ratio, {
        "long_name": "v_S over the quasi-static path's Rayleigh-line speed at the same u_P",
        "units": "1"})
    data["v_s_path"] = (dims + ("path_point",), v_s_path, {
        "long_name": "Rayleigh-line front speed to the quasi-static path's state", "units": "v_g"})
    data["path_trend"] = (dims + ("path_point",), path_trend, {
        "long_name": "v_S of the path's state over that of its first (below 1: the static "
                     "response softens with strain)", "units": "1"})
    data["v_s0_over_c"] = (dims, v_s0_over_c, {
        "long_name": "v_S(0) / c_M with friction at mu, v_S(0) from the weak runs", "units": "1"})
    data["level_crossover"] = (dims, crossover, {
        "long_name": "u_P*/u* where v_S/v_S(0) reaches F(1) (analysis.scaling.level_crossover)",
        "units": "1"})
    data["weak_trend"] = (dims, trend, {
        "long_name": "v_S at the largest weak u_P over v_S at the smallest (below 1: the weak "
                     "speed falls with amplitude)", "units": "1"})
    for name, (long, units) in PACKING_VARIABLES.items():
        data[name] = (dims, packings[name], {"long_name": long, "units": units})
    for name in ("speed_ratio", "quasistatic_ratio", "sliding_share", "rotational_share",
                 "front_width_mean", "v_s0_over_c", "level_crossover", "weak_trend", "path_trend",
                 *PACKING_VARIABLES):
        values = data[name][1]
        mean, err = mean_and_error(values, axis=2)
        kept = ("mu", "delta0") + data[name][0][3:]
        units = data[name][2]["units"]
        data[name + "_mean"] = (kept, mean, {"long_name": f"seed mean of {name}", "units": units})
        data[name + "_err"] = (kept, err, {"long_name": f"standard error of {name}", "units": units})
    mean, err = data["speed_ratio_mean"][1], data["speed_ratio_err"][1]
    differs = np.abs(mean - 1.0) > SIGMAS * err
    measured = np.isfinite(mean) & np.isfinite(err)
    data["speed_differs"] = (("mu", "delta0", "up_ratio"), (differs & measured).astype(np.int8), {
        "long_name": f"1 where v_S / v_S(mu = 0) differs from 1 by more than {SIGMAS:g} "
                     "standard errors of its seed mean", "units": "1"})
    data["speed_compared"] = (("mu", "delta0", "up_ratio"), measured.astype(np.int8), {
        "long_name": "1 where the seed mean of v_S / v_S(mu = 0) and its error are finite",
        "units": "1"})
    judged = judged_estimates(scalings, coefficients)
    if set(judged) & set(data):  # a judged scalar must not overwrite a per-delta0 variable
        raise ValueError(f"judged estimates named like the study's own: {sorted(set(judged) & set(data))}")
    for name, (values, long, units) in judged.items():
        data[name] = ("mu", np.asarray(values), {"long_name": long, "units": units})
    data["sliding_share_fits_median"] = ("mu", [float(scalings[mu].sliding_share_median) for mu in coefficients], {
        "long_name": "median D_slide / W over the runs the scaling fits use", "units": "1"})
    ds = xr.Dataset(data, coords={
        "mu": ("mu", np.array(coefficients), {"long_name": "Coulomb friction coefficient mu", "units": "1"}),
        "delta0": ("delta0", delta0, {"long_name": "target mean overlap delta0", "units": "diameter"}),
        "seed": ("seed", seeds, {"long_name": "packing seed", "units": "1"}),
        "up_ratio": ("up_ratio", ratios, {"long_name": "u_P over u_P*_est", "units": "1"}),
        "path_point": first.path_point,
    })
    ds.attrs.update({"protocol": protocol, "sigmas": SIGMAS, "weak_max": weak_max,
                     "strong_min": strong_min, "strain_max": strain_max})
    return ds


def combined_protocols(studies):
    """The `friction_dataset`s of several protocols (the same mu, delta0, seeds and ratios) as
    one Dataset over (protocol, mu, ...)."""
    names = [ds.attrs["protocol"] for ds in studies]
    # every variable's attributes are the same in each: the first's are kept
    ds = xr.concat(studies, dim="protocol", join="exact", combine_attrs="override")
    ds = ds.assign_coords(protocol=("protocol", names, {
        "long_name": "how the packings were made: switched_on (the default's, friction only in "
                     "the runs) or made_with_friction", "units": "1"}))
    ds.attrs = {k: v for k, v in studies[0].attrs.items() if k != "protocol"}
    return ds

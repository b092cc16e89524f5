"""Fig. 4: the 1D chain with dashpots, its Rankine-Hugoniot check, the viscosity at which the
front stops oscillating, and the effective particle in W(delta).

The Rankine-Hugoniot check is measured grain by grain, not from binned fields: bins of one
diameter over grains spaced 1 - delta0 alias (a bin holds 0, 1 or 2 grains), which biases the
binned front speed by ~1e-3.  v_S is the fit of the grains' initial x against the time each is
reached (u = u_P/2) over the steady window; delta_S is the mean contact overlap, from snapshots,
over the half of the compressed region nearest the piston (past `margin` from it), where the
wake of an oscillatory front has died out and a wide monotonic front has not yet reached.
"""

import numpy as np
import xarray as xr

from ..analysis.fronts import measure_front, velocity_overshoot
from ..analysis.locate import fit_speed
from ..md.contact import PAPER, mean_pair_prefactor
from ..model.effective import trajectory
from ..model.theory import (
    chain_sound_speed,
    compression_ratio,
    critical_damping,
    crossover_speed,
    effective_potential,
    front_speed_ratio,
    mass_balance,
)
from ..piston.parameters import PistonParameters
from ..piston.run import run_piston
from ..systems.chain import precompressed_chain
from ..units import mean_grain_mass


#: front positions (fractions of the chain's length) of the snapshots delta_S is averaged over
SNAPSHOT_FRONTS = (0.6, 0.65, 0.7, 0.75)


def chain_run(n, delta0, up_ratio, damping, frames=300, dt_factor=0.05, snapshot_fronts=(),
              dimension=2):
    """One piston run into the chain of disks (or spheres, dimension 3); returns (run dataset,
    u_P, c)."""
    chain = precompressed_chain(n, delta0, dimension=dimension)
    c = chain_sound_speed(delta0, mean_pair_prefactor(chain.form), mean_grain_mass(dimension))
    u_p = up_ratio * crossover_speed(c, delta0)
    run = run_piston(chain, PistonParameters(u_p=u_p, damping=damping, frames=frames,
                                             dt_factor=dt_factor, snapshot_fronts=snapshot_fronts),
                     delta0=delta0)
    return run, u_p, c


def arrival_front_speed(run, window=(0.3, 0.75)):
    """(v_S, standard error): initial x of the grains against the time each is reached, over
    the grains initially in the steady window (fractions of the box length)."""
    x0 = run.initial_position.values[:, 0]
    t = run.arrival_time.values
    length = run.attrs["box_length"]
    inside = (x0 >= window[0] * length) & (x0 <= window[1] * length) & np.isfinite(t)
    v_s, err, _ = fit_speed(t[inside], x0[inside])
    return v_s, err


def relaxed_overlap(run, v_s, margin):
    """Mean overlap of neighbouring grains in [piston + margin, (piston + front) / 2] at each
    snapshot (front at v_S t), averaged over the snapshots."""
    radii = run.radius.values
    means = []
    for k, t in enumerate(run.snapshot_time.values):
        x = run.snapshot_position.values[k][:, 0]
        order = np.argsort(x)
        x, r = x[order], radii[order]
        overlap = r[1:] + r[:-1] - np.diff(x)
        middle = 0.5 * (x[1:] + x[:-1])
        piston = run.attrs["u_p"] * t
        inside = (middle > piston + margin) & (middle < 0.5 * (piston + v_s * t))
        if inside.any():
            means.append(overlap[inside].mean())
    return float(np.mean(means)) if means else np.nan


def chain_study(n, delta0, up_ratios, dampings, scan_dampings, scan_up_ratio, margin,
                overshoot_margin=1.0, overshoot_threshold=0.01, window=(0.3, 0.75), dt_factor=0.05,
                log=None):
    """Everything of Fig. 4 as one Dataset.  margin: distance kept from the piston when
    averaging delta_S (and from piston and front in the binned profiles); overshoot_margin: the
    distance from the front for the peak velocity, which sits right behind it."""
    eps = mean_pair_prefactor(PAPER)
    shape = (len(dampings), len(up_ratios))
    out = {k: np.full(shape, np.nan) for k in ("u_p", "v_s", "v_s_err", "delta_s", "eq2_error",
                                                "eq5_error", "overshoot")}
    profiles = {}
    for i, gamma in enumerate(dampings):
        for j, ratio in enumerate(up_ratios):
            run, u_p, c = chain_run(n, delta0, ratio, gamma, dt_factor=dt_factor,
                                    snapshot_fronts=SNAPSHOT_FRONTS)
            v_s, v_s_err = arrival_front_speed(run, window)
            delta_s = relaxed_overlap(run, v_s, margin)
            out["u_p"][i, j], out["v_s"][i, j], out["delta_s"][i, j] = u_p, v_s, delta_s
            out["v_s_err"][i, j] = v_s_err
            out["eq2_error"][i, j] = mass_balance(delta0, u_p=u_p, delta_s=delta_s) / v_s - 1
            out["eq5_error"][i, j] = c * float(front_speed_ratio(delta_s / delta0)) / v_s - 1
            out["overshoot"][i, j] = velocity_overshoot(run, window, overshoot_margin)
            if log:
                log(f"chain gamma={gamma:g} u_P/u*={ratio:g}: v_S={v_s:.5f} "
                    f"Eq.2 error {out['eq2_error'][i, j]:+.2e}, Eq.5 error {out['eq5_error'][i, j]:+.2e}")
            if j == len(up_ratios) - 1:
                last = run.isel(time=-1)
                front = measure_front(run, window, margin)
                profiles[gamma] = (run.x.values - float(front.front_position[-1]),
                                   last.overlap.values, last.velocity_x.values / u_p)
    scan = []
    for gamma in scan_dampings:
        run, _, _ = chain_run(n, delta0, scan_up_ratio, gamma, frames=150, dt_factor=dt_factor)
        scan.append(velocity_overshoot(run, window, overshoot_margin))
    scan = np.array(scan)
    gamma_critical = _threshold_crossing(np.asarray(scan_dampings), scan, overshoot_threshold)
    # the model's critical damping at the scan's u_P
    mass = mean_grain_mass()  # the study's chain is of disks
    c = chain_sound_speed(delta0, eps, mass)
    x = compression_ratio(scan_up_ratio)
    v_model = c * float(front_speed_ratio(x))
    gamma_theory = critical_damping(x * delta0, delta0, v_model, eps, mass)
    dims = ("damping", "up_ratio")
    attrs = {
        "u_p": ("piston speed", "v_g"),
        "v_s": ("front speed: grains' initial x against their arrival times, steady window", "v_g"),
        "v_s_err": ("standard error of v_S", "v_g"),
        "delta_s": ("contact overlap behind the front, nearer half to the piston (snapshots)", "diameter"),
        "eq2_error": ("Eq. 2 (mass) prediction of v_S over the measured v_S, minus 1", "1"),
        "eq5_error": ("Eq. 5 (momentum) prediction of v_S over the measured v_S, minus 1", "1"),
        "overshoot": ("peak u/u_P - 1 behind the front", "1"),
    }
    ds = xr.Dataset({k: (dims, v, {"long_name": attrs[k][0], "units": attrs[k][1]}) for k, v in out.items()},
                    coords={"damping": ("damping", np.asarray(dampings, float), {"long_name": "dashpot coefficient gamma", "units": "mass v_g / diameter"}),
                            "up_ratio": ("up_ratio", np.asarray(up_ratios, float), {"long_name": "u_P / u*", "units": "1"})})
    ds["scan_overshoot"] = ("scan_damping", scan, {"long_name": f"peak u/u_P - 1 at u_P/u* = {scan_up_ratio:g}", "units": "1"})
    ds = ds.assign_coords(scan_damping=("scan_damping", np.asarray(scan_dampings, float),
                                        {"long_name": "dashpot coefficient of the scan", "units": "mass v_g / diameter"}))
    ds["gamma_critical"] = ((), gamma_critical, {"long_name": f"gamma where the overshoot falls below {overshoot_threshold:g}", "units": "mass v_g / diameter"})
    ds["gamma_critical_model"] = ((), gamma_theory, {"long_name": "critical damping of the linearised effective particle at delta_S", "units": "mass v_g / diameter"})
    # Fig. 4a profiles and Fig. 4b: W(delta) with the effective-particle trajectories
    small, large = min(profiles), max(profiles)
    for label, gamma in (("small", small), ("large", large)):
        xs, overlap, velocity = profiles[gamma]
        ds[f"profile_x_{label}"] = (f"x_{label}", xs, {"long_name": f"x - x_front, gamma = {gamma:g}", "units": "diameter"})
        ds[f"profile_overlap_{label}"] = (f"x_{label}", overlap, {"long_name": f"overlap, gamma = {gamma:g}", "units": "diameter"})
        ds[f"profile_velocity_{label}"] = (f"x_{label}", velocity, {"long_name": f"u/u_P, gamma = {gamma:g}", "units": "1"})
    ratio = up_ratios[-1]
    x = compression_ratio(ratio)
    v_model = c * float(front_speed_ratio(x))
    grid = np.linspace(0.7 * delta0, 1.4 * x * delta0, 400)
    ds["w_delta"] = ("w_grid", grid, {"long_name": "delta on the W curve", "units": "diameter"})
    ds["w"] = ("w_grid", effective_potential(grid, delta0, v_model, eps, mass),
               {"long_name": f"W(delta), Eq. 4, at u_P/u* = {ratio:g}", "units": "1 / diameter^2 x diameter^2"})
    for label, gamma in (("small", small), ("large", large)):
        s, d, _ = trajectory(delta0, v_model, eps, mass, gamma, length=2000.0)
        ds[f"trajectory_s_{label}"] = (f"s_{label}", s, {"long_name": f"s = v_S t - x, gamma = {gamma:g}", "units": "diameter"})
        ds[f"trajectory_delta_{label}"] = (f"s_{label}", d, {"long_name": f"effective particle delta(s), gamma = {gamma:g}", "units": "diameter"})
    ds.attrs.update({"delta0": delta0, "n_grains": n, "delta_s_model": x * delta0, "v_s_model": v_model,
                     "overshoot_threshold": overshoot_threshold, "scan_up_ratio": scan_up_ratio})
    return ds


def _threshold_crossing(gammas, overshoot, threshold):
    """Smallest gamma (log-interpolated) where the overshoot falls below threshold."""
    below = np.flatnonzero(overshoot < threshold)
    if below.size == 0:
        return np.nan
    k = below[0]
    if k == 0:
        return float(gammas[0])
    g0, g1 = np.log(gammas[k - 1]), np.log(gammas[k])
    o0, o1 = overshoot[k - 1], overshoot[k]
    return float(np.exp(g0 + (g1 - g0) * (o0 - threshold) / (o0 - o1)))

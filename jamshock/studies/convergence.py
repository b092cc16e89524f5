"""Convergence of the front measurements in the time step and in the packing tolerance (the
`convergence` rule).

A few runs of the default workflow (weak, crossover and strong u_P at its smallest and largest
delta0) are repeated twice: with the time step divided by `dt_divisor`, and on the same packing
relaxed to a residual `tolerance_divisor` times tighter, at the same u_P.  The changes of v_S
and delta_S are set against their error bars (`analysis.locate.steady_speed`, sub-window
spread); the tighter packing's mean overlap, contact number and c_M are stored beside the originals.
"""

import dataclasses

import numpy as np
import xarray as xr

from ..analysis.fronts import measure_front
from ..piston.run import run_piston
from ..systems.modulus import uniaxial_modulus
from ..systems.packing import relax

VARIANTS = ("half_time_step", "tighter_packing")
MEASURED = {
    "v_s": ("front speed v_S", "v_g"),
    "delta_s": ("mean overlap behind the front delta_S", "diameter"),
}


def tighter(packing, tolerance, delta0):
    """A copy of `packing` relaxed to the residual `tolerance`, its PackingState and c_M."""
    copy = packing.replaced(packing.positions.copy())
    state, _, converged = relax(copy, tolerance, delta0)
    if not converged:
        raise RuntimeError(f"the packing at delta0={delta0:.3g} did not relax to a residual of "
                           f"{tolerance:g}; raise FIRE's iteration limit or loosen the tolerance")
    _, c_modulus = uniaxial_modulus(copy, state.mean_overlap, tolerance=tolerance)
    return copy, state, c_modulus


def convergence_study(cases, piston, window, margin, dt_divisor, tolerance, tolerance_divisor,
                      log=None):
    """cases: list of (delta0, Packing, {up_ratio: base front Dataset}) with the packing as the
    workflow made it (residual `tolerance`); piston: the workflow's PistonParameters (u_p is
    replaced by each base run's).  Returns a Dataset over (variant, delta0, up_ratio)."""
    delta0s = [d for d, _, _ in cases]
    ratios = sorted(cases[0][2])
    shape = (len(VARIANTS), len(delta0s), len(ratios))
    out = {f"{name}{suffix}": np.full(shape, np.nan)
           for name in MEASURED for suffix in ("", "_err", "_base", "_base_err")}
    packing_vars = {k: np.full(len(delta0s), np.nan) for k in (
        "delta0_tight", "z_tight", "c_modulus_tight", "residual_tight")}
    strain = np.full(shape[1:], np.nan)
    for i, (delta0, packing, fronts) in enumerate(cases):
        tight, state, c_modulus = tighter(packing, tolerance / tolerance_divisor, delta0)
        packing_vars["delta0_tight"][i] = state.mean_overlap
        packing_vars["z_tight"][i] = state.contact_number
        packing_vars["c_modulus_tight"][i] = c_modulus
        packing_vars["residual_tight"][i] = state.residual
        for k, ratio in enumerate(ratios):
            base = fronts[ratio]
            u_p = float(base.u_p)
            strain[i, k] = u_p / float(base.v_s)
            runs = {
                "half_time_step": (packing, dataclasses.replace(
                    piston, u_p=u_p, dt_factor=piston.dt_factor / dt_divisor)),
                "tighter_packing": (tight, dataclasses.replace(piston, u_p=u_p)),
            }
            for v, variant in enumerate(VARIANTS):
                system, params = runs[variant]
                run = run_piston(system, params, delta0=float(base.attrs["delta0"]), log=log)
                front = measure_front(run, window, margin)
                for name in MEASURED:
                    out[name][v, i, k] = float(front[name])
                    out[name + "_err"][v, i, k] = float(front[name + "_err"])
                    out[name + "_base"][v, i, k] = float(base[name])
                    out[name + "_base_err"][v, i, k] = float(base[name + "_err"])
                if log:
                    log(f"convergence: delta0={delta0:g} u_P ratio {ratio:g} {variant}: v_S "
                        f"{out['v_s'][v, i, k]:.5f} (base {out['v_s_base'][v, i, k]:.5f} +- "
                        f"{out['v_s_base_err'][v, i, k]:.5f})")
    dims = ("variant", "delta0", "up_ratio")
    data = {}
    for name, (long, units) in MEASURED.items():
        data[name] = (dims, out[name], {"long_name": f"{long}, repeated run", "units": units})
        data[name + "_err"] = (dims, out[name + "_err"], {"long_name": f"standard error of {long}, repeated run", "units": units})
        data[name + "_base"] = (dims, out[name + "_base"], {"long_name": f"{long}, workflow run", "units": units})
        data[name + "_base_err"] = (dims, out[name + "_base_err"], {"long_name": f"standard error of {long}, workflow run", "units": units})
        change = out[name] - out[name + "_base"]
        data[name + "_change"] = (dims, change, {"long_name": f"repeated minus workflow {long}", "units": units})
        data[name + "_change_over_err"] = (dims, change / out[name + "_base_err"], {
            "long_name": f"change of {long} over the workflow run's error bar", "units": "1"})
    long_names = {"delta0_tight": ("mean overlap of the tighter packing", "diameter"),
                  "z_tight": ("contact number of the tighter packing", "1"),
                  "c_modulus_tight": ("c_M of the tighter packing", "v_g"),
                  "residual_tight": ("residual of the tighter packing", "1")}
    data["strain"] = (("delta0", "up_ratio"), strain, {
        "long_name": "strain behind the front u_P / v_S of the workflow run", "units": "1"})
    for name, values in packing_vars.items():
        data[name] = ("delta0", values, dict(zip(("long_name", "units"), long_names[name])))
    ds = xr.Dataset(data, coords={
        "variant": ("variant", np.array(VARIANTS), {"long_name": "what the repeated run changes", "units": "1"}),
        "delta0": ("delta0", np.array(delta0s), {"long_name": "target mean overlap delta0", "units": "diameter"}),
        "up_ratio": ("up_ratio", np.array(ratios), {"long_name": "u_P over u_P*_est", "units": "1"}),
    })
    ds.attrs.update({"dt_divisor": dt_divisor, "tolerance": tolerance,
                     "tolerance_divisor": tolerance_divisor})
    return ds

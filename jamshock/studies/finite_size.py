"""Finite-size study: the default's measurements in the default's box scaled in width at its
length (the `finite_size_packing`, `finite_size_case` and `finite_size` rules; a case as wide
as the default's box runs on the default's own packing).

Near jamming the rigidity length l* = 1 / Delta z (Delta z = Z - Z_iso, Z over non-rattlers,
Z_iso = 4 - N_w / N' the box's isostatic count) grows without bound, and a box narrower than l* may change the packings, the sound speed and the
shocks.  Each case (delta0, W, seed) is a packing of a W x L box and its piston runs at a few
u_P ratios; they are measured as the default's are (`analysis.scaling.per_packing`: v_S(0)
from the weak runs, u_P*/u* from the master-curve fit) and set against W / l*.

A width is called free of finite-size effects when every measure's seed mean at it, and at
every larger width, agrees with the largest width's (`free_width`: a t test per comparison,
Bonferroni-corrected over all of them so that a study without any effect reports one with
probability at most FAMILY_LEVEL; tests/test_finite_size.py measures it).  The largest width
is the reference: the study cannot tell whether it is free itself.
"""

import numpy as np
import xarray as xr
from scipy.stats import t as student_t

from ..analysis.scaling import excess_contact_number, mean_and_error, per_packing

#: family-wise probability that a study with no finite-size effect reports one
FAMILY_LEVEL = 0.05

#: measure -> (long name, units); per (delta0, width, seed)
MEASURES = {
    "v_s0_over_c": ("v_S(0) / c_M, v_S(0) from the weak runs", "1"),
    "crossover_ratio": ("u_P*/u* from the master-curve fit (model: 2.25)", "1"),
    "delta_z": ("excess contact number Delta z = Z - Z_iso, Z_iso = 4 - N_w / N'", "1"),
    "c_modulus": ("linear sound speed c_M", "v_g"),
}

#: measured and stored beside MEASURES, but not part of the free-width family (it came after)
ALSO_MEASURED = {
    "crossover_level": ("u_P*/u* where v_S/v_S(0) reaches F(1), u* = v_S(0) delta0 / (2R - delta0) "
                        "(analysis.scaling.level_crossover; model: 2.25)", "1"),
}


def case_measures(shocks, weak_max, strain_max, alpha=2.5):
    """The MEASURES and v_S / c_M per u_P ratio of the cases of one width, from a Dataset laid
    out as results/shocks.nc (delta0, seed, up_ratio).  Returns a dict of arrays."""
    p = per_packing(shocks, weak_max, np.inf, strain_max, alpha)
    c = shocks.c_modulus.values
    return {
        "v_s0_over_c": p["v_s0"] / c,
        "crossover_ratio": p["crossover_ratio"],
        "crossover_level": p["crossover_level"],
        "delta_z": excess_contact_number(shocks),
        "c_modulus": c,
        "v_s_over_c": p["v"] / c[:, :, None],
    }


def free_width(widths, samples, level=FAMILY_LEVEL):
    """Smallest width from which on every measure agrees with the largest width's.

    widths (W,) ascending; samples: one (W, seeds) array per measure (NaN: not measured).  A
    difference of seed means counts as a disagreement when t = difference / (s
    sqrt(1/n_k + 1/n_ref)), with s the standard deviation pooled over all widths, exceeds the
    two-sided Student-t quantile at level / (number of comparisons): Bonferroni's bound, so that
    a study without any finite-size effect names a smaller width than the smallest with
    probability at most `level`.
    """
    comparisons = len(samples) * (len(widths) - 1)
    tests = []  # per measure: finite values per width, pooled deviation, t threshold
    for values in samples:
        finite = [v[np.isfinite(v)] for v in values]
        dof = sum(max(v.size - 1, 0) for v in finite)
        if dof == 0:
            continue
        pooled = np.sqrt(sum(((v - v.mean()) ** 2).sum() for v in finite if v.size) / dof)
        tests.append((finite, pooled, student_t.ppf(1.0 - level / (2.0 * comparisons), dof)))
    free = widths[-1]
    for k in range(len(widths) - 2, -1, -1):
        for finite, pooled, threshold in tests:
            if finite[k].size == 0 or finite[-1].size == 0:
                continue
            error = pooled * np.sqrt(1.0 / finite[k].size + 1.0 / finite[-1].size)
            if abs(finite[k].mean() - finite[-1].mean()) > threshold * error:
                return float(free)
        free = widths[k]
    return float(free)


def finite_size_dataset(cases, box_length, weak_max, strain_max, alpha=2.5):
    """cases: {nominal width: Dataset over (delta0, seed, up_ratio) as results/shocks.nc,
    with box_width (delta0, seed)}; box_length: the nominal L of every case, the default's
    (diameters).  Returns the study's Dataset over (delta0, width, seed
    [, up_ratio]): the measures, their seed means and errors, W / l* and the free width."""
    widths = sorted(cases)
    first = cases[widths[0]]
    delta0, seeds, ratios = first.delta0.values, first.seed.values, first.up_ratio.values
    shape = (delta0.size, len(widths), seeds.size)
    values = {name: np.full(shape, np.nan) for name in MEASURES | ALSO_MEASURED}
    values["v_s_over_c"] = np.full(shape + (ratios.size,), np.nan)
    box_width = np.full(shape, np.nan)
    for k, width in enumerate(widths):
        measured = case_measures(cases[width], weak_max, strain_max, alpha)
        for name, array in measured.items():
            values[name][:, k] = array
        box_width[:, k] = cases[width].box_width.values
    rigidity = 1.0 / values["delta_z"]
    dims = ("delta0", "width", "seed")
    data = {name: (dims, values[name], {"long_name": long, "units": units})
            for name, (long, units) in (MEASURES | ALSO_MEASURED).items()}
    data["v_s_over_c"] = (dims + ("up_ratio",), values["v_s_over_c"],
                          {"long_name": "front speed over c_M, v_S / c_M", "units": "1"})
    data["box_width"] = (dims, box_width, {"long_name": "measured box width W", "units": "diameter"})
    data["rigidity_length"] = (dims, rigidity, {"long_name": "rigidity length l* = 1 / Delta z",
                                                "units": "diameter"})
    values["width_over_rigidity"] = box_width / rigidity
    data["width_over_rigidity"] = (dims, values["width_over_rigidity"],
                                   {"long_name": "box width over rigidity length W / l*", "units": "1"})
    for name in list(MEASURES) + list(ALSO_MEASURED) + ["width_over_rigidity", "v_s_over_c"]:
        mean, err = mean_and_error(values[name], axis=2)
        kept = ("delta0", "width") + (("up_ratio",) if name == "v_s_over_c" else ())
        units = data[name][2]["units"]
        data[name + "_mean"] = (kept, mean, {"long_name": f"seed mean of {name}", "units": units})
        data[name + "_err"] = (kept, err, {"long_name": f"standard error of {name}", "units": units})
    # every measure, and v_S / c_M at each ratio, must agree for a width to count as free
    compared = [values[name] for name in MEASURES]
    compared += [values["v_s_over_c"][..., r] for r in range(ratios.size)]
    free = np.array([free_width(np.array(widths, dtype=float), [array[i] for array in compared])
                     for i in range(delta0.size)])
    data["free_width"] = ("delta0", free, {
        "long_name": "smallest nominal width whose measures, and every larger width's, agree "
                     "with the largest width's (finite_size.free_width)",
        "units": "diameter"})
    ds = xr.Dataset(data, coords={
        "delta0": ("delta0", delta0, {"long_name": "target mean overlap delta0", "units": "diameter"}),
        "width": ("width", np.array(widths, dtype=float), {"long_name": "nominal box width W", "units": "diameter"}),
        "seed": ("seed", seeds, {"long_name": "packing seed", "units": "1"}),
        "up_ratio": ("up_ratio", ratios, {"long_name": "u_P over u_P*_est", "units": "1"}),
    })
    ds.attrs.update({"family_level": FAMILY_LEVEL, "weak_max": weak_max, "strain_max": strain_max,
                     "box_length": float(box_length)})
    return ds

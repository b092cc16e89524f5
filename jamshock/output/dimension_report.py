"""The report of a run of spheres (packing.dimension 3) and its comparison with a run of disks:
the 3D run's verdicts, and each quantity of the paper's claims in 2D against 3D where a 2D run's
results lie beside it (`report/templates/dimension.html.j2`).

The paper claims that shock formation does not depend on the dimension.  Its 1D model has no
dimension in it, so its exponents are the same in 2D and 3D; what may differ are the prefactors:
kappa (the overlap rise over the chain's), u_P*/u*, and the front's width.  Each row here sets a
quantity of one run beside the other's, with its interval where it has one.
"""

import os
from pathlib import Path

import numpy as np
import yaml

from ..output.io import provenance, write_atomically
from .report import (
    _environment,
    embedded,
    exponent_table,
    prediction_summary,
    stability_summary,
    verdict_counts,
)


def _interval(scaling, name):
    return dict(value=float(scaling[name]), low=float(scaling[name + "_low"]),
                high=float(scaling[name + "_high"]), verdict=scaling[name].attrs.get("verdict", ""))


def _ranges(scaling, name):
    """A per-u_P-range median (weak, crossover, strong) as a list of floats."""
    return [float(v) for v in scaling[name].values]


def dimension_quantities(scaling, shocks, hugoniot):
    """The quantities the 2D/3D comparison sets side by side, from one run's results."""
    overlap = hugoniot.overlap_rise_quasistatic.where(hugoniot.strain >= hugoniot.delta0_measured)
    return dict(
        exponent_v_s0=_interval(scaling, "exponent_v_s0"),
        exponent_strong=_interval(scaling, "exponent_strong"),
        model_strong=float(scaling.model_slope_strong),
        crossover_level=_interval(scaling, "crossover_level_mean"),
        crossover_fit=_interval(scaling, "crossover_ratio_mean"),
        crossover_relaxed=_interval(scaling, "quasistatic_u_p_star_level_over_u_star"),
        crossover_shock=_interval(scaling, "shock_u_p_star_level_over_u_star"),
        kappa_path=float(overlap.median()),
        kappa_fronts=[float(scaling[f"overlap_rise_ratio_median_{r}"]) for r in ("weak", "crossover", "strong")],
        data_over_relaxed=_ranges(scaling, "data_over_quasistatic_median"),
        data_over_shock=_ranges(scaling, "data_over_shock_median"),
        v_s0_over_c=[float(v) for v in scaling.v_s0_over_c_modulus.values],
        front_width=float(np.nanmedian(shocks.front_width_mean.where(scaling.in_hertz_range.astype(bool)))),
        front_width_strong=float(np.nanmedian(shocks.front_width_mean.where(
            scaling.in_hertz_range.astype(bool) & (scaling.data_u_p_ratio >= scaling.attrs["strong_min"])))),
        delta_z=_interval(scaling, "exponent_delta_z"),
        z_isostatic=float(shocks.z_isostatic.mean()),
        phi=float(shocks.phi.mean()),
        rattlers=float(shocks.rattler_fraction.mean()),
        delta0=[float(d) for d in scaling.delta0.values],
        packings=int(scaling.sizes["delta0"] * scaling.sizes["seed"]),
        runs=int(scaling.in_hertz_range.sum()),
        runs_used=int(scaling.runs_used),
    )


def holds(first, second):
    """Whether two intervals {value, low, high} overlap: the quantity is the same in both runs
    within their intervals."""
    return bool(first["low"] <= second["high"] and second["low"] <= first["high"])


def render_dimension(scaling, shocks, hugoniot, finite_size, packings, figures, config, output, template_dir,
                     other=None, data_files=()):
    """The 3D run's report at `output`: verdicts, the comparison with `other` (the 2D run's
    (scaling, shocks, hugoniot) or None), the finite-size check and the packings' order
    (packings: the 3D packing datasets)."""
    output = Path(output)
    rel = lambda p: os.path.relpath(p, output.parent)  # noqa: E731
    exponents = exponent_table(scaling)
    three = dimension_quantities(scaling, shocks, hugoniot)
    two = dimension_quantities(*other) if other is not None else None
    same = {name: holds(two[name], three[name]) for name in
            ("exponent_v_s0", "exponent_strong", "crossover_level", "crossover_fit")} if two else {}
    q6 = np.array([float(p.bond_order_q6) for p in packings])
    q6_random = np.array([float(p.bond_order_q6_random) for p in packings])
    context = dict(
        exponents=exponents, counts=verdict_counts(exponents), three=three, two=two, same=same,
        prediction=prediction_summary(scaling, hugoniot), stability=stability_summary(scaling),
        order=dict(q6_max=float(q6.max()), q6_median=float(np.median(q6)), random_median=float(np.median(q6_random)),
                   over_random_max=float((q6 / q6_random).max()), packings=len(q6)),
        finite_size=dict(free_width=[float(w) for w in finite_size.free_width.values],
                         delta0=[float(d) for d in finite_size.delta0.values],
                         widths=[float(w) for w in finite_size.width.values],
                         rigidity=[(float(finite_size.width_over_rigidity_mean.sel(delta0=d).min()),
                                    float(finite_size.width_over_rigidity_mean.sel(delta0=d).max()))
                                   for d in finite_size.delta0.values],
                         v_s_over_c=[[float(v) for v in row] for row in
                                     finite_size.v_s0_over_c_mean.transpose("delta0", "width").values]),
        figures={k: embedded(v) for k, v in figures.items()},
        data_files=[dict(name=str(Path(p)), path=rel(p)) for p in data_files],
        config_yaml=yaml.safe_dump(config, sort_keys=False), provenance=provenance(),
        interval_method=scaling.attrs["interval_method"],
        n_grains=config["packing"]["n"], aspect=config["packing"]["aspect"],
    )
    html = _environment(template_dir).get_template("dimension.html.j2").render(**context)
    write_atomically(output, lambda tmp: Path(tmp).write_text(html))
    return output

"""The scaling theory across contact exponents (the alpha study: `model.alpha` a list).

Each alpha has its own packings, runs and `scaling.nc`, judged there against the claims at that
alpha (`jamshock.model.claims`).  This module sets them side by side over alpha: every judged
estimate with its 95 % interval, the claim and the verdict; the model's u_P*/u* =
(alpha - 1)^(1/(alpha - 2)) and its strong slope at the runs' own u_P/u_P*; and, where the
quasi-static prediction was run, the same estimators on each packing's own Hugoniot.
"""

import numpy as np
import xarray as xr

from ..model.theory import crossover_factor
from .verdicts import BOUNDS, judged_estimates

#: estimates of scaling.nc carried over alpha as they are: name -> (long name, with _low and _high)
BESIDE = {
    "model_slope_strong": ("model's slope of log v_S on log u_P at the strong runs' u_P/u_P*", False),
    "quasistatic_u_p_star_level_over_u_star": ("u_P*/u*, level crossing, of each packing's relaxed Hugoniot", True),
    "quasistatic_u_p_star_over_u_star": ("u_P*/u*, master-curve fit, of each packing's relaxed Hugoniot", True),
    "quasistatic_exponent_strong": ("strong slope of each packing's relaxed Hugoniot at the runs' u_P", True),
}


def alpha_dataset(scalings):
    """One dataset over alpha from {alpha: scaling dataset} (each alpha's `results/alpha_*/
    scaling.nc`): `verdicts.judged_estimates` (the claims at each alpha), `crossover_factor_model`,
    and the estimates of BESIDE where present (NaN where an alpha lacks them)."""
    alphas = sorted(scalings)
    data = judged_estimates(scalings, alphas)
    for name, (long, bounded) in BESIDE.items():
        for suffix, what in BOUNDS if bounded else BOUNDS[:1]:
            data[name + suffix] = ([float(scalings[a][name + suffix]) if name + suffix in scalings[a] else np.nan
                                    for a in alphas], long + what, "1")
    data["crossover_factor_model"] = ([crossover_factor(a) for a in alphas],
                                      "the model's u_P*/u* = (alpha - 1)^(1/(alpha - 2)) (1 at alpha = 2)", "1")
    return xr.Dataset(
        {name: ("alpha", np.asarray(values), {"long_name": long, "units": units})
         for name, (values, long, units) in data.items()},
        coords={"alpha": ("alpha", np.asarray(alphas, dtype=float),
                          {"long_name": "contact exponent alpha of V = eps delta^alpha / alpha", "units": "1"})},
    )

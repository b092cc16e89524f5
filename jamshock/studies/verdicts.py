"""Several `scaling.nc` side by side over a study's parameter (the contact exponent alpha, the
friction coefficient mu): every judged estimate with its 95 % interval, the claim it was judged
against and the verdict, as variables over that parameter."""

import numpy as np

from ..analysis.scaling import EXPONENTS

#: judged in every scaling.nc: the exponents and the two estimates of u_P*/u*
JUDGED = (*EXPONENTS, "crossover_ratio_mean", "crossover_level_mean")
BOUNDS = (("", ""), ("_low", ", lower 95 % bound"), ("_high", ", upper 95 % bound"))


def judged_estimates(scalings, keys):
    """{name: (values over keys, long name, units)} from {key: scaling dataset}: for every
    estimate of JUDGED its value, _low, _high, _claim (the value it was judged against in that
    scaling.nc) and _verdict; `packings` and `runs_in_hertz_range`."""
    data = {}
    for name in JUDGED:
        long = scalings[keys[0]][name].attrs["long_name"]
        for suffix, what in BOUNDS:
            data[name + suffix] = ([float(scalings[k][name + suffix]) for k in keys], long + what, "1")
        data[name + "_claim"] = ([float(scalings[k][name].attrs["paper"]) for k in keys],
                                 f"the claim it is judged against ({long})", "1")
        data[name + "_verdict"] = (np.array([scalings[k][name].attrs["verdict"] for k in keys], dtype=object),
                                   f"verdict against the claim ({long})", "1")
    data["packings"] = ([float(scalings[k].sizes["delta0"] * scalings[k].sizes["seed"]) for k in keys],
                        "packings (delta0, seed)", "1")
    data["runs_in_hertz_range"] = ([float(scalings[k].in_hertz_range.sum()) for k in keys],
                                   "runs with a measured strain within scaling.strain_max", "1")
    return data

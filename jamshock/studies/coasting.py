"""Fronts after the piston stops, with and without friction (the `friction_coast` and
`friction_coasting` rules; config section `friction.coasting`).

The paper says its shocks "continue to propagate even after the driving stops", while plowing
fronts in frictional media "stop almost immediately".  Each run drives the default's packing at
u_P until the front is expected at `drive_fraction` of the box, then stops the piston; the
front is followed as a pulse (`analysis.coasting`) until its height falls below `pulse_floor`
u_P or its edge passes the run's stop_fraction of the box.  Per mu, delta0 and u_P ratio: how
far it goes (and how often it dies, or reaches the end of the box first), how much of its speed
it keeps, and the rate at which its height decays with distance, as seed means with standard
errors; and its height against the distance travelled, on a common grid.
"""

import numpy as np
import xarray as xr

from ..analysis.coasting import MEASURES, height_against_distance
from ..analysis.scaling import mean_and_error

#: spacing of the distance grid of the heights (diameters)
GRID_STEP = 1.0


def distance_grid(length):
    """The grid of distances travelled since the stop, 0 to the box length (diameters)."""
    return np.arange(0.0, length + GRID_STEP / 2, GRID_STEP)


def coasting_case(fronts, mu, delta0, seed, length):
    """One packing's coasting fronts as a Dataset over (mu, delta0, seed, up_ratio[, travelled]).
    fronts: {up_ratio: `analysis.coasting.coasting_front` Dataset}; length: the box's."""
    ratios = sorted(fronts)
    grid = distance_grid(length)
    data = {}
    for name in MEASURES:
        attrs = fronts[ratios[0]][name].attrs
        data[name] = (("up_ratio",), [float(fronts[r][name]) for r in ratios], attrs)
    data["height"] = (("up_ratio", "travelled"), np.array([height_against_distance(fronts[r], grid) for r in ratios]),
                      {"long_name": "pulse height u_peak / u_P against the distance its edge travelled since the "
                                    "stop (NaN once it has died)", "units": "1"})
    ds = xr.Dataset(data, coords={
        "up_ratio": ("up_ratio", np.array(ratios, dtype=float), {"long_name": "u_P over u_P*_est", "units": "1"}),
        "travelled": ("travelled", grid, {"long_name": "distance the pulse's edge travelled since the stop",
                                          "units": "diameter"}),
    })
    ds = ds.expand_dims(mu=[float(mu)], delta0=[float(delta0)], seed=[int(seed)])
    for name, long in (("mu", "Coulomb friction coefficient mu"), ("delta0", "target mean overlap delta0"),
                       ("seed", "packing seed")):
        ds[name].attrs.update(long_name=long, units="diameter" if name == "delta0" else "1")
    return ds


def coasting_dataset(cases):
    """The study's Dataset from the packings' `coasting_case` Datasets: the runs' measures over
    (mu, delta0, seed, up_ratio), speed_kept = v_coast / v_drive, seed means (_mean) and
    standard errors (_err) of distance, speed_kept, decay_rate, died, reached_end and height
    (over the seeds whose pulse is still alive at that distance: height_runs of them), and
    decay_length = 1 / decay_rate_mean (inf where the mean rate is not positive)."""
    ds = xr.combine_by_coords(cases, combine_attrs="drop_conflicts")
    ds["speed_kept"] = ds.v_coast / ds.v_drive
    ds.speed_kept.attrs.update(long_name="v_coast / v_drive: the share of its speed the front keeps after the stop",
                               units="1")
    for name in ("distance", "speed_kept", "decay_rate", "died", "reached_end", "height"):
        mean, err = mean_and_error(ds[name].values, axis=ds[name].get_axis_num("seed"))
        dims = tuple(d for d in ds[name].dims if d != "seed")
        units = ds[name].attrs.get("units", "1")
        ds[name + "_mean"] = (dims, mean, {"long_name": f"seed mean of {name}", "units": units})
        ds[name + "_err"] = (dims, err, {"long_name": f"standard error of {name}", "units": units})
    ds["height_runs"] = (ds.height_mean.dims, np.isfinite(ds.height.values).sum(axis=ds.height.get_axis_num("seed")),
                         {"long_name": "runs whose pulse is still alive at that distance (those height_mean is over)",
                          "units": "1"})
    rate = ds.decay_rate_mean.values
    with np.errstate(divide="ignore"):
        length = np.where(rate > 0.0, 1.0 / rate, np.inf)
    ds["decay_length"] = (ds.decay_rate_mean.dims, np.where(np.isfinite(rate), length, np.nan), {
        "long_name": "1 / decay_rate_mean: the length over which the pulse's height falls by e (inf: it does not "
                     "fall)", "units": "diameter"})
    return ds

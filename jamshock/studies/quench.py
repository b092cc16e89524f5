"""The shocked material of a packing's strong runs, quenched behind the front against its control
(`systems.quench`): one packing's dataset for `studies.structure`, `results/structure/quench/`."""

import numpy as np
import xarray as xr

from ..systems.packing_file import packing_from_dataset
from ..systems.quench import front_position, quench_behind_front
from ..units import cf_attrs

QUENCHED_VARIABLES = {
    # QuenchedState field: (name in the dataset, long name, units)
    "front": ("quench_front", "front position in the quenched snapshot, from the piston", "diameter"),
    "grains": ("quenched_grains", "shocked grains quenched (between the piston and the cut behind the front)", "1"),
    "strain": ("quenched_strain", "strain of the quenched material, from its length at rest", "1"),
    "stress_xx": ("quenched_stress_xx", "force of the quenched material on the piston per width", "E*"),
    "control_stress": ("control_stress_xx", "the same for the control: the same grains from rest, compressed affinely "
                       "to the quenched strain in one step between the same piston and frozen grains, relaxed", "E*"),
    "snapshot_stress": ("snapshot_piston_stress", "force on the piston per width in the snapshot, before the quench",
                        "E*"),
    "residual": ("quenched_residual", "max |F_i| of the quenched grains over their mean contact force (the larger of "
                 "quench and control)", "1"),
    "iterations": ("quench_iterations", "FIRE iterations of the quench", "1"),
    "contacts_differing": ("quench_contacts_differing", "contacts between quenched grains in one of the quenched and "
                           "control structures and not in the other", "1"),
    "contacts": ("quench_contacts", "contacts between quenched grains in the quenched structure", "1"),
    "fluctuation_energy": ("quenched_fluctuation_energy", "kinetic energy per quenched grain in the snapshot, about "
                           "their mean velocity", "E* diameter^2"),
    "released_energy": ("quench_released_energy", "contact energy per quenched grain that the quench released",
                        "E* diameter^2"),
    "area": ("quenched_area", "area per quenched grain in the snapshot", "diameter^2"),
}


def mid_box_snapshot(run, fraction=0.5):
    """Index of the snapshot of `run` (a run Dataset) whose front lies nearest `fraction` of the
    box length."""
    u_p, length = float(run.attrs["u_p"]), float(run.attrs["box_length"])
    fronts = [u_p * float(t) + front_position(run.snapshot_position.values[k, :, 0] - u_p * float(t),
                                              run.snapshot_velocity.values[k, :, 0], u_p)
              for k, t in enumerate(run.snapshot_time.values)]
    return int(np.argmin(np.abs(np.array(fronts) - fraction * length)))


def quench_dataset(pk, runs, ratios, margin, tolerance):
    """The shocked material of the runs {u_P ratio: run Dataset} of the packing Dataset `pk` at
    `ratios`, each quenched `margin` diameters behind its front at mid-box, to `tolerance`; a
    Dataset over up_ratio (QUENCHED_VARIABLES)."""
    packing = packing_from_dataset(pk)
    values = {name: [] for name, _, _ in QUENCHED_VARIABLES.values()}
    for ratio in ratios:
        run = runs[ratio]
        k = mid_box_snapshot(run)
        u_p = float(run.attrs["u_p"])
        one = quench_behind_front(packing, run.snapshot_position.values[k], run.snapshot_velocity.values[k],
                                  run.initial_position.values, u_p * float(run.snapshot_time.values[k]), u_p,
                                  margin, tolerance, packing.masses)
        for field, (name, _, _) in QUENCHED_VARIABLES.items():
            values[name].append(float(getattr(one, field)))
    ds = xr.Dataset(coords={"up_ratio": ("up_ratio", np.asarray(ratios, dtype=float),
                                         cf_attrs("u_P over the crossover estimate u_P*_est", "1"))})
    for field, (name, long_name, units) in QUENCHED_VARIABLES.items():
        ds[name] = ("up_ratio", np.array(values[name]), cf_attrs(long_name, units))
    ds.attrs.update(margin=margin, tolerance=tolerance)
    return ds

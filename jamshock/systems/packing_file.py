"""A packing's file: a `packing.Packing` (and its measured `packing.PackingState`, its
contacts' tangential springs where it has them, and extra scalars) as an xarray Dataset, and
back.  Lengths in diameters, stresses in E* (`jamshock.units`)."""

import numpy as np
import xarray as xr

from ..md.observables import COMPONENTS, VIRIAL_COMPONENTS
from .packing import Packing


def packing_dataset(packing, state=None, extra=None):
    """A Packing (and optionally its measured PackingState and extra scalars) as a Dataset.
    A 3D packing has a z component and the attribute box_depth; a 2D one has neither."""
    components = COMPONENTS[packing.dimension]
    ds = xr.Dataset(
        {
            "position": (("grain", "component"), packing.positions,
                         {"long_name": f"grain centre ({', '.join(components)})",
                          "units": "diameter"}),
            "radius": ("grain", packing.radii, {"long_name": "grain radius", "units": "diameter"}),
        },
        coords={"component": ("component", np.array(components),
                              {"long_name": "Cartesian component", "units": "1"})},
    )
    ds.attrs.update({"box_width": packing.width, "box_length": packing.length,
                     "alpha": packing.alpha, "prefactor_form": packing.prefactor_form})
    if packing.depth is not None:
        ds.attrs["box_depth"] = packing.depth
    if state is not None:
        ds["stress"] = ("stress_component", np.asarray(state.stress),
                        {"long_name": "total stress (virial plus walls), positive in compression",
                         "units": "E*"})
        ds = ds.assign_coords(stress_component=("stress_component",
                                                np.array(VIRIAL_COMPONENTS[packing.dimension]),
                                                {"long_name": "stress tensor component", "units": "1"}))
        for name, long_name, units in (
            ("mean_overlap", "mean grain-grain contact overlap delta0", "diameter"),
            ("pressure", "pressure, the stress's trace over d", "E*"),
            ("packing_fraction", "packing fraction phi", "1"),
            ("contact_number", "contact number Z of non-rattlers", "1"),
            ("isostatic_contact_number", "isostatic Z_iso = 2 d - N_w / N' of the box (N_w wall "
             "contacts of the N' non-rattlers)", "1"),
            ("rattler_fraction", "fraction of rattlers", "1"),
            ("residual", "max |F_i| of non-rattlers over the mean contact force", "1"),
            ("mean_contact_force", "mean grain-grain contact force", "E* diameter"),
            ("load_bearing_density", "mass of the non-rattlers per area (volume in 3D)",
             f"mass / diameter^{packing.dimension}"),
            ("load_bearing_overlap", "mean overlap of the contacts between non-rattlers",
             "diameter"),
        ):
            ds[name] = ((), getattr(state, name), {"long_name": long_name, "units": units})
        if state.torque_residual is not None:
            ds["torque_residual"] = ((), state.torque_residual, {
                "long_name": "max |tau_i| / R_i of non-rattlers over the mean contact force",
                "units": "1"})
    if packing.tangential is not None:
        pairs, history = packing.tangential
        ds["tangential_pair"] = (("contact", "end"), pairs.T.astype(np.int64), {
            "long_name": "grains i < j of a contact with a tangential spring", "units": "1"})
        ds["tangential_displacement"] = (("contact", "component"), history[:-1].T, {
            "long_name": "tangential displacement xi of grain i's surface against j's",
            "units": "diameter"})
        ds["tangential_stiffness"] = ("contact", history[-1], {
            "long_name": "tangential stiffness k_t the contact last had", "units": "E*"})
    for name, (value, long_name, units) in (extra or {}).items():
        ds[name] = ((), value, {"long_name": long_name, "units": units})
    return ds


def packing_from_dataset(ds):
    """The Packing stored by `packing_dataset`."""
    tangential = None
    if "tangential_pair" in ds:
        tangential = (np.ascontiguousarray(ds["tangential_pair"].values.T, dtype=np.uint32),
                      np.ascontiguousarray(np.vstack((ds["tangential_displacement"].values.T,
                                                      ds["tangential_stiffness"].values))))
    return Packing(
        positions=np.array(ds["position"].values, dtype=float),
        radii=np.array(ds["radius"].values, dtype=float),
        width=float(ds.attrs["box_width"]),
        length=float(ds.attrs["box_length"]),
        alpha=float(ds.attrs["alpha"]),
        prefactor_form=str(ds.attrs["prefactor_form"]),
        depth=float(ds.attrs["box_depth"]) if "box_depth" in ds.attrs else None,
        tangential=tangential,
    )

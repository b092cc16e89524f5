"""Each packing's own Hugoniot: its quasi-static uniaxial path (`systems.compression`) and the
front speeds the Rayleigh line gives from it (`model.hugoniot`), as the datasets of
`results/hugoniot/` (one packing) and `results/hugoniot.nc` (all, over delta0, seed, strain).

No parameter comes from a shock run: the path is the packing's static response, and the
prediction v_S(u_P) uses only its stress, its density rho0 and, below the path's first strain,
its linear sound speed c_M.
"""

import numpy as np
import xarray as xr

from ..model.hugoniot import rayleigh_line, strain_grid
from ..systems.compression import uniaxial_path
from ..systems.packing import packing_from_dataset
from ..units import cf_attrs

PATH_VARIABLES = {
    # UniaxialPath field: (name in the dataset, long name, units)
    "stress_xx": ("stress_xx_quasistatic", "sigma_xx of the relaxed state (pair virial plus walls over W L), "
                  "positive in compression", "E*"),
    "stress_xx_affine": ("stress_xx_affine", "sigma_xx of the initial packing compressed affinely, not relaxed", "E*"),
    "wall_stress": ("wall_stress_quasistatic", "force on the left wall per width, relaxed state", "E*"),
    "overlap": ("overlap_quasistatic", "mean grain-grain contact overlap, relaxed state", "diameter"),
    "overlap_affine": ("overlap_affine", "mean grain-grain contact overlap, affine state", "diameter"),
    "contact_number": ("contact_number_quasistatic", "Z of the non-rattlers (walls included), relaxed state", "1"),
    "energy": ("energy_quasistatic", "contact energy per grain, relaxed state", "E* diameter^2"),
    "energy_affine": ("energy_affine", "contact energy per grain, affine state", "E* diameter^2"),
    "residual": ("residual_quasistatic", "max |F_i| of non-rattlers over the mean contact force, relaxed state", "1"),
    "iterations": ("iterations_quasistatic", "FIRE iterations of the step's relaxation", "1"),
    "contacts_made": ("contacts_made", "grain-grain contacts present in this relaxed state and not the last", "1"),
    "contacts_broken": ("contacts_broken", "grain-grain contacts present in the last relaxed state and not this", "1"),
    "relaxation_energy": ("relaxation_energy", "energy per grain released by the step's relaxation (affinely "
                          "compressed last state minus this)", "E* diameter^2"),
}


def path_dataset(pk, strains, tolerance, log=None):
    """The quasi-static path of the packing Dataset `pk` (a packing file) through `strains`
    (S,), relaxed to `tolerance`, with its Rayleigh-line front speeds, as a Dataset over strain."""
    packing = packing_from_dataset(pk)
    path = uniaxial_path(packing, strains, tolerance, log=log)
    density, stress0 = float(pk.density), float(path.initial.stress[0])
    delta0 = float(path.initial.mean_overlap)
    ds = xr.Dataset(coords={"strain": ("strain", path.strain, cf_attrs("uniaxial strain 1 - L / L0 along x", "1"))})
    for field, (name, long_name, units) in PATH_VARIABLES.items():
        # counts too as floats: in hugoniot.nc the strains a delta0 did not reach are NaN
        ds[name] = ("strain", getattr(path, field).astype(float), cf_attrs(long_name, units))
    for kind, stress in (("quasistatic", path.stress_xx), ("affine", path.stress_xx_affine)):
        u_p, v_s = rayleigh_line(path.strain, stress, stress0, density)
        ds[f"v_s_{kind}"] = ("strain", v_s, cf_attrs(
            f"front speed of the Rayleigh line to the {kind} state, sqrt((sigma_xx - sigma_xx,0) / (rho0 strain))", "v_g"))
        ds[f"u_p_{kind}"] = ("strain", u_p, cf_attrs(f"piston speed strain v_S of that front, {kind} path", "v_g"))
    ds["overlap_rise_quasistatic"] = ("strain", (path.overlap - delta0) / (path.strain * (1.0 - delta0)), cf_attrs(
        "kappa of the relaxed path, (overlap - delta0) / (strain (2R - delta0)) (a chain: 1)", "1"))
    for name, value, long_name, units in (
        ("stress_xx_initial", stress0, "sigma_xx of the packing at rest", "E*"),
        ("energy_initial", path.initial_energy, "contact energy per grain of the packing at rest", "E* diameter^2"),
        ("contact_number_initial", path.initial.contact_number, "Z of the packing at rest", "1"),
        ("delta0_measured", delta0, "mean overlap delta0 of the packing at rest", "diameter"),
        ("density", density, "mass per area rho0 (grain density 1)", "mass / diameter^2"),
        ("c_modulus", float(pk.c_modulus), "linear sound speed c_M of the packing: the Hugoniot's u_P -> 0 limit", "v_g"),
    ):
        ds[name] = ((), value, cf_attrs(long_name, units))
    ds.attrs["tolerance"] = tolerance
    return ds


def hugoniot_strains(delta0, largest_model_strain, per_decade, strain_margin):
    """The path's strains at delta0: `strain_grid` up to strain_margin times the model strain of
    the delta0's strongest run."""
    return strain_grid(delta0, strain_margin * largest_model_strain, per_decade)


def hugoniot_dataset(cases):
    """The paths [(delta0, seed, path Dataset), ...] in one Dataset over (delta0, seed, strain):
    strains a delta0 did not reach are NaN."""
    by_delta0 = {}
    for delta0, seed, ds in cases:
        by_delta0.setdefault(delta0, []).append(ds.expand_dims(seed=[seed]))
    parts = [xr.concat(seeds, dim="seed", join="outer").expand_dims(delta0=[d])
             for d, seeds in sorted(by_delta0.items())]
    out = xr.concat(parts, dim="delta0", join="outer", fill_value=np.nan)
    out["delta0"].attrs.update(cf_attrs("target mean overlap delta0 of the packing", "diameter"))
    out["seed"].attrs.update(cf_attrs("packing seed", "1"))
    return out

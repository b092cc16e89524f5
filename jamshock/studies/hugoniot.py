"""Each packing's own Hugoniot: its quasi-static uniaxial path (`systems.compression`) and the
front speeds the Rayleigh line gives from it (`model.hugoniot`), as the datasets of
`results/hugoniot/` (one packing) and `results/hugoniot.nc` (all, over delta0, seed, strain).

No parameter comes from a shock run: the path is the packing's static response, and the
prediction v_S(u_P) uses only its stress, its density rho0 and, below the path's first strain,
its linear sound speed c_M.

Some packings' relaxed states are also heated at their strain (`systems.heating`): their
thermal stress gives the Grüneisen parameter Gamma(eps), and with the energy jump across the
front it closes the shock Hugoniot (`model.hugoniot.mie_gruneisen_stress`), the prediction
"shock" beside the relaxed ("quasistatic") and the affine ones.  Every packing of a delta0 takes
the mean Gamma of that delta0's heated packings, at the shocked state's own heat: Gamma is a
property of the material's state, measured on a few samples of it.
"""

import numpy as np
import xarray as xr

from ..md.observables import contact_pairs
from ..model.hugoniot import gruneisen_at, mie_gruneisen_stress, rayleigh_line, strain_grid
from ..piston.parameters import time_step
from ..systems.compression import uniaxial_path
from ..systems.heating import heat
from ..systems.packing import mechanical_state
from ..systems.packing_file import packing_from_dataset
from ..units import cf_attrs, dimension_of, mean_grain_mass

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


HEATED_VARIABLES = {
    # HeatedState field: (name in the dataset, long name, units)
    "heat": ("heat", "heat per grain given to the relaxed state (its energy above the relaxed state's)", "E* diameter^2"),
    "kinetic": ("heated_kinetic_energy", "time-averaged kinetic energy per grain of the heated state", "E* diameter^2"),
    "potential": ("heated_potential_energy", "time-averaged contact energy per grain of the heated state above the "
                  "relaxed state's", "E* diameter^2"),
    "thermal_stress": ("thermal_stress", "time-averaged sigma_xx (contact virial plus kinetic) of the heated state "
                       "minus the relaxed state's", "E*"),
    "stress_xx_error": ("thermal_stress_error", "standard error of thermal_stress over blocks of the run", "E*"),
    "wall_stress": ("heated_wall_stress", "time-averaged force on the fixed wall per width, heated state", "E*"),
    "gruneisen": ("gruneisen", "Grueneisen parameter Gamma = thermal_stress (area per grain) / heat", "1"),
    "energy_drift": ("heated_energy_drift", "energy drift of the heated run over the heat", "1"),
    "quench_stress_xx": ("quenched_stress_xx", "sigma_xx of the heated state quenched by FIRE", "E*"),
    "contacts_changed": ("quenched_contacts_changed", "grain-grain contacts of the quenched state not in the relaxed "
                         "one, plus the reverse", "1"),
}


def heated_strains(strains, delta0):
    """The strains of a path whose states are heated: the powers of ten at or above delta0,
    and the path's last strain (that of its strongest runs)."""
    decade = np.abs(np.log10(strains) - np.round(np.log10(strains))) < 1e-9
    return np.flatnonzero((decade & (strains >= delta0 * (1 - 1e-9))) | (np.arange(strains.size) == strains.size - 1))


def path_dataset(pk, strains, tolerance, log=None, heating=None, seed=0, protocol="incremental"):
    """The quasi-static path of the packing Dataset `pk` (a packing file) through `strains`
    (S,), relaxed to `tolerance` by `protocol` (`compression.PROTOCOLS`), with its Rayleigh-line
    front speeds, as a Dataset over strain.
    heating: {"fractions", "crossings", "dt_factor", "heated"} (the config's hugoniot.heating
    and whether this packing is heated); the heated states' variables are over (strain,
    heat_fraction), NaN where not heated.  seed: the heated velocities' random seed."""
    packing = packing_from_dataset(pk)
    mass = mean_grain_mass(packing.dimension)
    density = float(pk.density)
    fractions = np.asarray(heating["fractions"] if heating else [], dtype=float)
    heated = {name: np.full((strains.size, fractions.size), np.nan) for name, _, _ in HEATED_VARIABLES.values()}
    chosen = set(heated_strains(strains, float(pk.mean_overlap)).tolist() if heating and heating["heated"] else [])

    def heat_state(k, state, relaxed):
        if k not in chosen:
            return
        v_s = np.sqrt(max(relaxed.stress[0] - rest.stress[0], 0.0) / (density * strains[k]))
        u_p = strains[k] * v_s
        nl = state.neighbor_list()
        largest = float(contact_pairs(state.positions, state.radii, nl.pairs, nl.n_pairs, state.width, state.depth,
                                      state.alpha, state.form)[2].max())
        dt = time_step(state.radii, 2.0 * largest, heating["dt_factor"], state.alpha, state.form,
                       state.dimension)
        duration = heating["crossings"] * state.length / max(float(pk.c_modulus), v_s)
        for f, fraction in enumerate(fractions):
            one = heat(state, fraction * 0.5 * mass * u_p**2, dt, duration, tolerance,
                       seed=seed * 1000 + k * 10 + f)
            for field, (name, _, _) in HEATED_VARIABLES.items():
                heated[name][k, f] = getattr(one, field)
            if log:
                log(f"heated at strain {strains[k]:.3e}, heat {one.heat:.3e} per grain ({fraction:g} of 1/2 m u_P^2): "
                    f"Gamma = {one.gruneisen:.4g}, thermal stress {one.thermal_stress:.3e} +- {one.stress_xx_error:.1e}, "
                    f"kinetic {one.kinetic / one.heat:.3f} of the heat, quench changed {one.contacts_changed} contacts")

    rest = mechanical_state(packing)
    path = uniaxial_path(packing, strains, tolerance, log=log, at_state=heat_state, protocol=protocol)
    stress0 = float(path.initial.stress[0])
    delta0 = float(path.initial.mean_overlap)
    ds = xr.Dataset(coords={"strain": ("strain", path.strain, cf_attrs("uniaxial strain 1 - L / L0 along x", "1")),
                            "heat_fraction": ("heat_fraction", fractions, cf_attrs(
                                "heat of a heated state over (1/2) m u_P^2 of the path's Rayleigh line there", "1"))})
    for field, (name, long_name, units) in HEATED_VARIABLES.items():
        ds[name] = (("strain", "heat_fraction"), heated[name], cf_attrs(long_name, units))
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
        ("density", density, "mass per area (volume in 3D) rho0 (grain density 1)",
         f"mass / diameter^{packing.dimension}"),
        ("area_per_grain", packing.volume / packing.n, "area (volume in 3D) per grain at rest, W L0 / N (W D L0 / N)",
         f"diameter^{packing.dimension}"),
        ("c_modulus", float(pk.c_modulus), "linear sound speed c_M of the packing: the Hugoniot's u_P -> 0 limit", "v_g"),
    ):
        ds[name] = ((), value, cf_attrs(long_name, units))
    ds.attrs.update(tolerance=tolerance, protocol=protocol, dimension=packing.dimension)
    return ds


def hugoniot_strains(delta0, largest_model_strain, per_decade, strain_margin):
    """The path's strains at delta0: `strain_grid` up to strain_margin times the model strain of
    the delta0's strongest run."""
    return strain_grid(delta0, strain_margin * largest_model_strain, per_decade)


def hugoniot_dataset(cases):
    """The paths [(delta0, seed, path Dataset), ...] in one Dataset over (delta0, seed, strain)
    (`combined_paths`), with their shock Hugoniots."""
    return shock_hugoniot(combined_paths(cases))


def combined_paths(cases):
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


def gruneisen_along(hugoniot):
    """Gamma(delta0, heat_fraction, strain) at the strains each delta0's paths reach: for each
    heat, the mean over the delta0's heated packings between its heated strains (a decade
    apart), held at the end values beyond them; NaN for a delta0 with no heated state.

    Between the heated strains Gamma is read as Gamma delta / delta, linear in log strain, with
    delta the delta0's mean relaxed overlap there: a Hertz contact's quasi-harmonic Gamma goes
    as 1 / overlap (in the default run Gamma delta stayed between 0.09 and 0.15 over four
    decades of strain while Gamma fell a thousandfold), and Gamma itself read linearly between
    the decades overstates its mid-decade values by up to 1.75 times."""
    measured = hugoniot.gruneisen.mean("seed").transpose("delta0", "heat_fraction", "strain").values
    overlap = hugoniot.overlap_quasistatic.mean("seed").values
    reached = np.isfinite(hugoniot.stress_xx_quasistatic.values).any(axis=1)
    log_strain = np.log(hugoniot.strain.values)
    out = np.full(measured.shape, np.nan)
    for i in range(measured.shape[0]):
        for f, row in enumerate(measured[i]):
            keep = np.isfinite(row) & np.isfinite(overlap[i])
            if keep.any():
                scaled = np.interp(log_strain, log_strain[keep], row[keep] * overlap[i][keep])
                out[i, f] = np.where(reached[i], scaled / overlap[i], np.nan)
    return out


def shock_hugoniot(hugoniot, iterations=100, tolerance=1e-12):
    """`hugoniot` with each packing's shock Hugoniot: the relaxed path as the cold curve
    (sigma_c, e_c), the delta0's Gamma (`gruneisen_along`) at the shocked state's own heat and
    the energy jump across the front give sigma_S(eps) and the heat behind the front
    (`mie_gruneisen_stress`), and the Rayleigh line to it v_S and u_P: the prediction "shock".
    Gamma depends on the heat, and the heat on the shocked state: solved by iteration from the
    heats' mean Gamma until Gamma changes by less than `tolerance` relative (a Gamma independent
    of the heat needs one step).  The heat is counted, as the heated states' was, in units of
    (1/2) m u_P^2 with the relaxed path's own u_P at that strain."""
    by_heat = gruneisen_along(hugoniot).transpose(1, 0, 2)[:, :, None, :]
    fractions = hugoniot.heat_fraction.values
    scalar = {name: hugoniot[name].values[:, :, None] for name in (
        "stress_xx_initial", "energy_initial", "area_per_grain", "density")}
    strain = hugoniot.strain.values
    gamma = np.broadcast_to(by_heat.mean(axis=0), hugoniot.stress_xx_quasistatic.shape)
    for _ in range(iterations):
        stress, heat_s = mie_gruneisen_stress(strain, hugoniot.stress_xx_quasistatic.values,
                                              hugoniot.energy_quasistatic.values, gamma, scalar["stress_xx_initial"],
                                              scalar["energy_initial"], scalar["area_per_grain"])
        u_p, v_s = rayleigh_line(strain, stress, scalar["stress_xx_initial"], scalar["density"])
        with np.errstate(invalid="ignore", divide="ignore"):
            fraction = heat_s / (0.5 * mean_grain_mass(dimension_of(hugoniot)) * hugoniot.u_p_quasistatic.values**2)
        updated = gruneisen_at(by_heat, fractions, np.nan_to_num(fraction, nan=fractions[0]))
        updated = np.where(np.isfinite(gamma), updated, np.nan)
        with np.errstate(invalid="ignore"):
            change = np.nanmax(np.abs(updated - gamma) / np.maximum(np.abs(gamma), 1e-300), initial=0.0)
        gamma = updated
        if change <= tolerance:
            break
    else:
        raise RuntimeError(f"the shock Hugoniot's Gamma did not settle in {iterations} iterations (last change "
                           f"{change:.1e}): Gamma changes too fast with the heat for this iteration")
    dims = ("delta0", "seed", "strain")
    return hugoniot.assign(
        gruneisen_heat=(("heat_fraction", "delta0", "strain"), by_heat[:, :, 0, :], cf_attrs(
            "Grueneisen parameter of the delta0's heated states at each heat (mean over packings), interpolated in "
            "log strain and held beyond the heated strains", "1")),
        gruneisen_path=(dims, gamma, cf_attrs(
            "Grueneisen parameter at the shock Hugoniot's own heat (gruneisen_heat, linear in the heat between the "
            "heated states' and held beyond them)", "1")),
        heat_fraction_shock=(dims, fraction, cf_attrs("the shock Hugoniot's heat over (1/2) m u_P^2, u_P the relaxed "
                                                      "path's at that strain (as the heated states' heats)", "1")),
        stress_xx_shock=(dims, stress, cf_attrs("sigma_xx of the shocked state: relaxed cold curve, Gamma and the energy "
                                                "jump (Mie-Grueneisen)", "E*")),
        heat_shock=(dims, heat_s, cf_attrs("heat per grain behind the front on the shock Hugoniot: the energy jump less "
                                           "the relaxed state's contact energy", "E* diameter^2")),
        v_s_shock=(dims, v_s, cf_attrs("front speed of the Rayleigh line to the shock Hugoniot's state", "v_g")),
        u_p_shock=(dims, u_p, cf_attrs("piston speed strain v_S of that front, shock Hugoniot", "v_g")),
    )

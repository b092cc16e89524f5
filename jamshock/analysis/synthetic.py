"""shocks.nc-like data built from the model itself, with known truth: for the scaling tests and
for the coverage the scaling rule measures at a run's own design.

Every run obeys Eqs. 2 + 5 exactly, at any contact exponent alpha: a packing of sound speed c
(c ~ delta0^((alpha-2)/2), `jamshock.model.claims`) at overlap delta0 driven at u_P = ratio
(alpha-1)^(1/(alpha-2)) u* (2.25 u* for Hertz), u* = c delta0 / (2R - delta0), has v_S = c F with
F from the exact compression ratio (theory.compression_ratio, not the interpolated master curve
the estimators use), delta_S = x delta0, and the 1D chain's energies behind the front.  Noise: a per-packing
scatter of c (the seed to seed scatter of a packing's sound speed), a part of it shared by a
seed's packings at every delta0 (they share radii and starting positions), and a per-run
scatter of v_S and K (the front-speed and energy errors).
"""

import numpy as np
import xarray as xr

from ..model.claims import HERTZ, exponents
from ..model.hugoniot import mie_gruneisen_stress, rayleigh_line, strain_grid
from ..model.theory import compression_ratio, crossover_factor, front_speed_ratio, model_energies
from ..units import MEAN_GRAIN_AREA
from .prediction import KINDS

DELTA0 = np.array([1e-4, 3e-4, 1e-3, 3e-3])
RATIOS = np.array([0.01, 0.03, 0.1, 0.3, 1.0, 3.0, 10.0, 30.0, 100.0])


def pure_law(delta0, alpha=HERTZ):
    """The paper's c = 0.8 delta0^((alpha-2)/2), 0.8 delta0^(1/4) for Hertz."""
    return 0.8 * delta0 ** exponents(alpha)["v_s0"]


def corrected_law(delta0, alpha=HERTZ, b=10.0):
    """c = 0.8 delta0^((alpha-2)/2) (1 + b delta0^(1/2))^(1/2): the shear modulus's correction
    (G/B ~ Delta z ~ delta0^(1/2) at every alpha)."""
    return pure_law(delta0, alpha) * np.sqrt(1.0 + b * np.sqrt(delta0))


def violating_law(delta0, alpha=HERTZ):
    """c ~ delta0^((alpha-2)/2 + 0.1), delta0^0.35 for Hertz: a packing that breaks the paper's law."""
    return 0.8 * delta0 ** (exponents(alpha)["v_s0"] + 0.1)


#: packing fraction of the model packings (grain density 1: rho0)
DENSITY = 0.85


def model_shocks(law, n_seeds=8, seed_scatter=0.015, run_noise=0.003, rng_seed=0, alpha=2.5,
                 delta0=DELTA0, ratios=RATIOS, shared_scatter=None, z_scatter=0.05,
                 rattler_fraction=0.0):
    """shared_scatter: the part of c's relative scatter common to a seed at every delta0
    (default: two thirds of seed_scatter); z_scatter: relative scatter of Delta z = 3.5 delta0^(1/2).

    The fronts carry the load-bearing mass (1 - rattler_fraction) rho0 at the speed c of `law`
    and obey the momentum balance exactly, so c_M = sqrt(M / rho0) = c sqrt(1 - rattler_fraction)."""
    rng = np.random.default_rng(rng_seed)
    shape = (delta0.size, n_seeds)
    shared = 2.0 * seed_scatter / 3.0 if shared_scatter is None else shared_scatter
    own = np.sqrt(max(seed_scatter**2 - shared**2, 0.0))
    c = law(delta0, alpha)[:, None] * (1.0 + own * rng.normal(size=shape) + shared * rng.normal(size=n_seeds))
    d = np.broadcast_to(delta0[:, None], shape).copy()
    x = np.array([compression_ratio(crossover_factor(alpha) * r, alpha) for r in ratios])
    u_star = c * d / (1.0 - d)
    u_p = crossover_factor(alpha) * ratios * u_star[:, :, None]
    v_s = c[:, :, None] * front_speed_ratio(x, alpha) * (1.0 + run_noise * rng.normal(size=u_p.shape))
    kinetic, potential = model_energies(x, alpha)
    scale = d[:, :, None] ** alpha
    dims = ("delta0", "seed", "up_ratio")
    load_bearing = (1.0 - rattler_fraction) * DENSITY * np.ones(shape)
    stress0 = DENSITY * c**2 * d / (alpha - 1.0)  # sigma = M delta / (alpha - 1) for a power law: any baseline
    piston = stress0[:, :, None] + load_bearing[:, :, None] * v_s * u_p
    ones = np.ones(u_p.shape)
    return xr.Dataset(
        {
            "u_p": (dims, u_p), "v_s": (dims, v_s), "plateau": (dims, np.ones(u_p.shape, dtype=np.int8)),
            "kinetic_energy": (dims, scale * kinetic * (1.0 + run_noise * rng.normal(size=u_p.shape))),
            "potential_energy": (dims, scale * potential * np.ones(u_p.shape)),
            "delta_s": (dims, d[:, :, None] * x * np.ones(u_p.shape)),
            "v_s_err": (dims, run_noise * v_s), "v_s_drift": (dims, 0.0 * ones), "v_s_drift_err": (dims, 0.0 * ones),
            "v_s_crossing": (dims, v_s), "v_s_integral": (dims, v_s), "front_width_mean": (dims, ones),
            "piston_stress": (dims, piston), "energy_error_max": (dims, 0.0 * ones),
            # a chain's shocked state: all the stress in the contacts, no random motion
            "contact_stress": (dims, piston), "kinetic_stress": (dims, 0.0 * ones),
            "fluctuation_kinetic_energy": (dims, 0.0 * ones),
            "stress0_xx": (dims[:2], stress0), "density0": (dims[:2], DENSITY * np.ones(shape)),
            "density_load_bearing": (dims[:2], load_bearing),
            "rattler_fraction": (dims[:2], rattler_fraction * np.ones(shape)),
            "delta0_load_bearing": (dims[:2], d),
            "c_modulus": (dims[:2], c * np.sqrt(1.0 - rattler_fraction)), "delta0_measured": (dims[:2], d),
            "z": (dims[:2], 4.0 + 3.5 * np.sqrt(d) * (1.0 + z_scatter * rng.normal(size=shape))),
            "z_isostatic": (dims[:2], 4.0 * np.ones(shape)),
        },
        coords={
            "delta0": ("delta0", delta0, {"long_name": "target mean overlap delta0", "units": "diameter"}),
            "seed": ("seed", np.arange(1, n_seeds + 1), {"long_name": "packing seed", "units": "1"}),
            "up_ratio": ("up_ratio", ratios, {"long_name": "u_P over u_P*_est", "units": "1"}),
        },
        attrs={"dimension": 2},
    )


def hertz_stress(strain, stress0, delta0, density, c, alpha=2.5):
    """sigma_xx(eps) of a chain-like material: overlap delta0 + eps (1 - delta0) (Eq. 2 with
    kappa = 1) and force ~ delta^(alpha-1), scaled so that d sigma / d eps = rho0 c^2 at eps = 0."""
    scale = density * c**2 / ((alpha - 1.0) * delta0 ** (alpha - 2.0) * (1.0 - delta0))
    return stress0 + scale * ((delta0 + strain * (1.0 - delta0)) ** (alpha - 1.0) - delta0 ** (alpha - 1.0))


def model_hugoniot(shocks, per_decade=12, alpha=2.5, largest=0.06):
    """hugoniot.nc of the model packings of `shocks` (`model_shocks`): each packing's path is
    the chain-like `hertz_stress` with its own c, delta0, rho0 and sigma_xx,0 (the relaxed and
    the affine path alike, kappa = 1), on the shared strain grid up to `largest`.  With
    alpha = 2.5 its Rayleigh line is the model's master curve, so the data's prediction is the
    data."""
    strains = strain_grid(float(shocks.delta0.min()), largest, per_decade)
    d = shocks.delta0.values[:, None, None]
    c, density, stress0 = (shocks[name].values[:, :, None] for name in ("c_modulus", "density0", "stress0_xx"))
    stress = hertz_stress(strains, stress0, d, density, c, alpha)
    # each delta0 from its own first strain, as the workflow's paths
    first = np.array([strain_grid(delta0, largest, per_decade)[0] for delta0 in shocks.delta0.values])
    stress = np.where(strains >= first[:, None, None], stress, np.nan)
    u_p, v_s = rayleigh_line(strains, stress, stress0, density)
    # the work of the stress per grain along the path, v0 times the integral of sigma over eps:
    # the cold energy of a material that stores all of it (no rearrangement), from e_0 = 0
    area0 = MEAN_GRAIN_AREA / density
    scale = (stress - stress0) / ((d + strains * (1.0 - d)) ** (alpha - 1.0) - d ** (alpha - 1.0))
    energy = area0 * (stress0 * strains + scale * (((d + strains * (1.0 - d)) ** alpha - d**alpha) / (alpha * (1.0 - d))
                                                   - d ** (alpha - 1.0) * strains))
    # no thermal stress (Gamma = 0): the shock Hugoniot is the relaxed path, the heat the rest of the energy jump
    _, heat = mie_gruneisen_stress(strains, stress, energy, 0.0, stress0, 0.0, area0)
    dims = ("delta0", "seed", "strain")
    shape = stress.shape
    return xr.Dataset(
        {f"{name}_{kind}": (dims, value) for kind in KINDS
         for name, value in (("stress_xx", stress), ("v_s", v_s), ("u_p", u_p))}
        | {"overlap_rise_quasistatic": (dims, np.where(np.isfinite(stress), 1.0, np.nan)),
           "energy_quasistatic": (dims, energy), "heat_shock": (dims, heat),
           "gruneisen_path": (dims, np.zeros(shape)),
           "gruneisen_heat": (("heat_fraction", "delta0", "strain"), np.zeros((1, shape[0], strains.size))),
           "c_modulus": (dims[:2], c[:, :, 0]), "stress_xx_initial": (dims[:2], stress0[:, :, 0]),
           "energy_initial": (dims[:2], np.zeros(shape[:2])), "area_per_grain": (dims[:2], area0[:, :, 0]),
           "density": (dims[:2], density[:, :, 0]), "delta0_measured": (dims[:2], d[:, :, 0] * np.ones(shape[:2]))},
        coords={"delta0": shocks.delta0, "seed": shocks.seed, "strain": ("strain", strains), "heat_fraction": [0.2]},
        attrs={"dimension": 2},
    )

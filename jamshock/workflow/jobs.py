"""The job each Snakemake rule runs, one function per rule, and the command line the rules call:

    python -m jamshock.workflow.jobs RULE --params JSON [--input NAME=PATH [PATH ...] ...]
                                     --output NAME=PATH [NAME=PATH ...]

Inputs and outputs go by the names the rule gives them (`shock`: --input packing=P.nc
--output runs=R.nc); a name followed by several paths stands for a list.  Each job is
`<rule>_job(params, inputs, outputs)` with inputs and outputs as {name: path or [paths]}:

    packing      outputs packing
    shock        inputs packing; outputs runs (every run on the packing, one group each)
    fronts       inputs runs; outputs fronts (one group each)
    collect      outputs shocks (the runs' paths come with their parameters in params)
    hugoniot_case  inputs packing; outputs path (the packing's quasi-static path)
    hugoniot     outputs hugoniot (the paths' paths in params, as for collect)
    quench       inputs packing, runs; outputs quench (the strong runs' shocked material quenched)
    structure    inputs shocks, hugoniot; outputs structure (the study's paths and quenches in params)
    scaling      inputs shocks, hugoniot; outputs scaling
    convergence  outputs convergence (paths in params, as for collect)
    figures      inputs shocks, scaling, snapshot, profile, chain, ordered, curved, steady;
                 outputs figures (a folder)
    report       inputs shocks, scaling, chain, ordered, curved, convergence, figures;
                 outputs html
    chain, curved  outputs chain, curved;  ordered  inputs packing; outputs ordered
    trajectories inputs snapshot (the Fig. 1 runs), ordered, curved; outputs fig1, fig2b, fig2c (GSD)
    alpha        outputs alpha (the alpha study: every alpha's scaling.nc, paths in params)
    alpha_figures  inputs alpha; outputs figures (a folder)
    alpha_report inputs alpha, figures; outputs html

Progress goes to stderr, which the rules send to their log files.
"""

import argparse
import json
import logging
import signal
import sys
import time
from pathlib import Path

import numpy as np
import xarray as xr

from ..output.io import DamagedInputError, read_dataset, read_runs, run_group, write_dataset, write_runs

log = logging.getLogger("jamshock")

def jammed_packing(params):
    """A packing at the target delta0 of `params` with its state, modulus M and c_M."""
    from ..systems.modulus import uniaxial_modulus
    from ..systems.packing import make_packing

    packing, report = make_packing(
        params["n"], delta0=params["delta0"], aspect=params["aspect"], seed=params["seed"],
        alpha=params["alpha"], prefactor_form=params["prefactor_form"],
        tolerance=params["tolerance"], log=log.info, dimension=params["dimension"],
    )
    state = report.state
    modulus, c_modulus = uniaxial_modulus(packing, state.mean_overlap, tolerance=params["tolerance"])
    log.info("packing done: delta0=%.4e P=%.3e phi=%.4f Z=%.3f M=%.4e c_M=%.4e in %.1f s",
             state.mean_overlap, state.pressure, state.packing_fraction, state.contact_number,
             modulus, c_modulus, report.wall_time)
    return packing, report, modulus, c_modulus


def packing_job(params, inputs, outputs):
    write_dataset(jammed_packing_dataset(params), outputs["packing"], params)


def jammed_packing_dataset(params):
    """`jammed_packing` as the Dataset of a packing file: positions, radii, state, M, c_M."""
    return _packing_file_dataset(*jammed_packing(params))


def _packing_file_dataset(packing, report, modulus, c_modulus, extra=None):
    """A packing file's Dataset: the packing, its state, M and c_M, how it was made, and extra
    scalars ({name: (value, long_name, units)})."""
    from ..systems.packing_file import packing_dataset

    extra = dict(extra or {}) | {
        "modulus": (modulus, "uniaxial (P-wave) modulus M along x", "E*"),
        "c_modulus": (c_modulus, "linear sound speed c_M = sqrt(M / rho0)", "v_g"),
        "density": (packing.packing_fraction, "mass per area (volume in 3D) rho0 (grain density 1)",
                    f"mass / diameter^{packing.dimension}"),
        "iterations": (report.iterations, "FIRE iterations", "1"),
        "wall_time": (report.wall_time, "wall time of the minimisation", "s"),
    }
    if packing.dimension == 3:
        from ..analysis.order import bond_order, contact_bonds, random_bond_order

        bonds = contact_bonds(packing)
        extra["bond_order_q6"] = (bond_order(bonds), "Steinhardt's global Q6 over the contact bonds "
                                  "(FCC: 0.5745)", "1")
        extra["bond_order_q6_random"] = (random_bond_order(bonds), "Q6 of as many bonds of random "
                                         "orientation, 1 / sqrt(bonds)", "1")
        log.info("packing: Q6 = %.4f (random bonds: %.4f)", extra["bond_order_q6"][0],
                 extra["bond_order_q6_random"][0])
    return packing_dataset(packing, report.state, extra)


def friction_packing_job(params, inputs, outputs):
    """The packings of one seed made with friction (the friction study's protocol
    "made_with_friction"): one decompression with Coulomb's mu = params["mu"] on
    (`packing.decompression_series`) through each of params["delta0"], then each one's M and c_M
    with the same friction.  params also hold "poisson_ratio", "n", "aspect", "seed", "alpha",
    "prefactor_form", "tolerance", "target_accuracy" and "dimension".  outputs: packings, one
    path per delta0 in that order."""
    from ..systems.packing import decompression_series

    friction = _grain_friction(params)
    series = decompression_series(
        params["n"], delta0=params["delta0"], aspect=params["aspect"], seed=params["seed"],
        alpha=params["alpha"], prefactor_form=params["prefactor_form"],
        tolerance=params["tolerance"], target_accuracy=params["target_accuracy"], log=log.info,
        dimension=params["dimension"], friction=friction,
    )
    paths = outputs["packings"]
    paths = [paths] if isinstance(paths, str) else paths
    for (packing, report), path in zip(series, paths, strict=True):
        state = report.state
        modulus, c_modulus = _modulus_or_nan(packing, state.mean_overlap, params["tolerance"],
                                             friction)
        log.info("friction packing done: mu=%g delta0=%.4e phi=%.4f Z=%.3f rattlers=%.3f "
                 "residuals %.1e (forces) %.1e (torques) c_M=%.4e in %.1f s", params["mu"],
                 state.mean_overlap, state.packing_fraction, state.contact_number,
                 state.rattler_fraction, state.residual, state.torque_residual, c_modulus,
                 report.wall_time)
        extra = {"friction_coefficient": (params["mu"], "Coulomb friction coefficient mu the "
                                          "packing was made and measured with", "1"),
                 "stiffness_ratio": (friction.stiffness_ratio, "Mindlin's k_t / k_n", "1")}
        write_dataset(_packing_file_dataset(packing, report, modulus, c_modulus, extra), path,
                      params)


def piston_parameters(params, u_p):
    """The PistonParameters of a piston run of the workflow (config section `shock`)."""
    from ..piston.parameters import PistonParameters

    return PistonParameters(
        u_p=u_p, dt_factor=params["dt_factor"], frames=params["frames"],
        bin_width=params["bin_width"], stop_fraction=params["stop_fraction"],
        energy_tolerance=params["energy_tolerance"],
        snapshot_fronts=tuple(params.get("snapshot_fronts", (0.5,))),
        friction=params.get("friction", 0.0), poisson_ratio=params.get("poisson_ratio", 0.25),
        drive_fraction=params.get("drive_fraction"), pulse_floor=params.get("pulse_floor", 0.1),
    )


def shock_job(params, inputs, outputs):
    """Every piston run on one packing, in one file of runs (`io.write_runs`): params hold the
    config's `shock` section, "up_ratios" (the packing's delta0's runs) and, for the Fig. 1
    packing, "snapshot": {"up_ratio", "fronts"} (that run's full snapshots)."""
    pk = read_dataset(inputs["packing"])
    snapshot = params.get("snapshot") or {}
    runs, start = {}, time.perf_counter()
    for k, ratio in enumerate(params["up_ratios"]):
        run_params = dict(params, up_ratio=ratio)
        if ratio == snapshot.get("up_ratio"):
            run_params["snapshot_fronts"] = snapshot["fronts"]
        runs[ratio] = shock_run(pk, run_params)
        log.info("run %d of %d done, %.0f s so far", k + 1, len(params["up_ratios"]),
                 time.perf_counter() - start)
    write_runs(runs, outputs["runs"], params)


def shock_run(pk, params):
    """The piston run on the packing Dataset `pk` at u_P = params["up_ratio"] u_P*_est, with
    the rest of params the config's `shock` section; u_P*_est is the packing's own, or
    params["u_p_scale"] where given."""
    from ..model.theory import crossover_estimate
    from ..piston.run import run_piston
    from ..systems.packing_file import packing_from_dataset

    packing = packing_from_dataset(pk)
    delta0 = float(pk.mean_overlap)
    scale = params.get("u_p_scale") or crossover_estimate(float(pk.c_modulus), delta0, packing.alpha)
    u_p = params["up_ratio"] * scale
    log.info("shock: delta0=%.4e u_P/u_P*_est=%g u_P=%.4e", delta0, params["up_ratio"], u_p)
    ds = run_piston(packing, piston_parameters(params, u_p), delta0=delta0, log=log.info)
    ds.attrs["up_ratio"] = params["up_ratio"]
    return ds


def fronts_job(params, inputs, outputs):
    """The fronts of one packing's runs (inputs runs), one group each (outputs fronts)."""
    from ..analysis.fronts import measure_front

    fronts = {}
    for ratio, run in read_runs(inputs["runs"]).items():
        ds = measure_front(run, window=tuple(params["window"]), margin=params["margin"])
        log.info("fronts: u_P=%.4e v_S=%.5f +- %.5f delta_S=%.4e", float(ds.u_p), float(ds.v_s),
                 float(ds.v_s_err), float(ds.delta_s))
        fronts[ratio] = ds.assign_attrs(up_ratio=ratio)
    write_runs(fronts, outputs["fronts"], params)


SHOCK_VARIABLES = ("u_p", "v_s", "v_s_err", "v_s_drift", "v_s_drift_err", "plateau",
                   "v_s_crossing", "v_s_integral", "front_width_mean", "delta_s", "delta_s_err",
                   "piston_stress", "piston_stress_err", "kinetic_energy", "potential_energy",
                   "contact_stress", "kinetic_stress", "fluctuation_kinetic_energy", "energy_error_max")
PACKING_VARIABLES = {
    "delta0_measured": (lambda ds: ds.mean_overlap, "measured mean contact overlap delta0", "diameter"),
    "phi": (lambda ds: ds.packing_fraction, "packing fraction phi", "1"),
    "z": (lambda ds: ds.contact_number, "contact number Z of non-rattlers", "1"),
    "z_isostatic": (lambda ds: ds.isostatic_contact_number,
                    "isostatic contact number Z_iso = 2 d - N_w / N' of the packing's box", "1"),
    "stress0": (lambda ds: ds.pressure, "initial pressure of the packing", "E*"),
    "stress0_xx": (lambda ds: ds.stress.sel(stress_component="xx"),
                   "initial stress sigma_xx of the packing (along the piston's motion)", "E*"),
    "density0": (lambda ds: ds.density, "mass per area rho0 ahead of the front", "mass / diameter^2"),
    "c_modulus": (lambda ds: ds.c_modulus, "linear sound speed c_M = sqrt(M / rho0)", "v_g"),
    "modulus": (lambda ds: ds.modulus, "uniaxial modulus M", "E*"),
    "rattler_fraction": (lambda ds: ds.rattler_fraction, "fraction of grains that are rattlers", "1"),
    "density_load_bearing": (lambda ds: ds.load_bearing_density,
                             "mass per area of the non-rattlers", "mass / diameter^2"),
    "delta0_load_bearing": (lambda ds: ds.load_bearing_overlap,
                            "mean overlap of the contacts between non-rattlers", "diameter"),
}


def shocks_dataset(fronts, packings):
    """One dataset over (delta0, seed, up_ratio), the layout of results/shocks.nc, from front
    datasets {(delta0, seed, up_ratio): Dataset} and packing datasets {(delta0, seed): Dataset}."""
    delta0s = sorted({d for d, _ in packings})
    seeds = sorted({s for _, s in packings})
    ratios = sorted({r for _, _, r in fronts})
    shape = (len(delta0s), len(seeds), len(ratios))
    data = {name: np.full(shape, np.nan) for name in SHOCK_VARIABLES}
    attrs = {}
    for (d, s, r), ds in fronts.items():
        index = (delta0s.index(d), seeds.index(s), ratios.index(r))
        for name in SHOCK_VARIABLES:
            data[name][index] = float(ds[name])
            attrs[name] = dict(ds[name].attrs)
    pdata = {name: np.full(shape[:2], np.nan) for name in PACKING_VARIABLES}
    for (d, s), ds in packings.items():
        for name, (source, _, _) in PACKING_VARIABLES.items():
            pdata[name][delta0s.index(d), seeds.index(s)] = float(source(ds))
    dims = ("delta0", "seed", "up_ratio")
    dimension = next(iter(packings.values())).sizes["component"]
    return xr.Dataset(
        {name: (dims, value, attrs.get(name, {})) for name, value in data.items()}
        | {name: (dims[:2], pdata[name], {"long_name": ln, "units": units})
           for name, (_, ln, units) in PACKING_VARIABLES.items()},
        coords={
            "delta0": ("delta0", np.array(delta0s), {"long_name": "target mean overlap delta0", "units": "diameter"}),
            "seed": ("seed", np.array(seeds), {"long_name": "packing seed", "units": "1"}),
            "up_ratio": ("up_ratio", np.array(ratios),
                         {"long_name": "u_P over u_P*_est = 2.25 c_M delta0 / (2R - delta0) "
                                       "((alpha-1)^(1/(alpha-2)) in place of 2.25 at alpha other than 5/2)", "units": "1"}),
        },
        attrs={"dimension": dimension},
    )


def collect_job(params, inputs, outputs):
    """One dataset over (delta0, seed, up_ratio) from the per-run front and packing files.

    params["fronts"] and params["packings"] list (delta0, seed, path of fronts) and
    (delta0, seed, path); the other keys are kept as provenance.
    """
    params = dict(params)
    fronts = {(d, s, r): ds for d, s, path in params.pop("fronts")
              for r, ds in read_runs(path).items()}
    packings = {(d, s): read_dataset(path) for d, s, path in params.pop("packings")}
    write_dataset(shocks_dataset(fronts, packings), outputs["shocks"], params)


def hugoniot_case_job(params, inputs, outputs):
    """One packing's quasi-static path: params hold "delta0", "largest_strain" (the model
    strain of the delta0's strongest run), "protocol", "per_decade", "strain_margin", "tolerance"
    (the packing's), "seed" and "heating" (the config's hugoniot.heating, with "heated": whether this
    packing's states are heated); inputs: packing; outputs: path."""
    from ..studies.hugoniot import hugoniot_strains, path_dataset

    strains = hugoniot_strains(params["delta0"], params["largest_strain"], params["per_decade"],
                               params["strain_margin"])
    log.info("hugoniot: %d strains from %.3g to %.3g", strains.size, strains[0], strains[-1])
    ds = path_dataset(read_dataset(inputs["packing"]), strains, params["tolerance"], log=log.info,
                      heating=params["heating"], seed=params["seed"], protocol=params["protocol"])
    write_dataset(ds, outputs["path"], params)


def hugoniot_job(params, inputs, outputs):
    """params: "cases" lists (delta0, seed, path file); outputs: hugoniot."""
    from ..studies.hugoniot import hugoniot_dataset

    cases = [(delta0, seed, read_dataset(path)) for delta0, seed, path in params["cases"]]
    write_dataset(hugoniot_dataset(cases), outputs["hugoniot"], params)


def quench_job(params, inputs, outputs):
    """The shocked material of one packing's strong runs quenched behind the front (inputs
    packing, runs; params "ratios", "margin", "tolerance"); outputs: quench."""
    from ..studies.quench import quench_dataset

    runs = read_runs(inputs["runs"], params["ratios"])
    ds = quench_dataset(read_dataset(inputs["packing"]), runs, params["ratios"], params["margin"],
                        params["tolerance"])
    for ratio in params["ratios"]:
        one = ds.sel(up_ratio=ratio)
        log.info("quench: u_P ratio %g, %d grains at strain %.4e: sigma_xx %.4e (control %.4e, snapshot %.4e), "
                 "%d of %d contacts differ from the control's, residual %.1e in %d iterations", ratio,
                 int(one.quenched_grains), float(one.quenched_strain), float(one.quenched_stress_xx),
                 float(one.control_stress_xx), float(one.snapshot_piston_stress), int(one.quench_contacts_differing),
                 int(one.quench_contacts), float(one.quenched_residual), int(one.quench_iterations))
    write_dataset(ds, outputs["quench"], params)


def structure_job(params, inputs, outputs):
    """inputs: shocks, hugoniot; params: "paths" lists (label, delta0, seed, path file),
    "quenched" (delta0, seed, quench file), "default_path", and the scaling's "weak_max",
    "strong_min", "strain_max", "alpha"; outputs: structure."""
    from ..studies.structure import structure_dataset

    paths = {}
    for name, delta0, seed, path in params["paths"]:
        paths.setdefault(name, []).append((delta0, seed, read_dataset(path)))
    quenched = [(delta0, seed, read_dataset(path)) for delta0, seed, path in params["quenched"]]
    ds = structure_dataset(read_dataset(inputs["shocks"]), read_dataset(inputs["hugoniot"]), paths, quenched,
                           params["default_path"], params["weak_max"], params["strong_min"],
                           params["strain_max"], params["alpha"])
    for name in ds.path.values:
        log.info("structure: path %s, v_S over its prediction %s (weak to strong), %d stress drops, %d sub-sonic "
                 "states", name, np.round(ds.data_over_path_median.sel(path=name).values, 4),
                 int(ds.stress_drops.sel(path=name).sum()), int(ds.subsonic_states.sel(path=name).sum()))
    log.info("structure: %d strong runs quenched, mean excess %.4f, structural share %.3f +- %.3f, thermal share "
             "%.3f +- %.3f", int(ds.quenched_runs), float(ds.run_excess_mean), float(ds.structural_share),
             float(ds.structural_share_error), float(ds.thermal_share), float(ds.thermal_share_error))
    write_dataset(ds, outputs["structure"], params)


def _fronts_at_ratios(pk, shock, params, on_run):
    """The piston runs on the packing Dataset pk at each of params["up_ratios"] (shock: the
    config's `shock` section for them), each one's front measured with params["fronts"]:
    {(delta0, seed, up_ratio): front}, with delta0 and seed from params.  on_run(k, ratio, run,
    front) follows each run (its log line, what else it keeps of the run)."""
    from ..analysis.fronts import measure_front

    fronts = {}
    for k, ratio in enumerate(params["up_ratios"]):
        run = shock_run(pk, dict(shock, up_ratio=ratio))
        front = measure_front(run, tuple(params["fronts"]["window"]), params["fronts"]["margin"])
        fronts[(params["delta0"], params["seed"], ratio)] = front
        on_run(k, ratio, run, front)
    return fronts


def finite_size_case_job(params, inputs, outputs):
    """One case of the finite-size study: the piston runs on one packing (inputs: packing, the
    default's own where the case is one of its packings).  params hold "width" (nominal),
    "delta0", "seed", "up_ratios", and the config's "shock" and "fronts" sections.
    outputs: case, a Dataset laid out as results/shocks.nc (one delta0, one seed) with the
    box's size."""
    pk = read_dataset(inputs["packing"])

    def on_run(k, ratio, run, front):
        log.info("finite size: W=%.4g run %d of %d (u_P ratio %g): v_S=%.5f +- %.5f",
                 params["width"], k + 1, len(params["up_ratios"]), ratio, float(front.v_s),
                 float(front.v_s_err))

    fronts = _fronts_at_ratios(pk, params["shock"], params, on_run)
    ds = shocks_dataset(fronts, {(params["delta0"], params["seed"]): pk})
    ds["box_width"] = (("delta0", "seed"), [[pk.attrs["box_width"]]],
                       {"long_name": "box width W", "units": "diameter"})
    ds.attrs.update(width=params["width"], box_length=pk.attrs["box_length"], n=pk.sizes["grain"])
    write_dataset(ds, outputs["case"], params)


def friction_case_job(params, inputs, outputs):
    """One case of the friction study: the piston runs at Coulomb's mu = params["mu"] on one
    packing (inputs: packing) of protocol params["protocol"]: "switched_on", one of the
    default's packings, or "made_with_friction", a packing made with friction at mu; either is
    run at the u_P of the default's packing of the same delta0 and seed (inputs: reference, the
    packing itself for switched_on), so that the runs pair with mu = 0's.  params hold "mu", "poisson_ratio", "delta0", "seed",
    "up_ratios", "tolerance" (the packings'), and the config's "shock" and "fronts" sections.
    outputs: case, a Dataset laid out as results/shocks.nc (one delta0, one seed) with each
    run's shares of the piston's work dissipated by sliding and held by the spins, the
    packing's c_M with friction at mu, its quasi-static path with friction at the strains
    params["path_strains"] times its delta0 (`_friction_path`) and each run's front speed
    along that path's Rayleigh line (`model.hugoniot.speed_at`: continued below the path to c_M
    with friction, or NaN there where that is not defined)."""
    from ..model.hugoniot import speed_at
    from ..model.theory import crossover_estimate
    from ..studies.friction import run_shares

    pk = read_dataset(inputs["packing"])
    reference = read_dataset(inputs["reference"])
    u_p_scale = crossover_estimate(float(reference.c_modulus), float(reference.mean_overlap),
                                   float(reference.attrs["alpha"]))
    c_friction = _friction_c_modulus(pk, params)
    shares = {}

    def on_run(k, ratio, run, front):
        shares[ratio] = run_shares(run)
        log.info("friction: mu=%g run %d of %d (u_P ratio %g): v_S=%.5f +- %.5f, sliding %.3g and "
                 "spins %.3g of the work", params["mu"], k + 1, len(params["up_ratios"]), ratio,
                 float(front.v_s), float(front.v_s_err), *shares[ratio])

    shock = dict(params["shock"], friction=params["mu"], poisson_ratio=params["poisson_ratio"],
                 u_p_scale=u_p_scale)
    fronts = _fronts_at_ratios(pk, shock, params, on_run)
    ds = shocks_dataset(fronts, {(params["delta0"], params["seed"]): pk})
    shares = np.array([shares[ratio] for ratio in ds.up_ratio.values])
    for column, name, long_name in ((0, "sliding_share", "D_slide / W at the run's end"),
                                    (1, "rotational_share", "K_rot / W at the run's end")):
        ds[name] = (("delta0", "seed", "up_ratio"), shares[None, None, :, column],
                    {"long_name": long_name, "units": "1"})
    ds["c_modulus_friction"] = (("delta0", "seed"), [[c_friction]], {
        "long_name": "linear sound speed c_M of the packing with friction at mu (NaN: no strain "
                     "gave a linear response)", "units": "v_g"})
    path = _friction_path(pk, params)
    for name, values in path.items():
        ds[name] = (("delta0", "seed", "path_point"), values[None, None, :], PATH_ATTRS[name])
    ds = ds.assign_coords(path_point=("path_point", np.asarray(params["path_strains"], dtype=float), {
        "long_name": "strain of the quasi-static path over delta0", "units": "1"}))
    ds["v_s_quasistatic"] = (("delta0", "seed", "up_ratio"), speed_at(
        ds.u_p.values, path["path_strain"], path["v_s_path"], c_friction), {
        "long_name": "front speed at the run's u_P along the Rayleigh line of the packing's "
                     "quasi-static path with friction at mu", "units": "v_g"})
    # a frictionless packing holds no tangential force: its torques are 0
    torques = float(pk.torque_residual) if "torque_residual" in pk else 0.0
    for name, value, long_name in (
            ("residual", float(pk.residual), "the packing's max |F_i| of non-rattlers over the "
             "mean contact force"),
            ("torque_residual", torques, "the packing's max |tau_i| / R_i of non-rattlers over "
             "the mean contact force")):
        ds[name] = (("delta0", "seed"), [[value]], {"long_name": long_name, "units": "1"})
    if inputs["reference"] != inputs["packing"]:
        ds.up_ratio.attrs["long_name"] = ("u_P over u_P*_est of the default's packing of the "
                                          "same delta0 and seed")
    ds.attrs.update(mu=params["mu"], protocol=params["protocol"])
    write_dataset(ds, outputs["case"], params)


PATH_ATTRS = {
    "path_strain": {"long_name": "strain eps = 1 - L / L0 of the quasi-static path's state",
                    "units": "1"},
    "stress_xx_path": {"long_name": "sigma_xx of the path's relaxed state with friction at mu",
                       "units": "E*"},
    "v_s_path": {"long_name": "front speed of the Rayleigh line from the packing at rest to the "
                              "path's state", "units": "v_g"},
    "z_path": {"long_name": "Z of the non-rattlers (walls included), the path's relaxed state",
               "units": "1"},
    "residual_path": {"long_name": "max |F_i| of non-rattlers over the mean contact force, the "
                                   "path's relaxed state", "units": "1"},
}


def _friction_path(pk, params):
    """The quasi-static path of the packing Dataset pk with friction at params["mu"] (none at 0),
    through params["path_strains"] times its measured delta0 by the jump protocol (each strain
    applied to the packing as made, its springs loaded, then relaxed to params["tolerance"]):
    {name in PATH_ATTRS: (P,)}."""
    from ..model.hugoniot import rayleigh_line
    from ..systems.compression import uniaxial_path
    from ..systems.packing_file import packing_from_dataset

    friction = _grain_friction(params) if params["mu"] > 0 else None
    strains = float(pk.mean_overlap) * np.asarray(params["path_strains"], dtype=float)
    path = uniaxial_path(packing_from_dataset(pk), strains, params["tolerance"], log=log.info,
                         protocol="jump", friction=friction)
    _, v_s = rayleigh_line(path.strain, path.stress_xx, path.initial.stress[0],
                           float(pk.packing_fraction))
    return {"path_strain": path.strain, "stress_xx_path": path.stress_xx, "v_s_path": v_s,
            "z_path": path.contact_number, "residual_path": path.residual}


def _friction_c_modulus(pk, params):
    """c_M of the packing Dataset pk with friction at params["mu"]: the packing's own where it
    was measured so (made with that friction, or mu = 0), else measured here from its state
    (`modulus.uniaxial_modulus` with friction, the springs starting unloaded; NaN where it
    is not defined, `_modulus_or_nan`)."""
    from ..systems.packing_file import packing_from_dataset

    friction = _grain_friction(params)
    made_with = (float(pk["friction_coefficient"]), float(pk["stiffness_ratio"])) \
        if "friction_coefficient" in pk else (0.0, None)
    if made_with[0] == params["mu"] and made_with[1] in (None, friction.stiffness_ratio):
        return float(pk.c_modulus)
    c_modulus = _modulus_or_nan(packing_from_dataset(pk), float(pk.mean_overlap),
                                params["tolerance"], friction)[1]
    log.info("friction: c_M = %.5f with mu = %g (%.5f without)", c_modulus, params["mu"],
             float(pk.c_modulus))
    return c_modulus


def _grain_friction(params):
    """The `friction.GrainFriction` of params["mu"] and params["poisson_ratio"] (Mindlin's
    k_t / k_n)."""
    from ..md.friction import GrainFriction, mindlin_ratio

    return GrainFriction(params["mu"], mindlin_ratio(params["poisson_ratio"]))


def _modulus_or_nan(packing, overlap, tolerance, friction):
    """(M, c_M) of `modulus.uniaxial_modulus` with friction, or NaNs, logged, where no strain
    gives a linear response: packings made with weak friction soften under every strain
    measured (docs/friction.md), and their fronts are set against the quasi-static path."""
    from ..systems.modulus import NonlinearModulusError, uniaxial_modulus

    try:
        return uniaxial_modulus(packing, overlap, tolerance=tolerance, friction=friction)
    except NonlinearModulusError as error:  # a relaxation that fails still stops the job
        log.info("friction: no linear c_M with mu = %g: %s", friction.coefficient, error)
        return np.nan, np.nan


def friction_coast_job(params, inputs, outputs):
    """Fronts after the piston stops, on one of the default's packings (inputs: packing) at
    Coulomb's mu = params["mu"]: params hold "mu", "poisson_ratio", "delta0", "seed", the
    config's "shock" section and friction.coasting ("drive_fraction", "pulse_floor",
    "up_ratios").  outputs: case (`studies.coasting.coasting_case`)."""
    from ..analysis.coasting import coasting_front
    from ..studies.coasting import coasting_case

    pk = read_dataset(inputs["packing"])
    coast = params["coasting"]
    shock = dict(params["shock"], friction=params["mu"], poisson_ratio=params["poisson_ratio"],
                 drive_fraction=coast["drive_fraction"], pulse_floor=coast["pulse_floor"],
                 snapshot_fronts=[])
    fronts = {}
    for k, ratio in enumerate(coast["up_ratios"]):
        run = shock_run(pk, dict(shock, up_ratio=ratio))
        front = coasting_front(run, coast["pulse_floor"], shock["stop_fraction"])
        fronts[ratio] = front
        fate = ("died" if front.died else "reached the end" if front.reached_end else
                "still alive when the run ended")
        log.info("coasting: mu=%g run %d of %d (u_P ratio %g): stopped at x=%.1f, v=%.4f before "
                 "and %.4f after; went %.1f diameters (%s), decay rate %.3g per diameter, stop: %s",
                 params["mu"], k + 1, len(coast["up_ratios"]), ratio, float(front.x_stop),
                 float(front.v_drive), float(front.v_coast), float(front.distance), fate,
                 float(front.decay_rate), run.attrs["stop_reason"])
    ds = coasting_case(fronts, params["mu"], params["delta0"], params["seed"],
                       float(pk.attrs["box_length"]))
    write_dataset(ds, outputs["case"], params)


def friction_coasting_job(params, inputs, outputs):
    """params: "cases" (every coasting case file); outputs: coasting."""
    from ..studies.coasting import coasting_dataset

    ds = coasting_dataset([read_dataset(path) for path in params["cases"]])
    for mu in ds.mu.values:
        sel = ds.sel(mu=mu)
        log.info("coasting: mu=%g: distance %s diameters, speed kept %s; of %d runs %d died and %d "
                 "reached the end", mu, np.round(sel.distance_mean.values, 1),
                 np.round(sel.speed_kept_mean.values, 3), int(np.isfinite(sel.distance.values).sum()),
                 int(np.nansum(sel.died.values)), int(np.nansum(sel.reached_end.values)))
    write_dataset(ds, outputs["coasting"], params)


def _combined_cases(paths):
    """One Dataset over (delta0, seed, up_ratio) from case files laid out as results/shocks.nc
    (one delta0 and seed each), NaN where a delta0 did not run a ratio.  Each case is first
    brought onto every case's ratios: combined as they are, cases with different ratios would
    have their packings' variables spread along up_ratio."""
    cases = [read_dataset(path) for path in paths]
    ratios = sorted({float(r) for case in cases for r in case.up_ratio.values})
    return xr.combine_by_coords([case.reindex(up_ratio=ratios) for case in cases],
                                combine_attrs="drop_conflicts")


def friction_scaling_job(params, inputs, outputs):
    """One mu's scaling analysis, as results/scaling.nc's at the friction study's design:
    params "mu", "protocol", "cases" (its case files), the config's "scaling" section and
    "alpha"; outputs: scaling, with the runs' sliding and spin shares of the work."""
    from ..analysis.scaling import scaling_dataset
    from ..analysis.validity import run_validity
    from ..studies.friction import share_summaries

    shocks = _combined_cases(params["cases"])
    section = params["scaling"]
    ds = scaling_dataset(shocks, section["weak_max"], section["strong_min"], section["strain_max"],
                         alpha=params["alpha"], coverage_replicas=section["coverage_replicas"])
    ds = ds.merge(run_validity(shocks, section["weak_max"], section["strain_max"]))
    ds = ds.merge(share_summaries(shocks, ds.in_hertz_range))
    ds.attrs.update(mu=params["mu"], protocol=params["protocol"])
    _log_verdicts(ds, f"friction mu={params['mu']:g}: ")
    log.info("friction mu=%g: sliding dissipates a median %.3g of the work in the fits' runs",
             params["mu"], float(ds.sliding_share_median))
    write_dataset(ds, outputs["scaling"], params)


def friction_job(params, inputs, outputs):
    """params: "cases" lists (protocol, mu, case path), mu = 0 once, the reference of every
    protocol; "scalings" (protocol, mu, that case set's scaling path); "weak_max",
    "strong_min", "strain_max", "alpha".  outputs: friction, over (protocol, mu, ...)."""
    from ..studies.friction import combined_protocols, friction_dataset

    paths, scaling_paths = {}, {}
    for protocol, mu, path in params["cases"]:
        paths.setdefault((protocol, float(mu)), []).append(path)
    for protocol, mu, path in params["scalings"]:
        scaling_paths[(protocol, float(mu))] = path
    cases = {key: _combined_cases(files) for key, files in paths.items()}
    scalings = {key: read_dataset(path) for key, path in scaling_paths.items()}
    reference = [key for key in cases if key[1] == 0.0]
    if len(reference) != 1:
        raise ValueError(f"the friction study needs mu = 0 once, as its reference; got {reference}")
    studies = []
    for protocol in sorted({p for p, mu in cases if mu > 0.0}):
        keys = reference + sorted(k for k in cases if k[0] == protocol and k[1] > 0.0)
        ds = friction_dataset({mu: cases[(p, mu)] for p, mu in keys},
                              {mu: scalings[(p, mu)] for p, mu in keys}, params["weak_max"],
                              params["strong_min"], params["strain_max"], params["alpha"],
                              protocol)
        for mu in ds.mu.values[1:]:
            sel = ds.sel(mu=mu)
            log.info("friction (%s): mu=%g v_S differs from mu = 0 in %d of %d cells, by up to "
                     "%.2f %%; sliding dissipates a median %.3g of the work", protocol, mu,
                     int(sel.speed_differs.sum()), int(sel.speed_compared.sum()),
                     100 * float(np.nanmax(np.abs(sel.speed_ratio_mean - 1.0))),
                     float(np.nanmedian(sel.sliding_share_mean)))
        studies.append(ds)
    write_dataset(combined_protocols(studies), outputs["friction"], params)


def friction_report_job(params, inputs, outputs):
    """The friction study's page: inputs friction; params "config", "templates", "figures"
    (folder), "scalings" (each mu's scaling.nc, linked), "coasting" (the fronts after the
    piston stops: [path], or [] where not run); outputs html."""
    from ..output.friction_report import friction_figures, render_friction

    study = read_dataset(inputs["friction"])
    coasting_file = params["coasting"][0] if params["coasting"] else None
    coasting = read_dataset(coasting_file) if coasting_file else None
    figures = friction_figures(study, params["figures"], coasting)
    render_friction(study, figures, params["config"], outputs["html"], params["templates"],
                    inputs["friction"], params["scalings"], coasting, coasting_file)
    log.info("friction report written to %s", outputs["html"])


def finite_size_job(params, inputs, outputs):
    """params: "cases" lists (nominal width, case path); "length" (nominal L), "weak_max",
    "strain_max", "alpha".
    outputs: finite_size."""
    from ..studies.finite_size import finite_size_dataset

    by_width = {}
    for width, path in params["cases"]:
        by_width.setdefault(width, []).append(read_dataset(path))
    cases = {width: xr.combine_by_coords(parts, combine_attrs="drop_conflicts")
             for width, parts in by_width.items()}
    ds = finite_size_dataset(cases, params["length"], params["weak_max"], params["strain_max"],
                             params["alpha"])
    for d in ds.delta0.values:
        log.info("finite size: delta0=%g free from width %g (W/l* from %.2f to %.2f)", d,
                 float(ds.free_width.sel(delta0=d)),
                 float(ds.width_over_rigidity_mean.sel(delta0=d).min()),
                 float(ds.width_over_rigidity_mean.sel(delta0=d).max()))
    write_dataset(ds, outputs["finite_size"], params)


def scaling_job(params, inputs, outputs):
    from ..analysis.prediction import prediction_dataset
    from ..analysis.scaling import scaling_dataset
    from ..analysis.stability import stability_dataset
    from ..analysis.validity import run_validity

    shocks = read_dataset(inputs["shocks"])
    ds = scaling_dataset(shocks, params["weak_max"], params["strong_min"], params["strain_max"],
                         alpha=params["alpha"], coverage_replicas=params["coverage_replicas"])
    ds = ds.merge(run_validity(shocks, params["weak_max"], params["strain_max"]))
    hugoniot = read_dataset(inputs["hugoniot"])
    ds = ds.merge(prediction_dataset(shocks, hugoniot, params["weak_max"], params["strong_min"], params["strain_max"],
                                     params["alpha"], ds.model_deviation_unfitted.values))
    ds = ds.merge(stability_dataset(shocks, hugoniot, ds))
    _log_verdicts(ds)
    write_dataset(ds, outputs["scaling"], params)


def _log_verdicts(ds, prefix=""):
    """Every verdict of a scaling dataset, and its intervals' measured coverage, to the log."""
    for name, var in ds.data_vars.items():
        if "verdict" in var.attrs:
            log.info("%s%s = %.4f [%.4f, %.4f] (paper %s): %s: %s", prefix, name, float(var),
                     float(ds[name + "_low"]), float(ds[name + "_high"]), var.attrs["paper"],
                     var.attrs["verdict"], var.attrs["verdict_reason"])
    for name in (n for n in ds.data_vars if n.startswith("coverage_")):
        log.info("%s%s = %.3f (%s)", prefix, name, float(ds[name]), ds.attrs["coverage_noise"])


def convergence_job(params, inputs, outputs):
    """params: "cases" lists (delta0, packing path, fronts path, [up_ratio, ...]); "shock",
    "fronts" the workflow's sections; "packing_tolerance", "dt_divisor", "tolerance_divisor"."""
    from ..studies.convergence import convergence_study
    from ..systems.packing_file import packing_from_dataset

    cases = [(delta0, packing_from_dataset(read_dataset(path)), read_runs(fronts, ratios))
             for delta0, path, fronts, ratios in params["cases"]]
    ds = convergence_study(
        cases, piston_parameters(params["shock"], 1.0), tuple(params["fronts"]["window"]),
        params["fronts"]["margin"], params["dt_divisor"], params["packing_tolerance"],
        params["tolerance_divisor"], log=log.info)
    ds.attrs["seed"] = params["seed"]
    log.info("convergence: largest |change| / error: v_S %.2f, delta_S %.2f",
             float(np.nanmax(np.abs(ds.v_s_change_over_err))),
             float(np.nanmax(np.abs(ds.delta_s_change_over_err))))
    write_dataset(ds, outputs["convergence"], params)


def figures_job(params, inputs, outputs):
    """inputs: shocks, scaling, snapshot and profile (files of runs), chain, ordered, curved,
    finite_size, hugoniot, structure, and steady (files of fronts, one or more); params: "snapshot_up_ratio" and
    "profile_up_ratio" (the runs of Fig. 1 and Fig. 2a), "steady": [(fronts path, up_ratio), ...];
    outputs: figures (the folder)."""
    from ..output import figures

    data = {name: read_dataset(inputs[name]) for name in (
        "shocks", "scaling", "chain", "ordered", "curved", "finite_size", "hugoniot", "structure")}
    for name in ("snapshot", "profile"):
        data[name] = read_dataset(inputs[name], run_group(params[f"{name}_up_ratio"]))
    shocks, scaling, chain = data["shocks"], data["scaling"], data["chain"]
    out = Path(outputs["figures"])
    figures.snapshot(data["snapshot"], out / "fig1")
    figures.animation(data["snapshot"], out / "fig1_animation.webm")
    _, widths = figures.profiles(data["profile"], out / "fig2a")
    figures.speed_vs_piston(shocks, scaling, out / "fig3a")
    figures.collapse(scaling, out / "fig3b")
    figures.collapse_prediction(shocks, scaling, out / "collapse_prediction")
    figures.pressure_scaling(scaling, out / "fig3c")
    figures.energies(shocks, scaling, out / "fig3d")
    figures.local_exponents(scaling, out / "exponents")
    figures.steady_fronts([read_dataset(path, run_group(r)) for path, r in params["steady"]], out / "steady")
    figures.ordered_profile(data["ordered"], out / "fig2b")
    figures.curved_fronts(data["curved"], out / "fig2c")
    figures.finite_size(data["finite_size"], out / "finite_size")
    figures.crossover_prediction(shocks, scaling, data["hugoniot"], out / "crossover")
    figures.overlap_rise(scaling, data["hugoniot"], out / "overlap_rise")
    figures.shocked_state(scaling, out / "shocked_state")
    figures.shock_stability(scaling, out / "shock_stability")
    figures.shocked_structure(scaling, data["structure"], out / "shocked_structure")
    figures.chain_profiles(chain, out / "fig4a")
    figures.effective_particle(chain, out / "fig4b")
    (out / "fig2a_widths.json").write_text(json.dumps([float(w) for w in widths]))
    log.info("figures written to %s", out)


def report_job(params, inputs, outputs):
    """inputs: shocks, scaling, chain, ordered, curved, convergence, finite_size, hugoniot,
    structure, figures (the folder); outputs: html."""
    from ..output.report import render

    figure_dir = Path(inputs["figures"])
    figs = {stem: figure_dir / f"{stem}.png" for stem in params["figures"]}
    widths = json.loads((figure_dir / "fig2a_widths.json").read_text())
    names = ("shocks", "scaling", "chain", "ordered", "curved", "convergence", "finite_size", "hugoniot", "structure")
    data = {name: read_dataset(inputs[name]) for name in names}
    render(data["scaling"], data["shocks"], data["chain"], data["ordered"], data["curved"],
           data["convergence"], data["finite_size"], data["hugoniot"], data["structure"], figs, figure_dir / "fig1_animation.webm", widths, params["config"],
           outputs["html"],
           params["benchmarks"], [inputs[name] for name in names], params["templates"])
    log.info("report written to %s", outputs["html"])


def trajectories_job(params, inputs, outputs):
    """GSD files of the figure runs: the Fig. 1 run's full snapshots (inputs snapshot, the file
    of runs, and params "snapshot_up_ratio"), the Fig. 2b lattice's (inputs ordered) and the
    Fig. 2c case's grains with their arrival times (inputs curved); outputs fig1, fig2b, fig2c."""
    from ..output.trajectory import curved_frames, piston_frames, write_gsd

    snapshot = read_dataset(inputs["snapshot"], run_group(params["snapshot_up_ratio"]))
    write_gsd(piston_frames(snapshot), outputs["fig1"])
    write_gsd(piston_frames(read_dataset(inputs["ordered"]), prefix="lattice_"), outputs["fig2b"])
    write_gsd(curved_frames(read_dataset(inputs["curved"])), outputs["fig2c"])
    log.info("trajectories written: %s, %s, %s", outputs["fig1"], outputs["fig2b"], outputs["fig2c"])


def dimension_figures_job(params, inputs, outputs):
    """The 3D run's figures: the collapse in 2D and 3D (inputs scaling, and the 2D run's scaling
    "scaling_2d" where it exists) and the slab of the Fig. 1 run (inputs snapshot, params
    "snapshot_up_ratio"); outputs: figures (the folder)."""
    from ..output import figures

    scalings = {3: read_dataset(inputs["scaling"])}
    if inputs.get("scaling_2d"):
        scalings[2] = read_dataset(inputs["scaling_2d"])
    out = Path(outputs["figures"])
    figures.dimension_collapse(scalings, out / "dimension_collapse")
    figures.snapshot(read_dataset(inputs["snapshot"], run_group(params["snapshot_up_ratio"])), out / "fig1")
    log.info("3D figures written to %s (2D run beside it: %s)", out, 2 in scalings)


def dimension_report_job(params, inputs, outputs):
    """The 3D run's report: inputs shocks, scaling, hugoniot, finite_size, figures (the folder),
    and the 2D run's shocks_2d, scaling_2d, hugoniot_2d where they exist; params "packings"
    (delta0, seed, path) of the 3D packings, "figures", "config", "templates"; outputs: html."""
    from ..output.dimension_report import render_dimension

    figure_dir = Path(inputs["figures"])
    names = ("shocks", "scaling", "hugoniot", "finite_size")
    data = {name: read_dataset(inputs[name]) for name in names}
    other = None
    if inputs.get("scaling_2d"):
        other = tuple(read_dataset(inputs[f"{name}_2d"]) for name in ("scaling", "shocks", "hugoniot"))
    packings = [read_dataset(path) for _, _, path in params["packings"]]
    render_dimension(data["scaling"], data["shocks"], data["hugoniot"], data["finite_size"], packings,
                     {stem: figure_dir / f"{stem}.png" for stem in params["figures"]}, params["config"],
                     outputs["html"], params["templates"], other, [inputs[name] for name in names])
    log.info("3D report written to %s", outputs["html"])


def dimension_trajectory_job(params, inputs, outputs):
    """The Fig. 1 run's full snapshots in 3D as GSD (inputs snapshot, params "snapshot_up_ratio");
    outputs fig1."""
    from ..output.trajectory import piston_frames, write_gsd

    write_gsd(piston_frames(read_dataset(inputs["snapshot"], run_group(params["snapshot_up_ratio"]))),
              outputs["fig1"])
    log.info("trajectory written: %s", outputs["fig1"])


def chain_job(params, inputs, outputs):
    from ..studies.chain_shocks import chain_study

    ds = chain_study(params["n"], params["delta0"], params["up_ratios"], params["dampings"],
                     params["scan_dampings"], params["scan_up_ratio"], params["margin"],
                     overshoot_threshold=params["overshoot_threshold"], log=log.info)
    log.info("chain: largest |Eq. 2 error| %.2e, |Eq. 5 error| %.2e; gamma_c measured %.4g, model %.4g",
             float(np.abs(ds.eq2_error).max()), float(np.abs(ds.eq5_error).max()),
             float(ds.gamma_critical), float(ds.gamma_critical_model))
    write_dataset(ds, outputs["chain"], params)


def ordered_job(params, inputs, outputs):
    """Fig. 2b: the triangular lattice at zero overlap against a disordered packing, same u_P."""
    from ..studies.lattice_shocks import lattice_study

    ds = lattice_study(params["planes"], params["rows"], read_dataset(inputs["packing"]),
                       params["u_p"], params["frames"], log=log.info)
    write_dataset(ds, outputs["ordered"], params)


def curved_job(params, inputs, outputs):
    """Fig. 2c: sinusoidal pistons into disordered packings of a wide box, one per delta0."""
    from ..model.theory import crossover_estimate
    from ..studies.curved_piston import curved_study

    packings = []
    for delta0 in params["delta0"]:
        packing, report, _, c_modulus = jammed_packing(dict(params, delta0=delta0, dimension=2))  # a 2D study
        measured = report.state.mean_overlap
        packings.append((delta0, packing, crossover_estimate(c_modulus, measured, packing.alpha)))
    ds = curved_study(packings, params["up_ratio"], params["control_up_ratio"],
                      params["amplitudes"], params["modes"],
                      params["slab_width"], params["frames"], params["isochrone_fronts"],
                      log=log.info)
    for drive in ds.drive.values:
        stable = ds.stable.sel(drive=drive)
        log.info("curved, %s: %d of %d fronts stable (final modulation < %.2f of the initial)",
                 drive, int(stable.sum()), stable.size, ds.attrs["stable_fraction"])
    write_dataset(ds, outputs["curved"], params)


def alpha_job(params, inputs, outputs):
    """params: "scalings" lists (alpha, path of that alpha's scaling.nc); outputs alpha (the
    study over alpha, `studies.contact_exponent`)."""
    from ..studies.contact_exponent import alpha_dataset

    ds = alpha_dataset({alpha: read_dataset(path) for alpha, path in params["scalings"]})
    for name in ("exponent_v_s0", "exponent_u_p_star", "exponent_strong", "crossover_level_mean"):
        for a in ds.alpha.values:
            log.info("alpha = %g: %s = %.4f [%.4f, %.4f], claim %.4g: %s", a, name, float(ds[name].sel(alpha=a)),
                     float(ds[name + "_low"].sel(alpha=a)), float(ds[name + "_high"].sel(alpha=a)),
                     float(ds[name + "_claim"].sel(alpha=a)), str(ds[name + "_verdict"].sel(alpha=a).values))
    write_dataset(ds, outputs["alpha"], params)


def alpha_figures_job(params, inputs, outputs):
    """inputs: alpha (the study); params "scalings" as for alpha_job; outputs: figures (the
    folder)."""
    from ..output import figures

    study = read_dataset(inputs["alpha"])
    out = Path(outputs["figures"])
    figures.alpha_exponents(study, out / "alpha_exponents")
    figures.alpha_crossover(study, out / "alpha_crossover")
    figures.alpha_collapses({alpha: read_dataset(path) for alpha, path in params["scalings"]}, out / "alpha_collapses")
    log.info("figures written to %s", out)


def alpha_report_job(params, inputs, outputs):
    """inputs: alpha (the study), figures (the folder); params "scalings" and "hugoniots" list
    (alpha, path), "figures" the figure stems, "config", "templates"; outputs html."""
    from ..output.report import render_alpha

    figure_dir = Path(inputs["figures"])
    scalings = {alpha: read_dataset(path) for alpha, path in params["scalings"]}
    hugoniots = {alpha: read_dataset(path) for alpha, path in params["hugoniots"]}
    data_files = [inputs["alpha"]] + [path for _, path in params["scalings"] + params["hugoniots"]]
    render_alpha(read_dataset(inputs["alpha"]), scalings, hugoniots,
                 {stem: figure_dir / f"{stem}.png" for stem in params["figures"]}, params["config"],
                 outputs["html"], data_files, params["templates"])
    log.info("report written to %s", outputs["html"])


JOBS_BY_RULE = {
    "packing": packing_job, "shock": shock_job, "fronts": fronts_job,
    "collect": collect_job, "scaling": scaling_job, "figures": figures_job,
    "report": report_job, "chain": chain_job, "ordered": ordered_job,
    "curved": curved_job, "convergence": convergence_job, "trajectories": trajectories_job,
    "finite_size_case": finite_size_case_job, "finite_size": finite_size_job,
    "friction_packing": friction_packing_job, "friction_case": friction_case_job,
    "friction_scaling": friction_scaling_job,
    "friction": friction_job, "friction_report": friction_report_job,
    "friction_coast": friction_coast_job, "friction_coasting": friction_coasting_job,
    "hugoniot_case": hugoniot_case_job, "hugoniot": hugoniot_job, "quench": quench_job, "structure": structure_job,
    "alpha": alpha_job, "alpha_figures": alpha_figures_job, "alpha_report": alpha_report_job,
    "dimension_figures": dimension_figures_job, "dimension_report": dimension_report_job,
    "dimension_trajectory": dimension_trajectory_job,
}


def _stop_on_signal(signum, frame):
    # SystemExit unwinds through write_dataset, which removes its temporary file: a job killed
    # by scancel or its time limit (SIGTERM before SIGKILL) leaves no output behind.
    raise SystemExit(f"stopped by {signal.Signals(signum).name} (scancel, or the job's time "
                     "limit): no output written; rerun the workflow to finish the work")


def named_paths(tokens):
    """['a=x', 'y', 'b=z'] -> {'a': ['x', 'y'], 'b': 'z'}: each NAME=PATH opens an entry and
    bare paths after it join it as a list."""
    named = {}
    name = None
    for token in tokens:
        key, sep, path = token.partition("=")
        if sep and key.isidentifier():
            name = key
            named[name] = [path]
        elif name is None:
            raise SystemExit(f"path {token!r} has no name: write NAME=PATH")
        else:
            named[name].append(token)
    return {key: paths[0] if len(paths) == 1 else paths for key, paths in named.items()}


def main(argv=None):
    signal.signal(signal.SIGTERM, _stop_on_signal)
    parser = argparse.ArgumentParser(prog="python -m jamshock.workflow.jobs")
    parser.add_argument("rule", choices=sorted(JOBS_BY_RULE))
    parser.add_argument("--params", required=True, help="JSON object of the job's parameters")
    parser.add_argument("--input", nargs="*", default=[], help="NAME=PATH [PATH ...] ...")
    parser.add_argument("--output", nargs="+", required=True, help="NAME=PATH ...")
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.INFO, stream=sys.stderr,
                        format="%(asctime)s %(levelname)s %(message)s")
    try:
        JOBS_BY_RULE[args.rule](json.loads(args.params), named_paths(args.input),
                                named_paths(args.output))
    except (DamagedInputError, FileNotFoundError) as error:
        # An unreadable input is the user's to fix, not a bug: the message, without a traceback.
        log.error("%s", error)
        raise SystemExit(f"{args.rule}: {error}") from None


if __name__ == "__main__":
    main()

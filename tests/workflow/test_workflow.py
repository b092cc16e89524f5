"""The workflow end to end on the smoke config, and its rules one at a time."""

import shutil

import numpy as np
import pytest
import xarray as xr

from jamshock.output.io import read_runs
from tests.workflow.conftest import ROOT, copy_workflow, snakemake

SHOCK_VARS = ["u_p", "v_s", "v_s_err", "delta_s", "piston_stress", "kinetic_energy", "potential_energy",
              "contact_stress", "kinetic_stress", "fluctuation_kinetic_energy"]
PACKING_VARS = ["delta0_measured", "phi", "z", "stress0", "stress0_xx", "density0", "c_modulus"]


def test_smoke_contract(smoke_run):
    ds = xr.open_dataset(smoke_run / "results" / "shocks.nc")
    assert set(ds.dims) == {"delta0", "seed", "up_ratio"}
    for name in SHOCK_VARS:
        assert ds[name].dims == ("delta0", "seed", "up_ratio"), name
    for name in PACKING_VARS:
        assert ds[name].dims == ("delta0", "seed"), name
    for name in SHOCK_VARS + PACKING_VARS:
        assert {"units", "long_name"} <= set(ds[name].attrs), name
    # physical bounds: every run measured, fronts far faster than the piston (the strongest
    # smoke shock compresses by ~10 %), compression behind them
    assert np.isfinite(ds.v_s).all()
    assert np.all(ds.v_s > 5 * ds.u_p)
    assert np.all(ds.delta_s > ds.delta0_measured)
    np.testing.assert_allclose(ds.delta0_measured, ds.delta0.broadcast_like(ds.delta0_measured), rtol=0.01)
    # weak fronts travel near the linear sound speed c_M (a 150-grain box: within 20 %)
    weak = ds.v_s.isel(up_ratio=0) / ds.c_modulus
    assert np.all(np.abs(weak - 1) < 0.2)
    # stronger pistons drive faster fronts
    assert np.all(ds.v_s.isel(up_ratio=-1) > ds.v_s.isel(up_ratio=0))
    # momentum across the strongest fronts: piston stress - initial stress = rho0 v_S u_P.  In a
    # 3.5-diameter-wide box of 150 grains this is a plumbing check, not a physics one (that is
    # jamshock.analysis.validity's on the default runs, within 4 % with the load-bearing density): on the
    # packings of the decompression protocol one run in four is 31 % low (six of its own error
    # bars, measured), on the earlier packings all were within 25 %.  Bound 35 %.
    strong = ds.isel(up_ratio=-1)
    jump = strong.piston_stress - strong.stress0_xx
    np.testing.assert_allclose(jump, strong.density0 * strong.v_s * strong.u_p, rtol=0.35)
    assert "git_commit" in ds.attrs and "jamshock_version" in ds.attrs


def test_hugoniot_contract(smoke_run):
    """Every packing's quasi-static path: relaxed to the packing tolerance, in equilibrium with
    the walls (bulk stress = wall force per width; to 1e-3 at the smoke's residual 1e-5), a
    stress that rises with strain, and a Rayleigh line that starts at the linear sound speed
    (the first strain is 0.1 delta0 or less: v_S within 2 % of c_M).  The scaling file sets
    every run against it."""
    ds = xr.open_dataset(smoke_run / "results" / "hugoniot.nc")
    assert ds.stress_xx_quasistatic.dims == ("delta0", "seed", "strain")
    reached = np.isfinite(ds.stress_xx_quasistatic)
    assert reached.any("strain").all()
    assert float(ds.residual_quasistatic.max()) <= 1e-5
    np.testing.assert_allclose(ds.wall_stress_quasistatic.values[reached], ds.stress_xx_quasistatic.values[reached], rtol=1e-3)
    rise = ds.stress_xx_quasistatic.diff("strain").values
    assert (rise[np.isfinite(rise)] > 0).all()
    for d in ds.delta0.values:
        path = ds.sel(delta0=d).dropna("strain", how="all")
        assert float(path.strain[0]) <= 0.1 * d
        np.testing.assert_allclose(path.v_s_quasistatic.isel(strain=0), path.c_modulus, rtol=0.02)
    for name in ("stress_xx_quasistatic", "v_s_quasistatic", "u_p_quasistatic", "overlap_quasistatic"):
        assert {"units", "long_name"} <= set(ds[name].attrs), name
    scaling = xr.open_dataset(smoke_run / "results" / "scaling.nc")
    measured = np.isfinite(scaling.model_deviation.values)
    assert np.isfinite(scaling.v_s_quasistatic_run.values[measured]).all()
    assert scaling.data_over_quasistatic_median.dims == ("u_p_range",)


def test_structure_contract(smoke_run):
    """The structure study: every path of the config and the default's own, each predicting
    some of the study's runs and no run twice, the quenched runs are exactly the strong
    runs in Hertz's range with a v_S, each quenched to the packing tolerance, holding most of its
    grains still behind the cut, and the left-out check has a stated error for every state."""
    ds = xr.open_dataset(smoke_run / "results" / "structure.nc")
    assert set(ds.path.values) == {"jump_3", "incremental_3"} and ds.attrs["default_path"] == "jump_3"
    scaling = xr.open_dataset(smoke_run / "results" / "scaling.nc")
    used = (scaling.in_hertz_range & np.isfinite(scaling.model_deviation)).sel(seed=ds.path_seed.values)
    predicted = ds.data_over_path_runs.sum("u_p_range") + ds.path_runs_subsonic
    assert (predicted <= int(used.sum())).all() and (predicted > 0).all()
    strong = (scaling.in_hertz_range.values.astype(bool) & np.isfinite(scaling.model_deviation.values)
              & (ds.up_ratio.values >= 10.0))
    assert int(ds.quenched_runs) == int(strong.sum()) > 0
    assert (ds.quenched_residual.values[strong] <= 1e-5).all()
    assert np.isfinite(ds.structural_excess.values[strong]).all()
    assert np.isfinite(ds.left_out_stated_error).all()
    for name in ("quenched_stress_xx", "structural_share", "v_s_path_run", "step_error_run"):
        assert {"units", "long_name"} <= set(ds[name].attrs), name


def test_finite_size_runs_on_the_defaults_own_packings(smoke_run):
    """The study's box as wide as the default's is the default's: where delta0 and seed are the
    default's (seed 2) the case runs on the default's packing, makes none of its own, and its
    fronts are the default's runs at those ratios to the bit; for seed 3 the study makes the
    packing.  Twice the width holds twice the grains at the same length."""
    study = smoke_run / "results" / "finite_size"
    assert not (study / "packings/delta0_0.004/width_x1/seed_2.nc").exists()
    assert (study / "packings/delta0_0.004/width_x1/seed_3.nc").exists()
    own = xr.open_dataset(study / "delta0_0.004/width_x1/seed_2.nc")
    default = xr.open_dataset(smoke_run / "results" / "shocks.nc").sel(delta0=0.004, seed=2)
    for name in ("v_s", "v_s_err", "delta_s"):
        np.testing.assert_array_equal(own[name].squeeze(), default[name].sel(up_ratio=own.up_ratio))
    wide = xr.open_dataset(study / "delta0_0.004/width_x2/seed_2.nc")
    assert (own.attrs["n"], wide.attrs["n"]) == (150, 300)
    assert wide.box_width.item() == pytest.approx(2 * own.box_width.item(), rel=0.01)
    assert wide.attrs["box_length"] == pytest.approx(own.attrs["box_length"], rel=0.01)
    ds = xr.open_dataset(smoke_run / "results" / "finite_size.nc")
    np.testing.assert_allclose(ds.width, [own.attrs["width"], 2 * own.attrs["width"]])


def test_chain_lattice_and_curved_contract(smoke_run):
    """The chain, lattice and curved-piston rules on the smoke config, checked by meaning."""
    chain = xr.open_dataset(smoke_run / "results" / "chain.nc")
    # a 200-grain chain: the widest front (gamma = 0.3, u_P = 0.5 u*) leaves 1.9e-3 (measured)
    assert float(np.abs(chain.eq2_error).max()) < 5e-3 and float(np.abs(chain.eq5_error).max()) < 5e-3
    assert chain.scan_damping.min() < chain.gamma_critical < chain.scan_damping.max()
    ordered = xr.open_dataset(smoke_run / "results" / "ordered.nc")
    assert float(ordered.lattice_overshoot) > 0.3 > float(ordered.disordered_overshoot)
    curved = xr.open_dataset(smoke_run / "results" / "curved.nc")
    assert curved.stable.dims == ("drive", "delta0", "amplitude", "mode")
    shock = curved.sel(drive="shock")
    assert np.all(shock.initial_modulation > 2.0)
    assert np.all(shock.final_modulation < 0.25 * shock.initial_modulation)
    assert np.all(shock.stable == 1)
    # the weak-drive control: a face far flatter than the shock's, a front that forms anyway
    control = curved.sel(drive="weak")
    assert np.all(control.face_amplitude < 0.05 * shock.face_amplitude)
    assert np.all(np.isfinite(control.initial_modulation)) and np.all(control.v_s < shock.v_s)
    for name in ("modulation", "decay_rate", "flattening_distance", "figure_arrival_time"):
        assert {"units", "long_name"} <= set(curved[name].attrs), name


def test_convergence_contract(smoke_run):
    """Half the time step and a 10x tighter packing move v_S and delta_S by less than three of
    their error bars.  A halved time step re-samples a chaotic trajectory, so its change is a
    draw of about an error bar's size: at most 0.12 of them on the earlier smoke packings, 1.25
    (delta_S of a weak run at delta0 = 4e-3) on those of the decompression protocol (measured)."""
    ds = xr.open_dataset(smoke_run / "results" / "convergence.nc")
    assert ds.v_s.dims == ("variant", "delta0", "up_ratio")
    assert list(ds.variant.values) == ["half_time_step", "tighter_packing"]
    assert np.all(np.isfinite(ds.v_s)) and np.all(np.isfinite(ds.delta_s))
    assert float(np.abs(ds.v_s_change_over_err).max()) < 3.0
    assert float(np.abs(ds.delta_s_change_over_err).max()) < 3.0
    assert np.all(ds.residual_tight <= 1.0e-6)


def test_run_checks_in_the_scaling_file(smoke_run):
    ds = xr.open_dataset(smoke_run / "results" / "scaling.nc")
    assert ds.momentum_ratio.dims == ("delta0", "seed", "up_ratio")
    # the load-bearing grains are a subset: their density is below rho0, so the rattler
    # correction to v_S(0) / c_M is above 1
    assert np.all(ds.load_bearing_density_ratio <= 1.0) and np.all(ds.rattler_speed_correction >= 1.0)
    assert np.all(ds.energy_error_max_per_ratio < 1e-3)
    assert int(ds.runs_not_steady) <= ds.momentum_ratio.size


def _scheduled(result):
    """{rule: jobs} of a dry run's first job table (empty when there is nothing to do)."""
    lines = (result.stdout + result.stderr).splitlines()
    if "Job stats:" not in lines:
        return {}
    rows = lines[lines.index("Job stats:") + 3:]
    jobs = {}
    for row in rows:
        name, count = row.split()
        if name == "total":
            return jobs
        jobs[name] = int(count)
    return jobs


def test_reruns_follow_the_code_each_rule_runs(smoke_run, tmp_path):
    """The finished smoke project, copied, with a copy of the package put first on the path:
    nothing to do; then an edit of one module at a time schedules exactly the rules whose
    jobs import it (and what depends on their outputs)."""
    project = tmp_path / "project"
    shutil.copytree(smoke_run, project, symlinks=True)
    package = tmp_path / "package" / "jamshock"
    shutil.copytree(ROOT / "jamshock", package, ignore=shutil.ignore_patterns("__pycache__"))
    env = {"PYTHONPATH": str(package.parent)}

    def dry_run():
        return _scheduled(snakemake(project, "--configfile", "config/smoke.yaml", "-n", env=env))

    assert dry_run() == {}
    everything = set(_scheduled(snakemake(project, "--configfile", "config/smoke.yaml", "-n",
                                          "--forceall", env=env)))
    for module, rules in (
        ("output/figures.py", {"figures", "report", "all"}),
        ("output/report.py", {"report", "all"}),
        ("analysis/scaling.py", {"scaling", "finite_size", "structure", "figures", "report", "all"}),
        ("systems/quench.py", {"quench", "structure", "figures", "report", "all"}),
        ("studies/finite_size.py", {"finite_size", "figures", "report", "all"}),
        ("md/forces.py", everything),
    ):
        path = package / module
        original = path.read_text()
        path.write_text(original + "\n# an edit\n")
        try:
            assert set(dry_run()) == rules, module
        finally:
            path.write_text(original)
    assert dry_run() == {}


def test_nothing_to_do_on_second_call(smoke_run):
    result = snakemake(smoke_run, "--configfile", "config/smoke.yaml", "-n")
    assert "Nothing to be done" in result.stdout + result.stderr


def test_changed_parameter_reruns_only_what_depends_on_it(smoke_run):
    workdir = smoke_run
    config = (workdir / "config" / "smoke.yaml").read_text()
    changed = config.replace("margin: 2.0", "margin: 2.5")
    (workdir / "changed.yaml").write_text(changed)
    result = snakemake(workdir, "--configfile", "changed.yaml", "-n")
    jobs = _job_counts(result.stdout + result.stderr)
    assert jobs.get("fronts") == 4 and jobs.get("collect") == 1  # one per packing
    assert "packing" not in jobs and "shock" not in jobs


def _job_counts(dry_run_output):
    """{rule: count} from the 'Job stats' table of a dry run."""
    lines = dry_run_output[dry_run_output.index("Job stats:"):].splitlines()[3:]
    counts = {}
    for line in lines:
        parts = line.split()
        if len(parts) != 2 or parts[0] == "total":
            break
        counts[parts[0]] = int(parts[1])
    return counts


def test_packing_rule_alone(tmp_path):
    workdir = copy_workflow(tmp_path)
    target = "results/packings/delta0_0.004/seed_1.nc"
    snakemake(workdir, target, "--configfile", "config/smoke.yaml")
    ds = xr.open_dataset(workdir / target)
    assert float(ds.mean_overlap) == pytest.approx(0.004, rel=0.01)
    assert float(ds.contact_number) > 4.0
    assert float(ds.residual) < 1e-5
    assert 0 < float(ds.c_modulus) < 1
    assert (workdir / "logs/packing/delta0_0.004/seed_1.log").read_text().count("packing:") >= 1
    assert not (workdir / "results" / "shocks").exists()


def test_logs_report_progress(smoke_run):
    log = (smoke_run / "logs/shock/delta0_0.004/seed_1.log").read_text()
    assert "done:" in log and "ns per particle-step" in log
    assert "run 3 of 3 done" in log


def _check_shock(path):
    runs = read_runs(path)
    assert sorted(runs) == [0.03, 1.0, 20.0]
    for ds in runs.values():
        assert ds.attrs["stop_reason"] == "front reached stop_fraction"
        assert np.abs(ds.energy_error).max() < 1e-3
        assert float(ds.work[-1]) > 0


def _check_front(path):
    fronts = read_runs(path)
    assert sorted(fronts) == [0.03, 1.0, 20.0]
    for ds in fronts.values():
        # the error is the spread over six sub-windows of 10 frames in a 3.5-diameter-wide box:
        # 12 % of v_S here (measured), where the least-squares error over frames said 1 %
        assert float(ds.v_s) > 10 * float(ds.u_p) and float(ds.v_s_err) < 0.25 * float(ds.v_s)


def _check_path(path):
    ds = xr.open_dataset(path)
    assert (ds.residual_quasistatic <= 1e-5).all() and np.isfinite(ds.v_s_quasistatic).all()


def _check_collect(path):
    ds = xr.open_dataset(path)
    assert np.isfinite(ds.v_s).all()


def _check_scaling(path):
    ds = xr.open_dataset(path)
    assert 0.1 < float(ds.exponent_v_s0) < 0.5
    # two seeds give no interval, and the verdicts say so instead of judging
    assert np.isnan(float(ds.exponent_v_s0_low))
    for name, var in ds.data_vars.items():
        if "verdict" in var.attrs:
            assert var.attrs["verdict"] == "undecided", name
            assert "too few seeds" in var.attrs["verdict_reason"], name


def _check_figure(path):
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and path.stat().st_size > 10_000


def _check_report(path):
    assert "Fig. 3b" in path.read_text()


RULE_TARGETS = {
    "shock": ("results/shocks/delta0_0.004/seed_2.nc", _check_shock),
    "fronts": ("results/fronts/delta0_0.004/seed_2.nc", _check_front),
    "collect": ("results/shocks.nc", _check_collect),
    "hugoniot_case": ("results/hugoniot/delta0_0.004/seed_2.nc", _check_path),
    "scaling": ("results/scaling.nc", _check_scaling),
    "figures": ("results/figures/fig3b.png", _check_figure),
    "report": ("results/report/index.html", _check_report),
}


@pytest.mark.smoke_copy
@pytest.mark.parametrize("rule", sorted(RULE_TARGETS))
def test_each_rule_alone(smoke_run, tmp_path, rule):
    # The smoke results are the small inputs; the rule's own output is removed and only that
    # rule may run to make it again.  The copy leaves out any lock that a smoke-group test's
    # snakemake holds in the run meanwhile.
    import shutil

    workdir = tmp_path / "w"
    shutil.copytree(smoke_run, workdir, symlinks=True, ignore=shutil.ignore_patterns("locks"))
    target, check = RULE_TARGETS[rule]
    (workdir / target).unlink()
    snakemake(workdir, target, "--allowed-rules", rule, "--configfile", "config/smoke.yaml")
    check(workdir / target)
    dry = snakemake(workdir, target, "-n", "--configfile", "config/smoke.yaml")
    assert "Nothing to be done" in dry.stdout + dry.stderr


def _job_resources(dry_run_output):
    """{(rule, wildcards): {resource: value}} of every job in a dry run."""
    jobs, rule, wildcards = {}, None, ""
    for line in dry_run_output.splitlines():
        line = line.strip()
        if line.startswith("rule ") and line.endswith(":"):
            rule, wildcards = line[5:-1], ""
        elif line.startswith("wildcards:"):
            wildcards = line[len("wildcards:"):].strip()
        elif line.startswith("resources:") and rule:
            pairs = (item.split("=", 1) for item in line[len("resources:"):].split(", "))
            jobs[(rule, wildcards)] = dict(pairs)
    return jobs


def test_job_sizes_follow_the_config_and_match_the_runs(smoke_run):
    """The shock rule's MD-step estimate is within 25 % of the steps the smoke runs took; every
    job asked for more time and memory than it used; paper-scale jobs ask for more (shock
    runtimes of both sit at the fixed per-job allowance)."""
    from jamshock.workflow import sizing

    for path in (smoke_run / "results" / "shocks").rglob("*.nc"):
        for ratio, run in read_runs(path).items():
            estimate = sizing.shock_steps(150, 12.0, run.attrs["delta0"], ratio, 0.05, 0.8)
            assert estimate == pytest.approx(int(run.attrs["steps"]), rel=0.25), (path, ratio)
    smoke = _job_resources(snakemake(smoke_run, "-n", "-F", "--configfile", "config/smoke.yaml").stdout)
    for benchmark in (smoke_run / "results" / "benchmarks").rglob("*.tsv"):
        rule = benchmark.relative_to(smoke_run / "results" / "benchmarks").parts[0]
        used_s, rss_mb = (float(v) for v in np.genfromtxt(benchmark, skip_header=1)[[0, 2]])
        asked = [r for (name, _), r in smoke.items() if name == rule]
        assert asked and all(60 * int(r["runtime"]) > used_s and int(r["mem_mb"]) > rss_mb
                             for r in asked), (benchmark, asked)
    paper = _job_resources(snakemake(smoke_run, "-n", "-F", "--configfile", "config/paper.yaml").stdout)
    def largest(jobs, rule, resource):
        return max(int(r[resource]) for (name, _), r in jobs.items() if name == rule)

    assert largest(paper, "packing", "runtime") > largest(smoke, "packing", "runtime")
    assert largest(paper, "shock", "mem_mb") > largest(smoke, "shock", "mem_mb")
    packing = {w: int(r["runtime"]) for (name, w), r in paper.items() if name == "packing"}
    assert packing["delta0=1e-06, seed=1"] > packing["delta0=0.001, seed=1"]


def test_outputs_follow_the_umask(smoke_run):
    # Collaborators on a shared project directory read the results: every netCDF output gets
    # the mode a new file of the user's gets (the umask of this test process, inherited by the jobs).
    import os
    import stat

    mask = os.umask(0o022)
    os.umask(mask)
    modes = {path.relative_to(smoke_run): stat.S_IMODE(path.stat().st_mode)
             for path in (smoke_run / "results").rglob("*.nc")}
    assert len(modes) > 12
    assert set(modes.values()) == {0o666 & ~mask}, modes


def test_truncated_packing_gives_a_clear_error(smoke_run, tmp_path):
    import shutil

    workdir = tmp_path / "w"
    shutil.copytree(smoke_run, workdir, symlinks=True)
    packing = workdir / "results/packings/delta0_0.004/seed_1.nc"
    packing.write_bytes(packing.read_bytes()[:20000])
    target = "results/shocks/delta0_0.004/seed_1.nc"
    (workdir / target).unlink()
    result = snakemake(workdir, target, "--allowed-rules", "shock", "--configfile", "config/smoke.yaml",
                       check=False)
    assert result.returncode != 0
    log = (workdir / "logs/shock/delta0_0.004/seed_1.log").read_text()
    assert f"input {packing.relative_to(workdir)}" in log and "truncated or damaged" in log
    assert "Delete it and rerun" in log
    assert "Traceback" not in log
    assert not (workdir / target).exists()


@pytest.mark.parametrize("law, verdict", [("pure", "agrees"), ("corrected", "agrees with corrections"),
                                          ("violating", "disagrees")])
def test_scaling_rule_on_model_data(smoke_run, tmp_path, law, verdict):
    """The scaling rule itself, fed runs that obey Eqs. 2 + 5 exactly (tests/synthetic.py) in
    place of results/shocks.nc: the verdict on v_S(0) ~ delta0^(1/4) comes out by the rules."""
    import shutil

    from jamshock.analysis.synthetic import corrected_law, model_hugoniot, model_shocks, pure_law, violating_law

    laws = {"pure": pure_law, "corrected": corrected_law, "violating": violating_law}
    workdir = tmp_path / "w"
    shutil.copytree(smoke_run, workdir, symlinks=True)
    delta0 = np.array([1e-5, 3e-5, 1e-4, 3e-4, 1e-3, 3e-3])
    shocks = model_shocks(laws[law], delta0=delta0)
    shocks.to_netcdf(workdir / "results" / "shocks.nc")
    model_hugoniot(shocks).to_netcdf(workdir / "results" / "hugoniot.nc")
    snakemake(workdir, "results/scaling.nc", "--allowed-rules", "scaling", "--configfile", "config/smoke.yaml")
    ds = xr.open_dataset(workdir / "results" / "scaling.nc")
    assert ds.exponent_v_s0.attrs["verdict"] == verdict
    np.testing.assert_allclose(ds.u_p_star_over_u_star, 2.25, rtol=0.01)
    assert ds.exponent_strong.attrs["verdict"] == "agrees"
    assert abs(float(ds.exponent_strong) - float(ds.model_slope_strong)) < 0.005
    # the packings' own Hugoniot is the model's here: the data's intervals admit it
    assert float(ds.data_minus_quasistatic_u_p_star_over_u_star_low) <= 0 <= float(ds.data_minus_quasistatic_u_p_star_over_u_star_high)
    log = (workdir / "logs" / "scaling.log").read_text()
    assert f"exponent_v_s0 = {float(ds.exponent_v_s0):.4f}" in log and verdict in log


def test_figure_trajectories_open_in_gsd_and_ovito(smoke_run):
    """The GSD files of the figure runs: the Fig. 2b lattice's snapshot holds every grain of the
    lattice in its box, and OVITO sees the same."""
    import gsd.hoomd
    from ovito.io import import_file

    ordered = xr.open_dataset(smoke_run / "results" / "ordered.nc")
    path = smoke_run / "results" / "trajectories" / "fig2b.gsd"
    with gsd.hoomd.open(path, mode="r") as trajectory:
        frame = trajectory[0]
        assert frame.particles.N == ordered.sizes["lattice_grain"] == 120 * 6  # planes x rows
        half_box = [0.5 * ordered.attrs["lattice_box_length"], 0.5 * ordered.attrs["lattice_box_width"]]
        # float32 positions, centred on the box: exact to float32 rounding
        np.testing.assert_allclose(frame.particles.position[:, :2] + half_box,
                                   ordered.lattice_snapshot_position.values[0], rtol=0, atol=1e-4)
    data = import_file(str(path)).compute(0)
    assert data.particles.count == ordered.sizes["lattice_grain"]
    assert np.asarray(data.cell[...])[0, 0] == pytest.approx(ordered.attrs["lattice_box_length"], rel=1e-6)
    for name in ("fig1", "fig2c"):
        assert import_file(str(smoke_run / "results" / "trajectories" / f"{name}.gsd")).source.num_frames >= 1

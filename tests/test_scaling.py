"""Scaling analysis on synthetic runs that obey Eqs. 2 + 5 exactly (tests/synthetic.py), for a
law c(delta0) that follows the paper, one with the shear modulus's delta0^(1/2) correction, and
one that breaks the paper's law."""

from functools import partial

import numpy as np
import pytest

from jamshock.analysis.scaling import (
    corrected_power_law,
    coverage,
    jackknife,
    master_curve,
    master_curve_fit,
    noise_levels,
    model_ratio,
    per_packing,
    scaling_dataset,
    verdict,
    with_design,
    within_slope,
)
from jamshock.analysis.synthetic import DELTA0, RATIOS, corrected_law, model_shocks, pure_law, violating_law
from jamshock.model.theory import ratios_within_strain

LAWS = {"pure": pure_law, "corrected": corrected_law, "violating": violating_law}
# Six delta0 over 2.5 decades: four over 1.5 decades cannot tell a delta0^(1/2) correction from a
# changed exponent (the corrections fit's interval is then too wide or, 1 time in 20, misses).
WIDE = np.array([1e-5, 3e-5, 1e-4, 3e-4, 1e-3, 3e-3])


def exact(law, **kwargs):
    return scaling_dataset(model_shocks(law, seed_scatter=0.0, run_noise=0.0, **kwargs))


@pytest.mark.parametrize("law", sorted(LAWS))
def test_estimators_recover_exact_model_data(law):
    ds = exact(LAWS[law])
    # the bounds: strong slope within 0.005 of the model's own over the same ratios,
    # u_P*/u* within 1 % of 2.25, collapse medians within 1e-3 of 1 (measured: 1e-7, 2e-7, 3e-8,
    # the interpolation of the master curve)
    assert abs(float(ds.exponent_strong) - float(ds.model_slope_strong)) < 0.005
    np.testing.assert_allclose(ds.u_p_star_over_u_star, 2.25, rtol=0.01)
    for label in ("weak", "crossover", "strong"):
        assert float(ds[f"deviation_median_{label}"]) == pytest.approx(1.0, abs=1e-3), label
        assert float(ds[f"deviation_unfitted_median_{label}"]) == pytest.approx(1.0, abs=1e-3), label
    # the model's slope over ratios 10 to 100 is below the asymptotic 1/5 (the issue: 0.1875)
    assert 0.18 < float(ds.model_slope_strong) < 0.195
    # the 1D model's energies at the same delta_S/delta0 are what the data carry
    assert float(ds.slope_energy) == pytest.approx(float(ds.model_energy), abs=1e-9)
    # each half of the model alone: Eq. 2 (kappa = 1, a chain's overlap rise) and Eq. 5
    for name in ("overlap_rise_ratio", "eq5_speed_ratio"):
        used = np.isfinite(ds.model_deviation.values)
        np.testing.assert_allclose(ds[name].values[used], 1.0, rtol=1e-6, err_msg=name)
    # v_S(0) from the weak branch is the packing's c
    truth = LAWS[law](DELTA0)
    np.testing.assert_allclose(ds.v_s0, truth, rtol=1e-3)


def test_exponents_of_exact_laws():
    pure, corrected, violating = (exact(LAWS[k]) for k in ("pure", "corrected", "violating"))
    assert float(pure.exponent_v_s0) == pytest.approx(0.25, abs=1e-6)
    assert float(violating.exponent_v_s0) == pytest.approx(0.35, abs=1e-6)
    # u_P* = 2.25 c delta0 / (1 - delta0): 1 + 1/4, plus 3e-3 at most from (1 - delta0)
    assert float(pure.exponent_u_p_star) == pytest.approx(1.25, abs=2e-3)
    assert float(pure.exponent_crossover_ratio) == pytest.approx(0.0, abs=1e-5)
    # the correction raises the free exponent; the corrections fit finds the asymptote and b
    assert float(corrected.exponent_v_s0) > 0.28
    assert float(corrected.exponent_v_s0_asymptotic) == pytest.approx(0.25, abs=1e-3)
    assert float(corrected.correction_v_s0) == pytest.approx(10.0, rel=0.05)
    np.testing.assert_allclose(pure.local_exponent_v_s0, 0.25, atol=1e-6)
    assert np.all(np.diff(corrected.local_exponent_v_s0.values) > 0)


def test_verdicts_follow_the_rules():
    pure = scaling_dataset(model_shocks(pure_law))
    corrected = scaling_dataset(model_shocks(corrected_law, delta0=WIDE))
    violating = scaling_dataset(model_shocks(violating_law))
    assert pure.exponent_v_s0.attrs["verdict"] == "agrees"
    assert corrected.exponent_v_s0.attrs["verdict"] == "agrees with corrections"
    assert "corrections fit" in corrected.exponent_v_s0.attrs["verdict_reason"]
    assert violating.exponent_v_s0.attrs["verdict"] == "disagrees"
    # u_P* = 2.25 u* holds in all three: its free fit's offset from 5/4 is v_S(0)'s, a finite-delta0
    # correction for the corrected law and a failure for the violating one
    assert corrected.exponent_u_p_star.attrs["verdict"] == "agrees with corrections"
    assert violating.exponent_u_p_star.attrs["verdict"] == "disagrees"
    assert "offset is v_S(0)'s" in violating.exponent_u_p_star.attrs["verdict_reason"]
    # P-independence of the strong branch: the violating law's prefactor depends on delta0
    assert violating.exponent_strong_prefactor.attrs["verdict"] == "disagrees"
    assert pure.exponent_strong_prefactor.attrs["verdict"] in ("agrees", "agrees with corrections")
    for ds in (pure, corrected, violating):
        # data made of the model: the strong slope is the model's (below 1/5 at these ratios)
        assert ds.exponent_strong.attrs["verdict"] == "agrees"
        assert ds.exponent_strong.attrs["verdict_asymptotic"] == "disagrees"
        assert ds.slope_energy.attrs["verdict"] == "agrees"
        assert ds.crossover_ratio_mean.attrs["verdict"] == "agrees"
        for name, var in ds.data_vars.items():
            if "verdict" in var.attrs:
                assert var.attrs["verdict"] in ("agrees", "agrees with corrections", "disagrees", "undecided")
                assert var.attrs["verdict_reason"], name


def test_verdict_rules():
    assert verdict((0.26, 0.24, 0.28), 0.25, "1/4")[0] == "agrees"
    assert verdict((0.26, 0.10, 0.42), 0.25, "1/4")[0] == "undecided"
    assert verdict((0.30, 0.29, 0.31), 0.25, "1/4")[0] == "disagrees"
    assert verdict((0.30, 0.29, 0.31), 0.25, "1/4", (0.26, 0.24, 0.28, 0.25, "fit", "1/4"))[0] == "agrees with corrections"
    assert verdict((0.30, 0.29, 0.31), 0.25, "1/4", (0.20, 0.18, 0.22, 0.25, "fit", "1/4"))[0] == "disagrees"
    assert verdict((0.30, 0.29, 0.31), 0.25, "1/4", (0.2, -np.inf, np.inf, 0.25, "fit", "1/4"))[0] == "undecided"
    assert verdict((0.30, np.nan, np.nan), 0.25, "1/4")[0] == "undecided"


def test_runs_outside_hertz_range_are_flagged_and_left_out():
    shocks = model_shocks(pure_law)
    ds = scaling_dataset(shocks, strain_max=0.05)
    strain = (shocks.u_p / shocks.v_s).values
    np.testing.assert_array_equal(ds.in_hertz_range.values, (strain <= 0.05).astype(np.int8))
    assert int(ds.runs_outside_hertz) == int((strain > 0.05).sum()) > 0
    # runs outside the range, broken without changing their strain, change nothing
    broken = shocks.copy(deep=True)
    outside = strain > 0.05
    for name in ("u_p", "v_s", "kinetic_energy"):
        broken[name].values[outside] *= 3.0
    again = scaling_dataset(broken, strain_max=0.05)
    for name in ("exponent_strong", "slope_energy", "exponent_u_p_star", "crossover_ratio_mean"):
        assert float(again[name]) == float(ds[name]), name


def test_within_slope_ignores_group_offsets():
    rng = np.random.default_rng(1)
    x = rng.uniform(0, 1, size=(5, 3, 4))
    y = 0.3 * x + rng.normal(size=(5, 3, 1)) * 10
    assert within_slope(x, y) == pytest.approx(0.3, abs=1e-12)
    x[0, 0, 1:] = np.nan  # a one-point group adds nothing
    assert within_slope(x, y) == pytest.approx(0.3, abs=1e-12)


def test_master_curve_fit_and_limits():
    u, v = master_curve()
    assert v[0] == pytest.approx(1.0, abs=1e-6)
    # strong asymptote: v = (alpha-1)^(-1/alpha) (2.25 u)^(1/5)
    assert v[-1] == pytest.approx(1.5**-0.4 * (2.25 * u[-1]) ** 0.2, rel=2e-2)
    ratios = np.array([0.05, 0.5, 2.0, 20.0])
    v0, star = master_curve_fit(ratios * 3e-4, 0.1 * model_ratio(ratios), 2.5)
    assert (v0, star) == (pytest.approx(0.1, rel=1e-6), pytest.approx(3e-4, rel=1e-5))
    # weak runs alone cannot place the crossover
    assert np.isnan(master_curve_fit(np.array([1e-6, 2e-6]), np.array([0.1, 0.1]), 2.5)[1])


def test_jackknife_is_the_t_interval_of_a_mean():
    from scipy import stats

    values = np.array([1.0, 1.3, 0.8, 1.1, 0.9])
    (mean, low, high), = jackknife(lambda s: {"m": values[s].mean()}, values.size).values()
    half = stats.t.ppf(0.975, 4) * values.std(ddof=1) / np.sqrt(5)
    assert (low, high) == (pytest.approx(mean - half), pytest.approx(mean + half))


def test_corrected_power_law_bounds():
    d = np.repeat(WIDE, 3)
    a, low, high, b = corrected_power_law(d, corrected_law(d))
    assert a == pytest.approx(0.25, abs=1e-3) and b == pytest.approx(10.0, rel=0.05)
    assert low <= a <= high


@pytest.mark.slow
def test_interval_coverage():
    """400 replicas of model data with the default's 4 delta0 and 8 seeds, 1.5 % seed to seed
    scatter of c (1 % of it shared by a seed at every delta0) and 0.3 % per-run scatter of v_S
    and K: each 95 % interval covers the truth (the estimator on the noise-free data) 0.90 to
    0.98 of the time.  400 replicas put the binomial error of a true 0.95 at 0.011."""
    measured = coverage(corrected_law, 8, DELTA0, RATIOS, (0.015, 0.01, 0.003), 400, rng_seed=1000)
    print("coverage of the 95 % intervals:", {name: round(value, 4) for name, value in measured.items()})
    for name, value in measured.items():
        assert 0.90 <= value <= 0.98, f"{name}: {measured}"


def test_noise_levels_are_recovered():
    p = per_packing(model_shocks(pure_law, n_seeds=40, seed_scatter=0.02, shared_scatter=0.015, run_noise=0.004),
                    0.1, 10.0, 0.05)
    seed_scatter, shared, run_noise = noise_levels(p)
    assert seed_scatter == pytest.approx(0.02, rel=0.2)
    assert shared == pytest.approx(0.015, rel=0.3)
    assert run_noise == pytest.approx(0.004, rel=0.3)


def test_dataset_reports_its_own_coverage():
    ds = scaling_dataset(model_shocks(pure_law), coverage_replicas=40)
    assert 0.8 <= float(ds.coverage_v_s0) <= 1.0
    assert "seed_scatter=" in ds.attrs["coverage_noise"] and ds.attrs["coverage_replicas"] == 40


def test_run_checks_on_model_data_with_rattlers():
    """Model fronts that carry only the load-bearing 96 % of the mass: the momentum ratio with
    rho0 is 0.96 and 1 with rho_lb, and the weak runs' v_S / c_M exceeds that of a packing
    without rattlers by exactly the correction sqrt(rho0 / rho_lb)."""
    from jamshock.analysis.validity import run_validity

    kwargs = dict(run_noise=0.003, seed_scatter=0.0)
    checks = run_validity(model_shocks(pure_law, rattler_fraction=0.04, **kwargs), weak_max=0.1, strain_max=0.05)
    plain = run_validity(model_shocks(pure_law, **kwargs), weak_max=0.1, strain_max=0.05)
    assert np.allclose(checks.momentum_ratio, 0.96) and np.allclose(checks.momentum_ratio_load_bearing, 1.0)
    assert np.allclose(plain.momentum_ratio, 1.0)
    assert np.allclose(checks.rattler_speed_correction, 1 / np.sqrt(0.96))
    assert np.allclose(checks.v_s_weak_over_c_load_bearing, plain.v_s_weak_over_c_modulus)
    assert np.allclose(checks.v_s_weak_over_c_modulus, plain.v_s_weak_over_c_modulus / np.sqrt(0.96))
    assert int(checks.runs_not_steady) == 0


# --- v_S(0) from every packing, with the default run's pattern of runs without a plateau -------

DEFAULT_DELTA0 = np.array([1e-5, 3e-5, 1e-4, 3e-4, 1e-3])
DEFAULT_RATIOS = np.array([0.01, 0.03, 0.1, 0.3, 1.0, 3.0, 10.0, 30.0, 100.0, 300.0, 1000.0, 3000.0, 10000.0])
# the default run's runs without a plateau (config/config.yaml at be0a5dc and since: the same
# packings and runs), {(delta0, seed): u_P ratios}: 47 of its 416 runs, 5 packings with no weak
# run left
DEFAULT_NO_PLATEAU = {
    (1e-05, 2): [0.3, 1.0, 100.0, 300.0], (1e-05, 6): [0.01, 0.03, 0.1, 0.3, 1.0], (1e-05, 7): [10000.0],
    (3e-05, 2): [0.03, 0.1, 0.3, 10.0, 30.0, 100.0], (3e-05, 4): [3000.0], (3e-05, 6): [0.01, 0.03, 0.1, 0.3],
    (3e-05, 7): [1000.0, 3000.0], (0.0001, 2): [1.0, 3.0, 10.0, 30.0], (0.0001, 3): [0.01, 0.03, 0.1],
    (0.0001, 6): [0.01, 0.03, 0.1, 0.3], (0.0001, 7): [300.0], (0.0003, 3): [0.01], (0.0003, 4): [0.01, 0.03, 0.1],
    (0.0003, 7): [100.0], (0.001, 2): [0.01], (0.001, 6): [0.03, 0.1, 0.3, 1.0], (0.001, 7): [10.0, 30.0],
}
# the law: c = A delta0^(1/4) (1 + 4 delta0^(1/2))^(1/2)
DEFAULT_LAW = partial(corrected_law, b=4.0)


def default_design():
    """(runs (delta0, up_ratio), steady (delta0, seed, up_ratio)) of the default run: the
    ratios within shock.strain_max = 0.05 of each delta0, and its runs with a plateau."""
    runs = np.array([np.isin(DEFAULT_RATIOS, ratios_within_strain(DEFAULT_RATIOS, d, 0.05)) for d in DEFAULT_DELTA0])
    steady = np.ones((DEFAULT_DELTA0.size, 8, DEFAULT_RATIOS.size), dtype=bool)
    for (d, seed), ratios in DEFAULT_NO_PLATEAU.items():
        steady[list(DEFAULT_DELTA0).index(d), seed - 1, np.isin(DEFAULT_RATIOS, ratios)] = False
    return runs, steady


def default_like(**noise):
    return model_shocks(DEFAULT_LAW, delta0=DEFAULT_DELTA0, ratios=DEFAULT_RATIOS, **noise)


def test_default_design_is_the_default_run_s():
    runs, steady = default_design()
    assert runs.sum(axis=1).tolist() == [13, 12, 10, 9, 8] and 8 * runs.sum() == 416
    assert (~steady & runs[:, None, :]).sum() == 47


def test_every_packing_gets_v_s0_and_the_verdict_survives_the_default_s_failed_plateaus():
    """The issue's check: runs obeying Eqs. 2 + 5 with the law above and 0.2 % scatter, flagged
    as the default's runs were.  The straight line through the plateau-passing weak runs left 5
    packings without v_S(0) and its corrections fit excluded the true 1/4 (0.2486 [0.2478,
    0.2495], "disagrees")."""
    runs, steady = default_design()
    shocks = with_design(default_like(seed_scatter=0.002, run_noise=0.002, rng_seed=3), runs, steady)
    ds = scaling_dataset(shocks)
    assert np.isfinite(ds.v_s0_seed).all()
    assert float(ds.exponent_v_s0_asymptotic_low) <= 0.25 <= float(ds.exponent_v_s0_asymptotic_high)
    assert ds.exponent_v_s0.attrs["verdict"] == "agrees with corrections"
    assert int(ds.packings_complete) == 40 - len(DEFAULT_NO_PLATEAU)


def test_one_surviving_weak_run_gives_no_bias():
    """The default's runs without a plateau as runs lost altogether: exact model data give
    each packing's c from whichever weak runs are left (a line through a ratio-0.1 run alone read
    2.6 % high)."""
    runs, steady = default_design()
    shocks = with_design(default_like(seed_scatter=0.0, run_noise=0.0), runs)
    shocks = shocks.assign(v_s=shocks.v_s.where(steady))
    p = per_packing(shocks, 0.1, 10.0, 0.05)
    weak_left = (steady & runs[:, None, :])[:, :, DEFAULT_RATIOS <= 0.1].any(axis=2)
    assert np.array_equal(np.isfinite(p["v_s0"]), weak_left) and (~weak_left).sum() == 5
    truth = np.broadcast_to(DEFAULT_LAW(DEFAULT_DELTA0)[:, None], weak_left.shape)
    np.testing.assert_allclose(p["v_s0"][weak_left], truth[weak_left], rtol=1e-6)


def test_selection_check_leaves_out_the_packings_that_lost_runs():
    runs, steady = default_design()
    exact = model_shocks(pure_law, delta0=DEFAULT_DELTA0, ratios=DEFAULT_RATIOS, seed_scatter=0.0, run_noise=0.0)
    ds = scaling_dataset(with_design(exact, runs, steady))
    # exact data of a pure law: the same values on the 23 complete packings
    assert float(ds.selection_v_s0) == pytest.approx(0.25, abs=1e-6)
    assert float(ds.selection_crossover_ratio_mean) == pytest.approx(2.25, rel=1e-4)
    noisy = scaling_dataset(with_design(default_like(seed_scatter=0.01, run_noise=0.003), runs, steady))
    for name in ("v_s0", "u_p_star", "strong", "energy"):
        assert noisy[f"selection_{name}_low"] < noisy[f"selection_{name}"] < noisy[f"selection_{name}_high"], name
    assert float(noisy.selection_v_s0) != float(noisy.exponent_v_s0)


def _bent(shocks, exponent):
    """Model data whose strong branch is steeper than F's: v_S multiplied by (1 + u_P/u_P*)^e,
    a strong slope of 1/5 + e, the weak branch and c untouched."""
    u_star_p = 2.25 * shocks.c_modulus * shocks.delta0 / (1 - shocks.delta0)
    return shocks.assign(v_s=shocks.v_s * (1 + shocks.u_p / u_star_p) ** exponent)


@pytest.mark.parametrize("shift", [1.0, 1.7, 0.6])
def test_level_crossover_is_exact_on_the_model_wherever_the_runs_sit(shift):
    """On Eqs. 2 + 5 exactly the level crossing is u_P* = 2.25 u* to 1e-5 whether or not a run
    sits at the crossover: each bracketing run places it through F's inverse."""
    shocks = model_shocks(pure_law, seed_scatter=0.0, run_noise=0.0, shared_scatter=0.0, z_scatter=0.0,
                          ratios=RATIOS * shift)
    p = per_packing(shocks, 0.1 * shift, 10.0, 0.05)
    np.testing.assert_allclose(p["crossover_level"], 2.25, rtol=1e-5)


@pytest.mark.parametrize("exponent", [0.01, 0.05])
def test_level_crossover_does_not_move_with_the_runs_range(exponent):
    """Data whose curve is not F (strong slope 0.21 and 0.25): the level crossing is the same to
    1e-9 whether the runs stop at ratio 30 (the finite-size study's) or go on to 1e4 (the
    default's), and within 3 % of the true crossing of v_S/v_S(0) through F(1) (interpolated
    between runs a factor 3 apart); the master-curve fit's u_P*/u* moves with the range."""
    from scipy.optimize import brentq

    delta0 = np.array([1e-5, 1e-4])
    found = {}
    for top in (30.0, 1e4):
        ratios = np.array([0.01, 0.03, 0.1, 0.3, 1.0, 3.0, 10.0, 30.0, 100.0, 1e3, 1e4])
        shocks = _bent(model_shocks(pure_law, seed_scatter=0.0, run_noise=0.0, shared_scatter=0.0, z_scatter=0.0,
                                    ratios=ratios[ratios <= top], delta0=delta0), exponent)
        p = per_packing(shocks, 0.1, 10.0, 0.05)
        found[top] = (p["crossover_level"], p["crossover_ratio"])
    np.testing.assert_allclose(found[30.0][0], found[1e4][0], rtol=1e-9)
    truth = brentq(lambda x: model_ratio(x / 2.25) * (1 + x / 2.25) ** exponent - model_ratio(1.0), 0.1, 10.0)
    np.testing.assert_allclose(found[1e4][0], truth, rtol=0.03)
    assert np.all(np.abs(found[1e4][1] / found[30.0][1] - 1) > 0.01)

"""The claims at general alpha (jamshock.model.claims) against the model's own formulas, and the
estimators and verdicts on model data at alpha = 2, 3 and 3.5."""

import numpy as np
import pytest

from jamshock.analysis.scaling import EXPONENTS, NO_CLAIM, coverage, scaling_dataset
from jamshock.analysis.synthetic import DELTA0, RATIOS, corrected_law, model_shocks, pure_law, violating_law
from jamshock.model import claims
from jamshock.model.theory import chain_sound_speed, crossover_factor, crossover_speed, front_speed_ratio, piston_speed_ratio
from jamshock.studies.contact_exponent import alpha_dataset


def test_hertz_is_the_paper():
    e = claims.exponents(2.5)
    assert [claims.fraction(e[k]) for k in ("v_s0", "u_p_star", "strong", "strong_prefactor", "energy", "delta_z")] == \
        ["1/4", "5/4", "1/5", "0", "1", "1/2"]
    assert claims.claim_text("strong", 2.5) == "the asymptotic 1/5"
    assert claims.crossover_text(2.5) == "the model's 2.25"
    assert [claims.fraction(claims.exponents(a)["strong"]) for a in (2.0, 3.0, 3.5, 4.0)] == ["0", "1/3", "3/7", "1/2"]
    assert claims.fraction(0.3) == "3/10" and claims.fraction(np.pi) == "3.142"


@pytest.mark.parametrize("alpha", [2.2, 2.5, 3.0, 3.5, 4.0])
def test_claims_are_the_model_s_own_scaling(alpha):
    """Each claimed exponent measured on the formulas it comes from, independently of the claims
    table: c of a precompressed chain against delta0, u_P* = (alpha-1)^(1/(alpha-2)) u* against
    delta0, and the slope of Eq. 5's v_S against Eqs. 2 + 5's u_P far into the strong branch.
    Tolerances: 1e-6 for the power laws (delta0 <= 1e-6 makes 2R - delta0 = 1 to 1e-6); 2e-3 for
    the strong slope at compression 1e8, where the approach to the asymptote goes as
    x^-(alpha-2) (1e-3.2 at alpha = 2.2)."""
    expected = claims.exponents(alpha)
    delta0 = np.array([1e-8, 1e-7])
    c = chain_sound_speed(delta0, 1.0, 1.0, alpha)
    sound = np.diff(np.log(c))[0] / np.diff(np.log(delta0))[0]
    assert sound == pytest.approx(expected["v_s0"], abs=1e-6)
    star = crossover_factor(alpha) * crossover_speed(c, delta0)
    assert np.diff(np.log(star))[0] / np.diff(np.log(delta0))[0] == pytest.approx(expected["u_p_star"], abs=1e-6)
    x = np.array([1e8, 2e8])
    slope = np.diff(np.log(front_speed_ratio(x, alpha)))[0] / np.diff(np.log(piston_speed_ratio(x, alpha)))[0]
    assert slope == pytest.approx(expected["strong"], abs=2e-3)


@pytest.mark.parametrize("alpha", [3.0, 3.5])
def test_model_data_at_alpha_get_the_right_verdicts(alpha):
    """Model data at alpha recover the claims at alpha, not Hertz's: a packing with c ~
    delta0^((alpha-2)/2) agrees on every claim, one with 0.1 more disagrees where it should."""
    pure = scaling_dataset(model_shocks(pure_law, alpha=alpha), alpha=alpha)
    violating = scaling_dataset(model_shocks(violating_law, alpha=alpha), alpha=alpha)
    e = claims.exponents(alpha)
    assert float(pure.exponent_v_s0) == pytest.approx(e["v_s0"], abs=0.01)
    assert float(pure.exponent_u_p_star) == pytest.approx(e["u_p_star"], abs=0.01)
    assert float(pure.crossover_ratio_mean) == pytest.approx(crossover_factor(alpha), rel=0.01)
    assert float(pure.crossover_level_mean) == pytest.approx(crossover_factor(alpha), rel=0.02)
    for name in ("exponent_v_s0", "exponent_u_p_star", "exponent_strong", "slope_energy", "crossover_ratio_mean",
                 "crossover_level_mean", "exponent_delta_z"):
        assert pure[name].attrs["verdict"] == "agrees", (name, pure[name].attrs["verdict_reason"])
        claim = crossover_factor(alpha) if name.startswith("crossover") else e[EXPONENTS[name][2]]
        assert pure[name].attrs["paper"] == pytest.approx(claim), name
    assert pure.exponent_strong_prefactor.attrs["verdict"] in ("agrees", "agrees with corrections")
    assert violating.exponent_v_s0.attrs["verdict"] == "disagrees"
    assert violating.exponent_u_p_star.attrs["verdict"] == "disagrees"
    assert violating.exponent_strong_prefactor.attrs["verdict"] == "disagrees"
    # judged at the wrong alpha, the same data fail: the verdicts do depend on the claims
    hertz = scaling_dataset(model_shocks(pure_law, alpha=alpha), alpha=2.5)
    assert hertz.exponent_v_s0.attrs["verdict"] == "disagrees"


def test_linear_contact_has_no_crossover_and_no_strong_branch():
    """alpha = 2: v_S = c at every u_P in the model; the strong slope and the prefactor's
    exponent are 0 and agree, and no verdict is given on a crossover the model does not have."""
    ds = scaling_dataset(model_shocks(pure_law, alpha=2.0), alpha=2.0)
    assert float(ds.exponent_strong) == pytest.approx(0.0, abs=0.01)
    assert ds.exponent_strong.attrs["verdict"] == "agrees"
    assert ds.exponent_v_s0.attrs["verdict"] == "agrees" and ds.exponent_v_s0.attrs["paper"] == 0.0
    for name in ("exponent_u_p_star", "exponent_crossover_ratio", "crossover_ratio_mean", "crossover_level_mean"):
        assert ds[name].attrs["verdict"] == NO_CLAIM, name
        assert "no crossover" in ds[name].attrs["verdict_reason"]
    assert np.isfinite(ds.data_u_p_ratio.values).sum() == np.isfinite(ds.strain.values).sum()


@pytest.mark.slow
def test_interval_coverage_at_alpha_3():
    """The intervals keep their coverage at alpha = 3: 200 replicas of the same design and noise
    as the Hertz coverage test (tests/test_scaling.py), each interval covering the truth at least
    0.89 of the time (binomial error of a true 0.95 at 200 replicas: 0.015).  Measured: 0.925 to
    0.96 for all but the strong slope and its difference from the model, which over-cover (0.995:
    wider than needed, so conservative), hence no upper bound here."""
    measured = coverage(corrected_law, 8, DELTA0, RATIOS, (0.015, 0.01, 0.003), 200, alpha=3.0, rng_seed=2000)
    print("coverage at alpha = 3:", {name: round(value, 3) for name, value in measured.items()})
    for name, value in measured.items():
        assert value >= 0.89, f"{name}: {measured}"


def test_alpha_study_gathers_the_claims_and_verdicts():
    scalings = {a: scaling_dataset(model_shocks(pure_law, alpha=a), alpha=a) for a in (2.0, 2.5, 3.5)}
    study = alpha_dataset(scalings)
    np.testing.assert_array_equal(study.alpha.values, [2.0, 2.5, 3.5])
    np.testing.assert_allclose(study.exponent_strong_claim.values, [0.0, 0.2, 3 / 7])
    np.testing.assert_allclose(study.exponent_v_s0_claim.values, [0.0, 0.25, 0.75])
    np.testing.assert_allclose(study.crossover_factor_model.values, [1.0, 2.25, 2.5 ** (1 / 1.5)])
    assert list(study.crossover_level_mean_verdict.values) == [NO_CLAIM, "agrees", "agrees"]
    for a in (2.5, 3.5):
        assert float(study.exponent_u_p_star.sel(alpha=a)) == float(scalings[a].exponent_u_p_star)
    # the prediction was not run on these: its estimates are missing, not made up
    assert np.isnan(study.quasistatic_u_p_star_level_over_u_star.values).all()

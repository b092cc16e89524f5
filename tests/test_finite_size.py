"""Finite-size study: the free-width test's false-alarm rate and power on samples whose truth
is known, and the study's measures on model shocks (no width dependence by construction)."""

import numpy as np
import pytest

from jamshock.analysis.synthetic import model_shocks, pure_law
from jamshock.studies.finite_size import FAMILY_LEVEL, finite_size_dataset, free_width

WIDTHS = np.array([10.0, 20.0, 40.0, 80.0])


def _samples(rng, measures=8, seeds=4):
    return [rng.normal(size=(WIDTHS.size, seeds)) for _ in range(measures)]


def test_free_width_false_alarms_stay_below_the_family_level():
    # 8 measures x 3 comparisons with 4 seeds each: two standard errors per comparison would
    # call about half of these effect-free studies affected.
    rng = np.random.default_rng(0)
    replicas = 400
    alarms = sum(free_width(WIDTHS, _samples(rng)) > WIDTHS[0] for _ in range(replicas))
    assert alarms / replicas <= FAMILY_LEVEL + 3 * np.sqrt(FAMILY_LEVEL / replicas)


def test_free_width_finds_a_planted_effect_and_where_it_ends():
    rng = np.random.default_rng(1)
    found = []
    for _ in range(100):
        samples = _samples(rng)
        samples[3][0] += 6.0  # the narrowest box only: six sample standard deviations
        found.append(free_width(WIDTHS, samples))
    assert np.mean(np.array(found) == WIDTHS[1]) >= 0.95
    # an effect that reaches the second-largest box leaves only the reference
    samples = _samples(rng)
    samples[0][:3] += 20.0
    assert free_width(WIDTHS, samples) == WIDTHS[-1]


def test_study_of_model_shocks_measures_the_model():
    ratios = np.array([0.03, 0.3, 1.0, 3.0, 30.0])
    delta0 = np.array([1e-4, 1e-3])
    cases = {}
    for k, width in enumerate(WIDTHS):
        shocks = model_shocks(pure_law, n_seeds=4, delta0=delta0, ratios=ratios, rng_seed=k)
        shocks["box_width"] = (("delta0", "seed"), np.full((2, 4), width))
        cases[width] = shocks
    study = finite_size_dataset(cases, 100.0, weak_max=0.1, strain_max=0.05)
    assert study.attrs["box_length"] == 100.0
    assert study.v_s0_over_c.shape == (2, 4, 4)
    assert study.v_s_over_c.shape == (2, 4, 4, 5)
    # v_S(0) from the weak run is c F(0.03 ratio), within a few per mille of c
    assert np.allclose(study.v_s0_over_c, 1.0, atol=0.02)
    assert study.crossover_ratio_mean.values == pytest.approx(2.25, rel=0.05)
    # model Delta z = 3.5 delta0^(1/2): W / l* = W Delta z
    expected = WIDTHS[None, :] * 3.5 * np.sqrt(delta0)[:, None]
    assert study.width_over_rigidity_mean.values == pytest.approx(expected, rel=0.1)
    assert set(study.free_width.values) <= set(WIDTHS)

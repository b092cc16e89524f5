"""Eqs. 2 and 5 and their limits (closed forms from the physics notes)."""

import numpy as np
import pytest

from jamshock.model.theory import compression_ratio, front_speed_ratio, piston_speed_ratio


def test_weak_limit():
    # v_S / c -> 1 + u_P / (8 u*) for Hertz (alpha = 5/2)
    for up in (1e-4, 1e-3):
        x = compression_ratio(up)
        assert front_speed_ratio(x) == pytest.approx(1 + up / 8, rel=1e-6)


def test_strong_limit():
    # v_S / c -> (alpha - 1)^(-1/alpha) (u_P / u*)^((alpha - 2) / alpha)
    for alpha in (2.5, 3.0):
        up = 1e8
        x = compression_ratio(up, alpha)
        expected = (alpha - 1) ** (-1 / alpha) * up ** ((alpha - 2) / alpha)
        assert front_speed_ratio(x, alpha) == pytest.approx(expected, rel=1e-3)


def test_inverse_and_continuity_at_one():
    for up in (0.01, 1.0, 100.0):
        assert piston_speed_ratio(compression_ratio(up)) == pytest.approx(up, rel=1e-10)
    assert front_speed_ratio(1 + 1e-9) == pytest.approx(1.0, abs=1e-9)
    assert np.all(np.diff(front_speed_ratio(np.linspace(1.001, 50, 200))) > 0)


def test_linear_contact_has_no_shock_speedup():
    assert front_speed_ratio(np.array([1.5, 3.0, 10.0]), alpha=2.0) == pytest.approx(1.0)


def test_mass_balance_solves_eq2_for_either_unknown():
    # Eq. 2 is mass conservation across the front: in the front's frame grains arrive at v_S
    # spaced 2R - delta0 and leave at v_S - u_P spaced 2R - delta_S, and as many leave as
    # arrive.  Both solutions are checked against that grain flux, to rounding.
    from jamshock.model.theory import mass_balance

    u_p, delta0, delta_s = 3e-4, 1e-3, np.array([1.5e-3, 4e-3, 2e-2])
    v_s = mass_balance(delta0, u_p=u_p, delta_s=delta_s)
    assert v_s / (1 - delta0) == pytest.approx((v_s - u_p) / (1 - delta_s), rel=1e-12)
    assert mass_balance(delta0, u_p=u_p, v_s=v_s) == pytest.approx(delta_s, rel=1e-13)
    assert mass_balance(delta0, v_s=v_s, delta_s=delta_s) == pytest.approx(u_p, rel=1e-13)
    assert np.all(mass_balance(delta0, u_p=u_p, v_s=v_s, diameter=2.0) > delta_s)  # 2R as given
    for given in ({"u_p": u_p}, {"u_p": u_p, "v_s": 1.0, "delta_s": 2e-3}):
        with pytest.raises(ValueError, match="exactly two"):
            mass_balance(delta0, **given)
    assert mass_balance(delta0, v_s=1.0, delta_s=delta0) == 0.0  # no front, no strain


def test_model_strain_is_piston_over_front_speed():
    # u_P / v_S from its definition at two sound speeds (it must not depend on c), and the weak
    # limit u_P / c = 2.25 r u* / c = 2.25 r delta0 / (1 - delta0)
    from jamshock.model.theory import crossover_factor, crossover_speed, model_strain

    for delta0 in (1e-5, 1e-3):
        for ratio in (1e-3, 1.0, 1e3):
            for c in (0.01, 3.0):
                u_p = crossover_factor() * ratio * crossover_speed(c, delta0)
                x = compression_ratio(u_p / crossover_speed(c, delta0))
                v_s = c * front_speed_ratio(x)
                assert model_strain(ratio, delta0) == pytest.approx(u_p / v_s, rel=1e-10)
    assert model_strain(1e-6, 1e-3) == pytest.approx(2.25e-6 * 1e-3 / (1 - 1e-3), rel=1e-6)


def test_ratios_within_strain_keep_the_weaker_runs():
    from jamshock.model.theory import model_strain, ratios_within_strain

    ratios = [0.01, 1.0, 100.0, 1e4]
    # the model strain grows with the ratio and with delta0 (values printed in the module's use)
    assert ratios_within_strain(ratios, 1e-5, 0.05) == ratios
    assert ratios_within_strain(ratios, 1e-3, 0.05) == [0.01, 1.0]
    assert model_strain(100.0, 1e-3) > 0.05 > model_strain(1e4, 1e-5)

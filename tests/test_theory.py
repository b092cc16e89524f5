"""Eqs. 2 and 5 and their limits (closed forms from the physics notes)."""

import numpy as np
import pytest

from jamshock.theory import compression_ratio, front_speed_ratio, piston_speed_ratio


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

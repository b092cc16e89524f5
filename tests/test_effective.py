"""W(delta) of Eq. 4 and the effective particle that settles in its minimum (Fig. 4b)."""

import numpy as np
import pytest

from jamshock.model.effective import trajectory
from jamshock.model.theory import (
    chain_sound_speed,
    compression_ratio,
    critical_damping,
    effective_force,
    effective_potential,
    front_speed_ratio,
)

EPS, MASS, D0 = 1 / 3, np.pi / 4, 1e-3


def _front(up_ratio):
    """(v_S, delta_S) of the continuum model: Eq. 3 spaces grains by 2R, not 2R - delta0, so its
    sound speed is c = 2R sqrt(k/m); the chain's differs by the factor 1 - delta0."""
    c = chain_sound_speed(D0, EPS, MASS) / (1 - D0)
    x = compression_ratio(up_ratio)
    return c * float(front_speed_ratio(x)), x * D0


def test_w_is_stationary_at_delta0_and_delta_s():
    # Eq. 5 is the condition W'(delta_S) = 0; W(delta0) = W'(delta0) = 0 by construction.
    v_s, delta_s = _front(5.0)
    assert effective_potential(D0, D0, v_s, EPS, MASS) == pytest.approx(0.0, abs=1e-20)
    scale = 12.0 * (delta_s - D0)  # size of either term of W'/2 at delta_S
    assert abs(effective_force(D0, D0, v_s, EPS, MASS)) < 1e-12 * scale
    assert abs(effective_force(delta_s, D0, v_s, EPS, MASS)) < 1e-9 * scale
    h = 1e-7 * D0
    numeric = -(effective_potential(delta_s + h, D0, v_s, EPS, MASS)
                - effective_potential(delta_s - h, D0, v_s, EPS, MASS)) / (2 * h) / 2
    assert numeric == pytest.approx(float(effective_force(delta_s, D0, v_s, EPS, MASS)), abs=1e-6 * scale)


def test_effective_particle_settles_in_the_minimum_with_and_without_oscillation():
    v_s, delta_s = _front(5.0)
    gamma_c = critical_damping(delta_s, D0, v_s, EPS, MASS)
    _, under, _ = trajectory(D0, v_s, EPS, MASS, 0.3 * gamma_c, length=3000.0)
    _, over, _ = trajectory(D0, v_s, EPS, MASS, 3.0 * gamma_c, length=3000.0)
    assert under[-1] == pytest.approx(delta_s, rel=1e-3)
    assert over[-1] == pytest.approx(delta_s, rel=1e-3)
    assert under.max() > 1.02 * delta_s  # overshoots the minimum: oscillatory front
    assert over.max() < 1.0005 * delta_s  # monotonic

"""The friction study's reductions (`studies.friction`): the shares of the piston's work over
the runs the fits use, the weak regime's trend with amplitude, and the front speed along a
quasi-static path's Rayleigh line."""

import numpy as np
import pytest
import xarray as xr

from jamshock.model.hugoniot import rayleigh_line
from jamshock.studies.friction import quasistatic_speed, share_summaries, weak_trend


def test_share_summaries_keep_to_the_runs_the_fits_use():
    # (delta0, seed, up_ratio) = (1, 2, 3); the strongest run of seed 2 is beyond the strain
    # limit and must not count: the median of the five others, 0.02, and their largest, 0.04
    sliding = np.array([[[0.01, 0.02, 0.04], [0.0, 0.03, 0.9]]])
    dims = ("delta0", "seed", "up_ratio")
    shocks = xr.Dataset({"sliding_share": (dims, sliding, {"units": "1"}),
                         "rotational_share": (dims, sliding / 10, {"units": "1"})})
    in_range = xr.DataArray(np.array([[[1, 1, 1], [1, 1, 0]]], dtype=np.int8), dims=dims)
    out = share_summaries(shocks, in_range)
    assert float(out.sliding_share_median) == 0.02
    assert float(out.sliding_share_max) == 0.04
    assert float(out.rotational_share_max) == pytest.approx(0.004)
    np.testing.assert_array_equal(out.sliding_share.values, sliding)


def test_weak_trend_compares_the_largest_weak_speed_with_the_smallest():
    ratios = np.array([0.01, 0.03, 0.3, 3.0])
    v_s = np.array([[1.0, 0.99, 1.2, 2.0], [1.0, 1.01, 1.1, 1.5]])
    np.testing.assert_allclose(weak_trend(v_s, ratios, 0.1), [0.99, 1.01])
    assert np.all(np.isnan(weak_trend(v_s, ratios, 0.02)))  # one weak ratio: no trend


def test_quasistatic_speed_on_paths_of_known_response():
    # a path of a linear material, sigma - sigma0 = M eps: every Rayleigh line has v_S =
    # sqrt(M / rho0), at every u_P the path reaches; one that softens, sigma - sigma0 =
    # M eps (1 - eps / eps_s), has v_S^2 = (M / rho0)(1 - eps / eps_s) at eps = u_P / v_S
    density, modulus = 0.84, 2e-3
    strain = 1e-4 * np.array([0.0125, 0.05, 0.2, 0.8, 3.2])
    _, linear = rayleigh_line(strain, 1e-6 + modulus * strain, 1e-6, density)
    c = np.sqrt(modulus / density)
    u_p = c * strain[[1, 2, 3]] * np.array([1.5, 1.0, 2.0])
    np.testing.assert_allclose(quasistatic_speed(u_p, strain, linear, c), c, rtol=1e-12)
    # without a linear c the path is not continued below its first u_P, and never above its last
    below, above = c * strain[0] / 2, c * strain[-1] * 2
    out = quasistatic_speed(np.array([below, u_p[0], above]), strain, linear, np.nan)
    assert np.isnan(out[0]) and np.isnan(out[2]) and out[1] == pytest.approx(c, rel=1e-12)
    # with one it continues to c
    assert quasistatic_speed(np.array([below]), strain, linear, c)[0] == pytest.approx(c, rel=1e-12)
    # a path that softens 10 %, sigma - sigma0 = M eps (1 - eps / eps_s): at the u_P of its own
    # states, v_S is their exact Rayleigh speed c sqrt(1 - eps / eps_s), to rounding; between
    # states it is interpolated, and falls with u_P between its neighbours' speeds
    softening = 1e-3
    u_states, soft = rayleigh_line(strain, modulus * strain * (1 - strain / softening), 0.0, density)
    np.testing.assert_allclose(quasistatic_speed(u_states[1:], strain, soft, np.nan),
                               c * np.sqrt(1 - strain[1:] / softening), rtol=1e-12)
    between = np.sqrt(u_states[:-1] * u_states[1:])
    speed = quasistatic_speed(between, strain, soft, np.nan)
    assert np.all(speed < soft[:-1]) and np.all(speed > soft[1:])
    assert np.all(np.diff(speed) < 0)

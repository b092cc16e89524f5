"""Scaling analysis on synthetic data built from known power laws and the model itself."""

import numpy as np
import pytest
import xarray as xr

from jamshock.scaling import master_curve, model_ratio, scaling_dataset


def _synthetic(noise, seed=0, a=0.25, alpha=2.5):
    """shocks.nc-like data whose v_S follows Eqs. 2 + 5 exactly with c = 0.8 delta0^a."""
    rng = np.random.default_rng(seed)
    delta0 = np.array([1e-4, 3e-4, 1e-3, 3e-3])
    seeds = np.arange(10)
    ratios = np.array([0.01, 0.03, 0.1, 1.0, 10.0, 30.0, 100.0, 300.0, 1000.0])
    c = 0.8 * delta0[:, None] ** a * (1 + noise * rng.normal(size=(delta0.size, seeds.size)))
    u_star = c * delta0[:, None]
    u_p = ratios[None, None, :] * 2.25 * u_star[:, :, None]
    v_s = c[:, :, None] * model_ratio(u_p / (2.25 * u_star[:, :, None]), alpha)
    pe = u_p**2 * (1 + noise * rng.normal(size=u_p.shape))
    dims = ("delta0", "seed", "up_ratio")
    ds = xr.Dataset(
        {"u_p": (dims, u_p), "v_s": (dims, v_s), "kinetic_energy": (dims, 0.8 * pe),
         "potential_energy": (dims, pe), "c_modulus": (dims[:2], c),
         "delta0_measured": (dims[:2], np.broadcast_to(delta0[:, None], c.shape).copy()),
         "delta_s": (dims, np.full(u_p.shape, 2e-3))},
        coords={"delta0": delta0, "seed": seeds, "up_ratio": ratios},
    )
    return ds


def test_recovers_exponents_from_the_model():
    ds = scaling_dataset(_synthetic(noise=0.03), weak_max=0.03, strong_min=100.0, samples=300)
    for name, expected in (("exponent_v_s0", 0.25), ("exponent_u_p_star", 1.25), ("slope_energy", 1.0)):
        assert float(ds[name + "_low"]) <= expected <= float(ds[name + "_high"]), name
        assert float(ds[name]) == pytest.approx(expected, abs=0.05)
    # the model approaches 1/5 far above the crossover (pooled over noisy delta0)
    assert float(ds.exponent_strong) == pytest.approx(0.2, abs=0.015)
    # data made from the model deviate from it only through the v_S(0), u_P* estimates
    assert float(ds.deviation_median_weak) == pytest.approx(1.0, abs=0.01)
    assert float(ds.deviation_median_strong) == pytest.approx(1.0, abs=0.05)


def test_wrong_exponent_is_detected():
    ds = scaling_dataset(_synthetic(noise=0.02, a=0.35), weak_max=0.03, strong_min=100.0, samples=300)
    assert not float(ds.exponent_v_s0_low) <= 0.25 <= float(ds.exponent_v_s0_high)
    assert float(ds.exponent_v_s0) == pytest.approx(0.35, abs=0.03)


def test_master_curve_limits():
    u, v = master_curve()
    assert v[0] == pytest.approx(1.0, abs=1e-3)
    # strong asymptote: v = (alpha-1)^(-1/alpha) (2.25 u)^(1/5)
    assert v[-1] == pytest.approx(1.5**-0.4 * (2.25 * u[-1]) ** 0.2, rel=2e-2)

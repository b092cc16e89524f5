"""The curved piston (Fig. 2c): the front-shape fit on synthetic fronts, and a real front that
flattens."""

import numpy as np
import pytest

from jamshock.analysis.modulation import decay, front_modulation
from jamshock.model.theory import crossover_estimate
from jamshock.studies.curved_piston import curved_study
from jamshock.systems.modulus import uniaxial_modulus
from jamshock.systems.packing import make_packing


def _synthetic(a_of_x, b=0.3, v_s=0.2, noise=0.0, n=6000, width=40.0, length=80.0, wavelength=20.0, seed=0):
    """Grains at random positions reached by a front x_f(y, t) = v_s t + a(x) sin + b cos."""
    rng = np.random.default_rng(seed)
    positions = np.column_stack([rng.uniform(0, length, n), rng.uniform(0, width, n)])
    x, y = positions.T
    k = 2 * np.pi / wavelength
    arrival = (x - a_of_x(x) * np.sin(k * y) - b * np.cos(k * y)) / v_s + rng.normal(0, noise, n)
    return positions, arrival


def test_modulation_of_a_synthetic_front_is_recovered():
    # a(x) = 3 exp(-x / 20), b = 0.3; arrival-time noise of 5 time units = 1 diameter of front
    # roughness per grain: ~170 grains per 4-diameter slab give errors of ~0.11 on a and b
    positions, arrival = _synthetic(lambda x: 3 * np.exp(-x / 20), noise=5.0)
    m = front_modulation(positions, arrival, 40.0, 80.0, 20.0, 4.0)
    assert float(m.v_s) == pytest.approx(0.2, rel=0.01)
    expected = 3 * np.exp(-m.x.values / 20)
    # a slab's mean exp(-x/20) differs from its centre's by < 0.3 %; bound: 4 standard errors
    assert np.all(np.abs(m.modulation.values - expected) < 4 * m.modulation_err.values + 0.01 * expected)
    assert np.all(np.abs(m.modulation_quadrature.values - 0.3) < 4 * m.modulation_quadrature_err.values)
    assert 0.05 < float(np.median(m.modulation_err)) < 0.2


def test_decay_rate_of_an_exponential_and_the_floor():
    t = np.linspace(0, 100, 30)
    a = 5 * np.exp(-0.03 * t)
    result = decay(t, a, 0.01 * a, floor=0.5)
    assert result["rate"] == pytest.approx(0.03, rel=1e-6)
    # |a| = 0.5 at t = ln(10) / 0.03 = 76.8; the first slab below is the next sample
    assert 76.8 < result["t_flat"] < 76.8 + t[1]
    assert np.isnan(decay(t, np.full(t.size, 5.0), np.ones(t.size), floor=0.5)["t_flat"])


def test_wavelength_must_divide_the_box():
    positions, arrival = _synthetic(lambda x: 0 * x)
    with pytest.raises(ValueError, match="wavelength"):
        front_modulation(positions, arrival, 40.0, 80.0, 15.0, 4.0)


@pytest.mark.slow
def test_curved_front_flattens():
    # 800 grains, W = 19.4, L = 38.9; u_P = 30 u_P*_est: the front starts modulated by ~8
    # diameters (measured) and its modulation falls below a quarter of that past 0.75 L
    packing, report = make_packing(800, delta0=2e-3, aspect=2.0, seed=1, tolerance=1e-5)
    c_m = uniaxial_modulus(packing, report.state.mean_overlap, tolerance=1e-5)[1]
    u_p_star = crossover_estimate(c_m, report.state.mean_overlap, packing.alpha)
    ds = curved_study([(2e-3, packing, u_p_star)], 30.0, 0.1, [1.0], [1], 3.0, 150, [0.3])
    case = ds.sel(drive="shock").isel(delta0=0, amplitude=0, mode=0)
    assert float(case.initial_modulation) > 3.0
    assert float(case.final_modulation) < 0.25 * float(case.initial_modulation)
    assert int(case.stable) == 1
    assert float(case.decay_rate) > 0
    assert ds.figure_position.shape == (800, 2) and np.isfinite(ds.figure_arrival_time).mean() > 0.8
    assert np.all(np.diff(ds.figure_isochrone_time.values) > 0)
    # the weak-drive control: a nearly linear wave (v_S near c_M) from a face that imprints the
    # same A v_S / u_P, which is ~u_P ratio 0.1 / 30 of the shock's face.  In a box this small
    # one packing's weak front is no better than 15 %: v_S / c_M = 0.88, 1.06, 1.03 for seeds
    # 1, 2, 3 (measured).
    control = ds.sel(drive="weak").isel(delta0=0, amplitude=0, mode=0)
    assert float(control.v_s) == pytest.approx(c_m, rel=0.15)
    assert 0.0 < float(control.face_amplitude) < 0.02
    assert np.isfinite(control.modulation.values).sum() > 5

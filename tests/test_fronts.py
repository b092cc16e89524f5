"""Front tracking on synthetic profiles whose front moves at a known speed."""

import numpy as np
import pytest
import xarray as xr

from jamshock.analysis.fronts import measure_front
from jamshock.analysis.locate import front_shape, steady_speed


def _synthetic_run(v_s=0.3, u_p=0.01, width=2.0, length=200.0, delta0=1e-3, strain_rise=5e-4,
                   frames=120, plateau=1.0, broadening=0.0, noise=0.0, wobble=0.0,
                   startup_rise=None, parked=False, rng=None):
    """Profiles of a tanh front at speed v_s: `plateau` u_P behind it, a width that grows by
    `broadening` per diameter travelled, independent noise in the bins (fraction of u_P), and a
    front position that wanders by a random walk of step `wobble` diameters per frame (frames
    correlated).  startup_rise: the overlap rise of the material the front passed before the
    steady window (x0 < 0.3 L), strain_rise elsewhere.  parked: the front's centre stays at
    0.5 L, wandering as it does, for the whole run (a locator that follows no front)."""
    rng = rng or np.random.default_rng(0)
    x = np.arange(0.5, length, 1.0)
    t = np.linspace(0, 0.8 * length / v_s, frames)
    front = (0.5 * length if parked else 5.0 + v_s * t) + np.cumsum(rng.normal(0.0, wobble, frames))
    w = width + broadening * v_s * t
    shape = front_shape(x[None, :], front[:, None], w[:, None], 1.0)
    velocity = u_p * plateau * shape + noise * u_p * rng.normal(size=shape.shape)
    origin = (x[None, :] - u_p * t[:, None]) / (1.0 - u_p / v_s)
    rise = np.full(shape.shape, strain_rise)
    if startup_rise is not None:
        rise[origin < 0.3 * length] = startup_rise
    overlap = delta0 + rise * shape
    piston = u_p * t
    velocity[x[None, :] < piston[:, None]] = np.nan
    dims = ("time", "x")
    return xr.Dataset(
        {"velocity_x": (dims, velocity), "overlap": (dims, overlap),
         "kinetic_energy": (dims, 0.5 * velocity**2), "potential_energy": (dims, overlap**2.5),
         "stress_xx": (dims, 0.01 + 0.04 * shape), "kinetic_stress_xx": (dims, 0.002 * shape),
         "fluctuation_kinetic_energy": (dims, 1e-6 * shape),
         "piston_position": ("time", piston), "piston_force": ("time", np.full(t.size, 0.05)),
         "energy_error": ("time", np.zeros(t.size)), "front_position_online": ("time", front)},
        coords={"time": ("time", t, {"units": "diameter / v_g", "long_name": "time"}), "x": x},
        attrs={"u_p": u_p, "box_length": length, "box_width": 10.0, "delta0": delta0},
    )


def test_front_speed_and_overlap_of_a_known_front():
    ds = measure_front(_synthetic_run(), window=(0.3, 0.75), margin=2.0)
    assert float(ds.v_s) == pytest.approx(0.3, rel=1e-3)
    assert float(ds.v_s_err) < 1e-3
    assert int(ds.plateau) == 1
    # the crossing and the integral front (x_p + int u dx / u_P) move at the same speed here
    assert float(ds.v_s_crossing) == pytest.approx(0.3, rel=1e-3)
    assert float(ds.v_s_integral) == pytest.approx(0.3, rel=1e-3)
    assert float(ds.front_width_mean) == pytest.approx(2.0, rel=1e-3)
    assert float(ds.delta_s) == pytest.approx(1e-3 + 5e-4, rel=1e-3)
    assert float(ds.piston_stress) == pytest.approx(0.005)
    # the behind-front means of the stress split, where the front shape is 1 to e^-8
    assert float(ds.contact_stress) == pytest.approx(0.05, rel=1e-3)
    assert float(ds.kinetic_stress) == pytest.approx(0.002, rel=1e-3)
    assert float(ds.fluctuation_kinetic_energy) == pytest.approx(1e-6, rel=1e-3)
    assert int(ds.steady_frames) > 30


def test_locator_bias_on_a_broadening_noisy_front_is_below_its_error_bar():
    """A weak front as the default runs have them: plateau 0.95 u_P (rattlers left behind),
    width growing from 2 to ~20 diameters, 10 % noise per bin, a wandering position.  Over 30
    replicas the fitted centre's speed is unbiased within its (block) error bar, and the error
    bar is not too small: the scatter of the replicas matches it within a factor 2."""
    v_true = 0.3
    estimates, errors = [], []
    for seed in range(30):
        run = _synthetic_run(v_s=v_true, frames=100, plateau=0.95, broadening=0.12, noise=0.1,
                             wobble=0.4, rng=np.random.default_rng(seed))
        ds = measure_front(run, window=(0.3, 0.75), margin=2.0)
        estimates.append(float(ds.v_s))
        errors.append(float(ds.v_s_err))
    estimates, errors = np.array(estimates), np.array(errors)
    bias = estimates.mean() - v_true
    assert abs(bias) < np.mean(errors)
    # the mean of 30 replicas resolves a bias 5x finer than one run's error bar
    assert abs(bias) < 3.0 * estimates.std(ddof=1) / np.sqrt(estimates.size)
    assert 0.5 < estimates.std(ddof=1) / np.sqrt(np.mean(errors**2)) < 2.0


def test_delta_s_counts_only_material_shocked_inside_the_steady_window():
    """Material the front passed during the start-up (before 0.3 L) is marked by a rise 4x the
    steady one; delta_S must be the steady value alone."""
    ds = measure_front(_synthetic_run(startup_rise=2e-3), window=(0.3, 0.75), margin=2.0)
    assert float(ds.delta_s) == pytest.approx(1e-3 + 5e-4, rel=1e-3)
    assert int(ds.averaged_bins) > 100


def test_plateau_test_flags_an_accelerating_front():
    t = np.linspace(0.0, 100.0, 60)
    steady = steady_speed(t, 0.3 * t)
    accelerating = steady_speed(t, 0.3 * t + 2e-4 * t**2)
    assert steady["plateau"] and steady["drift"] == pytest.approx(0.0, abs=1e-12)
    assert not accelerating["plateau"] and accelerating["drift"] > 0.05


@pytest.mark.parametrize("speed", [0.0, -0.003])
def test_plateau_test_rejects_a_locator_that_does_not_advance(speed):
    """A position that stands still or runs backward, wandering, as the fitted front centre did
    in packings made with mu = 1 near jamming: its relative drift, over a speed near 0, passed
    the drift test there, but it is no steady front."""
    rng = np.random.default_rng(3)
    t = np.linspace(0.0, 2000.0, 80)
    position = 100.0 + speed * t + np.cumsum(rng.normal(0.0, 0.4, t.size))
    measured = steady_speed(t, position)
    assert not measured["advancing"] and not measured["plateau"]


def test_a_parked_front_has_no_speed():
    """The fitted centre wanders about 0.5 L for the whole run: v_S is NaN, plateau 0; the
    same wander on a front moving at 0.3 leaves it advancing and steady."""
    parked = measure_front(_synthetic_run(parked=True, wobble=0.4), window=(0.3, 0.75), margin=2.0)
    assert np.isnan(float(parked.v_s)) and int(parked.plateau) == 0
    moving = measure_front(_synthetic_run(wobble=0.4), window=(0.3, 0.75), margin=2.0)
    assert abs(float(moving.v_s) - 0.3) < 3.0 * float(moving.v_s_err) and int(moving.plateau) == 1

"""Front tracking on a synthetic profile whose front moves at a known speed."""

import numpy as np
import pytest
import xarray as xr

from jamshock.profiles import measure_front


def _synthetic_run(v_s=0.3, u_p=0.01, width=2.0, length=200.0, delta0=1e-3, strain_rise=5e-4):
    x = np.arange(0.5, length, 1.0)
    t = np.linspace(0, 0.8 * length / v_s, 120)
    front = 5.0 + v_s * t
    shape = 0.5 * (1 - np.tanh((x[None, :] - front[:, None]) / width))
    velocity = u_p * shape
    overlap = delta0 + strain_rise * shape
    piston = u_p * t
    velocity[x[None, :] < piston[:, None]] = np.nan
    dims = ("time", "x")
    return xr.Dataset(
        {"velocity_x": (dims, velocity), "overlap": (dims, overlap),
         "kinetic_energy": (dims, 0.5 * velocity**2), "potential_energy": (dims, overlap**2.5),
         "piston_position": ("time", piston), "piston_force": ("time", np.full(t.size, 0.05)),
         "energy_error": ("time", np.zeros(t.size))},
        coords={"time": ("time", t, {"units": "diameter / v_g", "long_name": "time"}), "x": x},
        attrs={"u_p": u_p, "box_length": length, "box_width": 10.0, "delta0": delta0},
    )


def test_front_speed_and_overlap_of_a_known_front():
    ds = measure_front(_synthetic_run(), window=(0.3, 0.75), margin=8.0)
    assert float(ds.v_s) == pytest.approx(0.3, rel=1e-3)
    assert float(ds.v_s_err) < 1e-3
    # the integral front (x_p + int u dx / u_P) moves at the same speed
    assert float(ds.v_s_integral) == pytest.approx(0.3, rel=1e-3)
    assert float(ds.delta_s) == pytest.approx(1e-3 + 5e-4, rel=1e-3)
    assert float(ds.piston_stress) == pytest.approx(0.005)
    assert int(ds.steady_frames) > 30

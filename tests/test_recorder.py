"""The recorder's binned fields against sums done by hand, and the kinetic stress and
fluctuation energy's independence of the frame (a uniform velocity added changes neither)."""

import numpy as np
import pytest

from jamshock.piston.recorder import Recorder
from jamshock.systems.packing import Packing


def _record(velocities, positions, masses):
    n = positions.shape[0]
    packing = Packing(positions, np.full(n, 0.5), 4.0, 3.0)
    recorder = Recorder(packing, 1.0)
    observables = (np.zeros(n), np.zeros((n, 3)), np.ones(n), np.zeros(n), np.zeros(n))
    totals = {name: 0.0 for name in ("piston_position", "piston_force", "wall_force", "kinetic_total",
                                     "potential_total", "work", "dissipated", "energy_error", "max_overlap")}
    recorder.record(0.0, positions, velocities, masses, observables, totals, 0.01)
    return recorder.dataset().isel(time=0)


def test_kinetic_stress_and_fluctuation_energy_by_hand():
    rng = np.random.default_rng(1)
    positions = np.column_stack([rng.uniform(0, 3, 30), rng.uniform(0, 4, 30)])
    masses = rng.uniform(0.5, 1.1, 30)
    velocities = rng.normal(0.0, 0.01, (30, 2))
    ds = _record(velocities, positions, masses)
    for b in range(3):
        inside = (positions[:, 0] >= b) & (positions[:, 0] < b + 1)
        m, v = masses[inside], velocities[inside]
        mean = (m[:, None] * v).sum(axis=0) / m.sum()
        assert float(ds.kinetic_stress_xx[b]) == pytest.approx((m * (v[:, 0] - mean[0]) ** 2).sum() / 4.0, rel=1e-10)
        fluctuation = 0.5 * (m[:, None] * (v - mean) ** 2).sum() / inside.sum()
        assert float(ds.fluctuation_kinetic_energy[b]) == pytest.approx(fluctuation, rel=1e-10)
    moved = _record(velocities + np.array([0.3, -0.2]), positions, masses)
    np.testing.assert_allclose(moved.kinetic_stress_xx, ds.kinetic_stress_xx, rtol=1e-8)
    np.testing.assert_allclose(moved.fluctuation_kinetic_energy, ds.fluctuation_kinetic_energy, rtol=1e-8)
    assert not np.allclose(moved.kinetic_energy, ds.kinetic_energy)

"""The mirror diagnostic (jamshock.diagnostics): slab speeds of a known front, the mirrored
packing, and the two runs on a small packing."""

import numpy as np
import pytest

from jamshock.diagnostics import compare, mirrored, slab_speeds
from jamshock.workflow.jobs import jammed_packing_dataset

SHOCK = dict(dt_factor=0.05, frames=60, bin_width=1.0, stop_fraction=0.8, energy_tolerance=1e-3)


def test_slab_speeds_of_a_front_with_known_speeds():
    # speed 2 up to x = 5, then 1: arrival times 0, 2.5, then 2.5 + (x - 5)
    t = np.linspace(0.0, 10.0, 2001)
    front = np.where(t < 2.5, 2.0 * t, 5.0 + (t - 2.5))
    speeds = slab_speeds(t, front, np.array([1.0, 3.0, 5.0, 7.0, 9.0]))
    np.testing.assert_allclose(speeds, [2.0, 2.0, 1.0, 1.0], rtol=1e-9)


@pytest.fixture(scope="module")
def packing():
    return jammed_packing_dataset(dict(n=150, aspect=12.0, delta0=4e-3, seed=1, tolerance=1e-5,
                                       alpha=2.5, prefactor_form="paper", dimension=2))


def test_mirrored_packing_is_the_same_packing_read_from_the_other_end(packing):
    image = mirrored(packing)
    length = packing.attrs["box_length"]
    np.testing.assert_allclose(image.position.values[:, 0], length - packing.position.values[:, 0], rtol=0, atol=1e-12)
    np.testing.assert_array_equal(image.position.values[:, 1], packing.position.values[:, 1])
    assert float(image.mean_overlap) == float(packing.mean_overlap)


def test_both_ends_give_the_packing_s_sound_speed(packing):
    result = compare(packing, SHOCK, up_ratio=0.03)
    for end in ("original", "mirrored"):
        # a 150-grain, 3.5-diameter-wide box: weak fronts within 20 % of c_M, as the smoke contract
        assert abs(result[end]["v_s"] / float(packing.c_modulus) - 1) < 0.2
        assert result[end]["slabs"].shape == (6,) and np.all(result[end]["slabs"] > 0)
    assert -1.0 <= result["correlation"] <= 1.0 and np.isfinite(result["v_s_difference_over_error"])

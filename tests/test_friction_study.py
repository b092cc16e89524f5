"""The friction study's reductions (`studies.friction`): the shares of the piston's work over
the runs the fits use, and the weak regime's trend with amplitude."""

import numpy as np
import pytest
import xarray as xr

from jamshock.studies.friction import share_summaries, weak_trend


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

"""The netCDF writer: round trip, CF attributes, provenance, atomic writes."""

import json

import numpy as np
import pytest
import xarray as xr

from jamshock.io import packing_dataset, packing_from_dataset, read_dataset, write_dataset


def test_packing_round_trip_is_exact(small_packing, tmp_path):
    packing, report = small_packing
    path = write_dataset(packing_dataset(packing, report.state), tmp_path / "p.nc", {"seed": 7})
    ds = read_dataset(path)
    back = packing_from_dataset(ds)
    np.testing.assert_array_equal(back.positions, packing.positions)
    np.testing.assert_array_equal(back.radii, packing.radii)
    assert (back.width, back.length, back.alpha) == (packing.width, packing.length, packing.alpha)
    assert float(ds.mean_overlap) == report.state.mean_overlap
    assert json.loads(ds.attrs["parameters"]) == {"seed": 7}
    for key in ("jamshock_version", "git_commit", "reduced_units", "version_numba"):
        assert ds.attrs[key]
    for var in list(ds.data_vars) + list(ds.coords):
        assert {"units", "long_name"} <= set(ds[var].attrs), var


def test_missing_units_are_refused(tmp_path):
    ds = xr.Dataset({"a": ("x", np.arange(3.0), {"long_name": "a"})})
    with pytest.raises(ValueError, match="units"):
        write_dataset(ds, tmp_path / "a.nc")
    assert not list(tmp_path.iterdir())


def test_failed_write_leaves_no_file(tmp_path, monkeypatch):
    ds = xr.Dataset({"a": ("x", np.arange(3.0), {"long_name": "a", "units": "1"})})

    def crash(self, path, **kwargs):
        open(path, "wb").write(b"CDF\x01 half")
        raise OSError("disk full")

    monkeypatch.setattr(xr.Dataset, "to_netcdf", crash)
    with pytest.raises(OSError):
        write_dataset(ds, tmp_path / "a.nc")
    assert not list(tmp_path.iterdir())

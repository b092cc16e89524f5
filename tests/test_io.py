"""The netCDF writer: round trip, CF attributes, provenance, atomic writes, file mode, damaged
inputs."""

import json
import os
import stat

import numpy as np
import pytest
import xarray as xr

from jamshock.output.io import DamagedInputError, read_dataset, read_runs, run_group, write_dataset, write_runs
from jamshock.systems.packing_file import packing_dataset, packing_from_dataset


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


def _small_dataset():
    return xr.Dataset({"a": ("x", np.arange(3.0), {"long_name": "a", "units": "1"})})


@pytest.mark.parametrize("umask", [0o022, 0o002, 0o077])
def test_written_file_follows_the_umask(tmp_path, umask):
    # A result on a shared project directory must be as readable as any new file of the user's.
    old = os.umask(umask)
    try:
        path = write_dataset(_small_dataset(), tmp_path / "a.nc")
    finally:
        os.umask(old)
    assert stat.S_IMODE(path.stat().st_mode) == 0o666 & ~umask
    # reading the umask left it as it was
    assert os.umask(old) == old


@pytest.mark.parametrize("damage", ["truncated", "not netCDF", "empty"])
def test_damaged_input_names_the_file_and_the_remedy(tmp_path, damage):
    path = write_dataset(_small_dataset(), tmp_path / "a.nc")
    data = path.read_bytes()
    path.write_bytes({"truncated": data[: len(data) // 2], "not netCDF": b"hello " * 100,
                      "empty": b""}[damage])
    with pytest.raises(DamagedInputError) as info:
        read_dataset(path)
    message = str(info.value)
    assert str(path) in message and "truncated or damaged" in message
    assert "Delete it and rerun" in message


def test_missing_input_is_not_called_damaged(tmp_path):
    with pytest.raises(FileNotFoundError, match="does not exist"):
        read_dataset(tmp_path / "nowhere.nc")


def _run(ratio):
    return _small_dataset().assign(a=lambda ds: ds.a * ratio).assign_attrs(up_ratio=ratio)


def test_runs_round_trip_one_group_each(tmp_path):
    ratios = (0.01, 1.0, 1e4)
    path = write_runs({r: _run(r) for r in ratios}, tmp_path / "runs.nc", {"seed": 3})
    back = read_runs(path)
    assert sorted(back) == list(ratios)
    for r in ratios:
        np.testing.assert_array_equal(back[r].a, _run(r).a)
        assert json.loads(back[r].attrs["parameters"]) == {"seed": 3}
    assert list(read_runs(path, [1.0])) == [1.0]
    # what a user does in xarray
    with xr.open_datatree(path) as tree:
        assert sorted(tree.children) == sorted(run_group(r) for r in ratios)
    with pytest.raises(DamagedInputError, match="group up_3 of input"):
        read_runs(path, [3.0])


def test_damaged_runs_name_the_file(tmp_path):
    path = write_runs({1.0: _run(1.0)}, tmp_path / "runs.nc")
    path.write_bytes(path.read_bytes()[:100])
    with pytest.raises(DamagedInputError, match="Delete it and rerun"):
        read_runs(path)

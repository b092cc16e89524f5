"""The jobs' command line: inputs and outputs by name, each job runnable on its own."""

import json

import pytest
import xarray as xr

from jamshock.analysis.synthetic import model_hugoniot, model_shocks, pure_law
from jamshock.workflow.jobs import main, named_paths


def test_named_paths():
    assert named_paths(["a=x", "y", "b=z"]) == {"a": ["x", "y"], "b": "z"}
    assert named_paths([]) == {}
    with pytest.raises(SystemExit, match="no name"):
        named_paths(["x.nc"])


def test_scaling_job_alone_on_model_data(tmp_path):
    shocks, hugoniot = tmp_path / "shocks.nc", tmp_path / "hugoniot.nc"
    data = model_shocks(pure_law)
    data.to_netcdf(shocks)  # model data: no CF attributes to write
    model_hugoniot(data).to_netcdf(hugoniot)
    params = dict(alpha=2.5, weak_max=0.1, strong_min=10.0, strain_max=0.05, coverage_replicas=0)
    main(["scaling", "--params", json.dumps(params), "--input", f"shocks={shocks}", f"hugoniot={hugoniot}",
          "--output", f"scaling={tmp_path / 'scaling.nc'}"])
    ds = xr.open_dataset(tmp_path / "scaling.nc")
    assert ds.exponent_v_s0.attrs["verdict"] == "agrees"
    assert float(ds.momentum_ratio_median.max()) == pytest.approx(1.0)

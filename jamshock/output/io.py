"""The one netCDF reader and writer of jamshock.

Every dataset is written with CF attributes (`units`, `long_name` on every variable), the
reduced units spelled out, and provenance (parameters, package version, git commit, library
versions).  Writes are atomic: a temporary file in the target's folder, then `os.replace`, so a
crash never leaves a valid-looking half file under the final name; the file gets the mode the
user's umask gives any new file (`mkstemp` alone would leave it readable by its owner only).
Reads of a file that is truncated or not netCDF raise `DamagedInputError`, naming the file and
what to do.
"""

import glob
import json
import os
import subprocess
import tempfile
from importlib import metadata
from pathlib import Path

import xarray as xr

from .. import __version__
from ..units import REDUCED_UNITS

LIBRARIES = ("numpy", "numba", "scipy", "xarray", "netCDF4")


def git_commit(path=None):
    """Commit hash of the source tree holding this package (or `path`), 'unknown' outside git."""
    where = Path(path or Path(__file__).resolve().parent)
    try:
        out = subprocess.run(["git", "rev-parse", "HEAD"], cwd=where, capture_output=True,
                             text=True, timeout=10, check=True)
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"],
                               cwd=where, capture_output=True, text=True, timeout=10).stdout
        return out.stdout.strip() + ("-dirty" if dirty.strip() else "")
    except (OSError, subprocess.SubprocessError):
        return "unknown"


def provenance(parameters=None):
    """Attributes that say where a dataset came from."""
    attrs = {
        "Conventions": "CF-1.10",
        "source": f"jamshock {__version__}",
        "jamshock_version": __version__,
        "git_commit": git_commit(),
        "reduced_units": REDUCED_UNITS,
        "references": "L. R. Gomez, A. M. Turner, M. van Hecke, V. Vitelli, PRL 108, 058001 (2012)",
    }
    for lib in LIBRARIES:
        try:
            attrs[f"version_{lib}"] = metadata.version(lib)
        except metadata.PackageNotFoundError:
            attrs[f"version_{lib}"] = "not installed"
    if parameters is not None:
        attrs["parameters"] = json.dumps(parameters, sort_keys=True, default=str)
    return attrs


def check_cf(ds):
    """Raise ValueError if a variable or coordinate lacks `units` or `long_name`."""
    missing = [name for name, var in {**ds.data_vars, **ds.coords}.items()
               if not {"units", "long_name"} <= set(var.attrs)]
    if missing:
        raise ValueError(f"variables without units/long_name: {missing}")


class DamagedInputError(OSError):
    """An input file exists but cannot be read as netCDF (truncated, damaged or not netCDF)."""


def new_file_mode():
    """The permission bits that the process's umask gives a newly created file (0o666 & ~umask)."""
    # os.umask can only be read by setting it; set it straight back.
    mask = os.umask(0o022)
    os.umask(mask)
    return 0o666 & ~mask


def temporary_files(path):
    """The temporary files of writes to `path` (`write_atomically`) in its folder."""
    path = Path(path)
    return sorted(path.parent.glob(f".{glob.escape(path.name)}.*.tmp"))


def write_atomically(path, write):
    """Call write(temporary path) in the folder of `path`, give the file the umask's mode and
    rename it to `path`; on any error the temporary file goes.  Returns path.

    A write killed by SIGKILL cannot remove its temporary file: the next write to the same
    path does.  (Snakemake never runs two jobs for one output at once.)"""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    for leftover in temporary_files(path):
        leftover.unlink(missing_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    os.close(fd)
    try:
        write(tmp)
        os.chmod(tmp, new_file_mode())
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path


def write_dataset(ds, path, parameters=None):
    """Write `ds` to netCDF at `path` atomically, with provenance added to its attributes."""
    ds = _with_provenance(ds, parameters)
    return write_atomically(path, lambda tmp: ds.to_netcdf(tmp, engine="netcdf4"))


def run_group(up_ratio):
    """The netCDF group of the run at u_P ratio `up_ratio` in a file of runs: 'up_0.01', 'up_100'."""
    return f"up_{up_ratio:.4g}"


def write_runs(runs, path, parameters=None):
    """Write the runs {up_ratio: Dataset} of one packing to one netCDF file at `path`
    atomically, one group per run (`run_group`), each with its provenance.  xarray opens one
    run with `xr.open_dataset(path, group="up_1")`, all of them with `xr.open_datatree(path)`."""
    tree = xr.DataTree.from_dict({f"/{run_group(ratio)}": _with_provenance(ds, parameters)
                                  for ratio, ds in runs.items()})
    # one write for every group: appending them one by one took 2.4 times as long
    return write_atomically(path, lambda tmp: tree.to_netcdf(tmp, engine="netcdf4"))


def _with_provenance(ds, parameters):
    check_cf(ds)
    ds = ds.copy()
    ds.attrs.update(provenance(parameters))
    ds.attrs = {k: (json.dumps(v) if isinstance(v, dict) else v) for k, v in ds.attrs.items()}
    return ds


def read_dataset(path, group=None):
    """Open a jamshock netCDF file (or one `group` of it) fully into memory; the file is
    closed on return.

    A missing file raises FileNotFoundError; one that exists but cannot be read, or lacks the
    group, raises DamagedInputError with the path, the library's message and the remedy.
    """
    path = _existing(path)
    try:
        with xr.open_dataset(path, group=group, engine="netcdf4") as ds:
            return ds.load()
    except (OSError, ValueError, RuntimeError, KeyError) as error:
        raise _damaged(path, error, f"group {group} of " if group else "") from error


def read_runs(path, up_ratios=None):
    """The runs {up_ratio: Dataset} of a file that `write_runs` wrote: all of them, or those
    at `up_ratios`, fully into memory.  One DataTree open reads every group: opening each group
    on its own took 4-5 times as long (xarray reacquires the file for every variable), 45 s of
    the 40 fronts files in `collect`."""
    path = _existing(path)
    failures = (OSError, ValueError, RuntimeError, KeyError, AttributeError)
    try:
        tree = xr.open_datatree(path, engine="netcdf4")
    except failures as error:
        raise _damaged(path, error, "the runs of ") from error
    with tree:
        names = list(tree.children) if up_ratios is None else [run_group(r) for r in up_ratios]
        for name in names:
            if name not in tree.children:
                raise _damaged(path, KeyError(name), f"group {name} of ")
        try:
            runs = [tree[name].to_dataset(inherit=False).load() for name in names]
            return {float(ds.attrs["up_ratio"]): ds for ds in runs}
        except failures as error:
            raise _damaged(path, error, "the runs of ") from error


def _existing(path):
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"input {path} does not exist")
    return path


def _damaged(path, error, what=""):
    return DamagedInputError(
        f"{what}input {path} ({path.stat().st_size} bytes) cannot be read as netCDF: it looks "
        f"truncated or damaged ({type(error).__name__}: {error}). Delete it and rerun the "
        "workflow: Snakemake remakes a missing input from the rule that writes it."
    )

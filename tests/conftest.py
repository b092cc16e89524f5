import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from jamshock.systems.packing import make_packing


@pytest.fixture(scope="session")
def small_packing():
    """A 300-grain packing at delta0 = 1e-2, aspect 3 (shared by several tests)."""
    return make_packing(300, delta0=1e-2, aspect=3.0, seed=7, tolerance=1e-6)


@pytest.fixture(scope="session")
def small_sphere_packing():
    """A 600-sphere packing at delta0 = 1e-2, aspect 4 (the 3D counterpart of small_packing)."""
    return make_packing(600, delta0=1e-2, aspect=4.0, seed=7, tolerance=1e-6, dimension=3)


def random_overlapping(n, width, length, seed, radius_scale=1.0, depth=None):
    """Random disk configuration with many overlaps, for force checks; spheres (positions
    (n, 3), z in [0, depth)) when depth is given."""
    rng = np.random.default_rng(seed)
    radii = radius_scale * rng.uniform(0.4, 0.6, n)
    columns = [rng.uniform(0.2, length - 0.2, n), rng.uniform(0, width, n)]
    if depth is not None:
        columns.append(rng.uniform(0, depth, n))
    return np.column_stack(columns), radii


def pytest_sessionstart(session):
    """With several xdist workers, compile the engine's kernels once before they start (2D and
    3D side by side, tests/warm_kernels.py), into the cache they and the workflow tests' jobs
    share (.ci/run): started cold together, each worker and job would compile the same kernels
    at the same time, minutes each."""
    workers = getattr(session.config.option, "numprocesses", None)
    if hasattr(session.config, "workerinput") or not workers:
        return
    script = Path(__file__).with_name("warm_kernels.py")
    started = [subprocess.Popen([sys.executable, str(script), str(d)]) for d in (2, 3)]
    for process in started:
        if process.wait() != 0:
            raise RuntimeError(f"{script} failed (exit {process.returncode}): the kernels do not compile")


def pytest_collection_modifyitems(items):
    """Under pytest-xdist, the tests that use the session's smoke run, or the SLURM cluster,
    run on one worker, "smoke": the cluster is one per machine, and the smoke run is made once
    (tests/workflow/conftest.py) and changed by some of them.  Those marked smoke_copy only
    copy the finished run: they form a group of their own, which can go to another worker, so
    that the smoke group is not the whole suite's critical path."""
    for item in items:
        if item.get_closest_marker("smoke_copy"):
            item.add_marker(pytest.mark.xdist_group("smoke_copy"))
        elif "smoke_run" in getattr(item, "fixturenames", ()) or item.get_closest_marker("slurm"):
            item.add_marker(pytest.mark.xdist_group("smoke"))

import fcntl
import os
import shlex
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[2]


def copy_workflow(target):
    """A runnable copy of the workflow (Snakefile, rules, config, workflow profile, report
    templates) in target; the jobs import the installed jamshock package."""
    for name in ("Snakefile", "rules", "config", "profiles", "report"):
        source = ROOT / name
        if source.is_dir():
            shutil.copytree(source, target / name, ignore=shutil.ignore_patterns("__pycache__"))
        elif source.exists():
            shutil.copy(source, target / name)
    return target


def one_packing_workflow(target, n):
    """A copy of the workflow in target whose config, config/kill.yaml, is the smoke config
    with one packing of n grains at delta0 = 3e-4: a job long enough to be killed half-way.
    Returns (workdir, the packing's path below it, its log)."""
    workdir = copy_workflow(target)
    config = yaml.safe_load((workdir / "config" / "smoke.yaml").read_text())
    config["packing"].update(n=n, delta0=[0.0003], seeds=[1])
    config["hugoniot"]["heating"]["seeds"] = [1]
    config["figures"]["delta0"] = 0.0003
    (workdir / "config" / "kill.yaml").write_text(yaml.safe_dump(config))
    return workdir, Path("results/packings/delta0_0.0003/seed_1.nc"), workdir / "logs/packing/delta0_0.0003/seed_1.log"


def wait_for(condition, timeout, what):
    """Poll condition() until it holds; fail after timeout seconds."""
    deadline = time.monotonic() + timeout
    while not condition():
        if time.monotonic() > deadline:
            raise TimeoutError(f"timed out after {timeout} s waiting for {what}")
        time.sleep(0.2)


def snakemake(workdir, *args, check=True, env=None):
    """Run snakemake in workdir (environment variables `env` added); returns the
    CompletedProcess (stdout and stderr joined)."""
    cmd = [sys.executable, "-m", "snakemake", "--cores", "2", *args]
    result = subprocess.run(cmd, cwd=workdir, capture_output=True, text=True, timeout=900,
                            env=None if env is None else {**os.environ, **env})
    if check and result.returncode != 0:
        raise AssertionError(f"snakemake {' '.join(args)} failed:\n{result.stdout}\n{result.stderr}")
    return result


def readme_line(paragraph):
    """The README's command line for `paragraph`: the first indented line after the paragraph
    that starts with those words (as .ci/run reads the test command)."""
    lines = (ROOT / "README.md").read_text().splitlines()
    start = next(k for k, line in enumerate(lines) if line.startswith(paragraph))
    return next(line.strip() for line in lines[start:] if line.startswith("    "))


def readme_command(paragraph):
    """readme_line(paragraph) split at '&&' into its commands, each a list of words."""
    return [shlex.split(part) for part in readme_line(paragraph).split("&&")]


def readme_workflow_words(paragraph):
    """The snakemake commands of the README's `paragraph`, each without 'snakemake' and its
    '--cores all' (the tests' `snakemake` sets the cores)."""
    words = [command for command in readme_command(paragraph) if command[0] == "snakemake"]
    assert words, f"no snakemake command after '{paragraph}' in README.md"
    return [[w for w in command[1:] if w not in ("--cores", "all")] for command in words]


RUN_PARAGRAPH = "Run the default reproduction"


@pytest.fixture(scope="session")
def smoke_run(tmp_path_factory, worker_id):
    """The README's run command on the smoke config, once end to end in a temporary directory
    (the package is installed by the test command already).  Under pytest-xdist it is made
    once for all workers, in the folder they share, by the first to ask (the others wait on a
    lock): tests that only read or copy it can then run on another worker than those of the
    "smoke" group (tests/conftest.py), without a second run."""
    if worker_id == "master":
        return _smoke_project(copy_workflow(tmp_path_factory.mktemp("smoke")))
    shared = tmp_path_factory.getbasetemp().parent
    with open(shared / "smoke.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        workdir, done = shared / "smoke", shared / "smoke.done"
        if not done.exists():
            shutil.rmtree(workdir, ignore_errors=True)  # a run of a worker that failed
            workdir.mkdir()
            _smoke_project(copy_workflow(workdir))
            done.touch()
    return workdir


def _smoke_project(workdir):
    for words in readme_workflow_words(RUN_PARAGRAPH):
        snakemake(workdir, *words, "--configfile", "config/smoke.yaml")
    return workdir

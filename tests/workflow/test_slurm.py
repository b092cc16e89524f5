"""The workflow on a real one-node SLURM cluster (slurmctld + slurmd + munged on localhost).

The fixture installs Debian's slurm-wlm and munge when they are missing (root and apt-get
needed), writes a minimal slurm.conf, starts the daemons and tears everything down afterwards.
SLURM's job steps read /etc/slurm/slurm.conf (the executor's srun drops SLURM_CONF), so the test
writes its configuration there and refuses to replace one it did not write.

Marked `slurm`: part of CI; skip locally with `pytest -m "not slurm"`.
"""

import os
import shutil
import socket
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from .conftest import copy_workflow, one_packing_workflow, wait_for

pytestmark = pytest.mark.slurm

SLURM_CONF = Path("/etc/slurm/slurm.conf")
MARK = "# written by jamshock tests/workflow/test_slurm.py"
DAEMONS = ("slurmctld", "slurmd", "munged", "sbatch", "squeue", "scancel", "sinfo")


def _install():
    if all(shutil.which(d) for d in DAEMONS):
        return
    if os.geteuid() != 0 or not shutil.which("apt-get"):
        pytest.fail("slurm-wlm and munge are missing and cannot be installed (needs root and "
                    "apt-get); install them or deselect with -m 'not slurm'")
    env = dict(os.environ, DEBIAN_FRONTEND="noninteractive")
    install = ["apt-get", "install", "-y", "-qq", "slurm-wlm", "munge"]
    if subprocess.run(install, env=env, capture_output=True).returncode != 0:
        subprocess.run(["apt-get", "update", "-qq"], env=env, check=True, capture_output=True)
        subprocess.run(install, env=env, check=True, capture_output=True)


def _free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _memory_mb():
    for line in Path("/proc/meminfo").read_text().splitlines():
        if line.startswith("MemTotal:"):
            return int(int(line.split()[1]) / 1024 * 0.8)
    raise RuntimeError("no MemTotal in /proc/meminfo")


def _slurm_conf(root, node):
    # MinJobAge keeps finished jobs visible to squeue: there is no accounting database here,
    # so the executor polls squeue instead of sacct.
    return f"""{MARK}
ClusterName=jamshock-test
SlurmctldHost={node}(127.0.0.1)
SlurmctldPort={_free_port()}
SlurmdPort={_free_port()}
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket={root}/socket/munge.socket
StateSaveLocation={root}/state
SlurmdSpoolDir={root}/spool
SlurmctldPidFile={root}/slurmctld.pid
SlurmdPidFile={root}/slurmd.pid
SlurmctldLogFile={root}/log/slurmctld.log
SlurmdLogFile={root}/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
MinJobAge=3600
ReturnToService=2
MpiDefault=none
NodeName={node} NodeAddr=127.0.0.1 CPUs={os.cpu_count()} RealMemory={_memory_mb()} State=UNKNOWN
PartitionName=test Nodes={node} Default=YES MaxTime=INFINITE State=UP
"""


@pytest.fixture(scope="module")
def slurm_cluster(tmp_path_factory):
    """A running one-node cluster; yields its working directory."""
    _install()
    if SLURM_CONF.exists() and MARK not in SLURM_CONF.read_text():
        pytest.skip(f"{SLURM_CONF} belongs to a real SLURM installation; not replacing it")
    root = tmp_path_factory.mktemp("slurm")
    for sub in ("munge", "socket", "state", "spool", "log"):
        (root / sub).mkdir()
    (root / "munge").chmod(0o700)
    (root / "socket").chmod(0o755)
    key = root / "munge" / "munge.key"
    subprocess.run(["mungekey", "--create", f"--keyfile={key}"], check=True)
    munge = ["munged", "--force", f"--socket={root}/socket/munge.socket", f"--key-file={key}",
             f"--log-file={root}/log/munged.log", f"--pid-file={root}/munge/munged.pid",
             f"--seed-file={root}/munge/munged.seed"]
    subprocess.run(munge, check=True)
    node = socket.gethostname().split(".")[0]
    SLURM_CONF.parent.mkdir(parents=True, exist_ok=True)
    SLURM_CONF.write_text(_slurm_conf(root, node))
    daemons = [subprocess.Popen([d, "-D"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
               for d in ("slurmctld", "slurmd")]
    try:
        wait_for(lambda: "idle" in subprocess.run(["sinfo", "-h", "-o", "%T"], capture_output=True,
                                               text=True).stdout, 60, "the node to come up idle")
        yield root
    finally:
        subprocess.run(["scancel", "--full", "--partition=test"], capture_output=True)
        for d in daemons:
            d.terminate()
        for d in daemons:
            try:
                d.wait(timeout=30)
            except subprocess.TimeoutExpired:
                d.kill()
        subprocess.run(["munged", "--stop", f"--socket={root}/socket/munge.socket"], capture_output=True)
        SLURM_CONF.unlink(missing_ok=True)


def slurm_snakemake(workdir, *args, background=False):
    """snakemake through the SLURM executor with the project's workflow profile."""
    cmd = [sys.executable, "-m", "snakemake", "--workflow-profile", "config/profiles/slurm",
           "--slurm-status-command", "squeue", "--slurm-init-seconds-before-status-checks", "2",
           "--slurm-no-account", *args]
    if background:
        return subprocess.Popen(cmd, cwd=workdir, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                text=True)
    return subprocess.run(cmd, cwd=workdir, capture_output=True, text=True, timeout=1500)


def _jobs():
    """{job id: (state, comment)} of every job the cluster knows."""
    out = subprocess.run(["squeue", "--states=all", "--noheader", "--format=%i|%T|%k"],
                         capture_output=True, text=True, check=True).stdout
    return {i: (state, comment) for i, state, comment in
            (line.split("|", 2) for line in out.splitlines())}


#: the smoke workflow's shock chain up to the collected runs: every kind of job the cluster path
#: has (multi-threaded FIRE and MD jobs with their own sizes, one-thread analysis jobs that
#: gather many files); the paths, scaling, studies, figures and report are more jobs of the
#: same kinds
SLURM_TARGET = "results/shocks.nc"
SLURM_RULES = ("packing", "shock", "fronts", "collect")


def test_smoke_on_slurm_gives_the_local_numbers(slurm_cluster, smoke_run, tmp_path):
    workdir = copy_workflow(tmp_path)
    start = time.monotonic()
    result = slurm_snakemake(workdir, SLURM_TARGET, "--configfile", "config/smoke.yaml")
    elapsed = time.monotonic() - start
    assert result.returncode == 0, f"{result.stdout}\n{result.stderr}"
    print(f"smoke workflow up to {SLURM_TARGET} through SLURM: {elapsed:.0f} s")
    # every job went through the scheduler, each rule with its own resources
    comments = [comment for state, comment in _jobs().values() if state == "COMPLETED"]
    for rule in SLURM_RULES:
        assert any(c.startswith(f"rule_{rule}") for c in comments), f"no SLURM job ran rule {rule}"
    for name in ("shocks.nc",):
        with xr.open_dataset(workdir / "results" / name) as cluster, \
                xr.open_dataset(smoke_run / "results" / name) as local:
            assert set(cluster.data_vars) == set(local.data_vars)
            for var in local.data_vars:
                np.testing.assert_array_equal(cluster[var].values, local[var].values,
                                              err_msg=f"{name}:{var} differs from the local run")


def test_cancelled_job_leaves_no_output_and_a_rerun_finishes(slurm_cluster, tmp_path):
    # one packing large enough (~20 s) to be caught half-way
    workdir, target, log = one_packing_workflow(tmp_path, 3000)
    args = (str(target), "--retries", "0", "--configfile", "config/kill.yaml")

    run = slurm_snakemake(workdir, *args, background=True)

    def running_packing():
        return [i for i, (state, comment) in _jobs().items()
                if state == "RUNNING" and comment.startswith("rule_packing")]

    def half_way():
        return running_packing() and log.exists() and log.read_text().count("packing: phi=") >= 2

    wait_for(half_way, 300, "the packing job to run and log progress")
    subprocess.run(["scancel", *running_packing()], check=True)
    output, _ = run.communicate(timeout=600)
    assert run.returncode != 0, output
    assert not (workdir / target).exists(), "a cancelled job left its output"
    leftovers = [p.name for p in (workdir / target.parent).glob("*") if p.name != target.name]
    assert leftovers == [], f"temporary files left behind: {leftovers}"
    assert "stopped by SIGTERM" in log.read_text()

    rerun = slurm_snakemake(workdir, *args)
    assert rerun.returncode == 0, f"{rerun.stdout}\n{rerun.stderr}"
    with xr.open_dataset(workdir / target) as packing:
        assert packing.sizes["grain"] > 2900
        assert abs(float(packing.mean_overlap) / 3e-4 - 1) < 0.01

import json

import numba
import pytest

from jamshock.bench import main


def test_md_benchmark_times_thread_counts_in_turns(capsys):
    if numba.config.NUMBA_NUM_THREADS < 2:
        pytest.skip("needs two Numba threads")
    main(["md", "--n", "300", "--threads", "1,2", "--steps", "20", "--repeats", "2"])
    result = json.loads(capsys.readouterr().out)
    assert result["threads"] == [1, 2]
    assert len(result["ns_per_particle_step"]) == 2
    assert all(ns > 0 for ns in result["ns_per_particle_step"])
    assert [len(r) for r in result["repeats_s"]] == [2, 2]
    assert result["speedup"][0] == 1.0 and result["speedup"][1] > 0


def test_md_benchmark_single_thread_count(capsys):
    threads = numba.get_num_threads()
    main(["md", "--n", "300", "--threads", "1", "--steps", "20", "--repeats", "1"])
    result = json.loads(capsys.readouterr().out)
    assert result["threads"] == 1 and result["ns_per_particle_step"] > 0
    assert "speedup" not in result
    assert numba.get_num_threads() == threads  # left as it found it


def test_md_benchmark_on_spheres(capsys):
    main(["md", "--n", "400", "--dimension", "3", "--threads", "1", "--steps", "20", "--repeats", "1"])
    result = json.loads(capsys.readouterr().out)
    assert result["dimension"] == 3 and result["n"] == 400 and result["ns_per_particle_step"] > 0
    # a sphere has about 6 contacts' worth of Verlet neighbours j > i, a disk about 3
    assert 4.0 < result["pairs_per_grain"] < 9.0

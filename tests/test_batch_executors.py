"""The executors: every item once, and a worker that dies is replaced without losing the other items."""

from __future__ import annotations

import os

import pytest

from vehiclemag.apps.batch.executors import LocalExecutor, WorkerLost, make_executor
from vehiclemag.errors import InputError


def _square_or_die(x):
    if x == 3:
        os._exit(7)  # a worker killed mid-item (as by the OOM killer)
    return x * x


def test_process_pool_survives_a_dying_worker():
    with LocalExecutor(2, max_in_flight=4) as ex:
        got = dict(ex.map_unordered(_square_or_die, range(8)))
        assert sorted(got) == list(range(8))
        assert isinstance(got[3], WorkerLost)
        assert {i: v for i, v in got.items() if i != 3} == {i: i * i for i in range(8) if i != 3}
        assert dict(ex.map_unordered(_square_or_die, [5, 6])) == {0: 25, 1: 36}  # the pool goes on


def test_make_executor_flags():
    with pytest.raises(InputError, match="at most one"):
        make_executor(workers=2, dask_local=2)
    with pytest.raises(InputError, match="expected >= 1"):
        make_executor(workers=0)
    assert make_executor().n_workers == (os.cpu_count() or 1)


def test_two_workers_solving_one_vehicle_leave_one_valid_cache_entry(tmp_path, monkeypatch):
    from pathlib import Path

    from vehiclemag import cache
    from vehiclemag.apps.batch.driver import _prepare
    from vehiclemag.field.response import _solution_key
    from vehiclemag.field.discretize import Discretization
    from vehiclemag.vehicle.description import load_vehicle

    monkeypatch.setenv("VEHICLEMAG_CACHE", str(tmp_path))  # inherited by the spawned workers
    toml = Path(__file__).parent / "data" / "batch" / "tiny_vehicle.toml"
    v = load_vehicle(toml)
    item = (str(toml), v.content_hash, ("dashboard", "console"), True)
    with LocalExecutor(2) as ex:
        got = dict(ex.map_unordered(_prepare, [item] * 4))  # both workers solve and write at once
    assert all(status == "ok" for status, _ in got.values())
    assert cache.load("solution", _solution_key(v, Discretization())) is not None
    assert not list(tmp_path.glob("*.tmp"))
    assert len(list(tmp_path.glob("solution-*.npz"))) == 1 and len(list(tmp_path.glob("response-*.npz"))) == 2


def _square(x):
    return x * x


def test_dask_local_cluster_executor():
    pytest.importorskip("dask.distributed")
    from vehiclemag.apps.batch.executors import DaskExecutor

    with make_executor(dask_local=1) as ex:
        assert isinstance(ex, DaskExecutor) and ex.describe() == {"executor": "dask-local", "workers": 1}
        assert dict(ex.map_unordered(_square, [1, 2, 3])) == {0: 1, 1: 4, 2: 9}

"""Batch runs: identical rows under the process pool and Dask, SIGKILL + --resume, failures kept, report."""

from __future__ import annotations

import json
import math
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from vehiclemag.apps.batch import runs, spec, store
from vehiclemag.apps.batch.driver import run_batch
from vehiclemag.apps.batch.executors import LocalExecutor
from vehiclemag.apps.batch.report import summarize
from vehiclemag.apps.cli import main
from vehiclemag.errors import InputError

DATA = Path(__file__).parent / "data" / "batch"
ROOT = Path(__file__).parent.parent


def _rows(out) -> list[dict]:
    """Result rows without the columns that differ between identical runs, sorted by run id."""
    t = store.read_results(out)
    drop = set(runs.NONDETERMINISTIC_COLUMNS)
    rows = [{k: v for k, v in r.items() if k not in drop} for r in t.to_pylist()]
    return sorted(rows, key=lambda r: r["run_id"])


def _same(a: list[dict], b: list[dict]) -> bool:
    def norm(v):
        return "nan" if isinstance(v, float) and math.isnan(v) else v
    return [{k: norm(v) for k, v in r.items()} for r in a] == [{k: norm(v) for k, v in r.items()} for r in b]


@pytest.fixture(scope="module")
def tiny_spec():
    return spec.load(DATA / "tiny_batch.toml")


@pytest.fixture(scope="module")
def pool_out(tiny_spec, tmp_path_factory):
    """The tiny batch, uninterrupted, on a local process pool of 2 workers."""
    out = tmp_path_factory.mktemp("pool") / "out"
    with LocalExecutor(2) as ex:
        summary = run_batch(tiny_spec, out, ex, progress=False)
    assert (summary.done, summary.failed, summary.total) == (6, 0, 6)
    return out


def test_pool_results_are_one_row_per_run_with_metrics(pool_out, tiny_spec):
    t = store.read_results(pool_out)
    assert t.num_rows == 6
    assert sorted(t.column("run_id").to_pylist()) == sorted(c.run_id for c in runs.expand(tiny_spec))
    cols = t.column_names
    for m in ("paper", "ellipse", "magnitude", "gnss_aided", "online"):
        assert f"{m}.heading_rmse_deg" in cols and f"{m}.status" in cols
    rmse = t.column("magnitude.heading_rmse_deg").to_pylist()
    assert all(0 < x < 20 for x in rmse), rmse  # the calibration loops give the fits something to do
    assert not list((pool_out / "results").glob(".tmp-*"))
    assert json.loads((pool_out / "batch.json").read_text())["runs"] == 6


def test_dask_cluster_gives_identical_rows(pool_out, tmp_path, capsys):
    """Through the CLI with --scheduler, on a 2-worker cluster started here (what a cluster looks like)."""
    distributed = pytest.importorskip("dask.distributed")

    out = tmp_path / "dask"
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster:
        assert main(["batch", "run", str(DATA / "tiny_batch.toml"), "--out", str(out),
                     "--scheduler", cluster.scheduler_address, "--no-progress", "--json"]) == 0
    summary = json.loads(capsys.readouterr().out)
    assert (summary["done"], summary["failed"], summary["workers"]) == (6, 0, 2)
    assert summary["executor"].startswith("dask tcp://")
    assert _same(_rows(out), _rows(pool_out))


def test_sigkill_then_resume_gives_every_run_once(pool_out, tmp_path):
    out = tmp_path / "killed"
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(ROOT / "src"), os.environ.get("PYTHONPATH", "")]))
    cmd = [sys.executable, "-m", "vehiclemag.apps.cli", "batch", "run", str(DATA / "tiny_batch.toml"), "--out", str(out),
           "--workers", "1", "--flush-s", "0", "--no-progress"]
    proc = subprocess.Popen(cmd, env=env, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            start_new_session=True)
    try:
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and proc.poll() is None:
            if len(list((out / "results").glob("part-*.parquet"))) >= 2:
                break
            time.sleep(0.05)
        assert proc.poll() is None, "the batch finished before it could be killed"
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait(timeout=30)
    finally:
        try:  # the orphaned pool worker, if any
            os.killpg(proc.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
    partial = store.read_results(out).num_rows
    assert 2 <= partial < 6
    assert main(["batch", "run", str(DATA / "tiny_batch.toml"), "--out", str(out), "--workers", "1",
                 "--no-progress"]) == 2  # a folder with results needs --resume
    assert main(["batch", "run", str(DATA / "tiny_batch.toml"), "--out", str(out), "--workers", "2", "--resume",
                 "--no-progress", "--json"]) == 0
    raw = store._read(out / "results").column("run_id").to_pylist()
    assert len(raw) == len(set(raw)) == 6  # every run exactly once, on disk too
    assert _same(_rows(out), _rows(pool_out))


def test_broken_route_is_recorded_and_the_rest_complete(tmp_path, capsys):
    out = tmp_path / "broken"
    assert main(["batch", "run", str(DATA / "broken_route_batch.toml"), "--out", str(out), "--workers", "2",
                 "--no-progress", "--json"]) == 0
    summary = json.loads(capsys.readouterr().out)
    assert (summary["done"], summary["failed"]) == (2, 2)
    t = store.read_results(out)
    assert set(t.column("route").to_pylist()) == {"calibration_town"}
    f = store.read_failures(out).to_pylist()
    assert {r["route"] for r in f} == {"broken"} and len(f) == 2
    assert all(r["error_type"] == "InputError" and "Traceback" in r["traceback"] for r in f)
    assert all("SUMO could not load" in r["error"] for r in f)

    assert main(["batch", "report", str(out), "--json"]) == 0
    rep = json.loads(capsys.readouterr().out)
    assert rep["runs"] == 2 and rep["failed"] == 2
    assert {x["error_type"] for x in rep["failures"]} == {"InputError"}


def test_report_quantiles_per_factor_level_and_method(pool_out, capsys, tmp_path):
    fig = tmp_path / "r.png"
    assert main(["batch", "report", str(pool_out), "--json", "--figure", str(fig)]) == 0
    rep = json.loads(capsys.readouterr().out)
    assert rep["runs"] == 6 and rep["failed"] == 0 and rep["metric"] == "heading_rmse_deg"
    assert set(rep["factors"]["mount"]) == {"dashboard", "console"}
    s = rep["factors"]["mount"]["console"]["magnitude"]
    assert s["n"] == 3 and s["scored"] == 3
    assert s["q05"] <= s["q25"] <= s["q50"] <= s["q75"] <= s["q95"]
    vals = sorted(r["magnitude.heading_rmse_deg"] for r in _rows(pool_out) if r["mount"] == "console")
    assert s["q50"] == pytest.approx(vals[1])
    assert fig.stat().st_size > 1000 and fig.read_bytes()[:4] == b"\x89PNG"
    assert main(["batch", "report", str(pool_out), "--no-figure"]) == 0
    assert "heading_rmse_deg by mount" in capsys.readouterr().out
    with pytest.raises(InputError, match="not a batch output folder"):
        summarize(tmp_path)

"""mount_placement, route_coverage, disturbances and the demo on the small test vehicle
(tests/data/small-vehicle, ~2 s solve, once per session cache): tables and figures exist and agree."""

from __future__ import annotations

import csv
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from vehiclemag.apps.experiments.runner import run_experiment

ROOT = Path(__file__).resolve().parents[1]
SMALL = ROOT / "tests" / "data" / "small-vehicle" / "small.toml"


def _rows(path):
    with open(path, newline="") as fh:
        return list(csv.DictReader(fh))


def _f(v):
    return float(v) if v not in ("", None) else np.nan


def _run(tmp_path, text):
    cfg = tmp_path / "cfg.toml"
    cfg.write_text(text)
    return run_experiment(cfg, tmp_path / "out", quiet=True), tmp_path / "out"


def _png(path):
    return path.is_file() and path.read_bytes()[:4] == b"\x89PNG"


def test_mount_placement_small(tmp_path):
    res, out = _run(tmp_path, f'''
[experiment]
name = "mount_placement"
seed = 1
[parameters]
vehicles = ["{SMALL}"]
grid_shape = [3, 3, 2]
duration_s = 200.0
rate_hz = 5.0
train_fraction = 0.5
methods = ["ellipse"]
''')
    grid = _rows(out / "tables" / "grid.csv")
    ranked = _rows(out / "tables" / "mounts_ranked.csv")
    assert len(grid) == 18 and len(ranked) == 7
    assert [int(r["rank"]) for r in ranked] == list(range(1, 8))
    rm = [_f(r["heading_rmse_deg"]) for r in ranked]
    finite = [v for v in rm if np.isfinite(v)]
    assert len(finite) >= 4 and finite == sorted(finite)  # ranked by heading RMSE
    assert all(float(r["w_condition"]) >= 1.0 and float(r["b_uT"]) > 0 for r in grid)
    # the field decays away from the magnetized block ahead of the cabin (x = +0.3 m)
    front = [float(r["b_uT"]) for r in grid if r["i"] == "2"]
    rear = [float(r["b_uT"]) for r in grid if r["i"] == "0"]
    assert min(front) > max(rear)
    assert any(np.isfinite(_f(r["heading_rmse_deg"])) for r in grid if r["on_map"] == "true")
    for name in ("small_xy", "small_xz", "small_mounts"):
        assert _png(out / "figures" / f"{name}.png")
    assert res.headline["small"]["best_mount"] == ranked[0]["mount"]


def test_route_coverage_small(tmp_path):
    _, out = _run(tmp_path, f'''
[experiment]
name = "route_coverage"
seed = 1
[parameters]
scenarios = ["calibration_town"]
calibration_s = [30.0, 100.0]
test_s = 40.0
vehicle = "{SMALL}"
rate_hz = 5.0
methods = ["ellipse", "paper"]
''')
    fits = _rows(out / "tables" / "fits.csv")
    best = _rows(out / "tables" / "best.csv")
    assert len(fits) == 4 and len(best) == 2
    cov = [float(r["coverage"]) for r in best]
    assert cov[0] < cov[1] and cov[1] > 0.9  # the loops fill the heading bins
    # 30 s of slow start is too little: refused; 100 s (the loops) is enough
    short = [r for r in fits if float(r["calibration_s"]) == 30.0]
    assert all(r["status"] == "refused" for r in short)
    assert np.isfinite(_f(best[1]["heading_rmse_deg"]))
    # the best row is the minimum of the fits
    long = [_f(r["heading_rmse_deg"]) for r in fits if float(r["calibration_s"]) == 100.0]
    assert _f(best[1]["heading_rmse_deg"]) == pytest.approx(np.nanmin(long))
    for name in ("rmse_vs_length", "coverage_vs_length", "methods_calibration_town"):
        assert _png(out / "figures" / f"{name}.png")


def test_disturbances_small(tmp_path):
    _, out = _run(tmp_path, f'''
[experiment]
name = "disturbances"
seed = 1
[parameters]
vehicles = ["{SMALL}"]
duration_s = 200.0
rate_hz = 5.0
train_fraction = 0.5
methods = ["ellipse", "online"]
traffic_levels = [0.0, 5.0]
traction_levels = [1.0]
load_levels = [0.0, 3.0]
''')
    summary = _rows(out / "tables" / "summary.csv")
    assert {(r["factor"], r["level"]) for r in summary} == {("traffic", "0.0"), ("traffic", "5.0"),
                                                          ("loads_12v", "0.0"), ("loads_12v", "3.0")} or len(summary) == 4
    by = {(r["factor"], float(r["level"])): r for r in summary}
    # level 0 of every factor is the same undisturbed drive
    assert _f(by["traffic", 0.0]["best_batch_rmse_deg"]) == pytest.approx(_f(by["loads_12v", 0.0]["best_batch_rmse_deg"]))
    assert float(by["loads_12v", 0.0]["disturbance_rms_uT"]) == 0.0
    # switched loads at 3x nominal disturb the heading more than none
    assert float(by["loads_12v", 3.0]["disturbance_rms_uT"]) > 1.0
    assert _f(by["loads_12v", 3.0]["best_batch_rmse_deg"]) > _f(by["loads_12v", 0.0]["best_batch_rmse_deg"])
    for r in summary:
        assert _f(r["recovered_deg"]) == pytest.approx(_f(r["best_batch_rmse_deg"]) - _f(r["online_rmse_deg"]))
    assert "traction skipped" in (out / "summary.md").read_text()  # the small vehicle has no hv_dc circuit
    assert _png(out / "figures" / "small_loads_12v.png")


def test_demo_cli_small_vehicle(tmp_path):
    """The main job end to end through the console script (small vehicle, short drive)."""
    import os

    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(ROOT / "src"), str(ROOT)]))
    out = tmp_path / "demo"
    p = subprocess.run([sys.executable, "-m", "vehiclemag.apps.cli", "demo", "--vehicle", str(SMALL), "--duration",
                        "300", "--rate", "20", "--train-fraction", "0.4", "--out", str(out), "--json"], capture_output=True, text=True, env=env, timeout=300)
    assert p.returncode == 0, p.stderr
    doc = json.loads(p.stdout)
    assert doc["reference"] == "truth" and set(doc["methods"]) >= {"paper", "ellipse", "gnss_aided", "online"}
    assert (out / "log.parquet").is_file()
    rows = _rows(out / "evaluation.csv")
    assert [r["method"] for r in rows] == list(doc["methods"])
    ej = json.loads((out / "evaluation.json").read_text())
    for r in rows:
        v = ej["methods"][r["method"]]["heading_rmse_deg"]
        assert (v is None and r["heading_rmse_deg"] == "") or float(r["heading_rmse_deg"]) == pytest.approx(v)
    for name in ("heading_error", "field_clouds", "route_error"):
        assert _png(out / "figures" / f"{name}.png")
    assert ej["config"]["vehicle"] == "small"

"""The drive chain: same chain and seed -> the same log; the CLI, the batch runner, the demo and the
experiments give the log (and scores) of the chain built from their inputs; inputs checked up front.

Vehicles: tests/data/small-vehicle (12 V circuits, ~2 s solve) and tests/data/batch/tiny_vehicle
(well under a second), once per session cache.
"""

from __future__ import annotations

import csv
import json
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from vehiclemag.apps.cli import main
from vehiclemag.chain import DriveChain, response_at_mount
from vehiclemag.errors import InputError
from vehiclemag.evaluation import evaluate_log
from vehiclemag.sensing.sensor_log import load_parquet

DATA = Path(__file__).parent / "data"
SMALL = DATA / "small-vehicle" / "small.toml"
TINY = DATA / "batch" / "tiny_vehicle.toml"


def _via_parquet(log, path):
    """``log`` written and read back (a log without circuits keeps its empty circuit map's shape
    only through Parquet, so two logs are compared after the same trip)."""
    return load_parquet(log.save_parquet(path))


def test_same_chain_same_seed_same_log_and_another_seed_another():
    chain = DriveChain(vehicle=TINY, mount="console", scenario="grid_town", sensor="MMC5603", duration_s=40.0,
                       rate_hz=10.0, seed=4)
    a, b = chain.run(), chain.run()
    assert a.log == b.log
    assert np.array_equal(a.log.mag["b_T"], b.log.mag["b_T"])
    other = replace(chain, seed=5).run().log
    assert not np.array_equal(other.mag["b_T"], a.log.mag["b_T"])
    # a stage computed before and handed in gives the same log as the chain computing it
    assert chain.run(trajectory=a.trajectory, response=a.response).log == a.log
    assert a.response.vehicle_name == "tiny" and a.log.metadata["config"]["seed"] == 4


def test_cli_drive_writes_the_chains_log(tmp_path, capsys):
    out = tmp_path / "log.parquet"
    argv = ["drive", "--vehicle", str(SMALL), "--mount", "dashboard", "--scenario", "grid_town", "--sensor",
            "BMM150", "--currents", "toggling", "--traffic-vehicle", str(TINY), "--duration", "40", "--rate", "10",
            "--seed", "8", "--out", str(out), "--json"]
    assert main(argv) == 0
    summary = json.loads(capsys.readouterr().out)
    result = DriveChain(vehicle=SMALL, mount="dashboard", scenario="grid_town", sensor="BMM150", currents="toggling",
                        traffic_vehicle=TINY, duration_s=40.0, rate_hz=10.0, seed=8).run()
    assert load_parquet(out) == result.log
    assert result.log.metadata["config"]["traffic"]["vehicle"] == "tiny"
    assert np.ptp(np.asarray(result.log.truth["currents_A"]), axis=0).max() > 0  # toggling loads
    expected = dict(result.summary(), out=str(out))
    assert summary == json.loads(json.dumps(expected))


def test_cli_drive_free_space_without_traffic_is_the_chains(tmp_path, capsys):
    out = tmp_path / "free.parquet"
    assert main(["drive", "--vehicle", "none", "--scenario", "rural_road", "--no-traffic", "--duration", "30",
                 "--rate", "20", "--seed", "2", "--out", str(out), "--json"]) == 0
    capsys.readouterr()
    log = DriveChain(vehicle=None, scenario="rural_road", traffic=False, duration_s=30.0, rate_hz=20.0, seed=2).run().log
    assert load_parquet(out) == _via_parquet(log, tmp_path / "chain.parquet")
    assert log.metadata["config"]["traffic"] is None and log.metadata["config"]["vehicle"] is None


def test_batch_run_is_the_chain_with_its_evaluation():
    from vehiclemag.apps.batch import runs, spec

    cfg = next(c for c in runs.expand(spec.load(DATA / "batch" / "tiny_batch.toml"))
               if c.run.mount == "console" and c.run.seed == 2)
    row = runs.compute_row(cfg)
    r = cfg.run
    chain = DriveChain(vehicle=TINY, mount=r.mount, scenario=r.route.scenario, sensor=r.sensor,
                       duration_s=r.duration_s, rate_hz=r.rate_hz, seed=r.seed, traffic=r.traffic)
    result = chain.run(evaluate={"methods": list(cfg.methods), "train_fraction": cfg.train_fraction})
    assert runs.simulate_run(cfg).log == result.log
    assert row["samples"] == len(result.log)
    for m in cfg.methods:
        expected = result.evaluation.methods[m].as_dict()
        assert row[f"{m}.status"] == expected["status"]
        for k in cfg.metrics:
            v = expected[k]
            assert (np.isnan(row[f"{m}.{k}"]) if v is None else row[f"{m}.{k}"] == v), (m, k)


def test_demo_log_is_the_chains(tmp_path):
    from vehiclemag.apps.demo import run_demo

    res = run_demo(tmp_path / "demo", vehicle=str(TINY), mount="console", duration_s=120.0, rate_hz=10.0, seed=3,
                   train_fraction=0.5, quiet=True)
    chain = DriveChain(vehicle=TINY, mount="console", duration_s=120.0, rate_hz=10.0, seed=3)
    log = chain.run().log
    assert load_parquet(res.files["log"]) == _via_parquet(log, tmp_path / "chain.parquet")
    ev = evaluate_log(log, methods="all", train_fraction=0.5)
    assert res.evaluation.as_dict() == ev.as_dict()


def test_route_coverage_scores_the_chains_drive(tmp_path):
    from vehiclemag.apps.experiments.route_coverage import _slice_log
    from vehiclemag.apps.experiments.runner import run_experiment

    cfg = tmp_path / "rc.toml"
    cfg.write_text(f'[experiment]\nname = "route_coverage"\nseed = 6\n[parameters]\n'
                   f'scenarios = ["calibration_town"]\ncalibration_s = [90.0]\ntest_s = 30.0\n'
                   f'vehicle = "{TINY}"\nrate_hz = 10.0\nmethods = ["ellipse", "magnitude"]\n')
    run_experiment(cfg, tmp_path / "out", quiet=True)
    with open(tmp_path / "out" / "tables" / "fits.csv", newline="") as fh:
        rows = {r["method"]: r for r in csv.DictReader(fh)}
    log = DriveChain(vehicle=TINY, duration_s=120.0, rate_hz=10.0, seed=6).run().log
    t0 = float(log.mag.t_s[0])
    ev = evaluate_log(_slice_log(log, t0, t0 + 120.0), methods=["ellipse", "magnitude"], train_fraction=0.75)
    for m in ("ellipse", "magnitude"):
        d = ev.methods[m].as_dict()
        assert d["status"] != "refused" and rows[m]["status"] == d["status"]
        assert float(rows[m]["heading_rmse_deg"]) == pytest.approx(d["heading_rmse_deg"], rel=1e-12)


def test_free_space_response_is_the_identity():
    r = response_at_mount(None, "dashboard")
    assert np.array_equal(r.soft_iron[0], np.eye(3)) and not r.hard_iron_T.any() and r.circuit_names == ()


@pytest.mark.parametrize("kw, match", [
    ({"vehicle": TINY, "mount": "steering_column"}, "has no mount 'steering_column'"),
    ({"sensor": "nope"}, "unknown sensor 'nope'"),
    ({"scenario": "nowhere"}, "scenario 'nowhere'"),
    ({"currents": "flickering"}, "unknown current model 'flickering'"),
    ({"traffic": "yes"}, "DriveChain.traffic"),
    ({"duration_s": 0.0}, r"DriveChain.duration_s: expected a finite number > 0, got 0.0"),
    ({"rate_hz": float("nan")}, "DriveChain.rate_hz"),
    ({"seed": 1.5}, "DriveChain.seed: expected an integer"),
    ({"traffic_vehicle": "spaceship"}, "unknown vehicle 'spaceship'"),
])
def test_bad_inputs_are_refused_before_driving(kw, match):
    args = dict(vehicle=None, duration_s=10.0, seed=1)
    args.update(kw)
    with pytest.raises(InputError, match=match):
        DriveChain(**args)

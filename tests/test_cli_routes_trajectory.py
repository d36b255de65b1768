"""`vehiclemag routes` and `vehiclemag trajectory` (parsers registered as cli.py does)."""

import argparse
import json

import pytest

from vehiclemag.apps import cli
from vehiclemag.apps.commands import routes, trajectory
from vehiclemag.drive.trajectory import load_parquet


def _main(argv):
    parser = argparse.ArgumentParser(prog="vehiclemag")
    sub = parser.add_subparsers(dest="command", required=True)
    routes.register(sub)
    trajectory.register(sub)
    args = parser.parse_args(argv)
    return args.func(args)


def test_registered_in_cli():
    assert "vehiclemag.apps.commands.routes" in cli.COMMAND_MODULES
    assert "vehiclemag.apps.commands.trajectory" in cli.COMMAND_MODULES


def test_routes_json_lists_scenarios(capsys):
    assert _main(["routes", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    names = {s["name"]: s for s in out["scenarios"]}
    assert names["braunschweig"]["georeference"] == "projection"
    assert names["calibration_town"]["georeference"] == "anchor"
    assert names["calibration_town"]["anchor_lat_deg"] == pytest.approx(47.608)


def test_trajectory_writes_parquet_and_summary(tmp_path, capsys):
    out = tmp_path / "d.parquet"
    assert _main(["trajectory", "--scenario", "spider_town", "--duration", "60", "--rate", "50", "--seed", "3",
                  "--out", str(out), "--json"]) == 0
    summary = json.loads(capsys.readouterr().out)
    for key in ("duration_s", "distance_m", "heading_coverage", "max_yaw_rate_dps", "max_lateral_accel_mps2",
                "teleports"):
        assert key in summary
    assert summary["duration_s"] == pytest.approx(60.0, abs=0.05)
    traj = load_parquet(out)
    assert len(traj) == summary["samples"] == 3001
    assert traj.metadata["seed"] == 3 and traj.metadata["scenario"] == "spider_town"


def test_trajectory_on_user_net_with_random_ego(tmp_path, capsys):
    from vehiclemag.drive import scenarios

    net = scenarios.get("grid_town").net_file
    out = tmp_path / "u.parquet"
    assert _main(["trajectory", "--net", str(net), "--anchor", "2.35", "48.85", "--duration", "30", "--rate", "50",
                  "--seed", "1", "--out", str(out)]) == 0
    text = capsys.readouterr().out
    assert "heading coverage" in text and "teleports 0" in text
    assert load_parquet(out).lat_deg.mean() == pytest.approx(48.85, abs=0.02)


def test_trajectory_needs_anchor_for_unprojected_net(tmp_path):
    from vehiclemag.drive import scenarios
    from vehiclemag.errors import InputError

    net = scenarios.get("grid_town").net_file
    with pytest.raises(InputError, match="no projection"):
        _main(["trajectory", "--net", str(net), "--duration", "5", "--seed", "1", "--out", str(tmp_path / "x.parquet")])

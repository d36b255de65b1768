"""CLI: vehiclemag mounts / sensors / drive (free space on a tiny net: fast, no vehicle solve)."""

from __future__ import annotations

import json

import numpy as np

from vehiclemag.apps.cli import main
from vehiclemag.sensing.sensor_log import load_parquet


def _json(capsys, argv):
    assert main(argv) == 0
    return json.loads(capsys.readouterr().out)


def test_mounts_and_sensors(capsys):
    out = _json(capsys, ["mounts", "--vehicle", "hatchback", "--json"])
    names = {m["name"] for m in out["mounts"]}
    assert {"dashboard", "windshield", "vent_left", "cup_holder", "console", "steering_column"} <= names
    R = np.array(next(m for m in out["mounts"] if m["name"] == "dashboard")["R_body_from_phone"])
    assert np.allclose(R @ [0, 0, 1], [0, 0, 1]) and np.allclose(R @ [0, 1, 0], [1, 0, 0])
    s = _json(capsys, ["sensors", "--json"])
    assert s["default"] == "AK09916"
    assert {"AK09916", "MMC5603", "BMM150", "LIS3MDL", "ADIS16488A"} <= {x["name"] for x in s["suites"]}


def test_drive_free_space(tmp_path, capsys, straight_net):
    out = tmp_path / "log.parquet"
    s = _json(capsys, ["drive", "--net", str(straight_net), "--anchor", "11.0", "48.0", "--vehicle", "none",
                       "--duration", "30", "--rate", "50", "--seed", "3", "--out", str(out),
                       "--csv", str(tmp_path / "log.csv"), "--json"])
    assert s["mag_samples"] > 1000 and s["vehicle"] is None and s["mag_saturated_samples"] == 0
    log = load_parquet(out)
    assert len(log) == s["mag_samples"] and log.metadata["config"]["seed"] == 3
    assert (tmp_path / "log.json").is_file()
    # bad inputs: one clear error line, exit 2
    assert main(["drive", "--net", str(straight_net), "--vehicle", "none", "--duration", "5", "--seed", "1",
                 "--sensor", "nope", "--out", str(out)]) == 2
    assert "unknown sensor" in capsys.readouterr().err
    assert main(["drive", "--vehicle", "hatchback", "--mount", "glovebox", "--duration", "5", "--seed", "1",
                 "--out", str(out)]) == 2
    assert "mount" in capsys.readouterr().err

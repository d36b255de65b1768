"""CLI: `vehiclemag evaluate/calibrate LOG --topic KEY=VALUE` on robotics logs; the autopilot's calibration
printed beside vehiclemag's fits."""

from __future__ import annotations

import json

import numpy as np
import pytest

from tests._robotics_logs import frd_drive, real_like, write_bag, write_dataflash
from vehiclemag.apps.cli import main


@pytest.fixture(scope="module")
def ref():
    return real_like(frd_drive(n=4000))


def test_evaluate_dataflash_beside_ardupilot(ref, tmp_path, capsys):
    p = write_dataflash(ref, tmp_path / "rover.bin", offsets_mG=(250, -120, 400))
    assert main(["evaluate", str(p), "--methods", "ellipse,magnitude", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    ap = out["autopilot_calibration"]
    assert ap["autopilot"] == "ArduPilot" and ap["hard_iron_uT"] == pytest.approx([-25.0, 12.0, -40.0])
    assert set(ap["methods"]) == {"ellipse", "magnitude"}
    m = ap["methods"]["magnitude"]
    assert m["hard_iron_difference_uT"] == pytest.approx(
        np.linalg.norm(np.asarray(m["hard_iron_uT"]) - ap["hard_iron_uT"]))
    assert main(["evaluate", str(p), "--methods", "magnitude"]) == 0
    text = capsys.readouterr().out
    assert "ArduPilot calibration (ArduPilot COMPASS_OFS/DIA/ODI/SCALE (PARM), body FRD)" in text
    assert "magnitude" in text.splitlines()[-1]


def test_topic_option_reaches_the_importer(ref, tmp_path, capsys):
    p = write_bag(ref, tmp_path / "a.bag", topics=("/imu/mag", "/imu/data", "/fix", "/vel"))
    assert main(["calibrate", str(p), "--method", "ellipse", "--topic", "mag=/imu/mag", "--stream",
                 "stamps=receive", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["status"] in ("ok", "flagged")
    assert main(["calibrate", str(p), "--method", "magnitude", "--topic", "mag=/fix"]) == 2
    err = capsys.readouterr().err
    assert "'/fix' is sensor_msgs/msg/NavSatFix, expected sensor_msgs/msg/MagneticField" in err
    assert "Traceback" not in err
    assert main(["evaluate", str(p), "--topic", "mag"]) == 2
    assert "expected KEY=VALUE" in capsys.readouterr().err

"""Round trip: a simulated drive written as a ROS 1 bag, ROS 2 MCAP and SQLite bags, a PX4 ULog and an
ArduPilot DataFlash log, imported and evaluated, scores as the same drive saved as a vehiclemag Parquet log."""

from __future__ import annotations

import numpy as np
import pytest

from tests._robotics_logs import R_BODY_FROM_FRD, frd_drive, real_like, ulog_topics, write_bag, write_dataflash, \
    write_ulog
from vehiclemag.evaluation.evaluate import evaluate_log
from vehiclemag.io import load_log
from vehiclemag.sensing.sensor_log import load_parquet


@pytest.fixture(scope="module")
def drive():
    return frd_drive()


def _scores(log):
    d = evaluate_log(log).as_dict()
    return d["samples"], {n: m for n, m in d["methods"].items()}


def _write(kind, ref, tmp_path):
    if kind in ("ros1", "mcap", "db3"):
        p = write_bag(ref, tmp_path / ("drive.bag" if kind == "ros1" else f"drive_{kind}"), kind)
        return p if kind == "ros1" else next(p.glob(f"*.{kind}"))
    if kind == "ulog":
        return write_ulog(tmp_path / "drive.ulg", ulog_topics(ref), {})
    return write_dataflash(ref, tmp_path / "drive.bin", offsets_mG=(250, -120, 400))


@pytest.mark.parametrize("kind", ["ros1", "mcap", "db3", "ulog", "dataflash"])
def test_same_scores_as_parquet(kind, drive, tmp_path):
    # the bags' sensor frame ("imu_link") has no known mount; the autopilots' FRD axes have
    consts = {} if kind in ("ros1", "mcap", "db3") else {"R_body_from_phone": R_BODY_FROM_FRD}
    ref = real_like(drive, constants=consts)
    parquet = load_parquet(ref.save_parquet(tmp_path / "drive.parquet"))
    imported = load_log(_write(kind, ref, tmp_path))
    assert imported.metadata["format"] == {"ros1": "rosbag", "mcap": "rosbag", "db3": "rosbag"}.get(kind, kind)
    assert imported.metadata["t0_utc"].startswith("2025-06-15T")  # GPS time to the millisecond in DataFlash
    n_ref, want = _scores(parquet)
    n_got, got = _scores(imported)
    assert n_got == n_ref > 50  # GNSS fixes (1 Hz) of the test part
    assert list(got) == list(want)
    usable = 0
    for name, w in want.items():
        g = got[name]
        assert g["status"] == w["status"], name
        for key, v in w.items():
            if isinstance(v, float):
                assert g[key] == pytest.approx(v, rel=1e-5, abs=1e-6), (name, key)
            else:
                assert g[key] == v, (name, key)
        usable += w["heading_rmse_deg"] is not None
    # the bags' 100 s drive holds 29 fixes for the mount estimate (30 needed): the methods that need
    # it refuse alike on both logs; the GNSS-aided ones score
    assert usable >= 2

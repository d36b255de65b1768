"""PX4 ULog importer on files written by the minimal ULog writer of tests/_robotics_logs.py."""

from __future__ import annotations

import numpy as np
import pytest

from tests._robotics_logs import R_BODY_FROM_FRD, frd_drive, real_like, ulog_topics, write_ulog
from vehiclemag.errors import InputError
from vehiclemag.io import detect_format, load_log

CAL = {"CAL_MAG0_ID": 1, "CAL_MAG0_ROT": -1, "CAL_MAG0_XOFF": 0.12, "CAL_MAG0_YOFF": -0.05, "CAL_MAG0_ZOFF": 0.31,
       "CAL_MAG0_XSCALE": 1.02, "CAL_MAG0_YSCALE": 0.97, "CAL_MAG0_ZSCALE": 1.0, "CAL_MAG0_XODIAG": 0.01,
       "CAL_MAG0_YODIAG": 0.0, "CAL_MAG0_ZODIAG": -0.02, "SENS_BOARD_ROT": 0}


@pytest.fixture(scope="module")
def ref():
    return real_like(frd_drive(n=400))


def _close(a, b, name):
    np.testing.assert_allclose(np.asarray(a, float), np.asarray(b, float), rtol=2e-7, atol=1e-12, err_msg=name)


def test_round_trip_and_px4_calibration(ref, tmp_path):
    p = write_ulog(tmp_path / "a.ulg", ulog_topics(ref), CAL)
    assert detect_format(p) == "ulog"
    log = load_log(p)
    for name in ("mag", "acc", "gyro", "gnss"):
        for key in getattr(ref, name).columns:
            _close(getattr(log, name)[key], getattr(ref, name)[key], f"{name}.{key}")
    np.testing.assert_array_equal(log.constants["R_body_from_phone"], R_BODY_FROM_FRD)
    m = log.metadata
    assert m["mag_source"].startswith("raw (sensor_mag") and m["mag_frame"] == "body FRD (SENS_BOARD_ROT = 0)"
    assert m["t0_utc"] == "2025-06-15T08:00:00+00:00"
    cal = m["autopilot_calibration"]["calibrations"]["0"]
    assert m["autopilot_calibration"]["instance_of_this_magnetometer"] == 0
    np.testing.assert_allclose(cal["hard_iron_uT"], [12.0, -5.0, 31.0], rtol=1e-6)
    np.testing.assert_allclose(cal["soft_iron_inv"], [[1.02, 0.01, 0.0], [0.01, 0.97, -0.02], [0.0, -0.02, 1.0]],
                               rtol=1e-6)


def test_rotated_raw_magnetometer_refused_calibrated_read(ref, tmp_path):
    topics = ulog_topics(ref)
    cal = dict(CAL, CAL_MAG0_ROT=2)  # yaw 90 degrees: an external compass mounted sideways
    fields = [("uint64_t", "timestamp"), ("uint64_t", "timestamp_sample"), ("uint32_t", "device_id"),
              ("float[3]", "magnetometer_ga"), ("uint8_t", "calibration_count")]
    rows = [(r[0], r[1], 1, (r[3], r[4], r[5]), 1) for r in topics["sensor_mag"][1]]
    topics["vehicle_magnetometer"] = (fields, rows)
    p = write_ulog(tmp_path / "rot.ulg", topics, cal)
    with pytest.raises(InputError, match=r"rotated from the body frame \(CAL_MAG0_ROT = 2\).*--topic "
                                         r"mag=vehicle_magnetometer"):
        load_log(p)
    log = load_log(p, options={"mag": "vehicle_magnetometer"})
    assert log.metadata["mag_source"].startswith("calibrated (vehicle_magnetometer")
    _close(log.mag["b_T"], ref.mag["b_T"], "calibrated stream")
    with pytest.raises(InputError, match=r"SENS_BOARD_ROT = 4"):
        load_log(write_ulog(tmp_path / "board.ulg", ulog_topics(ref), dict(CAL, SENS_BOARD_ROT=4)))


def test_instances_vehicle_imu_and_old_gps_fields(ref, tmp_path):
    topics = ulog_topics(ref)
    topics["sensor_mag#1"] = topics["sensor_mag"]
    dt_us = 25_000
    imu_rows = [(r[0], r[0], 1, tuple(np.asarray(r[1]) * dt_us * 1e-6), tuple(np.asarray(r[4]) * dt_us * 1e-6),
                 dt_us, dt_us) for r in topics.pop("sensor_combined")[1]]
    topics["vehicle_imu"] = ([("uint64_t", "timestamp"), ("uint64_t", "timestamp_sample"),
                              ("uint32_t", "accel_device_id"), ("float[3]", "delta_angle"),
                              ("float[3]", "delta_velocity"), ("uint32_t", "delta_angle_dt"),
                              ("uint32_t", "delta_velocity_dt")], imu_rows)
    gf, grows = topics.pop("vehicle_gps_position")
    old = [("uint64_t", "timestamp"), ("int32_t", "lat"), ("int32_t", "lon"), ("int32_t", "alt"), ("float", "eph"),
           ("float", "s_variance_m_s"), ("float", "c_variance_rad"), ("uint8_t", "fix_type"), ("float", "vel_m_s"),
           ("float", "cog_rad")]
    topics["vehicle_gps_position"] = (old, [(r[0], int(round(r[2] * 1e7)), int(round(r[3] * 1e7)),
                                             int(round(r[4] * 1e3)), r[5], r[7], r[8], r[9], r[10], r[14])
                                            for r in grows])
    p = write_ulog(tmp_path / "multi.ulg", topics, {})
    with pytest.raises(InputError, match=r"topic 'sensor_mag' has instances \[0, 1\]; choose one with "
                                         r"--topic mag_instance=N"):
        load_log(p)
    log = load_log(p, options={"mag_instance": "1"})
    _close(log.mag["b_T"], ref.mag["b_T"], "instance 1")
    np.testing.assert_allclose(log.acc["f_mps2"], ref.acc["f_mps2"], rtol=1e-6)
    np.testing.assert_allclose(log.gyro["w_radps"], ref.gyro["w_radps"], rtol=1e-6, atol=1e-9)
    _close(log.gnss["lat_deg"], ref.gnss["lat_deg"], "lat")
    np.testing.assert_allclose(log.gnss["alt_m"], ref.gnss["alt_m"], atol=1e-3)
    assert "t0_utc" not in log.metadata and "not wall-clock" in log.metadata["t0_utc_missing"]
    assert "rotation is not known" in log.metadata["mag_frame"]
    with pytest.raises(InputError, match=r"no instance 3 \(instances \[0, 1\]\)"):
        load_log(p, options={"mag_instance": "3"})


def test_errors(ref, tmp_path):
    topics = ulog_topics(ref)
    del topics["sensor_mag"]
    p = write_ulog(tmp_path / "nomag.ulg", topics, {})
    with pytest.raises(InputError, match=r"no 'sensor_mag' messages .*try --topic mag=vehicle_magnetometer"):
        load_log(p)
    with pytest.raises(InputError, match=r"--topic mag='mag', expected one of sensor_mag, vehicle_magnetometer"):
        load_log(p, options={"mag": "mag"})
    with pytest.raises(InputError, match=r"mag_instance='first', expected an integer"):
        load_log(p, options={"mag_instance": "first"})
    topics = ulog_topics(ref)
    rows = topics["sensor_mag"][1]
    rows[5] = rows[5][:3] + (float("nan"),) + rows[5][4:]
    with pytest.raises(InputError, match=r"topic 'sensor_mag': sample 5 \(in time order\) holds \[nan, "):
        load_log(write_ulog(tmp_path / "nan.ulg", topics, {}))
    (tmp_path / "x.ulg").write_bytes(b"ULag" + bytes(20))
    with pytest.raises(InputError, match="does not start with the ULog magic"):
        load_log(tmp_path / "x.ulg", format="ulog")

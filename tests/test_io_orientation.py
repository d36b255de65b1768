"""Mount orientation from GNSS speed changes and the accelerometer, on the real drive excerpt."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from tests._io_data import ANDROID_DIR, SENSORLOGGER_CSV
from vehiclemag.io import estimate_mount_orientation, load_log
from vehiclemag.sensing.sensor_log import SensorLog, Stream


@pytest.fixture(scope="module")
def drive():
    return load_log(SENSORLOGGER_CSV)


def _angle_deg(a, b):
    return float(np.degrees(np.arccos(np.clip(np.dot(a, b), -1, 1))))


# The IMU part of the drive is 411 s at 1 Hz. Each half gives an independent estimate; measured:
# yaw -89.8° vs -85.4° (4.4° apart), up axes 0.8° apart, correlation 0.67/0.68. Tolerances: 8° for
# the forward axis (the per-half yaw standard errors are ~3° and are optimistic), 2° for the up axis.
def test_two_halves_agree(drive):
    a = estimate_mount_orientation(drive, slice(0, 206))
    b = estimate_mount_orientation(drive, slice(206, 412))
    assert a.usable and b.usable, (a.reason, b.reason)
    assert _angle_deg(a.forward_phone, b.forward_phone) < 8.0
    assert _angle_deg(a.up_phone, b.up_phone) < 2.0
    for e in (a, b):
        assert e.correlation > 0.5 and e.n_samples > 150 and e.n_quiet > 40
        assert e.yaw_sigma_deg < 5.0 and e.tilt_sigma_deg < 1.0
        R = e.R_body_from_phone
        np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-12)
        assert np.linalg.det(R) == pytest.approx(1.0)
        np.testing.assert_allclose(Rotation.from_euler("ZYX", e.zyx_deg, degrees=True).as_matrix(), R,
                                   atol=1e-9)
        # the phone stands ~60° up from flat (screen towards the driver): up is mostly +y, +z
        assert e.up_phone[1] > 0.8 and e.up_phone[2] > 0.4


def test_whole_window(drive):
    e = estimate_mount_orientation(drive)
    assert e.usable, e.reason
    assert e.yaw_halves_deg < 8.0
    assert e.R_body_from_phone.shape == (3, 3)


def test_refuses_without_gnss():
    log = load_log(ANDROID_DIR)
    e = estimate_mount_orientation(log)
    assert e.status == "refused" and "no GNSS speed" in e.reason
    assert np.isnan(e.R_body_from_phone).all()


def test_refuses_past_the_imu_data(drive):
    e = estimate_mount_orientation(drive, (412, None))
    assert e.status == "refused" and "samples" in e.reason


def test_refuses_at_constant_speed():
    t = np.arange(300.0)
    rng = np.random.default_rng(0)
    f = np.tile([0.0, 8.5, 4.9], (300, 1)) + 0.05 * rng.standard_normal((300, 3))
    log = SensorLog(mag=Stream("mag", {"t_s": t, "b_T": np.tile([20e-6, 0, -40e-6], (300, 1))}),
                    acc=Stream("acc", {"t_s": t, "f_mps2": f}),
                    gnss=Stream("gnss", {"t_s": t, "fix": np.ones(300, bool),
                                         "speed_mps": 15.0 + 0.01 * rng.standard_normal(300)}))
    e = estimate_mount_orientation(log)
    assert e.status == "refused" and "too little acceleration" in e.reason
    assert e.up_phone[1] > 0.8  # the tilt alone is still reported


def test_synthetic_mount_recovered():
    # a car accelerating and braking (sinusoidal speed), phone yawed 30° and pitched back 60°
    t = np.arange(0.0, 400.0, 1.0)
    v = 10 + 5 * np.sin(2 * np.pi * t / 40)
    a = np.gradient(v, t)
    R_true = Rotation.from_euler("ZYX", [30.0, -60.0, 5.0], degrees=True).as_matrix()  # body from phone
    f_body = np.stack([a, np.zeros_like(a), np.full_like(a, 9.81)], axis=1)
    rng = np.random.default_rng(1)
    f_phone = f_body @ R_true + 0.05 * rng.standard_normal(f_body.shape)
    log = SensorLog(mag=Stream("mag", {"t_s": t, "b_T": np.tile([20e-6, 0, -40e-6], (len(t), 1))}),
                    acc=Stream("acc", {"t_s": t, "f_mps2": f_phone}),
                    gnss=Stream("gnss", {"t_s": t, "fix": np.ones(len(t), bool), "speed_mps": v}))
    e = estimate_mount_orientation(log)
    assert e.usable, e.reason
    err = Rotation.from_matrix(e.R_body_from_phone @ R_true.T).magnitude()
    assert np.degrees(err) < 1.0

"""Gravity (down, phone frame) for each part of a log: what tilt-compensates the headings.

``tilt="imu"``: the accelerometer-and-gyroscope filter of :mod:`vehiclemag.estimation.tilt`
(the gyroscope carries the body roll and pitch, the accelerometer with the vehicle's own
acceleration taken out the long-term level) runs forward through the whole log, causal
across the train/test cut, and is smoothed within each part. ``tilt="accelerometer"``:
the same specific force with the vehicle acceleration removed (longitudinal ``dv/dt`` from
the GNSS speed, lateral ``v · ω_up``), the rest suppressed by a zero-phase low-pass
(``tau_s``) on each part separately, so nothing leaks across the cut. ``"truth"``: the true
attitude (simulated logs); ``"none"``: a level vehicle.
"""

from __future__ import annotations

import numpy as np

from vehiclemag.errors import InputError
from vehiclemag.estimation.calibration import CalibrationData
from vehiclemag.estimation.heading import gravity_dir_from_specific_force
from vehiclemag.estimation.tilt import gravity_from_imu, vehicle_acceleration

TILT_MODES = ("auto", "imu", "accelerometer", "truth", "none")


def _body_acceleration(data: CalibrationData, R_bp) -> np.ndarray | None:
    """Vehicle acceleration in the phone frame (N, 3) [m/s²] from GNSS speed and gyro yaw rate
    (:func:`vehiclemag.estimation.tilt.vehicle_acceleration`; zero where there is no GNSS
    speed), or None without GNSS speed."""
    a = vehicle_acceleration(data.t_s, data.speed_mps, data.gyro_radps, R_bp)
    return None if a is None else np.nan_to_num(a, nan=0.0)


def gravity_for(data: CalibrationData, R_bp, *, tilt: str, tau_s: float, truth_gravity=None):
    """Gravity direction (N, 3, down) in the phone frame for one part of the log, or None
    (``tilt`` "accelerometer", "truth" or "none"; the IMU filter runs over both parts at
    once, see :func:`gravity_parts`)."""
    if tilt == "none":
        return None
    if tilt == "truth":
        return truth_gravity
    if data.f_mps2 is None:
        return None
    a = _body_acceleration(data, R_bp) if R_bp is not None else None
    return gravity_dir_from_specific_force(data.t_s, data.f_mps2, tau_s=tau_s, a_sensor_mps2=a)


def resolve_tilt(tilt: str, data: CalibrationData) -> str:
    """``"auto"`` -> ``"imu"`` when the log has accelerometer and gyroscope, else ``"accelerometer"``
    (``tilt`` one of :data:`TILT_MODES`, checked by the caller)."""
    if tilt == "auto":
        return "imu" if data.f_mps2 is not None and data.gyro_radps is not None else "accelerometer"
    if tilt == "imu" and (data.f_mps2 is None or data.gyro_radps is None):
        raise InputError("evaluate: tilt='imu' needs accelerometer and gyroscope streams")
    return tilt


def gravity_parts(data: CalibrationData, train_mask, R_bp, *, tilt: str, tau_s: float, truth=None):
    """Gravity (down, phone frame) on the training and the test part, and a description.

    ``tilt="imu"``: :func:`vehiclemag.estimation.tilt.gravity_from_imu` over the whole log,
    causal across the cut and smoothed within each part (nothing from the test part
    reaches a training estimate). Otherwise :func:`gravity_for` on each part separately.
    ``truth``: the true gravity (train, test) for ``tilt="truth"``."""
    train_mask = np.asarray(train_mask, bool)
    if tilt == "imu":
        n_train = int(train_mask.sum())
        if not (train_mask[:n_train].all() and not train_mask[n_train:].any()):
            raise InputError("evaluate: the training part must be the first samples of the log")
        est = gravity_from_imu(data.t_s, data.f_mps2, data.gyro_radps, R_bp, speed_mps=data.speed_mps,
                               course_rad=data.course_rad, parts=[n_train])
        desc = est.description
        if data.speed_mps is None:
            desc += " (no GNSS speed: vehicle acceleration unknown, measurement noise inflated)"
        return est.gravity_dir[:n_train], est.gravity_dir[n_train:], desc
    train, test = data.slice(train_mask), data.slice(~train_mask)
    tg_train, tg_test = truth if truth is not None else (None, None)
    g_train = gravity_for(train, R_bp, tilt=tilt, tau_s=tau_s, truth_gravity=tg_train)
    g_test = gravity_for(test, R_bp, tilt=tilt, tau_s=tau_s, truth_gravity=tg_test)
    desc = {"accelerometer": f"accelerometer, GNSS/gyro vehicle acceleration removed, low-pass "
                             f"tau {tau_s:g} s", "truth": "true attitude", "none": "level"}[tilt]
    if tilt == "accelerometer" and data.speed_mps is None:
        desc = f"accelerometer, low-pass tau {tau_s:g} s (no GNSS speed to remove accelerations)"
    return g_train, g_test, desc

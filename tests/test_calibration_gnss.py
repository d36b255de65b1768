"""GNSS-course-aided affine calibration."""

import numpy as np
from _synthetic import R_BODY_FROM_PHONE_FLAT, make_drive, symmetric_soft_iron
from scipy.spatial.transform import Rotation

from vehiclemag.estimation.calibration import GnssAidedCalibrator, earth_field_level_T
from vehiclemag.frames import attitude
from vehiclemag.estimation.heading import heading_from_field
from vehiclemag.evaluation.metrics import heading_error_stats_deg


def test_level_reference_matches_frames():
    # b_level = (B_h cos(ψ - D), B_h sin(ψ - D), -B sin I), and agrees with frames.attitude
    psi = np.array([0.0, 0.5, 2.0, 4.0])
    b = earth_field_level_T(psi, 50e-6, np.deg2rad(60), np.deg2rad(4))
    bh = 25e-6
    np.testing.assert_allclose(b[:, 0], bh * np.cos(psi - np.deg2rad(4)), atol=1e-15)
    np.testing.assert_allclose(b[:, 1], bh * np.sin(psi - np.deg2rad(4)), atol=1e-15)
    np.testing.assert_allclose(b[:, 2], -50e-6 * np.sin(np.deg2rad(60)), atol=1e-15)
    world = attitude(psi).apply(b)
    np.testing.assert_allclose(world, np.tile(world[0], (4, 1)), atol=1e-15)


def test_recovers_map_including_mount_yaw_and_gates():
    rng = np.random.default_rng(40)
    n = 3600
    W = symmetric_soft_iron(rng, strength=0.2)
    c = np.array([10e-6, -5e-6, 20e-6])
    # phone yawed 25° on its mount: invisible to magnetometer-only fits, absorbed by A
    R_bp = Rotation.from_euler("z", 25, degrees=True).as_matrix() @ R_BODY_FROM_PHONE_FLAT
    speed = rng.uniform(0, 20, n)
    data, truth = make_drive(rng, W=W, hard_iron_T=c, sigma_T=0.3e-6, R_body_from_phone=R_bp,
                             speed_mps=speed)
    r = GnssAidedCalibrator(min_speed_mps=5.0).fit(data).result_
    assert r.status == "ok", r.reason
    assert r.params["n_used"] == int(np.sum(speed >= 5.0))
    assert r.output_frame == "body_level"
    a_true = W @ R_bp.T  # b_meas = W R_phone_from_body b_level + c
    # observable columns: LSQ with 1° course noise on 25 µT; error ~ B_h σ_ψ/sqrt(N/2) -> 1e-3
    np.testing.assert_allclose(r.params["forward_map"][:, :2], a_true[:, :2], atol=3e-3)
    psi = heading_from_field(r.apply(data.b_T), declination_rad=data.declination_rad)
    stats = heading_error_stats_deg(psi, truth.heading_rad)
    assert stats["rmse_deg"] < 0.8 and abs(stats["mean_deg"]) < 0.1  # no mount-yaw offset
    # the polar factor of A^-1 is the mount rotation when W is symmetric (level block)
    yaw = np.degrees(np.arctan2(r.params["R_body_from_sensor_est"][1, 0],
                                r.params["R_body_from_sensor_est"][0, 0]))
    yaw_true = np.degrees(np.arctan2(R_bp[1, 0], R_bp[0, 0]))
    assert abs(yaw - yaw_true) < 0.5


def test_refuses_when_gates_leave_too_few():
    rng = np.random.default_rng(41)
    data, _ = make_drive(rng, speed_mps=2.0, sigma_T=0.3e-6)
    r = GnssAidedCalibrator().fit(data).result_
    assert r.status == "refused" and "only 0 samples" in r.reason
    data, _ = make_drive(rng, course_sigma_rad=np.deg2rad(10), sigma_T=0.3e-6)
    assert GnssAidedCalibrator().fit(data).result_.status == "refused"

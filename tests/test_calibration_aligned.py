"""Two-stage calibration: magnetometer-only shape + GNSS-course heading alignment."""

import numpy as np
from _synthetic import R_BODY_FROM_PHONE_FLAT, make_drive, symmetric_soft_iron
from scipy.spatial.transform import Rotation

from vehiclemag.estimation.calibration import GnssAlignedCalibrator, MagnitudeCalibrator, align_heading_gnss
from vehiclemag.estimation.heading import heading_from_field
from vehiclemag.evaluation.metrics import heading_error_stats_deg


def _yaw_deg(R):
    return float(np.degrees(np.arctan2(R[1, 0], R[0, 0])))


def _drive(seed, beta_deg=2.0, mount_yaw_deg=-3.0, **kw):
    rng = np.random.default_rng(seed)
    W = Rotation.from_euler("z", beta_deg, degrees=True).as_matrix() @ symmetric_soft_iron(
        rng, strength=0.15, plane_only=True)
    R_bp = Rotation.from_euler("z", mount_yaw_deg, degrees=True).as_matrix() @ R_BODY_FROM_PHONE_FLAT
    data, truth = make_drive(rng, W=W, hard_iron_T=[12e-6, -7e-6, 30e-6], sigma_T=0.15e-6,
                             R_body_from_phone=R_bp, **kw)
    return data, truth, R_bp


def _headings(r, data):
    u = np.asarray(r.params["R_body_from_sensor_est"])
    return heading_from_field(r.apply(data.b_T), gravity_dir_sensor=data.gravity_dir @ u.T,
                              declination_rad=data.declination_rad)


def test_recovers_injected_constant_rotation():
    # 2° antisymmetric soft iron + a -3° mount yaw: a magnetometer-only fit with the nominal
    # mount is off by β - yaw = 5°; the alignment recovers the rotation within 0.15° (course noise 1° per
    # sample, n_eff = 360 independent values by the 1 s rule: reported sigma ~0.05°)
    beta = 2.0
    data, truth, R_bp = _drive(50, beta_deg=beta)
    mag = MagnitudeCalibrator(form="planar").fit(data).result_
    psi_mag = heading_from_field(mag.apply(data.b_T), R_body_from_sensor=R_BODY_FROM_PHONE_FLAT,
                                 gravity_dir_sensor=data.gravity_dir, declination_rad=data.declination_rad)
    assert abs(heading_error_stats_deg(psi_mag, truth.heading_rad)["mean_deg"] - 5.0) < 0.3
    r = GnssAlignedCalibrator().fit(data).result_
    assert r.status == "ok", r.reason
    assert r.output_frame == "body_level" and r.method == "gnss-aligned-magnitude"
    # corrected field = phone field turned by β (the symmetric fit's view), so the mount it
    # implies is the true one turned back by β
    assert abs(_yaw_deg(r.params["R_body_from_sensor_est"]) - (_yaw_deg(R_bp) - beta)) < 0.15
    assert 0.02 < np.degrees(r.params["rotation_sigma_rad"]) < 0.1
    stats = heading_error_stats_deg(_headings(r, data), truth.heading_rad)
    assert abs(stats["mean_deg"]) < 0.15 and stats["rmse_deg"] < 0.6


def test_ellipse_shape_and_tilted_drive():
    rng = np.random.default_rng(51)
    n = 3600
    data, truth, _ = _drive(51, beta_deg=-1.5, mount_yaw_deg=-4.0, n=n,
                            roll_rad=np.deg2rad(rng.normal(0, 1.0, n)))
    for shape in ("ellipse", "magnitude"):
        r = GnssAlignedCalibrator(shape=shape).fit(data).result_
        assert r.usable, r.reason
        stats = heading_error_stats_deg(_headings(r, data), truth.heading_rad)
        assert abs(stats["mean_deg"]) < 0.2 and stats["rmse_deg"] < 0.8, (shape, stats)


def test_gates_and_refusals():
    data, _, _ = _drive(52, speed_mps=2.0)
    r = GnssAlignedCalibrator().fit(data).result_
    assert r.status == "refused" and "independent GNSS course values" in r.reason
    from dataclasses import replace

    d2, _, _ = _drive(53)
    assert "no GNSS course" in GnssAlignedCalibrator().fit(replace(d2, course_rad=None, course_sigma_rad=None,
                                                                    speed_mps=None)).result_.reason


def test_align_heading_gnss_circular():
    rng = np.random.default_rng(54)
    course = rng.uniform(0, 2 * np.pi, 2000)
    az = course - 0.1 + np.radians(179.0) + rng.normal(0, 0.02, 2000)  # near the ±180° wrap
    a, s, c = align_heading_gnss(az, course, 0.1)
    assert abs(np.degrees(a) - 179.0) < 0.1 and abs(c - 0.02) < 0.002 and abs(s - 0.02 / np.sqrt(2000)) < 1e-4

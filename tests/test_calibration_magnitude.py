"""Field-strength and inclination constrained nonlinear fits (3D and planar forms)."""

import numpy as np
from _synthetic import make_drive, symmetric_soft_iron
from scipy.spatial.transform import Rotation

from vehiclemag.estimation.calibration import MagnitudeCalibrator
from vehiclemag.estimation.heading import heading_from_field
from vehiclemag.evaluation.metrics import hard_iron_error_uT, heading_error_stats_deg, soft_iron_error_uT


def test_3d_form_recovers_parameters():
    rng = np.random.default_rng(30)
    W = symmetric_soft_iron(rng, strength=0.2)
    c = np.array([10e-6, -5e-6, 20e-6])
    zyx = Rotation.random(3600, random_state=7).as_euler("ZYX")
    data, truth = make_drive(rng, heading_rad=np.pi / 2 - zyx[:, 0], pitch_rad=-zyx[:, 1],
                             roll_rad=zyx[:, 2], W=W, hard_iron_T=c, sigma_T=0.3e-6)
    r = MagnitudeCalibrator().fit(data).result_
    assert r.status == "ok" and r.params["form"] == "3d" and r.params["used_inclination"]
    assert hard_iron_error_uT(r.hard_iron_T, c) < 0.05  # ~5x the 3D centre CRLB
    assert soft_iron_error_uT(r.soft_iron_inv, truth.W_inv, 50e-6) < 0.1
    # the dip constraint holds on the corrected field: angle to gravity = 90° - I
    m = r.apply(data.b_T)
    ang = np.degrees(np.arccos(np.sum(m * data.gravity_dir, 1) / np.linalg.norm(m, axis=1)))
    assert abs(ang.mean() - (90 - 60)) < 0.05


def test_planar_form_exact_for_level_driving():
    # Yaw-only: the full 3D W (including its vertical column) is unobservable, but the
    # correction must return the true field for level driving (module docstring).
    rng = np.random.default_rng(31)
    W = symmetric_soft_iron(rng, strength=0.2)
    c = np.array([12e-6, -6e-6, 25e-6])
    data, truth = make_drive(rng, W=W, hard_iron_T=c, sigma_T=0.3e-6)
    r = MagnitudeCalibrator().fit(data).result_
    assert r.status == "ok" and r.params["form"] == "planar", r.reason
    corrected = r.apply(data.b_T)
    # residual vs truth: noise 0.3 µT per axis mapped by W^-1; RMS of the 3D error < 0.6 µT
    err = np.sqrt(np.mean(np.sum((corrected - truth.b_earth_phone_T) ** 2, axis=1)))
    assert err < 0.6e-6
    psi = heading_from_field(corrected, R_body_from_sensor=truth.R_body_from_phone,
                             gravity_dir_sensor=data.gravity_dir, declination_rad=data.declination_rad)
    assert heading_error_stats_deg(psi, truth.heading_rad)["rmse_deg"] < 0.8  # floor 0.69°


def test_planar_refused_without_gravity():
    rng = np.random.default_rng(32)
    data, _ = make_drive(rng, sigma_T=0.3e-6)
    from dataclasses import replace
    data = replace(data, gravity_dir=None, f_mps2=None)
    r = MagnitudeCalibrator().fit(data).result_
    assert r.status == "refused" and "gravity" in r.reason

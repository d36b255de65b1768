"""Gyroscope-aided planar calibration (vehiclemag.estimation.calibration.gyro_aided) on synthetic drives
with known parameters (tests/_synthetic.py: ``b = W b_earth + c + noise``) and a gyroscope
with a known bias and scale error."""

from dataclasses import replace

import numpy as np
from _synthetic import make_drive, symmetric_soft_iron

from vehiclemag.estimation.calibration import EllipseCalibrator, GnssAlignedCalibrator
from vehiclemag.estimation.calibration import GyroAidedCalibrator, fit_planar_known_angles, relative_heading
from vehiclemag.estimation.heading import heading_from_field

BIAS = 0.02  # rad/s (1.15°/s, a phone gyroscope's turn-on offset)
SCALE = 0.01  # +1 % on the axis about the vertical


def _gyro_drive(seed, heading_rad, dt_s=0.1):
    rng = np.random.default_rng(seed)
    W = symmetric_soft_iron(rng, strength=0.15, plane_only=True)
    data, truth = make_drive(rng, heading_rad=heading_rad, W=W, hard_iron_T=[12e-6, -7e-6, 30e-6],
                             sigma_T=0.15e-6, dt_s=dt_s)
    # phone flat (z up): the rate about phone z is minus the heading rate (heading is clockwise)
    w = np.zeros((len(heading_rad), 3))
    w[:, 2] = -(1.0 + SCALE) * np.gradient(np.unwrap(heading_rad), dt_s) + BIAS
    w += rng.normal(0.0, np.radians(0.015) * np.sqrt(1 / (2 * dt_s)), w.shape)
    return replace(data, gyro_radps=w), truth


def _loops_then_arcs(n=1800, dt_s=0.1):
    t = np.arange(n) * dt_s
    return np.where(t < 90, 0.2 * t, 18.0 + 0.6 * np.sin(0.1 * (t - 90)))


def test_relative_heading_integrates_the_vertical_rate():
    t = np.arange(0, 10, 0.01)
    w = np.zeros((len(t), 3))
    w[:, 2] = -0.3  # turning right (clockwise) at 0.3 rad/s
    g = np.tile([0.0, 0.0, -1.0], (len(t), 1))
    assert np.allclose(relative_heading(t, w, g), 0.3 * t, atol=1e-12)


def test_fit_with_known_angles_is_exact_without_noise():
    phi = np.linspace(0, 2, 200)
    A = np.array([[18e-6, 2e-6], [-1e-6, 16e-6]])
    c = np.array([3e-6, -5e-6])
    p = np.column_stack([np.cos(phi), np.sin(phi)]) @ A.T + c
    A_f, c_f, res = fit_planar_known_angles(p, phi)
    assert np.allclose(A_f, A, rtol=1e-10, atol=1e-18) and np.allclose(c_f, c, atol=1e-18)
    assert np.abs(res).max() < 1e-18


def test_recovers_gyro_errors_hard_iron_and_heading():
    heading = _loops_then_arcs()
    data, truth = _gyro_drive(7, heading)
    r = GyroAidedCalibrator().fit(data).result_
    assert r.usable, r.reason
    # the fitted angle model undoes the gyroscope's errors: (1 + k)(1 + SCALE) = 1, β = bias
    assert abs((1 + r.params["gyro_scale_error"]) * (1 + SCALE) - 1) < 5e-4
    assert abs(r.params["drift_radps"] - BIAS / (1 + SCALE)) < np.radians(0.01)
    # in-plane hard iron (phone x, y: the level plane of a flat phone) within 0.05 µT
    assert np.allclose(r.hard_iron_T[:2], truth.hard_iron_T[:2], atol=0.05e-6)
    # with the GNSS course fixing the heading offset, headings at the noise level (0.5° per
    # reading at 0.15 µT over 25 µT horizontal; a 0.03° bound from 1,800 courses of 1°)
    a = GnssAlignedCalibrator(shape="gyro").fit(data).result_
    u = np.asarray(a.params["R_body_from_sensor_est"])
    psi = heading_from_field(a.apply(data.b_T), gravity_dir_sensor=data.gravity_dir @ u.T,
                             declination_rad=data.declination_rad)
    err = np.degrees(np.angle(np.exp(1j * (psi - truth.heading_rad))))
    assert np.sqrt(np.mean(err**2)) < 0.6


def test_an_arc_is_enough_where_the_ellipse_refuses():
    # one 150° turn: 42 % heading coverage, the ellipse fits refuse (< 70 %)
    n = 900
    heading = np.radians(150.0) * (0.5 - 0.5 * np.cos(np.pi * np.arange(n) / n))
    data, truth = _gyro_drive(11, heading)
    assert EllipseCalibrator().fit(data).result_.status == "refused"
    r = GyroAidedCalibrator().fit(data).result_
    assert r.usable, r.reason
    assert np.allclose(r.hard_iron_T[:2], truth.hard_iron_T[:2], atol=0.5e-6)


def test_refusals():
    heading = np.radians(60.0) * np.linspace(0, 1, 600)
    data, _ = _gyro_drive(3, heading)
    r = GyroAidedCalibrator().fit(data).result_
    # a 60° arc does not determine the gyro's scale and bias: the fit runs away (or the span
    # with the fitted errors taken out stays short); either way a refusal with the reason
    assert r.status == "refused" and ("spans" in r.reason or "scale error" in r.reason)
    r = GyroAidedCalibrator().fit(replace(data, gyro_radps=None)).result_
    assert r.status == "refused" and "gyroscope" in r.reason

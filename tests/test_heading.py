"""Heading from corrected field vectors, gravity from specific force, and metrics."""

import numpy as np
import pytest
from _synthetic import G_MPS2, make_drive

from vehiclemag.frames import wrap_pi
from vehiclemag.estimation.heading import gravity_dir_from_specific_force, heading_from_field
from vehiclemag.evaluation.metrics import (hard_iron_error_uT, heading_error_stats_deg, heading_errors_rad,
                                soft_iron_error_per_axis_uT, soft_iron_error_uT)


def test_heading_conventions_against_frames_attitude():
    # The synthetic field is built with frames.attitude (ψ clockwise from true north,
    # ENU); heading_from_field must invert it exactly: ψ = atan2(b_left, b_fwd) + D.
    rng = np.random.default_rng(60)
    n = 2000
    data, t = make_drive(rng, n=n, sigma_T=0.0, pitch_rad=rng.normal(0, 0.1, n),
                         roll_rad=rng.normal(0, 0.1, n))
    for kw in ({"gravity_dir_sensor": data.gravity_dir},
               {"pitch_rad": t.pitch_rad, "roll_rad": t.roll_rad}):
        psi = heading_from_field(data.b_T, R_body_from_sensor=t.R_body_from_phone,
                                 declination_rad=data.declination_rad, **kw)
        assert np.all((psi >= 0) & (psi < 2 * np.pi))
        assert np.max(np.abs(heading_errors_rad(psi, t.heading_rad))) < 1e-12
    # without tilt compensation the ±6° tilts at 60° dip cost degrees
    psi = heading_from_field(data.b_T, R_body_from_sensor=t.R_body_from_phone,
                             declination_rad=data.declination_rad)
    assert heading_error_stats_deg(psi, t.heading_rad)["rmse_deg"] > 3.0


def test_east_heading_hand_check():
    # Level, heading east, no declination: the north field is on the left (+y body).
    b_body = np.array([[0.0, 20e-6, -40e-6]])
    assert heading_from_field(b_body)[0] == pytest.approx(np.pi / 2)
    assert heading_from_field(b_body, declination_rad=np.deg2rad(10))[0] == pytest.approx(np.deg2rad(100))


def test_gravity_from_specific_force_rejects_vehicle_acceleration():
    # f = a - g; braking pulses of 3 m/s² along x lasting 1 s every 10 s. The low-pass
    # (tau 5 s) and the known-acceleration path both keep the tilt error small.
    t = np.arange(0, 60, 0.05)
    g = np.array([0.0, 0.0, -1.0])
    a = np.zeros((t.size, 3))
    a[(t % 10) < 1, 0] = 3.0
    f = a - G_MPS2 * g
    raw = -f / np.linalg.norm(f, axis=1, keepdims=True)
    err = lambda est: np.degrees(np.arccos(np.clip(est @ g, -1, 1))).max()  # noqa: E731
    assert err(raw) > 15  # atan(3/9.8) = 17°
    assert err(gravity_dir_from_specific_force(t, f, tau_s=5.0)) < 4.0
    assert err(gravity_dir_from_specific_force(t, f, tau_s=0.0, a_sensor_mps2=a)) < 1e-9


def test_metrics_hand_values():
    est = np.deg2rad([359.0, 10.0, 180.0])
    true = np.deg2rad([1.0, 5.0, 181.0])
    e = np.degrees(heading_errors_rad(est, true))
    np.testing.assert_allclose(e, [-2.0, 5.0, -1.0], atol=1e-9)  # wraps across north
    assert wrap_pi(np.pi) == np.pi and wrap_pi(-np.pi) == np.pi  # (-π, π]
    s = heading_error_stats_deg(est, true)
    assert s["rmse_deg"] == pytest.approx(np.sqrt(10.0)) and s["max_abs_deg"] == pytest.approx(5.0)
    assert hard_iron_error_uT([3e-6, 4e-6, 0], [0, 0, 0]) == pytest.approx(5.0)
    # δ(s + d_si) = ||Ŵ⁻¹ - W⁻¹||₂ |B|: a 2 % gain error on 50 µT is 1 µT
    assert soft_iron_error_uT(np.diag([1.02, 1, 1]), np.eye(3), 50e-6) == pytest.approx(1.0)
    np.testing.assert_allclose(soft_iron_error_per_axis_uT(np.diag([1.02, 1, 1]), np.eye(3), 50e-6),
                               [1.0, 0.0, 0.0], atol=1e-12)
    assert soft_iron_error_uT(0.8 * np.eye(3), np.eye(3), 50e-6, match_scale=True) < 1e-9

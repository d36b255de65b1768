"""The circle-survey fits on readings of a known ellipse, and the slow circles on uneven ground."""

import numpy as np
import pytest

from vehiclemag.drive.circles import circle_trajectory
from vehiclemag.errors import InputError
from vehiclemag.evaluation.circle_fit import heading_rmse_deg, naive_fit, survey_fit

UT = 1e-6


def ellipse_readings(n=4000, centre=(30e-6, -12e-6), a=21e-6, b=18e-6, tilt=0.4, noise=0.0, seed=0, turns=4.0):
    """Readings of a car turning ``turns`` times: (headings (n,), readings (n, 2) [T])."""
    rng = np.random.default_rng(seed)
    psi = np.linspace(0, 2 * np.pi * turns, n, endpoint=False)
    u = np.stack([np.cos(psi), np.sin(psi)], axis=1)  # the north vector in body x, y (left) at heading psi
    R = np.array([[np.cos(tilt), -np.sin(tilt)], [np.sin(tilt), np.cos(tilt)]])
    A = R @ np.diag([a, b]) @ R.T
    return psi, np.asarray(centre) + u @ A.T + noise * rng.standard_normal((n, 2))


@pytest.mark.parametrize("fit", [naive_fit, survey_fit])
def test_known_ellipse(fit):
    _, m = ellipse_readings()
    f = fit(m)
    assert f.hard_iron_T == pytest.approx(np.hypot(30e-6, 12e-6), rel=1e-9)
    assert f.axis_ratio == pytest.approx(21 / 18, rel=1e-9)
    assert f.radius_T == pytest.approx(np.sqrt(21e-6 * 18e-6), rel=1e-9)
    assert f.residual_T < 1e-15


def test_residual_is_the_noise_and_outliers_are_trimmed():
    _, m = ellipse_readings(noise=0.5 * UT, seed=3)
    m[::50] += 15 * UT  # a spike every 50 samples
    f = survey_fit(m)
    assert f.residual_T == pytest.approx(0.5 * UT, rel=0.1)  # radial part of isotropic noise: 1 sigma
    assert f.hard_iron_T == pytest.approx(np.hypot(30e-6, 12e-6), abs=0.2 * UT)
    assert f.n_used < len(m) - 70
    assert naive_fit(m).residual_T > 2 * f.residual_T  # the naive fit keeps the spikes


def test_heading_of_the_fit_against_a_course():
    psi, m = ellipse_readings(n=2000, tilt=0.0)  # an ellipse along the body axes: headings exact
    f = naive_fit(m)
    t = np.arange(len(psi)) * 0.1
    rmse, n = heading_rmse_deg(f, t, m, t[::10], np.mod(psi[::10], 2 * np.pi), np.full(len(t[::10]), 8.0))
    assert n == 200 and rmse < 1e-6
    rmse, n = heading_rmse_deg(f, t, m, t[::10], np.mod(psi[::10], 2 * np.pi), np.full(len(t[::10]), 8.0),
                               declination_rad=np.radians(3.0))
    assert rmse == pytest.approx(3.0, rel=1e-6)
    assert heading_rmse_deg(f, t, m, t[::10], psi[::10], np.full(200, 2.0))[1] == 0  # too slow: none scored


def test_bad_readings():
    with pytest.raises(InputError, match="expected .N >= 10, 2. finite horizontal readings"):
        survey_fit(np.zeros((5, 2)))


def test_circles_on_uneven_ground():
    tr = circle_trajectory(lon_deg=-71.06, lat_deg=42.36, radius_m=12.0, speed_mps=3.0, turns=3.0, rate_hz=20.0,
                           tilt_sigma_deg=1.0, tilt_length_m=5.0, seed=4)
    # on the circle, and the heading the direction of travel
    e, n = np.asarray(tr.x_m), np.asarray(tr.y_m)
    np.testing.assert_allclose(np.hypot(e, n), 12.0, rtol=1e-12)
    v = np.stack([np.gradient(e, tr.t_s), np.gradient(n, tr.t_s)], axis=1)
    np.testing.assert_allclose(np.mod(np.arctan2(v[1:-1, 0], v[1:-1, 1]) - tr.heading_rad[1:-1] + np.pi, 2 * np.pi)
                               - np.pi, 0.0, atol=1e-3)
    assert tr.yaw_rate_rps[0] < 0  # counter-clockwise: turning left
    assert np.degrees(np.std(tr.pitch_rad)) == pytest.approx(1.0, rel=0.5)
    flat = circle_trajectory(lon_deg=-71.06, lat_deg=42.36, tilt_sigma_deg=0.0, seed=4)
    assert np.all(flat.pitch_rad == 0) and np.ptp(flat.roll_rad) == 0  # only the steady body roll
    again = circle_trajectory(lon_deg=-71.06, lat_deg=42.36, radius_m=12.0, speed_mps=3.0, turns=3.0, rate_hz=20.0,
                              tilt_sigma_deg=1.0, tilt_length_m=5.0, seed=4)
    np.testing.assert_array_equal(again.pitch_rad, tr.pitch_rad)
    with pytest.raises(InputError, match="radius_m must be > 0"):
        circle_trajectory(lon_deg=0.0, lat_deg=0.0, radius_m=0.0)


def test_road_tilt_on_a_drive():
    from vehiclemag.drive.circles import with_road_tilt

    base = circle_trajectory(lon_deg=-71.06, lat_deg=42.36, radius_m=500.0, speed_mps=15.0, turns=2.0,
                             rate_hz=2.0, tilt_sigma_deg=0.0, seed=1)
    tr = with_road_tilt(base, grade_sigma_deg=1.5, grade_length_m=200.0, crossfall_deg=1.0, crossfall_sigma_deg=0.5,
                        crossfall_length_m=50.0, seed=3)
    grade = np.degrees(tr.pitch_rad - base.pitch_rad)
    cross = np.degrees(tr.roll_rad - base.roll_rad)
    assert np.std(grade) == pytest.approx(1.5, rel=0.4)  # 6.3 km: ~30 correlation lengths
    assert np.mean(cross) == pytest.approx(1.0, abs=0.2) and np.std(cross) == pytest.approx(0.5, rel=0.4)
    assert tr.metadata["road_tilt"]["grade_sigma_deg"] == 1.5
    with pytest.raises(InputError, match="grade_length_m must be > 0"):
        with_road_tilt(base, grade_sigma_deg=1.0, grade_length_m=0.0, crossfall_deg=0.0, crossfall_sigma_deg=0.0,
                       crossfall_length_m=50.0, seed=0)

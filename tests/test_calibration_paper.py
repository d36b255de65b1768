"""The source paper's method (Bakırcı 2020, Eqs. 1-6) on synthetic full circles."""

import numpy as np
import pytest
from _synthetic import make_drive, symmetric_soft_iron

from vehiclemag.estimation.calibration import PaperCalibrator, paper_fit
from vehiclemag.evaluation.metrics import hard_iron_error_uT, soft_iron_error_per_axis_uT, soft_iron_error_uT


def _ellipse(n, semi_major, semi_minor, angle_rad, centre, rng=None, sigma=0.0):
    phi = np.linspace(0, 2 * np.pi, n, endpoint=False)
    v = np.stack([semi_major * np.cos(phi), semi_minor * np.sin(phi)], axis=1)
    c, s = np.cos(angle_rad), np.sin(angle_rad)
    v = v @ np.array([[c, -s], [s, c]]).T + centre
    if sigma:
        v = v + rng.normal(scale=sigma, size=v.shape)
    return v


@pytest.mark.parametrize("angle_deg", [30.0, -30.0, 150.0, 100.0])
def test_eq2_eq3_angle_and_axes_noiseless(angle_deg):
    # Eqs. 2-3 with the x1 < 0 mirror rule: a major axis at 150° is the same axis as -30°.
    v = _ellipse(3600, 30e-6, 24e-6, np.deg2rad(angle_deg), [5e-6, -8e-6])
    f = paper_fit(v)
    expect = np.rad2deg(np.arctan(np.tan(np.deg2rad(angle_deg))))  # axis angle in (-90, 90)
    assert abs(np.rad2deg(f.theta_rad) - expect) < 0.1  # sampling step is 0.1°
    np.testing.assert_allclose(f.hard_iron_T, [5e-6, -8e-6], atol=1e-9)  # Eq. 1
    assert f.major_T == pytest.approx(30e-6, rel=1e-5)  # Eq. 2
    assert f.sigma == pytest.approx(24 / 30, rel=1e-3)  # Eq. 6
    # apply maps the ellipse to a circle of radius b
    r = np.linalg.norm(f.apply(v), axis=1)
    assert np.ptp(r) / r.mean() < 2e-3


def test_recovers_known_parameters_noiseless():
    rng = np.random.default_rng(11)
    W = symmetric_soft_iron(rng, strength=0.2, plane_only=True)
    c = np.array([12e-6, -7e-6, 0.0])
    data, truth = make_drive(rng, heading_rad=np.linspace(0, 2 * np.pi, 3600, endpoint=False),
                             W=W, hard_iron_T=c, sigma_T=0.0)
    r = PaperCalibrator().fit(data).result_
    assert r.params["plane_axes"] == (0, 1)
    # min/max on 3,600 headings 0.1° apart: offsets exact to (1 - cos 0.1°)·30 µT ≈ 0.05 nT
    assert hard_iron_error_uT(r.hard_iron_T[:2], c[:2]) < 0.01
    # no absolute scale (radius = minor axis): compare up to scale; farthest-point
    # angle quantised to the 0.1° sampling -> 1e-3 relative
    err = soft_iron_error_uT(r.soft_iron_inv[:2, :2], truth.W_inv[:2, :2], 50e-6, match_scale=True)
    assert err < 0.05


def test_table1_structure_monte_carlo():
    """Table 1 setting: one error-parameter set, 15 Monte Carlo runs of 3,600 readings on a
    full circle; bias errors δ(b + d_hi)_x,y and scale/soft-iron errors δ(s + d_si)_x,y [µT]."""
    rng = np.random.default_rng(2020)
    W = symmetric_soft_iron(rng, strength=0.2, plane_only=True)
    c = np.array([15e-6, -10e-6, 0.0])
    sigma = 1.0e-6  # the paper does not state its noise; 1 µT is a phone-grade figure
    rows = []
    for _ in range(15):
        data, truth = make_drive(rng, W=W, hard_iron_T=c, sigma_T=sigma)
        r = PaperCalibrator(plane_axes=(0, 1)).fit(data).result_
        bias = np.abs(r.hard_iron_T[:2] - c[:2]) * 1e6
        soft = soft_iron_error_per_axis_uT(r.soft_iron_inv[:2, :2], truth.W_inv[:2, :2],
                                           truth.b_earth_world_T[:2], match_scale=True)
        rows.append([*bias, *soft])
    table = np.array(rows)
    assert table.shape == (15, 4)
    # Min/max offsets are set by the noise extremes: per axis error ~ sigma / sqrt(2) order.
    # The paper reports means 1.4/1.2 µT (max 1.8) and 2.1/2.0 µT (max 2.6) at unknown noise;
    # at sigma = 1 µT we must be of the same order or better, and the soft-iron error (one
    # noisy farthest point + min/max minor axis) above the bias error, as in Table 1.
    assert 0.05 < table[:, :2].mean() < 0.6  # measured 0.19 / 0.26 µT (x / y)
    assert table[:, :2].max() < 3.0
    assert table[:, 2:].mean() > table[:, :2].mean()
    assert table[:, 2:].mean() < 1.5  # measured 0.53 µT


def test_refuses_half_circle():
    rng = np.random.default_rng(3)
    data, _ = make_drive(rng, heading_rad=rng.uniform(0, np.pi, 3600), sigma_T=0.1e-6)
    r = PaperCalibrator().fit(data).result_
    assert r.status == "refused" and "coverage" in r.reason

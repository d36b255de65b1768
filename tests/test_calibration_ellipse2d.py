"""2D ellipse fits: Halir-Flusser direct fit and the ML (orthogonal distance) refinement."""

import numpy as np
import pytest
from _synthetic import make_drive, symmetric_soft_iron

from vehiclemag.estimation.calibration import EllipseCalibrator, fit_ellipse_2d
from vehiclemag.estimation.heading import heading_from_field
from vehiclemag.evaluation.metrics import hard_iron_error_uT, heading_error_stats_deg, soft_iron_error_uT


def _circle_data(rng, n, sigma, W2, c2, r=30e-6, arc=2 * np.pi):
    phi = rng.uniform(0, arc, n)
    return c2 + (r * np.stack([np.cos(phi), np.sin(phi)], 1)) @ W2.T + rng.normal(scale=sigma, size=(n, 2))


@pytest.mark.parametrize("method", ["algebraic", "ml"])
def test_exact_on_noiseless_ellipse(method):
    # A conic through noiseless points is recovered to rounding error by both fits.
    rng = np.random.default_rng(5)
    W2 = np.array([[1.15, 0.08], [0.08, 0.88]])
    c2 = np.array([9e-6, -4e-6])
    f = fit_ellipse_2d(_circle_data(rng, 500, 0.0, W2, c2), method=method)
    np.testing.assert_allclose(f.centre_T, c2, atol=1e-12)
    np.testing.assert_allclose(f.a_T, 30e-6 * W2, atol=1e-11)


def test_calibrator_recovers_parameters_and_heading():
    rng = np.random.default_rng(6)
    W = symmetric_soft_iron(rng, strength=0.2, plane_only=True)
    c = np.array([14e-6, -6e-6, 0.0])
    sigma = 0.4e-6
    data, truth = make_drive(rng, W=W, hard_iron_T=c, sigma_T=sigma)
    r = EllipseCalibrator().fit(data).result_
    assert r.status == "ok", r.reason
    # tolerance 5x the CRLB per-axis centre sigma sqrt(2 sigma²/N) = 0.0094 µT
    assert hard_iron_error_uT(r.hard_iron_T, c) < 0.05
    # scaled to the model B cos I: the absolute soft iron is recovered, up to ~(sigma/r)²
    # radius bias and sigma/sqrt(N) noise -> 0.1 µT on 25 µT
    assert soft_iron_error_uT(r.soft_iron_inv[:2, :2], truth.W_inv[:2, :2], 25e-6) < 0.1
    psi = heading_from_field(r.apply(data.b_T), R_body_from_sensor=truth.R_body_from_phone,
                             declination_rad=data.declination_rad)
    stats = heading_error_stats_deg(psi, truth.heading_rad)
    # per-sample noise floor sigma/B_h = 0.016 rad = 0.92°; calibration adds < 5 %
    assert stats["rmse_deg"] < 0.92 * 1.1
    assert abs(stats["mean_deg"]) < 0.05


def test_ml_beats_algebraic_on_partial_arc_high_noise():
    # Algebraic fits are biased as noise grows (docs/architecture.md, "What a fit must check").
    # On a 200° arc at sigma = 3 µT the bias is visible; the ML fit's centre error must be smaller on average.
    rng = np.random.default_rng(7)
    W2 = np.array([[1.1, 0.05], [0.05, 0.92]])
    c2 = np.array([8e-6, -3e-6])
    err = {"ml": [], "algebraic": []}
    for _ in range(20):
        x = _circle_data(rng, 1500, 3e-6, W2, c2, arc=np.deg2rad(200))
        for m in err:
            err[m].append(np.linalg.norm(fit_ellipse_2d(x, method=m).centre_T - c2))
    assert np.mean(err["ml"]) < 0.7 * np.mean(err["algebraic"])


def test_refuses_little_coverage_and_degenerate():
    rng = np.random.default_rng(8)
    data, _ = make_drive(rng, heading_rad=rng.uniform(0, np.deg2rad(90), 2000), sigma_T=0.2e-6)
    r = EllipseCalibrator().fit(data).result_
    assert r.status == "refused" and "coverage" in r.reason
    # a straight drive: one heading, the readings are a noise blob -> no meaningful ellipse
    data, _ = make_drive(rng, heading_rad=np.full(2000, 1.0), sigma_T=0.2e-6)
    r = EllipseCalibrator(method="algebraic").fit(data).result_
    assert r.status == "refused"

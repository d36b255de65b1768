"""3D ellipsoid fits (eye/diag/sym/auto) and the refusal of planar data."""

import numpy as np
import pytest
from _synthetic import make_drive, symmetric_soft_iron
from scipy.spatial.transform import Rotation

from vehiclemag.estimation.calibration import EllipsoidCalibrator, fit_ellipsoid_3d
from vehiclemag.evaluation.metrics import hard_iron_error_uT, soft_iron_error_uT


def _tumbling(rng, n=3600, **kw):
    # hand-held: uniformly random attitudes (heading/pitch/roll from a random rotation)
    zyx = Rotation.random(n, random_state=int(rng.integers(1 << 31))).as_euler("ZYX")
    return make_drive(rng, heading_rad=np.pi / 2 - zyx[:, 0], pitch_rad=-zyx[:, 1],
                      roll_rad=zyx[:, 2], **kw)


@pytest.mark.parametrize("model", ["eye", "diag", "sym"])
def test_each_model_exact_on_its_own_noiseless_data(model):
    rng = np.random.default_rng(20)
    W = {"eye": np.eye(3), "diag": np.diag([1.1, 0.9, 1.05]),
         "sym": symmetric_soft_iron(rng, strength=0.2)}[model]
    c = np.array([10e-6, -20e-6, 5e-6])
    data, truth = _tumbling(rng, n=500, W=W, hard_iron_T=c, sigma_T=0.0)
    f = fit_ellipsoid_3d(data.b_T, model=model)
    np.testing.assert_allclose(f.centre_T, c, atol=1e-12)
    # S = r sqrtm(M) has det 1 at the fitted radius; W^-1 up to that scale
    s = f.soft_iron_inv()
    assert np.linalg.det(s) == pytest.approx(1.0, rel=1e-9)
    w_inv = truth.W_inv / np.linalg.det(truth.W_inv) ** (1 / 3)
    np.testing.assert_allclose(s, w_inv, atol=1e-9)


def test_auto_picks_sym_and_recovers_with_noise():
    rng = np.random.default_rng(21)
    W = symmetric_soft_iron(rng, strength=0.2)
    c = np.array([10e-6, -5e-6, 20e-6])
    data, truth = _tumbling(rng, W=W, hard_iron_T=c, sigma_T=0.3e-6)
    r = EllipsoidCalibrator(model="auto").fit(data).result_
    assert r.status == "ok", r.reason
    assert r.params["model"] == "sym"
    # 3D centre CRLB ~ sqrt(3 sigma²/N) per axis = 0.009 µT; tolerance 0.05 µT
    assert hard_iron_error_uT(r.hard_iron_T, c) < 0.05
    # scaled to the model's 50 µT: absolute W^-1 to < 0.1 µT equivalent
    assert soft_iron_error_uT(r.soft_iron_inv, truth.W_inv, 50e-6) < 0.1


def test_auto_keeps_eye_when_no_soft_iron():
    rng = np.random.default_rng(22)
    data, _ = _tumbling(rng, W=np.eye(3), hard_iron_T=[3e-6, 1e-6, -2e-6], sigma_T=0.5e-6)
    r = EllipsoidCalibrator(model="auto").fit(data).result_
    assert r.params["model"] == "eye"


def test_refuses_planar_yaw_only_data():
    # A ground vehicle that yaws with ±2° road tilt: readings on a near-planar ellipse.
    rng = np.random.default_rng(23)
    n = 3600
    data, _ = make_drive(rng, W=symmetric_soft_iron(rng), hard_iron_T=[10e-6, 0, 20e-6], sigma_T=0.3e-6,
                         pitch_rad=rng.normal(0, 0.03, n), roll_rad=rng.normal(0, 0.03, n))
    for model in ("eye", "diag", "sym", "auto"):
        r = EllipsoidCalibrator(model=model).fit(data).result_
        assert r.status == "refused"
        assert "planar" in r.reason and "tilt range" in r.reason
    # The planarity check is not what the bare fit does: on the same data a sym fit's
    # centre is far off along the unobservable normal, which is why we refuse.
    f = fit_ellipsoid_3d(data.b_T, model="sym")
    assert f is None or np.linalg.norm(f.centre_T - [10e-6, 0, 20e-6]) > 1e-6

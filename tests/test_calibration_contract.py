"""The calibrator contract (check_calibrator) over every registered calibrator, a user's own
calibrator through the registry and evaluate_log, and calibrators that break the contract."""

from __future__ import annotations

import numpy as np
import pytest

from vehiclemag.errors import InputError
from vehiclemag.estimation.calibration import (CalibrationResult, Calibrator, CalibratorCheckError,
                                               CalibratorTags, EllipseCalibrator, GnssAlignedCalibrator,
                                               GyroAidedCalibrator, MagnitudeCalibrator, check_calibrator,
                                               make_calibrator, register, registered)
from vehiclemag.estimation.calibration import registry
from vehiclemag.estimation.calibration.checks import level_drive_data
from vehiclemag.estimation.calibration.diagnostics import embed_plane


@pytest.mark.parametrize("name", registered())
def test_registered_calibrators_keep_the_contract(name):
    check_calibrator(make_calibrator(name))


def test_unregistered_library_calibrators_keep_the_contract():
    check_calibrator(GyroAidedCalibrator())
    check_calibrator(MagnitudeCalibrator(form="planar"))
    check_calibrator(GnssAlignedCalibrator(shape=EllipseCalibrator(method="algebraic")))


def test_tags_are_declared_not_decoded():
    t = {n: make_calibrator(n).tags() for n in registered()}
    assert t["online"].causal and not any(v.causal for n, v in t.items() if n != "online")
    assert t["gnss_aided"].output_frame == "body_level" and t["gnss_aided"].crlb_label == "affine"
    assert t["gnss_aligned"].crlb_label == "ellipse+rotation" and t["gyro_aligned"].crlb_label == "affine+rotation"
    assert t["gyro_aligned"].heading_reference == "gyro" and t["gyro_aligned"].needs_gyro
    assert t["ellipsoid"].geometry == "3d" and t["magnitude"].geometry == "auto" and t["paper"].geometry == "planar"
    assert not t["paper"].absolute_scale and t["ellipse"].absolute_scale
    with pytest.raises(ValueError, match="geometry"):
        CalibratorTags(geometry="spherical")


def test_typed_learned_attributes():
    data = level_drive_data()
    mag = MagnitudeCalibrator().fit(data)
    assert mag.form_ == "planar" and mag.plane_axes_ is not None and mag.R_body_from_sensor_ is None
    al = make_calibrator("gnss_aligned").fit(data)
    R = al.R_body_from_sensor_
    np.testing.assert_allclose(R, al.result_.params["R_body_from_sensor_est"])
    online = make_calibrator("online").fit(data)
    est = online.estimates_before()
    assert est.t_s.shape == (data.n,) and not est.valid[0] and est.valid[-1]
    # the estimate before the last sample is the one after all earlier samples
    r = est.result_at(data.n - 1)
    assert r.plane_axes == online.plane_axes_ and r.usable


class CentreOnly(Calibrator):
    """A user's calibrator: the hard iron as the mean of the readings in the plane of largest spread."""

    name = "centre-only"
    _tags = CalibratorTags(geometry="planar")

    def __init__(self, *, min_samples: int = 20):
        self.min_samples = min_samples

    def _fit(self, data):
        from vehiclemag.estimation.calibration.diagnostics import plane_axes_from_spread

        axes = plane_axes_from_spread(data.b_T)
        spread = np.ptp(data.b_T[:, list(axes)], axis=0)
        if data.n < self.min_samples or not (spread > 0).all():
            return CalibrationResult.refused(self.name, f"{data.n} samples or readings without spread",
                                             plane_axes=axes)
        m, c = embed_plane(np.eye(2), data.b_T[:, list(axes)].mean(axis=0), axes)
        return CalibrationResult(self.name, "ok", "", m, c, {"n": data.n}, plane_axes=axes)


@pytest.fixture(scope="module")
def circle_log():
    from tests._drives import circle_drive
    from vehiclemag.sensing.earth_field import EarthField
    from vehiclemag.sensing.simulate import simulate

    ef = EarthField.constant(50e-6, np.radians(12.0), np.radians(65.0))
    return simulate(None, "dashboard", circle_drive(n=6000, pitch_amp=0.0, roll_amp=0.0), "AK09916", seed=3,
                    earth_field=ef)


def test_user_calibrator_checked_registered_and_evaluated(circle_log):
    check_calibrator(CentreOnly())
    from vehiclemag.evaluation import evaluate_log

    mine = CentreOnly()
    ev = evaluate_log(circle_log, methods=[mine, "ellipse", ("mine_again", CentreOnly(min_samples=5))])
    assert list(ev.methods) == ["centre-only", "ellipse", "mine_again"]
    assert not hasattr(mine, "result_")  # the instance given is cloned, not fitted in place
    m = ev.methods["centre-only"]
    assert m.status == "ok" and m.heading_rmse_rad is not None and m.param_set == "ellipse"
    assert m.hard_iron_error_T is not None and m.crlb_heading_rmse_rad is not None
    try:
        register("centre_only", CentreOnly)
        assert "centre_only" in registered() and isinstance(make_calibrator("centre_only"), CentreOnly)
        with pytest.raises(InputError, match="already registered"):
            register("centre_only", CentreOnly)
    finally:
        registry._REGISTRY.pop("centre_only", None)
    with pytest.raises(InputError, match="usable method name"):
        register("a,b", CentreOnly)
    with pytest.raises(InputError, match="neither a method name nor a Calibrator"):
        evaluate_log(circle_log, methods=[("x", object())])


class Broken(CentreOnly):
    """Declares a plane it does not give and a need it ignores; raises a numpy error on few samples."""

    name = "broken"
    _tags = CalibratorTags(geometry="planar", needs_gyro=True)

    def _fit(self, data):
        if data.n < 10:
            np.linalg.inv(np.zeros((2, 2)))
        r = super()._fit(data)
        from dataclasses import replace

        return replace(r, plane_axes=None)


def test_check_reports_every_broken_rule():
    with pytest.raises(CalibratorCheckError) as err:
        check_calibrator(Broken())
    msg = str(err.value)
    assert "tagged planar but the result has no plane_axes" in msg
    assert "without the input it needs gyro: did not refuse" in msg
    assert "on four samples: fit raised LinAlgError" in msg
    assert "on readings that never change" not in msg  # that one it refuses with a reason
    with pytest.raises(InputError, match="expected a Calibrator"):
        check_calibrator(EllipseCalibrator)

"""CalibrationData validation and CalibrationResult contract."""

import numpy as np
import pytest

from vehiclemag.estimation.calibration import CalibrationData, CalibrationRefusedError, CalibrationResult
from vehiclemag.errors import InputError


def _data(n=10, **kw):
    rng = np.random.default_rng(0)
    base = dict(t_s=np.arange(n) * 0.1, b_T=rng.normal(scale=30e-6, size=(n, 3)))
    base.update(kw)
    return CalibrationData(**base)


def test_shape_error_names_field():
    with pytest.raises(InputError, match=r"b_T: expected shape \(10, 3\)"):
        _data(b_T=np.zeros((10, 2)))


def test_nonfinite_names_field_and_sample():
    b = np.zeros((10, 3))
    b[7, 1] = np.nan
    with pytest.raises(InputError, match="b_T: non-finite value at sample 7"):
        _data(b_T=b)


def test_time_must_increase_names_sample():
    t = np.arange(10) * 0.1
    t[4] = t[3]
    with pytest.raises(InputError, match="t_s: not strictly increasing at sample 4"):
        _data(t_s=t)


def test_gravity_must_be_unit():
    g = np.tile([0.0, 0.0, -1.0], (10, 1))
    g[2] *= 9.81
    with pytest.raises(InputError, match="gravity_dir: not a unit vector at sample 2"):
        _data(gravity_dir=g)


def test_field_in_microtesla_is_rejected():
    with pytest.raises(InputError, match="b_earth_total_T"):
        _data(b_earth_total_T=50.0)


def test_course_nan_allowed_but_needs_gates():
    c = np.full(10, np.nan)
    with pytest.raises(InputError, match="course_rad: needs course_sigma_rad"):
        _data(course_rad=c)
    d = _data(course_rad=c, course_sigma_rad=0.01, speed_mps=np.ones(10))
    assert d.course_sigma_rad.shape == (10,)


def test_slice_mask_and_slice_and_immutability():
    d = _data(gravity_dir=np.tile([0.0, 0.0, -1.0], (10, 1)), b_earth_total_T=50e-6)
    train = d.slice(slice(0, 6))
    test = d.slice(np.arange(10) >= 6)
    assert train.n == 6 and test.n == 4 and test.gravity_dir.shape == (4, 3)
    assert test.b_earth_total_T == 50e-6
    np.testing.assert_array_equal(test.b_T, d.b_T[6:])
    with pytest.raises(ValueError):
        d.b_T[0, 0] = 1.0  # read-only copy
    with pytest.raises(InputError, match="selects no samples"):
        d.slice(np.zeros(10, bool))


def test_result_apply_and_refusal():
    m = np.diag([2.0, 1.0, 0.5])
    c = np.array([1e-6, 2e-6, 3e-6])
    r = CalibrationResult("x", "ok", "", m, c)
    b = np.array([[3e-6, 2e-6, 5e-6]])
    np.testing.assert_allclose(r.apply(b), [[4e-6, 0.0, 1e-6]])
    ref = CalibrationResult.refused("x", "because")
    with pytest.raises(CalibrationRefusedError, match="because"):
        ref.apply(b)
    with pytest.raises(ValueError, match="needs a reason"):
        CalibrationResult("x", "refused")

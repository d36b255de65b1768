"""The pieces real logs need: a training log, the valid-time split, the course sigma from the
speed, refusals a user can act on, the OS-calibrated field, a result read back, the tilt of a
sensor-plane fit; and the Sensor Logger excerpt end to end."""

from __future__ import annotations

import json

import numpy as np
import pytest

from tests._drives import circle_drive
from tests._io_data import SENSORLOGGER_CSV
from vehiclemag.errors import InputError
from vehiclemag.estimation.calibration import AsLoggedCalibrator, CalibrationData, CalibrationResult, EllipseCalibrator
from vehiclemag.estimation.calibration.diagnostics import AcceptanceRules, unit_hint
from vehiclemag.estimation.calibration.fixed import FixedCalibrator, result_from_dict, result_to_dict
from vehiclemag.estimation.calibration.result import Diagnostics
from vehiclemag.evaluation.evaluate import evaluate_log
from vehiclemag.evaluation.plane_tilt import plane_level_rotation, sensor_plane_fit
from vehiclemag.evaluation.train_log import join_for_training, split_time
from vehiclemag.io import load_log
from vehiclemag.sensing.earth_field import EarthField
from vehiclemag.sensing.gnss_course import course_sigma_from_speed, with_course_sigma
from vehiclemag.sensing.sensor_log import SensorLog, Stream
from vehiclemag.sensing.simulate import simulate

EF = EarthField.constant(50e-6, np.radians(12.0), np.radians(65.0))


@pytest.fixture(scope="module")
def sim_log():
    return simulate(None, "dashboard", circle_drive(n=6000, pitch_amp=0.0, roll_amp=0.0), "AK09916", seed=3,
                    earth_field=EF)


def _cut(log, lo, hi):
    """The samples of every stream with lo <= t < hi (a simulated log's truth follows the mag)."""
    def part(s):
        if s is None:
            return None
        k = (s.t_s >= lo) & (s.t_s < hi)
        return Stream(s.name, {c: np.asarray(v)[k] for c, v in s.columns.items()}, labels=s.labels)
    km = (log.mag.t_s >= lo) & (log.mag.t_s < hi)
    truth = None if log.truth is None else Stream("truth", {c: np.asarray(v)[km] for c, v in log.truth.columns.items()},
                                                   labels=log.truth.labels)
    return SensorLog(mag=part(log.mag), acc=part(log.acc), gyro=part(log.gyro), gnss=part(log.gnss), truth=truth,
                     constants=log.constants, metadata=log.metadata)


def test_train_log_scores_all_of_the_other_log(sim_log):
    """Fitted on the first 30 s (a log of its own, 1.3 turns), scored on every sample of the other 30 s."""
    train, test = _cut(sim_log, 0.0, 30.0), _cut(sim_log, 30.0, 1e9)
    ev = evaluate_log(test, methods="ellipse", train_log=train, tilt="truth")
    assert ev.n_train == len(train.mag) and ev.n_test == len(test.mag) and ev.samples == len(test.mag)
    assert ev.methods["ellipse"].status == "ok"
    assert np.degrees(ev.methods["ellipse"].heading_rmse_rad) < 1.0  # measured 0.45° (as split by time: 0.45°)
    assert "separate log" in ev.table().splitlines()[0]


def test_gyro_fused_heading_in_the_evaluation(sim_log):
    """heading="gyro" on a simulated log (its training part has truth fixes: the fusion is kept only
    when it beats the field there): scored, finite, and the details say which heading was used."""
    ev = evaluate_log(sim_log, methods="ellipse", heading="gyro", tilt="truth")
    m = ev.methods["ellipse"]
    assert m.heading_rmse_rad is not None and np.isfinite(m.heading_rmse_rad)
    assert m.details["heading"] in ("gyro-fused", "field (gyro not used)")
    assert np.degrees(m.heading_rmse_rad) < 1.0


def test_join_refuses_another_mount(sim_log):
    train = _cut(sim_log, 0.0, 20.0)
    other = SensorLog(mag=train.mag, constants={**train.constants, "R_body_from_phone": -np.eye(3)})
    with pytest.raises(InputError, match="mount .* differs"):
        join_for_training(train, other)


def test_split_counts_valid_time_and_reports_gaps():
    t = np.concatenate([np.arange(0, 100, 1.0), np.arange(1000, 1100, 1.0)])  # a 901 s pause
    t_split, gaps = split_time(t, 0.25)
    assert t_split == pytest.approx(49.5, abs=0.6)  # a quarter of the 198 s of valid time
    assert gaps == [(99.0, 901.0)]


def test_course_sigma_from_speed():
    s = course_sigma_from_speed([0.2, 2.5, 10.0, np.nan], [np.nan, np.nan, 1.0, 1.0])
    assert np.isnan(s[0]) and np.isnan(s[3])  # below 0.5 m/s, no speed
    assert s[1] == pytest.approx(np.arctan(0.25 / 2.5))  # the default speed sigma
    assert s[2] == pytest.approx(np.arctan(0.1))  # the logged speed accuracy


def test_with_course_sigma_fills_only_what_is_missing():
    g = Stream("gnss", {"t_s": np.arange(3.0), "fix": np.ones(3, bool), "course_rad": np.array([0.1, 0.2, np.nan]),
                        "speed_mps": np.array([5.0, 5.0, 5.0]), "course_sigma_rad": np.array([0.01, np.nan, np.nan])})
    log = SensorLog(mag=Stream("mag", {"t_s": np.arange(3.0), "b_T": np.zeros((3, 3))}), gnss=g)
    out, note = with_course_sigma(log)
    sig = out.gnss["course_sigma_rad"]
    assert sig[0] == 0.01 and sig[1] == pytest.approx(np.arctan(0.05)) and np.isnan(sig[2])
    assert "estimated at 1 GNSS samples" in note


def _diag(radius, model=20e-6, residual=0.5e-6, coverage=1.0):
    return Diagnostics(coverage, residual, radius, model, 10.0, 1.1, 100)


@pytest.mark.parametrize("radius, expect", [
    (2000e-6, "about 100 times the model"), (0.2e-6, "about 0.01 times the model"),
    (float("nan"), "found no ellipse"), (4e-6, "80% off)"),
])
def test_radius_refusals_say_what_to_do(radius, expect):
    status, why = AcceptanceRules().judge(_diag(radius))
    assert status == "refused" and expect in why and "nan" not in why


def test_half_the_field_is_flagged_not_refused():
    """Six of 25 real cars' dashboard circles see 0.35-0.54 of the horizontal field: a scale
    the heading does not depend on, so 55 % off flags the fit and says how far off it is."""
    status, why = AcceptanceRules().judge(_diag(9e-6))
    assert status == "flagged" and "55% off)" in why


def test_absurd_residual_refuses_not_flags():
    """A 3D fit (model radius 50 µT): 6 µT of residual flags, 15 µT (30 % of the radius) refuses."""
    assert AcceptanceRules().judge(_diag(50e-6, model=50e-6, residual=4e-6))[0] == "ok"
    assert AcceptanceRules().judge(_diag(50e-6, model=50e-6, residual=6e-6))[0] == "flagged"
    status, why = AcceptanceRules().judge(_diag(50e-6, model=50e-6, residual=15e-6))
    assert status == "refused" and "not one ellipse" in why
    assert unit_hint(1.0) == "" and unit_hint(3.0) == ""


def _field_drive(hard_iron_T, n=720):
    """A level, calibrated-or-not field over two turns; gravity down along -z."""
    psi = np.linspace(0, 4 * np.pi, n)
    bh, bv = 50e-6 * np.cos(np.radians(65)), -50e-6 * np.sin(np.radians(65))
    b = np.column_stack([bh * np.cos(psi), -bh * np.sin(psi), np.full(n, bv)]) + hard_iron_T
    b = b + np.random.default_rng(0).normal(0.0, 0.1e-6, b.shape)
    return CalibrationData(t_s=np.arange(n, dtype=float), b_T=b, gravity_dir=np.tile([0.0, 0.0, -1.0], (n, 1)),
                           b_earth_total_T=50e-6, inclination_rad=np.radians(65.0), declination_rad=0.0)


def test_as_logged_accepts_a_calibrated_field_and_refuses_a_raw_one():
    assert AsLoggedCalibrator().fit(_field_drive(np.zeros(3))).result_.status == "ok"
    res = AsLoggedCalibrator().fit(_field_drive(np.array([15e-6, 0.0, 0.0]))).result_
    assert res.status == "refused" and "not a calibrated field" in res.reason


def _calibrated_log(log, scored_scale: float, cut: float):
    """``log`` with the field an OS would log if it calibrated perfectly (the Earth field in the
    phone frame plus the sensor noise), times ``scored_scale`` from the share ``cut`` of the time
    on: an OS calibration that stops holding after the cut."""
    t = log.mag.t_s
    b = np.asarray(log.truth["b_earth_phone_T"]) + np.random.default_rng(1).normal(0.0, 0.1e-6, (len(t), 3))
    b[t >= t[0] + cut * (t[-1] - t[0])] *= scored_scale
    mag = Stream("mag", {**log.mag.columns, "b_T": b}, labels=log.mag.labels)
    return SensorLog(mag=mag, acc=log.acc, gyro=log.gyro, gnss=log.gnss, truth=log.truth, constants=log.constants,
                     metadata=log.metadata)


def test_os_field_is_checked_where_it_is_scored(sim_log):
    """os_aligned passes the OS's field through, so its premise (the field is calibrated) is
    checked on the scored part as well as on the training part: a field that holds scores
    (measured 1.7° against the truth: the rotation from 42 course values in a circle); the same
    log whose scored part reads 0.6 of the field (its training part unchanged and accepted) is
    refused, naming the scored part's magnitude."""
    kw = dict(methods="os_aligned", tilt="truth", train_fraction=0.7)  # 42 s: 42 course values
    good = evaluate_log(_calibrated_log(sim_log, 1.0, 0.7), **kw).methods["os_aligned"]
    assert good.status == "ok" and np.degrees(good.heading_rmse_rad) < 3.0
    assert good.details["scored_part_field_radius_uT"] == pytest.approx(50.0, rel=0.01)
    bad = evaluate_log(_calibrated_log(sim_log, 0.6, 0.7), **kw).methods["os_aligned"]
    assert bad.status == "refused" and bad.heading_rmse_rad is None
    assert bad.reason.startswith("in the scored part the field as logged is not a calibrated one (median field "
                                 "magnitude 30.0") and "does not hold there" in bad.reason
    assert bad.result is not None and bad.result.usable  # the fit on the training part passed


def test_result_json_round_trip():
    res = EllipseCalibrator().fit(_field_drive(np.array([5e-6, -3e-6, 0.0]))).result_
    d = json.loads(json.dumps(result_to_dict("ellipse", res), allow_nan=False))
    back = result_from_dict(d)
    np.testing.assert_allclose(back.soft_iron_inv, res.soft_iron_inv)
    np.testing.assert_allclose(back.hard_iron_T, res.hard_iron_T)
    assert back.plane_axes == res.plane_axes
    assert FixedCalibrator(result=back).fit(_field_drive(np.zeros(3))).result_ is back
    with pytest.raises(InputError, match="was refused"):
        result_from_dict({**d, "status": "refused", "reason": "no ellipse"})
    with pytest.raises(InputError, match="not a result of"):
        result_from_dict({"method": "ellipse"})


def test_sensor_plane_fit_is_levelled_at_its_training_attitude():
    """A sensor tilted 20° about x: the rotation takes the mean gravity onto the plane's normal."""
    g = np.array([0.0, np.sin(np.radians(20)), -np.cos(np.radians(20))])
    res = CalibrationResult("ellipse", "ok", "", np.eye(3), np.zeros(3), plane_axes=(0, 1))
    assert sensor_plane_fit(res)
    R = plane_level_rotation((0, 1), np.tile(g, (5, 1)))
    np.testing.assert_allclose(R @ g, [0.0, 0.0, -1.0], atol=1e-12)
    S = np.eye(3)
    S[2, 2] = 0.9  # a fit that calibrates its third axis is not a sensor-plane one
    assert not sensor_plane_fit(CalibrationResult("magnitude", "ok", "", S, np.zeros(3), plane_axes=(0, 1)))


def test_sensorlogger_excerpt_no_ok_beyond_reason():
    """The 420 s Sensor Logger excerpt (its mount estimate is refused: the phone moved): every
    method that needs the mount is refused saying so, none is 'ok' above 20°, every refusal
    has a reason without 'nan'."""
    ev = evaluate_log(load_log(SENSORLOGGER_CSV), methods="all")
    for name, m in ev.methods.items():
        d = m.as_dict()
        assert not (d["status"] == "ok" and d["heading_rmse_deg"] is not None and d["heading_rmse_deg"] > 20), name
        if d["status"] == "refused":
            assert d["reason"] and "nan" not in d["reason"].lower(), name
    if ev.mount_estimate is not None and not ev.mount_estimate.usable:
        assert "needs the mount orientation" in ev.methods["ellipse"].reason or \
            ev.methods["ellipse"].result is None or not ev.methods["ellipse"].result.usable

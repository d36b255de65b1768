"""evaluate_log on small synthetic data: known parameters, train/test separation, refusals,
and a real log (GNSS-course reference)."""

from __future__ import annotations

import json

import numpy as np
import pytest

import vehiclemag.evaluation.evaluate as ev_mod
from tests._drives import circle_drive
from tests._io_data import SENSORLOGGER_CSV
from vehiclemag.estimation.calibration import EllipseCalibrator
from vehiclemag.sensing.earth_field import EarthField
from vehiclemag.errors import InputError
from vehiclemag.evaluation.evaluate import METRIC_KEYS, evaluate_log, noise_sigma_from_readings, resolve_methods
from vehiclemag.io import load_log
from vehiclemag.sensing.simulate import simulate

EF = EarthField.constant(50e-6, np.radians(12.0), np.radians(65.0))


@pytest.fixture(scope="module")
def level_log():
    """Free space, level circles (full rotations every ~24 s), AK09916 (its own gain, misalignment,
    offset and bias walk are the known parameters), 60 s at 100 Hz."""
    return simulate(None, "dashboard", circle_drive(n=6000, pitch_amp=0.0, roll_amp=0.0), "AK09916", seed=3,
                    earth_field=EF)


@pytest.fixture(scope="module")
def tilted_log():
    return simulate(None, "dashboard", circle_drive(n=12000, pitch_amp=0.03, roll_amp=0.02), "AK09916", seed=4,
                    earth_field=EF)


def test_synthetic_known_parameters_near_crlb(level_log):
    ev = evaluate_log(level_log, methods="ellipse,ellipse_algebraic,magnitude,paper,ellipsoid", tilt="truth")
    d = ev.as_dict()
    assert d["reference"] == "truth" and d["samples"] == ev.n_test
    e = d["methods"]["ellipse"]
    # noise floor σ/B_h ≈ 0.16 µT / 21 µT ≈ 0.43°; the rest is parameter estimation
    assert e["crlb_heading_rmse_deg"] == pytest.approx(0.43, rel=0.2)
    assert e["crlb_ratio"] < 1.3
    assert e["hard_iron_error_uT"] < 0.1  # ≈ 5× the CRLB centre sigma for 1,800 samples
    assert e["soft_iron_error_uT"] < 0.5
    assert d["methods"]["magnitude"]["crlb_ratio"] < 1.3
    assert d["methods"]["paper"]["heading_rmse_deg"] > e["heading_rmse_deg"]  # min/max is noisier
    assert d["methods"]["ellipsoid"]["status"] == "refused"
    assert all(v is None for k, v in d["methods"]["ellipsoid"].items() if k not in ("status", "reason"))


def test_tilt_compensation_accelerometer_vs_truth(tilted_log):
    """Pitch ±1.7°, roll ±1.1° oscillating on the circle (120 s): with the magnitude-constrained
    fit, tilt from the accelerometer (GNSS/gyro centripetal acceleration removed, 5 s low-pass,
    which attenuates this fast synthetic pitching) lies between the true attitude and a level
    assumption. (Measured: 2.0°, 2.7°, 3.8°; 2D fits on the tilted sensor plane are biased by
    the vertical field leaking into it, ≈ 1.9° even with the true attitude.)"""
    r = {t: evaluate_log(tilted_log, methods="magnitude", tilt=t).methods["magnitude"].heading_rmse_rad
         for t in ("truth", "accelerometer", "none")}
    assert np.degrees(r["truth"]) < 2.5
    assert r["truth"] < r["accelerometer"] < r["none"]


def test_train_test_separation(level_log):
    seen = []

    class Spy(EllipseCalibrator):
        def _fit(self, data):
            seen.append((data.t_s.min(), data.t_s.max(), data.n))
            return super()._fit(data)

    ev = evaluate_log(level_log, methods={"ellipse": Spy()}, train_fraction=0.4)
    (t_lo, t_hi, n), = seen
    assert t_hi < ev.t_split_s and n == ev.n_train
    assert ev.n_train + ev.n_test == len(level_log) and ev.samples == ev.n_test
    assert ev.t_split_s == pytest.approx(0.4 * (level_log.mag.t_s[-1] - level_log.mag.t_s[0]), abs=0.02)
    # readings of the test part do not change the fit: same parameter errors with the test part disturbed
    from vehiclemag.sensing.sensor_log import SensorLog, Stream

    b = np.array(level_log.mag["b_T"])
    b[level_log.mag.t_s >= ev.t_split_s] += 5e-6
    mag = Stream("mag", {"t_s": level_log.mag.t_s, "b_T": b, "saturated": level_log.mag["saturated"]})
    other = SensorLog(mag=mag, acc=level_log.acc, gyro=level_log.gyro, gnss=level_log.gnss, truth=level_log.truth,
                      constants=level_log.constants, metadata=level_log.metadata)
    ev2 = evaluate_log(other, methods="ellipse", train_fraction=0.4)
    assert ev2.methods["ellipse"].hard_iron_error_T == ev.methods["ellipse"].hard_iron_error_T
    assert ev2.methods["ellipse"].heading_rmse_rad != ev.methods["ellipse"].heading_rmse_rad


def test_online_is_causal(level_log):
    on = evaluate_log(level_log, methods="online", tilt="truth").methods["online"]
    assert on.status in ("ok", "flagged") and on.crlb_ratio < 3


def test_gnss_aided_affine_bound():
    """GNSS course at 1 Hz, interpolated on the circle between fixes (SensorLog.to_calibration_data):
    the fit uses every sample of the training part between two fixes. On a circle of constant rate
    the receiver's latency is a constant course offset the log cannot show (the estimate refuses), so
    the preset's latency is given."""
    from vehiclemag.sensing.sensors.presets import SUITES

    log = simulate(None, "dashboard", circle_drive(n=20000, pitch_amp=0.0, roll_amp=0.0), "AK09916", seed=5,
                   earth_field=EF)
    gn = evaluate_log(log, methods="gnss_aided", train_fraction=0.5, tilt="truth",
                      gnss_latency=SUITES["AK09916"].gnss.latency_s).methods["gnss_aided"]
    assert gn.param_set == "affine" and gn.status in ("ok", "flagged"), gn.reason
    assert gn.result.params["n_used"] >= 9900  # the interpolated course, not only the fix instants
    assert np.degrees(gn.heading_rmse_rad) < 2.0 and gn.hard_iron_error_T < 2e-6
    assert np.isfinite(gn.crlb_ratio) and gn.crlb_ratio < 3


def test_refusal_never_crashes():
    """Too short to cover the headings: everything refuses, metrics null."""
    log = simulate(None, "dashboard", circle_drive(n=400, pitch_amp=0.0, roll_amp=0.0), "AK09916", seed=1,
                   earth_field=EF)
    d = evaluate_log(log).as_dict()
    for name, m in d["methods"].items():
        assert tuple(m) == METRIC_KEYS
        if m["status"] == "refused":
            assert m["reason"] and m["heading_rmse_deg"] is None
    assert d["methods"]["paper"]["status"] == "refused"
    json.dumps(d, allow_nan=False)


def test_bad_arguments(level_log):
    with pytest.raises(InputError, match="unknown method"):
        resolve_methods("ellipse,nope")
    with pytest.raises(InputError, match="train_fraction"):
        evaluate_log(level_log, train_fraction=1.0)
    assert resolve_methods("all") == ev_mod.DEFAULT_METHODS
    assert resolve_methods(["paper", "paper"]) == ("paper",)


def test_noise_from_readings(level_log):
    spec = ev_mod.noise_sigma_from_metadata(level_log)
    est = noise_sigma_from_readings(level_log.mag["b_T"])
    assert est == pytest.approx(spec, rel=0.25)


def test_real_log_gnss_course_reference():
    """The shared Sensor Logger excerpt (1 Hz, 420 s, OS-calibrated field): it runs and scores
    against the GNSS course; no accuracy gate. With 30 % for training (123 s, 58 % heading
    coverage) every sensor-frame fit refuses, and os_aligned (the OS's field as logged), which
    passes its checks on the training part (|b| 44 µT against the model's 50.7 µT), is refused
    on the scored part, whose field as logged has a median |b| of 34 µT (33 % off: the OS's
    calibration does not hold there; scored, it had been 23.3° flagged); with 60 % the fits
    that pass their own checks are refused for the OS's recalibration step at t = 22 s in their
    training part (a fixed calibration across it is wrong on one side)."""
    log = load_log(SENSORLOGGER_CSV)
    ev = evaluate_log(log)
    d = ev.as_dict()
    assert d["reference"] == "gnss_course" and d["samples"] > 50
    assert any("mount orientation" in n for n in ev.notes)
    assert any("IGRF" in n for n in ev.notes)
    for m in d["methods"].values():
        assert m["hard_iron_error_uT"] is None and m["soft_iron_error_uT"] is None
    assert ev.noise_source.startswith("estimated")
    json.dumps(ev.as_dict(details=True), allow_nan=False)
    # the scored headings are the gated GNSS fixes of each part, matched to magnetometer samples
    for name, m in ev.methods.items():
        h = m.headings
        if h is None:
            assert m.heading_rmse_rad is None, name
            continue
        assert h.causal == (name == "online"), name
        assert h.test.sum() == d["samples"] and (~h.test).sum() > 0
        assert (h.t_s[h.test] >= ev.t_split_s).all() and (h.t_s[~h.test] < ev.t_split_s).all()
    assert all(m.heading_rmse_rad is None for m in ev.methods.values())
    osa = ev.methods["os_aligned"]
    assert osa.status == "refused" and osa.reason.startswith("in the scored part the field as logged is not a "
                                                             "calibrated one (median field magnitude 3")
    assert 30 < osa.details["scored_part_field_radius_uT"] < 38
    ev6 = evaluate_log(log, train_fraction=0.6)
    assert all(m.heading_rmse_rad is None for m in ev6.methods.values())
    across = [n for n, m in ev6.methods.items() if m.reason.startswith("the OS recalibrated the field 1 times")]
    assert across and all("wrong on one side" in ev6.methods[n].reason for n in across)

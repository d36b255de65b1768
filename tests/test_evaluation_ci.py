"""CI checks on calibration accuracy: every method on the fixed simulated drive
(:mod:`vehiclemag.drive.reference_drive`: hatchback, dashboard, calibration loops then town,
AK09916, seed 1, 240 s), calibrated on the first 30 % and scored on the rest."""

from __future__ import annotations

import json

import pytest

from vehiclemag.apps.cli import main
from vehiclemag.evaluation.evaluate import DEFAULT_METHODS, METRIC_KEYS, evaluate_log


@pytest.fixture(scope="module")
def evaluation(reference_drive_log):
    return evaluate_log(reference_drive_log, methods="all", train_fraction=0.3)


# The accuracy gate: best heading RMSE <= 1.0° and <= 1.5x its CRLB. Measured (docs/validation.md,
# "Calibrators on data with known parameters"): best = gyro_aligned (the gyroscope links the
# sample headings, the GNSS course fixes their offset) with the accelerometer-and-gyroscope tilt
# filter, 0.61° = 1.14x its 0.53° CRLB; gnss_aligned (magnetometer-only shape) 0.81° = 1.53x. With
# the accelerometer low-pass tilt and magnetometer-only shapes the best is 1.12° = 2.1x
# (docs/studies/fixed-drive-accuracy.md): the gate needs the gyroscope in both.
def test_best_method_within_gate(evaluation):
    best = evaluation.methods[evaluation.best()]
    assert evaluation.best() == "gyro_aligned"
    assert best.as_dict()["heading_rmse_deg"] <= 1.0
    assert best.crlb_ratio <= 1.5


def test_aligned_method_within_gate_with_true_tilt(reference_drive_log):
    # not the gate (that uses the accelerometer): the calibration itself, with the tilt known
    ev = evaluate_log(reference_drive_log, methods="magnitude,gnss_aligned", train_fraction=0.3, tilt="truth")
    m = ev.methods["gnss_aligned"]
    assert ev.best() == "gnss_aligned"
    assert m.as_dict()["heading_rmse_deg"] <= 1.0 and m.crlb_ratio <= 1.5


def test_all_methods_reported_with_contract(evaluation):
    d = evaluation.as_dict()
    assert d["reference"] == "truth" and d["samples"] == evaluation.n_test > 10_000
    assert list(d["methods"]) == list(DEFAULT_METHODS)
    for name, m in d["methods"].items():
        assert tuple(m) == METRIC_KEYS, name
        if m["status"] == "refused":
            assert m["reason"] and m["heading_rmse_deg"] is None and m["crlb_ratio"] is None
        else:
            assert m["heading_rmse_deg"] > 0 and m["crlb_heading_rmse_deg"] > 0
            assert m["hard_iron_error_uT"] is not None and m["soft_iron_error_uT"] is not None
    json.dumps(d, allow_nan=False)


def test_paper_method_scored_not_gated(evaluation):
    m = evaluation.methods["paper"].as_dict()
    assert m["status"] in ("ok", "flagged")
    assert m["heading_rmse_deg"] is not None and m["crlb_ratio"] is not None


def test_ellipsoid_refuses_planar_drive(evaluation):
    m = evaluation.methods["ellipsoid"]
    assert m.status == "refused" and "planar" in m.reason
    assert m.heading_rmse_rad is None


def test_known_mount_and_tilt_reported(evaluation):
    det = evaluation.details()
    assert det["mount"].startswith("known")
    assert "accelerometer" in det["tilt"] and det["noise_source"].startswith("sensor spec")
    assert 0.1 < det["noise_sigma_uT"] < 0.3  # AK09916: 1 LSB (0.15 µT) rms + quantization


def test_evaluate_cli_json(reference_drive_path, capsys):
    assert main(["evaluate", str(reference_drive_path), "--json", "--methods", "paper,ellipsoid,magnitude"]) == 0
    out = capsys.readouterr().out
    assert out.count("\n") == 1
    d = json.loads(out)
    assert set(d) == {"reference", "samples", "methods"} and d["reference"] == "truth"
    assert list(d["methods"]) == ["paper", "ellipsoid", "magnitude"]
    for m in d["methods"].values():
        assert tuple(m) == METRIC_KEYS
    assert d["methods"]["ellipsoid"]["status"] == "refused"


def test_calibrate_cli(reference_drive_path, tmp_path, capsys):
    out = tmp_path / "r.json"
    assert main(["calibrate", str(reference_drive_path), "--method", "ellipse", "--out", str(out), "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d == json.loads(out.read_text())
    assert d["method"] == "ellipse" and d["status"] in ("ok", "flagged")
    assert len(d["soft_iron_inv"]) == 3 and len(d["hard_iron_uT"]) == 3 and d["diagnostics"]["n_samples"] > 0
    assert main(["calibrate", str(reference_drive_path), "--method", "ellipsoid", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["status"] == "refused" and d["soft_iron_inv"] is None and d["reason"]

"""Android/iOS whitespace text recordings (tests/data/tyrex-smartphone-calibration), and the
Android OS's own hard-iron estimate reproduced by our 3D fits."""

from __future__ import annotations

import shutil

import numpy as np
import pytest

from tests._io_data import ANDROID_DIR, IOS_DIR, copy_with
from vehiclemag.estimation.calibration import EllipsoidCalibrator, MagnitudeCalibrator
from vehiclemag.errors import InputError
from vehiclemag.io.android_text import load_android_text, load_ios_text


@pytest.fixture(scope="module")
def android():
    return load_android_text(ANDROID_DIR)


def test_android_streams(android):
    log = android
    assert len(log.mag) == 1391 and len(log.acc) == 600 and len(log.gyro) == 600
    # first line of magnetometer.txt, by hand
    np.testing.assert_allclose(log.mag.t_s[0], 0.594995744)
    np.testing.assert_allclose(log.mag["b_T"][0], np.array([80.60455, -91.46271, 375.7431]) * 1e-6)
    np.testing.assert_allclose(log.mag["os_bias_T"][0], np.array([57.77246, -73.66943, 411.0855]) * 1e-6)
    np.testing.assert_allclose(log.gyro["os_drift_radps"][0], [0.013229372, 0.0019378662, 0.07392883])
    # the session starts face up: the specific force points up, ~9.8 m/s² on z
    assert 9.0 < log.acc["f_mps2"][:50, 2].mean() < 10.5
    assert log.metadata["properties"]["Device.Model"] == "Nexus 5"
    assert log.metadata["ignored_files"] == []
    # loading from the magnetometer file itself gives the same log
    assert load_android_text(ANDROID_DIR / "magnetometer.txt") == log


# The OS's hard-iron estimate (bias_x/y/z) is adaptive: over these 28 s it takes 15 values
# spanning 3.6 µT in x (0.8 and 1.3 µT in y, z). Our fits use the whole session at once, so we
# compare with the OS's median estimate (tolerance 1 µT, a third of the OS's own wander; measured
# 0.17 µT for 'sym') and with every per-sample OS estimate (tolerance 3 µT, the OS's range;
# measured at most 2.3 µT). For scale: the field radius is ~47 µT and the bias ~420 µT.
@pytest.mark.parametrize("model", ["sym", "auto"])
def test_android_os_bias_reproduced_by_ellipsoid(android, model):
    data = android.to_calibration_data()
    res = EllipsoidCalibrator(model=model, scale_to_model=False).fit(data).result_
    assert res.status == "ok", res.reason
    os_bias = android.mag["os_bias_T"]
    assert np.linalg.norm(res.hard_iron_T - np.median(os_bias, axis=0)) < 1.0e-6
    assert np.linalg.norm(res.hard_iron_T - os_bias, axis=1).max() < 3.0e-6
    # the corrected field is a sphere to within the OS's own result: |b - os_bias| is 47.2 ± 1.4 µT
    r = np.linalg.norm(res.apply(android.mag["b_T"]), axis=1)
    assert abs(r.mean() - np.linalg.norm(android.mag["b_T"] - os_bias, axis=1).mean()) < 1.0e-6


def test_android_os_bias_reproduced_by_magnitude_fit(android):
    # site field unknown (Inria, Grenoble area, IGRF ~47 µT): use the OS-corrected mean radius
    radius = float(np.linalg.norm(android.mag["b_T"] - android.mag["os_bias_T"], axis=1).mean())
    res = MagnitudeCalibrator().fit(android.to_calibration_data(b_earth_total_T=radius)).result_
    assert res.usable, res.reason
    assert np.linalg.norm(res.hard_iron_T - np.median(android.mag["os_bias_T"], axis=0)) < 1.0e-6


def test_ios_streams():
    raw = load_ios_text(IOS_DIR)
    assert len(raw.mag) == 400 and len(raw.acc) == 300 and len(raw.gyro) == 300
    # BootTime = 126298.5332 subtracted; first magnetometer line 126298.6510 76.1414 176.9168 -587.8793
    np.testing.assert_allclose(raw.mag.t_s[0], 126298.6510 - 126298.5332)
    np.testing.assert_allclose(raw.mag["b_T"][0], np.array([76.1414, 176.9168, -587.8793]) * 1e-6)
    # Core Motion reports -1 g on z face up; the log holds Android's specific force (+9.8 on z)
    np.testing.assert_allclose(raw.acc["f_mps2"][0], -9.80665 * np.array([0.0898, -0.2615, -0.9317]))
    assert 8.5 < raw.acc["f_mps2"][:50, 2].mean() < 11.0
    cal = load_ios_text(IOS_DIR, mag="os_calibrated")
    assert len(cal.mag) == 400 and "os_accuracy" in cal.mag
    np.testing.assert_allclose(cal.mag["b_T"][0], np.array([-11.0683, -31.1154, -35.5834]) * 1e-6)
    assert "OS-calibrated" in cal.metadata["mag_source"]
    assert raw.metadata["ignored_files"] == ["magnetometer-calibrated.txt"]


@pytest.fixture
def android_copy(tmp_path):
    d = tmp_path / "rec"
    shutil.copytree(ANDROID_DIR, d)
    return d


@pytest.mark.parametrize("file, line, edit, match", [
    ("magnetometer.txt", 20, lambda s: s.replace(s.split()[2], "x1.5", 1), r"line 20, column 'y': 'x1.5' is not a number"),
    ("magnetometer.txt", 30, lambda s: " ".join(s.split()[:6]) + "\n", r"line 30: 6 fields, expected 7"),
    ("magnetometer.txt", 40, lambda s: "0.5 " + " ".join(s.split()[1:]) + "\n",
     r"line 40, column 't \(column 1\)'.*strictly increasing"),
    ("accelerometer.txt", 50, lambda s: s.replace(s.split()[3], "inf"), r"accelerometer.txt: line 50, column 'z'"),
    ("gyroscope.txt", 60, lambda s: " ".join(s.split()[:4]) + "\n", r"gyroscope.txt: line 60: 4 fields, expected 7"),
])
def test_android_bad_input(android_copy, file, line, edit, match):
    copy_with(ANDROID_DIR / file, android_copy / file, line, edit)
    with pytest.raises(InputError, match=match) as err:
        load_android_text(android_copy)
    assert file in str(err.value)


def test_android_missing_magnetometer(tmp_path):
    with pytest.raises(InputError, match=r"no magnetometer.txt"):
        load_android_text(tmp_path)


def test_ios_needs_boot_time(tmp_path):
    d = tmp_path / "ios"
    shutil.copytree(IOS_DIR, d)
    (d / "description.txt").write_text("[Time]\nStart = 1\n")
    with pytest.raises(InputError, match=r"description.txt: no 'BootTime'"):
        load_ios_text(d)
    with pytest.raises(InputError, match=r"mag='both'"):
        load_ios_text(IOS_DIR, mag="both")

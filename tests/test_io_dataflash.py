"""ArduPilot DataFlash importer on .bin logs written by the minimal DataFlash writer of tests/_robotics_logs.py."""

from __future__ import annotations

import shutil

import numpy as np
import pytest

from tests._robotics_logs import R_BODY_FROM_FRD, DataFlashWriter, frd_drive, real_like, write_dataflash
from vehiclemag.errors import InputError
from vehiclemag.io import detect_format, load_log


@pytest.fixture(scope="module")
def ref():
    return real_like(frd_drive(n=400))


def test_round_trip_offsets_and_detection(ref, tmp_path):
    p = write_dataflash(ref, tmp_path / "a.bin", offsets_mG=(250, -120, 400))
    renamed = shutil.copy(p, tmp_path / "00000042.dat")
    assert detect_format(renamed) == "dataflash"
    log = load_log(renamed)
    for name in ("mag", "acc", "gyro", "gnss"):
        for key in getattr(ref, name).columns:
            np.testing.assert_allclose(np.asarray(getattr(log, name)[key], float),
                                       np.asarray(getattr(ref, name)[key], float), rtol=2e-7, atol=1e-12,
                                       err_msg=f"{name}.{key}")
    np.testing.assert_array_equal(log.constants["R_body_from_phone"], R_BODY_FROM_FRD)
    cal = log.metadata["autopilot_calibration"]["calibrations"]["0"]
    assert cal["hard_iron_uT"] == pytest.approx([-25.0, 12.0, -40.0])
    assert log.metadata["t0_utc"].startswith("2025-06-15T")
    calibrated = load_log(p, options={"mag": "calibrated"})
    np.testing.assert_allclose(calibrated.mag["b_T"] - log.mag["b_T"], np.broadcast_to([25e-6, -12e-6, 40e-6],
                                                                                          log.mag["b_T"].shape),
                               atol=1e-12)


def _log_with(records, params):
    w = DataFlashWriter()
    for name, value in params.items():
        w.write("PARM", 1000, name, float(value))
    for rec in records:
        w.write(*rec)
    return bytes(w.out)


def test_raw_field_recovered_through_matrix_scale_and_motor(tmp_path):
    rng = np.random.default_rng(1)
    raw_mG = rng.uniform(-400, 400, (200, 3))
    ofs = np.array([120.0, -80.0, 35.0])
    dia, odi, scale = np.array([1.05, 0.96, 1.01]), np.array([0.02, -0.01, 0.03]), 1.03
    M = np.array([[dia[0], odi[0], odi[1]], [odi[0], dia[1], odi[2]], [odi[1], odi[2], dia[2]]])
    mot = np.array([3.0, -2.0, 5.0])
    logged = np.round((scale * (raw_mG + ofs)) @ M.T + mot)  # ArduPilot: M s (raw + ofs) + mot, int16 mG
    params = {f"COMPASS_{k}_{a}": v for k, vec in (("OFS", ofs), ("DIA", dia), ("ODI", odi))
              for a, v in zip("XYZ", vec)}
    params["COMPASS_SCALE"] = scale
    recs = [("MAG", 10_000 + 20_000 * i, 0, *map(int, logged[i]), *map(int, ofs), *map(int, mot), 1, 0)
            for i in range(len(raw_mG))]
    p = tmp_path / "m.bin"
    p.write_bytes(_log_with(recs, params))
    log = load_log(p)
    # the logged field is rounded to 1 mG: the recovered raw field is within ||(sM)^-1||_inf / 2 mG
    bound = np.abs(np.linalg.inv(scale * M)).sum(axis=1).max() * 0.5 * 1e-7
    assert np.abs(log.mag["b_T"] - raw_mG * 1e-7).max() <= bound + 1e-12
    cal = log.metadata["autopilot_calibration"]["calibrations"]["0"]
    np.testing.assert_allclose(cal["soft_iron_inv"], scale * M, rtol=1e-6)
    assert log.acc is None and log.gnss is None


def test_parameter_change_during_the_log(tmp_path):
    recs = [("MAG", 10_000, 0, 100, 0, 0, 10, 0, 0, 0, 0, 0, 1, 0),
            ("PARM", 15_000, "COMPASS_OFS_X", 30.0),
            ("MAG", 20_000, 0, 130, 0, 0, 30, 0, 0, 0, 0, 0, 1, 0)]
    p = tmp_path / "c.bin"
    p.write_bytes(_log_with(recs, {"COMPASS_OFS_X": 10, "COMPASS_OFS_Y": 0, "COMPASS_OFS_Z": 0}))
    log = load_log(p)
    np.testing.assert_allclose(log.mag["b_T"][:, 0], [90e-7, 100e-7])  # MagX - OfsX with the offsets in use
    assert log.metadata["autopilot_calibration"]["changes_during_log"] == [
        {"TimeUS": 15_000, "name": "COMPASS_OFS_X", "value": 30.0}]
    assert log.metadata["autopilot_calibration"]["calibrations"]["0"]["offsets_mG"] == [10.0, 0.0, 0.0]


def test_instances_and_errors(tmp_path):
    recs = [("MAG", 10_000 * (i + 1), inst, 100 + inst, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0)
            for i in range(5) for inst in (0, 1)]
    p = tmp_path / "i.bin"
    p.write_bytes(_log_with(recs, {"COMPASS_OFS2_X": 0, "COMPASS_OFS2_Y": 0, "COMPASS_OFS2_Z": 0}))
    with pytest.raises(InputError, match=r"no COMPASS_OFS_X parameter before MAG sample 0.*--topic mag=calibrated"):
        load_log(p)
    assert load_log(p, options={"mag": "calibrated"}).mag["b_T"][0, 0] == pytest.approx(100e-7)
    log = load_log(p, options={"instance": "1"})
    assert len(log) == 5 and log.mag["b_T"][0, 0] == pytest.approx(101e-7)
    with pytest.raises(InputError, match=r"no MAG messages of instance 2"):
        load_log(p, options={"instance": "2", "mag": "calibrated"})
    with pytest.raises(InputError, match=r"--topic mag='corrected', expected one of raw, calibrated"):
        load_log(p, options={"mag": "corrected"})
    q = tmp_path / "nomag.bin"
    q.write_bytes(_log_with([], {"COMPASS_OFS_X": 0}))
    with pytest.raises(InputError, match=r"no MAG messages \(the magnetometer\); messages read: \['PARM'\]"):
        load_log(q)
    (tmp_path / "t.bin").write_bytes(b"\xfe\x09" + bytes(30))
    with pytest.raises(InputError, match="does not start with an FMT record"):
        load_log(tmp_path / "t.bin", format="dataflash")

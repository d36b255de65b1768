"""TOML-mapped CSV importer: the QMC5883L module (tests/data/qmc5883l-calibration), the authors'
soft/hard-iron result reproduced, and mapping/CSV errors."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from tests._io_data import QMC_CSV, QMC_PARAMS, QMC_TOML, copy_with
from vehiclemag.estimation.calibration import EllipsoidCalibrator
from vehiclemag.errors import InputError
from vehiclemag.io.csv_mapping import load_mapped_csv, read_mapping

T_PER_COUNT = 1e-4 / 3000.0  # the scale in qmc5883l.toml (±8 G range)


@pytest.fixture(scope="module")
def qmc():
    return load_mapped_csv(QMC_CSV, QMC_TOML)


def test_qmc_parse(qmc):
    assert len(qmc) == 2843 and qmc.acc is None and qmc.gnss is None
    np.testing.assert_allclose(qmc.mag["b_T"][0], np.array([6242, 980, 3872]) * T_PER_COUNT)
    np.testing.assert_allclose(np.diff(qmc.mag.t_s), 1 / 6.25)
    assert qmc.metadata["mapping"]["sensor"] == "QMC5883L"


def _reference():
    p = np.loadtxt(QMC_PARAMS)
    A, B = p[:9].reshape(3, 3), p[9:]
    return A, B


# Like with like. The authors' result is calibrated = A @ raw + B with |calibrated| = 1 (raw in
# counts; a Dorveaux-style iterative fit). So their hard iron is c = -A⁻¹B [counts] and their
# ellipsoid (raw - c)ᵀ AᵀA (raw - c) = 1. A is a general 3×3 matrix: only AᵀA (the ellipsoid's
# shape) is determined by magnitude data, its rotation is not, so we compare c and AᵀA.
# Our 'sym' ellipsoid: corrected = S (b - c) with |corrected| = r, i.e. M = SᵀS / r² [1/T²],
# converted to counts with the mapping's scale. Tolerances: centre within 20 counts (measured 10;
# the ellipsoid's semi-axes are 1607, 1083 and 739 counts, so 20 counts is 1.2–2.7 % of them),
# ‖M - AᵀA‖/‖AᵀA‖ < 6 % (measured 3.7 %), semi-axes within 3 % (measured ≤ 1.8 %). The two
# estimators differ (algebraic total least squares vs their iterative fit) and the data are the
# 'noisy' file with |calibrated| = 1 ± 0.06, decimated 8×; closer agreement is not expected.
def test_qmc_reference_reproduced_by_ellipsoid(qmc):
    A, B = _reference()
    c_ref = -np.linalg.solve(A, B)
    m_ref = A.T @ A
    res = EllipsoidCalibrator(model="sym", scale_to_model=False).fit(qmc.to_calibration_data()).result_
    assert res.status == "ok", res.reason
    c = res.hard_iron_T / T_PER_COUNT
    assert np.linalg.norm(c - c_ref) < 20.0
    r = res.params["fitted_radius_T"]
    m = res.soft_iron_inv.T @ res.soft_iron_inv / r**2 * T_PER_COUNT**2
    assert np.linalg.norm(m - m_ref) / np.linalg.norm(m_ref) < 0.06
    axes, axes_ref = (1 / np.sqrt(np.linalg.eigvalsh(x)) for x in (m, m_ref))
    np.testing.assert_allclose(axes, axes_ref, rtol=0.03)
    # their calibration applied to the excerpt: |A raw + B| = 1 within a few %
    raw = qmc.mag["b_T"] / T_PER_COUNT
    assert abs(np.linalg.norm(raw @ A.T + B, axis=1).mean() - 1) < 0.01


def _write(tmp_path, text, name="m.toml"):
    p = tmp_path / name
    p.write_text(text)
    return p


_BASE = """
[file]
delimiter = ","
[time]
column = "t"
unit = "{tunit}"
[mag]
columns = ["bx", "by", "bz"]
unit = "{munit}"
[acc]
columns = ["ax", "ay", "az"]
unit = "g"
convention = "gravity"
[gnss]
longitude = "lon"
latitude = "lat"
speed = "v"
speed_unit = "kmh"
course = "cog"
course_unit = "rad"
[mount]
R_body_from_phone_zyx_deg = [90.0, 0.0, 10.0]
"""


def _csv(tmp_path, times):
    rows = ["t,bx,by,bz,ax,ay,az,lon,lat,v,cog"]
    for k, t in enumerate(times):
        gnss = f"2.35,48.85,{36 * k},0.5" if k % 2 == 0 else ",,,"
        rows.append(f"{t},0.2,-0.1,0.4,0,0,-1,{gnss}")
    p = tmp_path / "log.csv"
    p.write_text("\n".join(rows) + "\n")
    return p


@pytest.mark.parametrize("tunit, times, expect", [
    ("s", ["0", "0.5", "1.0", "1.5"], [0, 0.5, 1.0, 1.5]),
    ("ms", ["1000", "1500", "2000", "2500"], [1.0, 1.5, 2.0, 2.5]),
    ("ns", ["1000000000", "1500000000", "2000000000", "2500000000"], [1.0, 1.5, 2.0, 2.5]),
    ("iso", ["2024-01-01T00:00:00Z", "2024-01-01T00:00:00.5Z", "2024-01-01T00:00:01Z",
             "2024-01-01T00:00:01.5Z"], [0, 0.5, 1.0, 1.5]),
])
def test_generic_mapping_units(tmp_path, tunit, times, expect):
    log = load_mapped_csv(_csv(tmp_path, times), _write(tmp_path, _BASE.format(tunit=tunit, munit="gauss")))
    np.testing.assert_allclose(log.mag.t_s, expect)
    np.testing.assert_allclose(log.mag["b_T"][0], [2e-5, -1e-5, 4e-5])  # gauss -> T
    np.testing.assert_allclose(log.acc["f_mps2"][0], [0, 0, 9.80665])  # Core Motion sign flipped
    g = log.gnss
    np.testing.assert_array_equal(g["fix"], [True, False, True, False])
    np.testing.assert_allclose(g["speed_mps"][[0, 2]], [0.0, 20.0])  # 72 km/h
    np.testing.assert_allclose(g["course_rad"][0], 0.5)
    assert np.isnan(g["lon_deg"][1])
    R = log.constants["R_body_from_phone"]
    np.testing.assert_allclose(R, Rotation.from_euler("ZYX", [90, 0, 10], degrees=True).as_matrix())
    if tunit == "iso":
        assert log.metadata["t0_utc"].startswith("2024-01-01T00:00:00")


@pytest.mark.parametrize("edit, match", [
    (lambda s: s.replace('unit = "gauss"', 'unit = "furlong"'), r"\[mag\].*unknown field unit 'furlong'"),
    (lambda s: s.replace('unit = "s"', 'unit = "fortnight"'), r"\[time\].*unknown time unit 'fortnight'"),
    (lambda s: s.replace("[mount]", "[mount]\nyaw_deg = 3"), r"unknown key 'yaw_deg' in \[mount\]"),
    (lambda s: s + "\n[magnetometer]\nx = 1\n", r"unknown section/key 'magnetometer'"),
    (lambda s: s.replace('course_unit = "rad"', ""), r"\[gnss\]: missing key 'course_unit'"),
    (lambda s: s.replace('unit = "gauss"', 'unit = "counts"'), r"\[mag\]: missing key 'scale'"),
    (lambda s: s.replace("[90.0, 0.0, 10.0]", "[90.0, 0.0]"), r"R_body_from_phone_zyx_deg must be 3"),
    (lambda s: s.replace('columns = ["bx", "by", "bz"]', 'columns = ["bx", "by"]'), r"'columns' must be 3"),
    (lambda s: s.replace("[time]", "[time]\nrate_hz = 10"), r"exactly one of 'column' or 'rate_hz'"),
    (lambda s: s + "\nnot toml ===", r"not valid TOML"),
])
def test_mapping_errors_name_file_and_key(tmp_path, edit, match):
    m = _write(tmp_path, edit(_BASE.format(tunit="s", munit="gauss")))
    with pytest.raises(InputError, match=match) as err:
        read_mapping(m)
    assert "m.toml" in str(err.value)


@pytest.mark.parametrize("line, edit, match", [
    (3, lambda s: s.replace("0.2", "zero", 1), r"log.csv: line 3, column 'bx': 'zero' is not a number"),
    (4, lambda s: "0.2" + s[s.index(","):], r"log.csv: line 4, column 't'.*non-decreasing"),
    (2, lambda s: s.replace("2.35,48.85", "2.35,", 1), r"line 2, column\(s\) \['lat'\]: empty while"),
    (2, lambda s: s.replace("2.35,48.85", "2.35,98.5", 1), r"line 2, columns 'lon'/'lat'.*not a position"),
])
def test_csv_errors_name_line_and_column(tmp_path, line, edit, match):
    src = _csv(tmp_path, ["0", "0.5", "1.0", "1.5"])
    bad = copy_with(src, tmp_path / "log.csv", line, edit)
    with pytest.raises(InputError, match=match):
        load_mapped_csv(bad, _write(tmp_path, _BASE.format(tunit="s", munit="gauss")))


def test_missing_mapped_column(tmp_path):
    src = _csv(tmp_path, ["0", "0.5", "1.0", "1.5"])
    m = _write(tmp_path, _BASE.format(tunit="s", munit="gauss").replace('"bz"', '"b_z"'))
    with pytest.raises(InputError, match=r"log.csv: missing column\(s\) \['b_z'\] \(named by \(mapping m.toml\)\)"):
        load_mapped_csv(src, m)


def test_qmc_non_numeric_count(tmp_path):
    bad = copy_with(QMC_CSV, tmp_path / "q.csv", 10, lambda s: s.replace(",", ",--,", 1).replace(",--,", ",-", 1)
                    .replace(",-", ",x", 1))
    with pytest.raises(InputError, match=r"q.csv: line 10, column 'my': 'x"):
        load_mapped_csv(bad, QMC_TOML)


def test_unix_epoch_and_fix_column(tmp_path):
    """``epoch = "unix"``: the clock starts at the first row and ``t0_utc`` is its date;
    ``[gnss] fix``: rows flagged 0 carry interpolated GNSS values and are left out."""
    rows = ["t,bx,by,bz,ax,ay,az,lon,lat,v,cog,f"]
    for k in range(4):
        rows.append(f"{1729636709.0 + 0.5 * k},0.2,-0.1,0.4,0,0,-1,2.35,48.85,{36 * k},0.5,{1 - k % 2}")
    (tmp_path / "log.csv").write_text("\n".join(rows) + "\n")
    text = _BASE.format(tunit="s", munit="gauss").replace('unit = "s"', 'unit = "s"\nepoch = "unix"')
    text = text.replace('course_unit = "rad"', 'course_unit = "rad"\nfix = "f"')
    log = load_mapped_csv(tmp_path / "log.csv", _write(tmp_path, text))
    np.testing.assert_allclose(log.mag.t_s, [0, 0.5, 1.0, 1.5])
    assert log.metadata["t0_utc"].startswith("2024-10-22T22:38:29")
    np.testing.assert_allclose(log.gnss.t_s, [0.0, 1.0])
    assert log.metadata["gnss_rows_between_fixes"] == 2


def test_t0_utc_key_dates_a_relative_clock(tmp_path):
    text = _BASE.format(tunit="s", munit="gauss").replace('unit = "s"', 'unit = "s"\nt0_utc = "2019-02-28T02:24:00"')
    log = load_mapped_csv(_csv(tmp_path, ["0", "0.5", "1.0", "1.5"]), _write(tmp_path, text))
    assert log.metadata["t0_utc"] == "2019-02-28T02:24:00+00:00"
    bad = text.replace("2019-02-28T02:24:00", "last winter")
    with pytest.raises(InputError, match=r"\[time\] t0_utc: 'last winter' is not an ISO 8601"):
        read_mapping(_write(tmp_path, bad, "bad.toml"))

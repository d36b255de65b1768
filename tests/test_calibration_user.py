"""Users' calibrators in their three forms (class, function, external program), on data with known
parameters: the map they return is applied exactly like a built-in's, and every way a user's code can
go wrong (raises, wrong shapes, NaN, singular map, crash, time limit, no or bad result file) is a
refusal naming the calibrator and the fault, never an exception out of fit or a silent "ok"."""

from __future__ import annotations

import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

from _synthetic import make_drive
from vehiclemag.errors import InputError
from vehiclemag.estimation.calibration.external import ExternalCalibrator
from vehiclemag.estimation.calibration.user import FunctionCalibrator, load_calibrator
from vehiclemag.evaluation.evaluate import make_calibrator

REPO = Path(__file__).resolve().parents[1]
C_SOURCE = REPO / "examples" / "calibrators" / "level_circle.c"
HARD_IRON_T = np.array([12e-6, -7e-6, 3e-6])


def _flat_drive(seed=3):
    rng = np.random.default_rng(seed)
    return make_drive(rng, n=2000, hard_iron_T=HARD_IRON_T, sigma_T=0.05e-6)


def _sphere_fit(b_T, data):
    """Linear least-squares sphere centre (the 3D readings of make_drive span a circle only, so
    only the in-plane centre is meaningful; the test checks those two components)."""
    A = np.column_stack([2 * b_T[:, :2], np.ones(len(b_T))])
    x, *_ = np.linalg.lstsq(A, (b_T[:, :2] ** 2).sum(axis=1), rcond=None)
    c = np.array([x[0], x[1], 0.0])
    r = np.sqrt(x[2] + x[0] ** 2 + x[1] ** 2)
    bh = data.b_earth_total_T * np.cos(data.inclination_rad)
    return np.eye(3) * bh / r, c


def test_function_calibrator_recovers_the_known_offset():
    data, truth = _flat_drive()
    res = FunctionCalibrator(fn=_sphere_fit, name="sphere").fit(data).result_
    assert res.status == "ok", res.reason
    # phone flat: sensor x, y horizontal; the in-plane offset is the true one within noise
    np.testing.assert_allclose(res.hard_iron_T[:2], truth.hard_iron_T[:2], atol=0.05e-6)
    assert res.diagnostics.n_samples == len(data.t_s)


@pytest.mark.parametrize("ret, fragment", [
    (lambda b, d: (np.eye(2), np.zeros(3)), "shape (2, 2), expected (3, 3)"),
    (lambda b, d: (np.eye(3), np.zeros(2)), "shape (2,), expected (3,)"),
    (lambda b, d: (np.full((3, 3), np.nan), np.zeros(3)), "NaN"),
    (lambda b, d: (np.zeros((3, 3)), np.zeros(3)), "singular"),
    (lambda b, d: 42, "returned int"),
    (lambda b, d: {"soft_iron_inv": np.eye(3)}, "lacks hard_iron_T"),
    (lambda b, d: {"status": "refused", "reason": "too few turns"}, "too few turns"),
    (lambda b, d: 1 / 0, "raised ZeroDivisionError"),
])
def test_function_calibrator_refuses_nonsense_naming_it(ret, fragment):
    data, _ = _flat_drive()
    res = FunctionCalibrator(fn=ret, name="mine").fit(data).result_
    assert res.status == "refused"
    assert fragment in res.reason and res.method == "mine"


def test_load_calibrator_from_a_file_and_module_forms(tmp_path, monkeypatch):
    src = tmp_path / "my_cal.py"
    src.write_text(textwrap.dedent("""
        import numpy as np
        from vehiclemag.estimation.calibration.base import Calibrator
        from vehiclemag.estimation.calibration.user import result_from_map

        def fit(b_T, data):
            return np.eye(3), b_T.mean(axis=0)

        class Mean(Calibrator):
            name = "mean"
            def __init__(self, *, scale=1.0):
                self.scale = scale
            def _fit(self, data):
                return result_from_map(self.name, np.eye(3) * self.scale, data.b_T.mean(axis=0), data)
    """))
    data, _ = _flat_drive()
    by_file = load_calibrator(f"{src}:Mean").fit(data).result_
    monkeypatch.chdir(tmp_path)
    monkeypatch.syspath_prepend(str(tmp_path))
    by_module = load_calibrator("my_cal:fit").fit(data).result_
    np.testing.assert_allclose(by_file.hard_iron_T, by_module.hard_iron_T)
    assert by_file.status == by_module.status == "ok"
    assert type(load_calibrator("ellipse")).__name__ == type(make_calibrator("ellipse")).__name__
    for bad, fragment in [("my_cal:nothing", "has no attribute"), ("no_such_mod:X", "importing no_such_mod"),
                          ("nonsense", "not a built-in method"), ("missing.toml", "not found")]:
        with pytest.raises(InputError, match=fragment):
            load_calibrator(bad)


@pytest.fixture(scope="module")
def level_circle(tmp_path_factory):
    cc = shutil.which("cc") or shutil.which("gcc")
    if cc is None:
        pytest.skip("no C compiler on this machine")
    exe = tmp_path_factory.mktemp("c") / "level_circle"
    subprocess.run([cc, "-O2", "-o", str(exe), str(C_SOURCE), "-lm"], check=True)
    return exe


def test_external_c_program_end_to_end(level_circle, tmp_path):
    """The shipped C example, compiled here, through the file protocol: it levels by the mean
    gravity, fits a circle, and its centre is the true in-plane hard iron."""
    data, truth = _flat_drive()
    toml = tmp_path / "c.toml"
    toml.write_text(f'[calibrator]\nname = "c"\ncommand = ["{level_circle}", "{{input}}", "{{meta}}", "{{output}}"]\n'
                    'needs = ["gravity"]\ntimeout_s = 20\n')
    res = load_calibrator(str(toml)).fit(data).result_
    assert res.status == "ok", res.reason
    np.testing.assert_allclose(res.hard_iron_T[:2], truth.hard_iron_T[:2], atol=0.05e-6)
    assert abs(res.hard_iron_T[2]) < 1e-12  # not observed: left at zero, as documented
    bh = data.b_earth_total_T * np.cos(data.inclination_rad)
    corrected = (data.b_T - res.hard_iron_T) @ res.soft_iron_inv.T
    np.testing.assert_allclose(np.linalg.norm(corrected[:, :2], axis=1), bh, rtol=0.01)  # scaled to the model


def _script(tmp_path, body: str) -> list[str]:
    p = tmp_path / "prog.py"
    p.write_text(body)
    return [sys.executable, str(p), "{input}", "{meta}", "{output}"]


@pytest.mark.parametrize("body, fragment", [
    ("import sys; sys.stderr.write('boom'); sys.exit(3)", "exited with code 3; stderr: boom"),
    ("pass", "wrote no result.json"),
    ("import sys; open(sys.argv[3], 'w').write('{not json')", "not valid JSON"),
    ("import sys, json; json.dump({'soft_iron_inv': [[1,0],[0,1]], 'hard_iron_uT': [0,0,0]}, open(sys.argv[3], 'w'))",
     "expected (3, 3)"),
    ("import sys, json; json.dump({'status': 'refused', 'reason': 'no turns'}, open(sys.argv[3], 'w'))", "no turns"),
    ("import time; time.sleep(30)", "did not finish within timeout_s = 1 s"),
])
def test_external_program_failures_are_refusals(tmp_path, body, fragment):
    data, _ = _flat_drive()
    cal = ExternalCalibrator(command=_script(tmp_path, body), name="ext", timeout_s=1)
    res = cal.fit(data).result_
    assert res.status == "refused" and fragment in res.reason and "ext" in res.reason


def test_external_program_configuration_errors(tmp_path):
    with pytest.raises(InputError, match="not found"):
        ExternalCalibrator(command=["/no/such/program"], name="x")
    with pytest.raises(InputError, match="needs"):
        ExternalCalibrator(command=[sys.executable], needs=["lidar"])
    with pytest.raises(InputError, match="timeout_s"):
        ExternalCalibrator(command=[sys.executable], timeout_s=True)
    toml = tmp_path / "bad.toml"
    toml.write_text('[calibrator]\ncommand = ["python3"]\ncolour = "red"\n')
    with pytest.raises(InputError, match="unknown key"):
        ExternalCalibrator.from_toml(toml)


def test_external_program_gets_what_it_declares(tmp_path):
    """The input file holds the declared streams in the documented columns and units."""
    data, _ = _flat_drive()
    body = ("import sys, json, csv\n"
            "rows = list(csv.DictReader(open(sys.argv[1])))\n"
            "meta = json.load(open(sys.argv[2]))\n"
            "json.dump({'soft_iron_inv': [[1,0,0],[0,1,0],[0,0,1]], 'hard_iron_uT': [float(rows[0]['mag_x_uT']),"
            " float(rows[0]['gyro_x_radps'] or 0), meta['earth_field']['total_uT']]}, open(sys.argv[3], 'w'))\n")
    res = ExternalCalibrator(command=_script(tmp_path, body), needs=["gyro"], name="ext").fit(data).result_
    assert res.status == "refused" and "needs gyro" in res.reason  # make_drive has no gyro
    body2 = body.replace("rows[0]['gyro_x_radps'] or 0", "rows[0]['gravity_z']")
    res2 = ExternalCalibrator(command=_script(tmp_path, body2), needs=["gravity", "parquet"][:1],
                              name="ext").fit(data).result_
    np.testing.assert_allclose(res2.hard_iron_T, [data.b_T[0, 0], data.gravity_dir[0, 2] * 1e-6,
                                                  data.b_earth_total_T], rtol=1e-12)


def test_users_calibrators_keep_the_calibrator_contract(level_circle, tmp_path):
    """The contract check every built-in passes (fit returns self, params round-trip, tags agree
    with results, refusals on degenerate data) holds for the shipped examples in both forms."""
    from vehiclemag.estimation.calibration.checks import check_calibrator

    check_calibrator(load_calibrator(f"{REPO / 'examples' / 'calibrators' / 'level_circle.py'}:fit"))
    toml = tmp_path / "c.toml"
    toml.write_text(f'[calibrator]\nname = "c"\ncommand = ["{level_circle}", "{{input}}", "{{meta}}", "{{output}}"]\n'
                    'needs = ["gravity"]\n')
    check_calibrator(load_calibrator(str(toml)))

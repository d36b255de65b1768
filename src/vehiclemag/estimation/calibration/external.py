"""An external program as a calibrator: the file protocol.

For each fit vehiclemag makes a fresh folder and writes

* ``input.csv`` (or ``input.parquet``): one row per training sample, columns
  ``t_s, mag_x_uT, mag_y_uT, mag_z_uT`` (raw readings, sensor frame) and, for what the
  program declares it ``needs``: ``acc_x_mps2 .. acc_z_mps2`` (specific force, sensor
  frame), ``gravity_x .. gravity_z`` (unit vector down, sensor frame, from the same tilt
  the built-in methods get), ``gyro_x_radps .. gyro_z_radps``, ``course_deg`` (GNSS course,
  clockwise from true north; empty without a fix), ``speed_mps``;
* ``meta.json``: ``{"protocol": 1, "n_samples", "columns", "earth_field": {"total_uT",
  "horizontal_uT", "inclination_deg", "declination_deg"}}`` (null entries when unknown);

then runs the command (a list of arguments; ``{input}``, ``{meta}``, ``{output}`` and
``{dir}`` are replaced by the paths) with the folder as working directory and a time
limit, and reads ``result.json``::

    {"status": "ok" | "flagged" | "refused", "reason": "...",
     "soft_iron_inv": [[...], [...], [...]], "hard_iron_uT": [x, y, z]}

meaning ``b_corrected = soft_iron_inv @ (b - hard_iron)`` in the sensor frame. A program
that fails (non-zero exit, time limit, no or malformed result) gives a refusal whose reason
says what happened and quotes the end of its standard error: the check reports it.

A TOML file describes the program for ``--calibrator FILE.toml``::

    [calibrator]
    name = "level_circle_c"
    command = ["./level_circle", "{input}", "{meta}", "{output}"]   # relative to the TOML
    needs = ["gravity"]                                            # accelerometer, gravity, gyro, gnss
    format = "csv"                                                 # or "parquet"
    timeout_s = 30
"""

from __future__ import annotations

import json
import math
import shutil
import subprocess
import tempfile
import tomllib
from pathlib import Path

import numpy as np

from vehiclemag.errors import InputError

from .base import Calibrator, CalibratorTags
from .data import CalibrationData
from .result import CalibrationResult
from .user import result_from_map

NEEDS = ("accelerometer", "gravity", "gyro", "gnss")
FORMATS = ("csv", "parquet")
PROTOCOL_VERSION = 1
_STDERR_TAIL = 600


def _put_triad(cols: dict, prefix: str, suffix: str, arr, what: str) -> None:
    if arr is None:
        raise _Missing(what)
    for i, ax in enumerate("xyz"):
        cols[f"{prefix}_{ax}{suffix}"] = arr[:, i]


def _columns(data: CalibrationData, needs) -> dict[str, np.ndarray]:
    cols = {"t_s": data.t_s}
    _put_triad(cols, "mag", "_uT", data.b_T * 1e6, "magnetometer")
    if "accelerometer" in needs:
        _put_triad(cols, "acc", "_mps2", data.f_mps2, "accelerometer")
    if "gravity" in needs:
        _put_triad(cols, "gravity", "", data.gravity_dir_sensor(), "gravity (no accelerometer in the log)")
    if "gyro" in needs:
        _put_triad(cols, "gyro", "_radps", data.gyro_radps, "gyro")
    if "gnss" in needs:
        if data.course_rad is None:
            raise _Missing("gnss course")
        cols["course_deg"] = np.degrees(data.course_rad)
        cols["speed_mps"] = data.speed_mps if data.speed_mps is not None else np.full(len(data.t_s), np.nan)
    return cols


class _Missing(Exception):
    pass


def _meta(data: CalibrationData, columns) -> dict:
    total, incl, decl = data.b_earth_total_T, data.inclination_rad, data.declination_rad
    return {
        "protocol": PROTOCOL_VERSION,
        "n_samples": int(len(data.t_s)),
        "columns": list(columns),
        "earth_field": {
            "total_uT": None if total is None else total * 1e6,
            "horizontal_uT": None if total is None or incl is None else total * math.cos(incl) * 1e6,
            "inclination_deg": None if incl is None else math.degrees(incl),
            "declination_deg": None if decl is None else math.degrees(decl),
        },
    }


def _write_input(path: Path, cols: dict, fmt: str) -> None:
    if fmt == "parquet":
        import pyarrow as pa
        import pyarrow.parquet as pq

        pq.write_table(pa.table({k: np.asarray(v, float) for k, v in cols.items()}), path)
        return
    arr = np.column_stack([np.asarray(v, float) for v in cols.values()])
    with open(path, "w", encoding="utf-8") as fh:
        fh.write(",".join(cols) + "\n")
        for row in arr:
            fh.write(",".join("" if not np.isfinite(x) else repr(float(x)) for x in row) + "\n")


class ExternalCalibrator(Calibrator):
    """Runs an external program through the file protocol (module docstring)."""

    def tags(self) -> CalibratorTags:
        """A 3x3 map in the sensor frame, as a function's; the program's needs as declared."""
        return CalibratorTags(geometry="3d", needs_gnss="gnss" in self.needs, needs_gyro="gyro" in self.needs)

    def __init__(self, *, command=(), name: str = "external", needs=(), file_format: str = "csv",
                 timeout_s: float = 60.0, workdir: str | None = None):
        self.command = tuple(command)
        self.name = name
        self.needs = tuple(needs)
        self.file_format = file_format
        self.timeout_s = timeout_s
        self.workdir = workdir
        self._check()

    def _check(self) -> None:
        where = f"external calibrator {self.name!r}"
        if not self.command or not all(isinstance(a, str) for a in self.command):
            raise InputError(f"{where}: command must be a non-empty list of strings, got {self.command!r}")
        bad = [n for n in self.needs if n not in NEEDS]
        if bad:
            raise InputError(f"{where}: needs {bad} not in {', '.join(NEEDS)}")
        if self.file_format not in FORMATS:
            raise InputError(f"{where}: format {self.file_format!r} not in {', '.join(FORMATS)}")
        if not (isinstance(self.timeout_s, (int, float)) and not isinstance(self.timeout_s, bool)
                and 0 < self.timeout_s < math.inf):
            raise InputError(f"{where}: timeout_s {self.timeout_s!r} must be a positive number")
        exe = self.command[0]
        base = Path(self.workdir) if self.workdir else Path.cwd()
        if not (shutil.which(exe) or (base / exe).is_file()):
            raise InputError(f"{where}: program {exe!r} not found (on PATH or in {base})")

    @classmethod
    def from_toml(cls, path) -> "ExternalCalibrator":
        """Read the ``[calibrator]`` table of a TOML file (command relative to the file)."""
        path = Path(path)
        try:
            doc = tomllib.loads(path.read_text(encoding="utf-8"))
        except FileNotFoundError:
            raise InputError(f"{path}: calibrator file not found") from None
        except (UnicodeDecodeError, tomllib.TOMLDecodeError) as err:
            raise InputError(f"{path}: not a valid UTF-8 TOML file ({err})") from None
        table = doc.get("calibrator")
        if not isinstance(table, dict):
            raise InputError(f"{path}: expected a [calibrator] table")
        known = {"name", "command", "needs", "format", "timeout_s"}
        unknown = sorted(set(table) - known)
        if unknown:
            raise InputError(f"{path}: [calibrator] unknown key(s) {', '.join(unknown)}; known: {', '.join(sorted(known))}")
        if "command" not in table:
            raise InputError(f"{path}: [calibrator] needs command = [\"program\", \"{{input}}\", ...]")
        command = table["command"]
        if isinstance(command, str):
            command = [command]
        base = path.resolve().parent
        command = list(command)
        if command and isinstance(command[0], str) and not shutil.which(command[0]) and (base / command[0]).is_file():
            command[0] = str(base / command[0])
        return cls(command=command, name=str(table.get("name", path.stem)), needs=table.get("needs", ()),
                   file_format=table.get("format", "csv"), timeout_s=table.get("timeout_s", 60.0),
                   workdir=str(base))

    def _refuse(self, reason: str) -> CalibrationResult:
        return CalibrationResult(self.name, "refused", f"{self.name}: {reason}")

    def _fit(self, data: CalibrationData) -> CalibrationResult:
        try:
            cols = _columns(data, self.needs)
        except _Missing as err:
            return self._refuse(f"declares it needs {err}, which the log does not have")
        with tempfile.TemporaryDirectory(prefix="vehiclemag-ext-") as tmp:
            d = Path(tmp)
            inp = d / f"input.{self.file_format}"
            meta, out = d / "meta.json", d / "result.json"
            _write_input(inp, cols, self.file_format)
            meta.write_text(json.dumps(_meta(data, cols)), encoding="utf-8")
            subs = {"{input}": str(inp), "{meta}": str(meta), "{output}": str(out), "{dir}": str(d)}
            argv = [a for a in self.command]
            for k, v in subs.items():
                argv = [a.replace(k, v) for a in argv]
            try:
                proc = subprocess.run(argv, cwd=d, capture_output=True, text=True, timeout=self.timeout_s,
                                      stdin=subprocess.DEVNULL)
            except subprocess.TimeoutExpired:
                return self._refuse(f"program did not finish within timeout_s = {self.timeout_s:g} s")
            except OSError as err:
                return self._refuse(f"program could not be started: {err}")
            tail = (proc.stderr or "")[-_STDERR_TAIL:].strip()
            if proc.returncode != 0:
                return self._refuse(f"program exited with code {proc.returncode}"
                                    + (f"; stderr: {tail}" if tail else ""))
            if not out.is_file():
                return self._refuse("program exited 0 but wrote no result.json ({output})")
            try:
                doc = json.loads(out.read_text(encoding="utf-8"))
            except (UnicodeDecodeError, json.JSONDecodeError) as err:
                return self._refuse(f"result.json is not valid JSON ({err})")
        return self._interpret(doc, data)

    def _interpret(self, doc, data: CalibrationData) -> CalibrationResult:
        if not isinstance(doc, dict):
            return self._refuse(f"result.json holds {type(doc).__name__}, expected an object")
        status = doc.get("status", "ok")
        if status == "refused":
            return self._refuse(str(doc.get("reason") or "refused without a reason"))
        missing = [k for k in ("soft_iron_inv", "hard_iron_uT") if k not in doc]
        if missing:
            return self._refuse(f"result.json lacks {', '.join(missing)}")
        try:
            c = np.asarray(doc["hard_iron_uT"], dtype=float) * 1e-6
        except (TypeError, ValueError):
            return self._refuse(f"hard_iron_uT is not a list of numbers: {doc['hard_iron_uT']!r}")
        return result_from_map(self.name, doc["soft_iron_inv"], c, data, status=str(status),
                               reason=str(doc.get("reason", "")))

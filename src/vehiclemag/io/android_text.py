"""Importers for whitespace-separated phone recordings (the Inria "tyrex" benchmark layout).

A recording is a folder of headerless text files, one sample per line, time first.

**Android** (``format="android-text"``; ``android_Nexus5_d1``):

=========================  ===============================================================
file                       columns -> log
=========================  ===============================================================
``magnetometer.txt``       t [s], x, y, z [µT, uncalibrated], bias_x, bias_y, bias_z [µT]
                           (``TYPE_MAGNETIC_FIELD_UNCALIBRATED``) -> ``mag.b_T`` (the raw
                           reading) and ``mag.os_bias_T``: the OS's own hard-iron
                           estimate per sample (OS-calibrated field = b_T - os_bias_T)
``accelerometer.txt``      t, x, y, z [m/s², specific force] -> ``acc.f_mps2`` (optional)
``gyroscope.txt``          t, x, y, z [rad/s] -> ``gyro.w_radps``; with 7 columns
                           (``TYPE_GYROSCOPE_UNCALIBRATED``) also the OS's drift estimate
                           ``gyro.os_drift_radps`` (optional file)
``record.properties``      ``key = value`` lines -> ``metadata['properties']`` (optional)
=========================  ===============================================================

**iOS** (``format="ios-text"``; ``ios_iPhone4S_d2``): times are seconds since boot;
``description.txt`` holds ``BootTime`` (the recording start on that clock), which is
subtracted (``metadata['t0_boot_s']``).

============================  ============================================================
file                          columns -> log
============================  ============================================================
``magnetometer.txt``          t, x, y, z [µT, raw] -> ``mag.b_T`` (``mag="raw"``, default)
``magnetometer-calibrated``   t, x, y, z [µT, OS-calibrated], accuracy flag -> ``mag.b_T``
``.txt``                      and ``mag.os_accuracy`` with ``mag="os_calibrated"``
``accelerometer.txt``         t, x, y, z [g; Core Motion sign: -1 g on z face up] ->
                              ``acc.f_mps2 = -9.80665 · a`` (Android's specific force)
``gyroscope.txt``             t, x, y, z [rad/s] -> ``gyro.w_radps``
============================  ============================================================

iOS and Android share the phone axes (x right, y up the screen, z out of it). Other
files (``rotation-vector.txt``, ``attitude.txt``) are not imported
(``metadata['ignored_files']``). Every line must have the stated number of fields;
times must increase strictly.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from vehiclemag.errors import InputError
from vehiclemag.sensing.sensor_log import SensorLog, Stream

from ._table import G0_MPS2, check_increasing, read_delimited

_T_PER_UT = 1e-6
_XYZ = ["x", "y", "z"]
_MAG_ANDROID = ["t", "x", "y", "z", "bias_x", "bias_y", "bias_z"]
_GYRO_UNCAL = ["t", "x", "y", "z", "drift_x", "drift_y", "drift_z"]
_TXYZ = ["t", "x", "y", "z"]


def recording_folder(path) -> Path:
    """The folder of a recording: ``path`` itself or, for one of its files, its parent."""
    p = Path(path)
    if p.is_file():
        return p.parent
    if p.is_dir():
        return p
    raise InputError(f"{p}: not found (expected a recording folder or its magnetometer.txt)")


def field_count(path) -> int | None:
    """Number of whitespace fields on the first non-blank line of a text file (None if unreadable)."""
    try:
        with open(path, encoding="utf-8", errors="strict") as fh:
            for line in fh:
                if line.strip():
                    fields = line.split()
                    [float(f) for f in fields]
                    return len(fields)
    except (OSError, UnicodeDecodeError, ValueError):
        return None
    return None


def _read(path, names, alt_names=None):
    n = field_count(path)
    if alt_names is not None and n == len(alt_names):
        names = alt_names
    tab = read_delimited(path, delimiter=None, header_line=None, names=names)
    t = tab.numeric("t")
    check_increasing(path, t, tab.lines, "t (column 1)")
    return tab, t


def _vec(tab, names, scale=1.0):
    return np.stack([tab.numeric(n) for n in names], axis=1) * scale


def _properties(path: Path) -> dict:
    out, section = {}, ""
    for k, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
        s = line.strip()
        if not s or s.startswith(("#", ";")):
            continue
        if s.startswith("[") and s.endswith("]"):
            section = s[1:-1].strip()
            continue
        if "=" not in s:
            raise InputError(f"{path}: line {k}: expected 'key = value' or '[section]', got {s!r}")
        key, _, value = s.partition("=")
        out[f"{section}.{key.strip()}" if section else key.strip()] = value.strip()
    return out


def load_android_text(path) -> SensorLog:
    """Read an Android recording folder (or its ``magnetometer.txt``); see the module docstring."""
    folder = recording_folder(path)
    mag_file = folder / "magnetometer.txt"
    if not mag_file.is_file():
        raise InputError(f"{folder}: no magnetometer.txt (expected an Android text recording)")
    tab, t = _read(mag_file, _MAG_ANDROID)
    mag = Stream("mag", {"t_s": t, "b_T": _vec(tab, _XYZ, _T_PER_UT),
                         "os_bias_T": _vec(tab, ["bias_x", "bias_y", "bias_z"], _T_PER_UT)})
    used = {"magnetometer.txt"}
    acc = gyro = None
    if (folder / "accelerometer.txt").is_file():
        at, ta = _read(folder / "accelerometer.txt", _TXYZ)
        acc = Stream("acc", {"t_s": ta, "f_mps2": _vec(at, _XYZ)})
        used.add("accelerometer.txt")
    if (folder / "gyroscope.txt").is_file():
        gt, tg = _read(folder / "gyroscope.txt", _TXYZ, alt_names=_GYRO_UNCAL)
        cols = {"t_s": tg, "w_radps": _vec(gt, _XYZ)}
        if "drift_x" in gt.cells:
            cols["os_drift_radps"] = _vec(gt, ["drift_x", "drift_y", "drift_z"])
        gyro = Stream("gyro", cols)
        used.add("gyroscope.txt")
    meta = {"format": "android-text", "source_folder": folder.name,
            "mag_source": "uncalibrated (TYPE_MAGNETIC_FIELD_UNCALIBRATED); OS hard-iron estimate in os_bias_T"}
    if (folder / "record.properties").is_file():
        meta["properties"] = _properties(folder / "record.properties")
        used.add("record.properties")
    meta["ignored_files"] = sorted(p.name for p in folder.iterdir() if p.is_file() and p.name not in used)
    return SensorLog(mag=mag, acc=acc, gyro=gyro, metadata=meta)


def _boot_time(folder: Path) -> float:
    desc = folder / "description.txt"
    if not desc.is_file():
        raise InputError(f"{folder}: no description.txt (expected 'BootTime = <s>' of an iOS recording)")
    props = _properties(desc)
    key = next((k for k in props if k.split(".")[-1] == "BootTime"), None)
    if key is None:
        raise InputError(f"{desc}: no 'BootTime' entry (expected 'BootTime = <seconds since boot>')")
    try:
        return float(props[key])
    except ValueError:
        raise InputError(f"{desc}: BootTime {props[key]!r} is not a number") from None


def load_ios_text(path, *, mag: str = "raw") -> SensorLog:
    """Read an iOS recording folder; ``mag`` = "raw" (magnetometer.txt) or "os_calibrated"."""
    folder = recording_folder(path)
    if mag not in ("raw", "os_calibrated"):
        raise InputError(f"load_ios_text: mag={mag!r}, expected 'raw' or 'os_calibrated'")
    t0 = _boot_time(folder)
    used = {"description.txt"}
    if mag == "raw":
        f = folder / "magnetometer.txt"
        if not f.is_file():
            raise InputError(f"{folder}: no magnetometer.txt (expected an iOS text recording)")
        tab, t = _read(f, _TXYZ)
        mag_stream = Stream("mag", {"t_s": t - t0, "b_T": _vec(tab, _XYZ, _T_PER_UT)})
    else:
        f = folder / "magnetometer-calibrated.txt"
        if not f.is_file():
            raise InputError(f"{folder}: no magnetometer-calibrated.txt")
        tab, t = _read(f, _TXYZ + ["accuracy"])
        mag_stream = Stream("mag", {"t_s": t - t0, "b_T": _vec(tab, _XYZ, _T_PER_UT),
                                    "os_accuracy": tab.numeric("accuracy")})
    used.add(f.name)
    acc = gyro = None
    if (folder / "accelerometer.txt").is_file():
        at, ta = _read(folder / "accelerometer.txt", _TXYZ)
        acc = Stream("acc", {"t_s": ta - t0, "f_mps2": -_vec(at, _XYZ, G0_MPS2)})
        used.add("accelerometer.txt")
    if (folder / "gyroscope.txt").is_file():
        gt, tg = _read(folder / "gyroscope.txt", _TXYZ)
        gyro = Stream("gyro", {"t_s": tg - t0, "w_radps": _vec(gt, _XYZ)})
        used.add("gyroscope.txt")
    meta = {"format": "ios-text", "source_folder": folder.name, "t0_boot_s": t0,
            "mag_source": "raw (magnetometer.txt)" if mag == "raw"
            else "OS-calibrated (magnetometer-calibrated.txt)",
            "ignored_files": sorted(p.name for p in folder.iterdir() if p.is_file() and p.name not in used)}
    return SensorLog(mag=mag_stream, acc=acc, gyro=gyro, metadata=meta)

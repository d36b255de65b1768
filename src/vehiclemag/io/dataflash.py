"""Importer for ArduPilot DataFlash logs (``.bin``), read with ``pymavlink``'s DataFlash reader.

=========  ==========================================================================
message    log stream / columns
=========  ==========================================================================
``MAG``    ``mag.b_T`` [mG -> T] at ``TimeUS``. ArduPilot logs its **corrected** field
           ``MagX = M s (raw + OfsX) + MOX`` (``M`` from ``COMPASS_DIA*``/``ODI*``,
           ``s`` = ``COMPASS_SCALE*``, ``OfsX`` the offsets in use, ``MOX`` the motor
           compensation); ``mag="raw"`` (default) inverts that with the logged offsets and
           the PARM values in force at each sample, ``mag="calibrated"`` keeps it.
           ``metadata['mag_source']`` says which
``IMU``    ``acc.f_mps2`` (``AccX/Y/Z``, the specific force: -9.8 m/s² on z at rest),
           ``gyro.w_radps`` (``GyrX/Y/Z``)
``GPS``    ``gnss``: ``fix`` = ``Status`` >= 3 (3D); ``Lat``/``Lng`` [deg], ``Alt`` [m],
           ``Spd`` [m/s], ``GCrs`` [deg -> rad]; UTC from ``GWk``/``GMS`` (GPS time minus
           the 18 leap seconds in force since 2017)
``GPA``    ``HAcc`` -> ``pos_sigma_m``, ``SAcc`` -> ``speed_sigma_mps`` and
           ``course_sigma_rad = SAcc / Spd`` (the course accuracy a receiver reports,
           rad, from its speed accuracy), matched to the GPS record with the same
           ``TimeUS`` (the two are written together)
``PARM``   ``COMPASS_*`` of the chosen instance -> ``metadata['autopilot_calibration']``
=========  ==========================================================================

Instances: ``I`` field (``instance`` option, default 0) or, in old logs, ``MAG2``/``IMU2``
message names. Frames: ArduPilot's body frame is FRD (x forward, y right, z down), the
board and compass orientations (``AHRS_ORIENTATION``, ``COMPASS_ORIENT``) already applied;
the mount is ``R_body_from_phone = diag(1, -1, -1)``.

The autopilot's calibration in vehiclemag's terms (``b_raw = W b + hard_iron``):
``hard_iron = -COMPASS_OFS``, ``soft_iron_inv = COMPASS_SCALE · M`` (body frame); the
evaluate command prints it beside vehiclemag's fits.
"""

from __future__ import annotations

import datetime as _dt
import math
from pathlib import Path

import numpy as np

from vehiclemag.errors import InputError

from ._messages import SampleBuffer, assemble, option_choice, option_number, parse_options, require_module

FORMAT_NAME = "dataflash"
HEAD = b"\xa3\x95\x80"
R_BODY_FROM_FRD = np.diag([1.0, -1.0, -1.0])
OPTIONS = {"mag": "raw (default: ArduPilot's correction undone) or calibrated (MagX as logged)",
           "instance": "sensor instance (default 0)"}
_T_PER_MG = 1e-7
_GPS_EPOCH = _dt.datetime(1980, 1, 6, tzinfo=_dt.timezone.utc)
_LEAP_S = 18
_PARAM_SUFFIX = {0: "", 1: "2", 2: "3"}


def sniff(path) -> bool:
    """A DataFlash binary log starts with an FMT record: A3 95 80, a type, the length 89."""
    try:
        with open(path, "rb") as fh:
            head = fh.read(12)
    except OSError:
        return False
    return len(head) == 12 and head[:3] == HEAD and head[4] == 89


def compass_params(params: dict, instance: int) -> dict | None:
    """The COMPASS_* calibration of ``instance`` in vehiclemag's terms, or None if not logged."""
    s = _PARAM_SUFFIX.get(instance)
    if s is None or f"COMPASS_OFS{s}_X" not in params:
        return None
    ofs = np.array([params[f"COMPASS_OFS{s}_{a}"] for a in "XYZ"], float)
    dia = [params.get(f"COMPASS_DIA{s}_{a}", 1.0) or 1.0 for a in "XYZ"]
    if all(d == 0 for d in (params.get(f"COMPASS_DIA{s}_{a}", 1.0) for a in "XYZ")):
        dia = [1.0, 1.0, 1.0]  # ArduPilot treats an all-zero diagonal as the identity
    odi = [params.get(f"COMPASS_ODI{s}_{a}", 0.0) for a in "XYZ"]
    scale = float(params.get(f"COMPASS_SCALE{s}", 1.0) or 1.0)
    M = np.array([[dia[0], odi[0], odi[1]], [odi[0], dia[1], odi[2]], [odi[1], odi[2], dia[2]]], float)
    return {"source": f"ArduPilot COMPASS_OFS{s}/DIA{s}/ODI{s}/SCALE{s} (PARM)", "offsets_mG": ofs.tolist(),
            "M": M.tolist(), "scale": scale, "hard_iron_uT": (-ofs * _T_PER_MG * 1e6).tolist(),
            "soft_iron_inv": (scale * M).tolist(), "frame": "body FRD"}


def _mag_field(rows, cals, mode: str) -> np.ndarray:
    """MAG rows -> the field [T]: as logged, or the raw reading ``M⁻¹ (MagX - MOX) / s - OfsX`` with the
    calibration in force at each row (``cals``: inverses of ``s·M``)."""
    a = np.array([r[1:10] for r in rows], float).reshape(-1, 9)
    b = a[:, 0:3]
    if mode == "raw":
        which = np.array([r[10] for r in rows], int)
        out = np.empty_like(b)
        for k, inv in enumerate(cals):
            sel = which == k
            out[sel] = (b[sel] - a[sel, 6:9]) @ inv.T - a[sel, 3:6]
        b = out
    return b * _T_PER_MG


def _utc_offset_ns(time_us: int, week: int, ms: int) -> int:
    utc = _GPS_EPOCH + _dt.timedelta(weeks=week, milliseconds=ms) - _dt.timedelta(seconds=_LEAP_S)
    utc_ns = int(round(utc.timestamp() * 1e3)) * 1_000_000
    return utc_ns - time_us * 1000


def load_dataflash(path, topics=None):
    """Read an ArduPilot DataFlash .bin (see the module docstring) into a SensorLog."""
    path = Path(path)
    if not path.is_file():
        raise InputError(f"DataFlash {path}: not found (expected a file)")
    if not sniff(path):
        raise InputError(f"DataFlash {path}: does not start with an FMT record (A3 95 80, length 89); "
                         "expected an ArduPilot .bin log (a .log text or .tlog telemetry file is another format)")
    opts = parse_options(topics, OPTIONS, FORMAT_NAME)
    where = f"DataFlash {path.name}"
    mode = option_choice(opts, "mag", ("raw", "calibrated"), "raw", where)
    instance = option_number(opts, "instance", 0, int, where)
    require_module("pymavlink", FORMAT_NAME)
    from pymavlink.DFReader import DFReader_binary

    try:
        reader = DFReader_binary(str(path))
    except Exception as err:  # noqa: BLE001 - pymavlink's errors for a damaged file
        raise InputError(f"{where}: cannot be read ({err})") from None
    old = "" if instance == 0 else str(instance + 1)  # MAG2/IMU2 of old logs
    names = sorted({"MAG", "IMU", "GPS", "GPA", "PARM", "MAG" + old, "IMU" + old})
    mag_rows = []  # TimeUS, MagX/Y/Z, OfsX/Y/Z, MOX/Y/Z, index of the calibration in force
    cals = []
    acc = SampleBuffer(f"{where}: IMU instance {instance} (AccX/Y/Z)", 3)
    gyro = SampleBuffer(f"{where}: IMU instance {instance} (GyrX/Y/Z)", 3)
    gps_rows, gpa = [], {}
    params: dict = {}
    changes = []
    first_params = None
    cal = None
    utc_offset = None
    seen = set()
    while True:
        m = reader.recv_match(type=names)
        if m is None:
            break
        typ = m.get_type()
        seen.add(typ)
        if typ == "PARM":
            if first_params is not None and m.Name.startswith("COMPASS_") and params.get(m.Name) != m.Value:
                changes.append({"TimeUS": int(m.TimeUS), "name": m.Name, "value": float(m.Value)})
            params[m.Name] = float(m.Value)
            cal = None
            continue
        inst = getattr(m, "I", None)
        if typ in ("MAG", "MAG" + old) and (inst == instance if inst is not None else typ == "MAG" + old):
            if first_params is None:
                first_params = dict(params)
            if mode == "raw" and cal is None:
                cal = compass_params(params, instance)
                if cal is None:
                    raise InputError(f"{where}: no COMPASS_OFS{_PARAM_SUFFIX.get(instance, '?')}_X parameter "
                                     f"before MAG sample {len(mag_rows)}; the raw field cannot be recovered (read "
                                     "ArduPilot's corrected field with --topic mag=calibrated)")
                cals.append(np.linalg.inv(cal["scale"] * np.asarray(cal["M"])))
            mag_rows.append((m.TimeUS, m.MagX, m.MagY, m.MagZ, m.OfsX, m.OfsY, m.OfsZ, m.MOX, m.MOY, m.MOZ,
                             len(cals) - 1))
        elif typ in ("IMU", "IMU" + old) and (inst == instance if inst is not None else typ == "IMU" + old):
            t = int(m.TimeUS) * 1000
            acc.add(t, (m.AccX, m.AccY, m.AccZ))
            gyro.add(t, (m.GyrX, m.GyrY, m.GyrZ))
        elif typ == "GPS" and (inst is None or inst == instance):
            fix = m.Status >= 3
            gps_rows.append((int(m.TimeUS), fix, m.Lng, m.Lat, m.Alt, m.Spd, math.radians(m.GCrs)))
            if fix and utc_offset is None and m.GWk > 0:
                utc_offset = _utc_offset_ns(int(m.TimeUS), int(m.GWk), int(m.GMS))
        elif typ == "GPA" and (inst is None or inst == instance):
            gpa[int(m.TimeUS)] = (m.HAcc, m.SAcc)
    if "MAG" + old not in seen and "MAG" not in seen:
        raise InputError(f"{where}: no MAG messages (the magnetometer); messages read: {sorted(seen) or 'none'}")
    if not mag_rows:
        raise InputError(f"{where}: no MAG messages of instance {instance}")
    mag = SampleBuffer(f"{where}: MAG instance {instance}", 3)
    mag.extend(np.array([r[0] for r in mag_rows], dtype=np.int64) * 1000, _mag_field(mag_rows, cals, mode))
    meta = {"format": FORMAT_NAME, "source_file": path.name, "axes": "ArduPilot body FRD (x forward, y right, "
            "z down)", "instance": instance, "not_imported": {},
            "mag_source": ("raw (ArduPilot's COMPASS_* correction undone: M^-1 (MagX - MOX) / scale - OfsX)"
                           if mode == "raw" else "calibrated (MagX as logged: ArduPilot's corrected field)")}
    cal0 = compass_params(first_params or params, instance)
    meta["autopilot_calibration"] = {"autopilot": "ArduPilot", "calibrations": {str(instance): cal0} if cal0 else {},
                                     "instance_of_this_magnetometer": instance, "changes_during_log": changes}
    buffers = {"mag": mag}
    if len(acc):
        buffers["acc"], buffers["gyro"] = acc, gyro
    if gps_rows:
        g = SampleBuffer(f"{where}: GPS instance {instance}", 9)
        missing = 0
        for t_us, fix, lon, lat, alt, spd, crs in gps_rows:
            hacc, sacc = gpa.get(t_us, (np.nan, np.nan))
            missing += t_us not in gpa
            csig = sacc / spd if spd > 0 else np.inf
            g.add(t_us * 1000, (1.0 if fix else 0.0, lon, lat, alt, spd, crs, hacc, sacc, csig))
        meta["not_imported"]["gps_without_gpa"] = missing
        buffers["gnss"] = g
    return assemble(buffers, meta, {"R_body_from_phone": R_BODY_FROM_FRD}, utc_offset_ns=utc_offset)

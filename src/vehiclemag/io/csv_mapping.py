"""Importer for any delimited text log, described by a small TOML mapping file.

Mapping format (every key not listed here is an error naming the key and the file)::

    [file]
    delimiter = ","            # one character, or "whitespace"   (default ",")
    header_line = 1            # 1-based line with the column names; data follow it.
                               # 0 = no header: name the columns in `columns`
    columns = ["t", "x", ...]  # only with header_line = 0
    comment = "#"              # lines starting with it are skipped (optional)

    [time]                     # exactly one of `column` or `rate_hz`
    column = "t"
    unit = "s"                 # s, ms, us, ns, or "iso" (ISO 8601 datetime; no zone = UTC)
    # rate_hz = 50.0           # no time column: sample k is at k / rate_hz
    # epoch = "unix"           # numeric column counted from 1970-01-01 UTC: the log's
                               # absolute start (metadata['t0_utc']) comes from its first row
    # t0_utc = "2024-10-22T22:32:27+00:00"   # or: the UTC time of t = 0 of a relative clock
                               # (the date of the Earth-field model)

    [mag]                      # required
    columns = ["mx", "my", "mz"]
    unit = "uT"                # uT, nT, mT, T (tesla), gauss, mG, or "counts"
    # scale = 0.0333           # counts only: the value of one count ...
    # scale_unit = "uT"        # ... in this field unit

    [acc]                      # optional
    columns = ["ax", "ay", "az"]
    unit = "mps2"              # mps2 or g
    convention = "specific_force"   # points up at rest (Android); "gravity": points
                                    # down at rest (Core Motion), the sign is flipped

    [gyro]                     # optional
    columns = ["gx", "gy", "gz"]
    unit = "radps"             # radps or degps

    [gnss]                     # optional; longitude and latitude required in it
    longitude = "lon"          # degrees
    latitude = "lat"
    altitude = "alt"           # m (optional)
    speed = "v"                # optional
    speed_unit = "mps"         # mps, kmh, mph, knots
    course = "cog"             # reference course over ground, true, clockwise from north
    course_unit = "deg"        # deg or rad
    course_sigma = "cog_acc"   # optional, in course_unit
    pos_sigma = "hacc"         # optional, m
    speed_sigma = "vacc"       # optional, in speed_unit
    fix = "gps_fix"            # optional: 1 on rows that carry a GNSS fix, 0 on rows whose
                               # GNSS values are interpolations between fixes (left out)

    [mount]                    # optional: the sensor axes' relation to the vehicle, if known
    R_body_from_phone_zyx_deg = [0.0, 0.0, 0.0]   # intrinsic z-y-x angles [deg]
                               # -> constants['R_body_from_phone'] (3, 3)

    [metadata]                 # optional, free-form: copied to metadata['mapping']

The sensor's axes are taken as the phone frame (:mod:`vehiclemag.frames`); the file's
columns are mapped as given (no sign or axis swaps). Every row must hold a number in
every mapped mag (and time) column. In the optional acc/gyro/gnss streams a row whose
mapped fields are ALL empty has no sample of that stream (counted in
``metadata['rows_without']``); partly empty is an error. Without a time column the
streams share the row clock. ``docs/log-formats.md`` has a worked example.
"""

from __future__ import annotations

import datetime as _dt
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from scipy.spatial.transform import Rotation

from vehiclemag.config_check import read_toml
from vehiclemag.errors import InputError
from vehiclemag.sensing.sensor_log import SensorLog, Stream

from ._table import (positions_deg, ACC_UNITS, ANGLE_UNITS, GYRO_UNITS, MAG_UNITS, SPEED_UNITS, TIME_UNITS,
                     parse_utc, read_delimited, spread_repeated_times, unit_factor)

FORMAT_NAME = "csv-mapping"
_SECTIONS = {
    "file": {"delimiter", "header_line", "columns", "comment"},
    "time": {"column", "unit", "rate_hz", "epoch", "t0_utc"},
    "mag": {"columns", "unit", "scale", "scale_unit"},
    "acc": {"columns", "unit", "convention"},
    "gyro": {"columns", "unit"},
    "gnss": {"longitude", "latitude", "altitude", "speed", "speed_unit", "course", "course_unit",
             "course_sigma", "pos_sigma", "speed_sigma", "fix"},
    "mount": {"R_body_from_phone_zyx_deg"},
    "metadata": None,  # free-form
}


@dataclass(frozen=True)
class CsvMapping:
    """A validated mapping (see the module docstring); build with :func:`read_mapping`."""

    path: Path
    delimiter: str | None = ","
    header_line: int = 1
    columns: tuple = ()
    comment: str | None = None
    time_column: str | None = None
    time_unit: str = "s"
    time_epoch: str | None = None
    t0_utc: str | None = None
    rate_hz: float | None = None
    mag_columns: tuple = ()
    mag_T_per_unit: float = 1e-6
    acc_columns: tuple = ()
    acc_factor: float = 1.0  # includes the sign of the convention
    gyro_columns: tuple = ()
    gyro_factor: float = 1.0
    gnss: dict = field(default_factory=dict)
    speed_factor: float = 1.0
    course_factor: float = np.pi / 180.0
    R_body_from_phone: np.ndarray | None = None
    extra: dict = field(default_factory=dict)
    raw: dict = field(default_factory=dict)


def _get(sec: dict, key: str, typ, where: str, default=None, required=False):
    if key not in sec:
        if required:
            raise InputError(f"{where}: missing key {key!r}")
        return default
    v = sec[key]
    ok = isinstance(v, typ) and not (typ in ((int, float), int) and isinstance(v, bool))
    if not ok:
        names = typ.__name__ if isinstance(typ, type) else " or ".join(t.__name__ for t in typ)
        raise InputError(f"{where}: key {key!r} = {v!r}, expected {names}")
    return v


def _three(sec, where):
    cols = _get(sec, "columns", list, where, required=True)
    if len(cols) != 3 or not all(isinstance(c, str) and c for c in cols):
        raise InputError(f"{where}: 'columns' must be 3 column names (x, y, z), got {cols!r}")
    return tuple(cols)


def read_mapping(path) -> CsvMapping:
    """Parse and validate a mapping TOML; errors name the file, the section and the key."""
    path = Path(path)
    if not path.is_file():
        raise InputError(f"mapping {path}: not found")
    doc = read_toml(path, f"mapping {path}")
    for sec, value in doc.items():
        if sec not in _SECTIONS:
            raise InputError(f"mapping {path}: unknown section/key {sec!r}; expected one of {sorted(_SECTIONS)}")
        if not isinstance(value, dict):
            raise InputError(f"mapping {path}: {sec!r} must be a table [{sec}]")
        allowed = _SECTIONS[sec]
        if allowed is not None:
            for key in value:
                if key not in allowed:
                    raise InputError(f"mapping {path}: unknown key {key!r} in [{sec}]; expected one of "
                                     f"{sorted(allowed)}")
    kw = {"path": path, "raw": doc, "extra": dict(doc.get("metadata", {}))}

    w = f"mapping {path}: [file]"
    f = doc.get("file", {})
    delim = _get(f, "delimiter", str, w, ",")
    if delim == "whitespace":
        kw["delimiter"] = None
    elif len(delim) == 1:
        kw["delimiter"] = delim
    else:
        raise InputError(f"{w}: delimiter {delim!r}, expected one character or 'whitespace'")
    kw["header_line"] = _get(f, "header_line", int, w, 1)
    if kw["header_line"] < 0:
        raise InputError(f"{w}: header_line must be >= 0, got {kw['header_line']}")
    cols = _get(f, "columns", list, w, [])
    if kw["header_line"] == 0 and not cols:
        raise InputError(f"{w}: header_line = 0 needs 'columns' (the column names)")
    if kw["header_line"] > 0 and cols:
        raise InputError(f"{w}: give 'columns' only with header_line = 0 (the file names its columns)")
    kw["columns"] = tuple(str(c) for c in cols)
    kw["comment"] = _get(f, "comment", str, w, None)

    w = f"mapping {path}: [time]"
    if "time" not in doc:
        raise InputError(f"mapping {path}: missing section [time] (a 'column' with a 'unit', or 'rate_hz')")
    tsec = doc["time"]
    if ("column" in tsec) == ("rate_hz" in tsec):
        raise InputError(f"{w}: give exactly one of 'column' or 'rate_hz'")
    if "column" in tsec:
        kw["time_column"] = _get(tsec, "column", str, w)
        unit = _get(tsec, "unit", str, w, required=True)
        if unit != "iso":
            unit_factor(TIME_UNITS, unit, "time", w + " unit (or 'iso')")
        kw["time_unit"] = unit
        epoch = _get(tsec, "epoch", str, w, None)
        if epoch is not None:
            if epoch != "unix":
                raise InputError(f"{w}: epoch {epoch!r}, expected 'unix' (seconds, ms, ... since 1970-01-01 UTC)")
            if unit == "iso":
                raise InputError(f"{w}: 'epoch' goes with a numeric time unit, not 'iso'")
            kw["time_epoch"] = epoch
    else:
        if "unit" in tsec:
            raise InputError(f"{w}: 'unit' goes with 'column', not with 'rate_hz'")
        rate = float(_get(tsec, "rate_hz", (int, float), w))
        if not rate > 0:
            raise InputError(f"{w}: rate_hz must be > 0, got {rate}")
        kw["rate_hz"] = rate
    if "t0_utc" in tsec:
        if kw.get("time_epoch") or kw.get("time_unit") == "iso":
            raise InputError(f"{w}: 't0_utc' is for a relative clock; this [time] is absolute already")
        d = parse_utc(_get(tsec, "t0_utc", str, w), f"{w} t0_utc")
        kw["t0_utc"] = d.astimezone(_dt.timezone.utc).isoformat()

    w = f"mapping {path}: [mag]"
    if "mag" not in doc:
        raise InputError(f"mapping {path}: missing section [mag] (the magnetometer columns and unit)")
    msec = doc["mag"]
    kw["mag_columns"] = _three(msec, w)
    unit = _get(msec, "unit", str, w, required=True)
    if unit == "counts":
        scale = _get(msec, "scale", (int, float), w, required=True)
        if not scale > 0:
            raise InputError(f"{w}: scale must be > 0, got {scale}")
        su = _get(msec, "scale_unit", str, w, required=True)
        kw["mag_T_per_unit"] = float(scale) * unit_factor(MAG_UNITS, su, "field", w + " scale_unit")
    else:
        if "scale" in msec or "scale_unit" in msec:
            raise InputError(f"{w}: 'scale'/'scale_unit' go with unit = 'counts' only")
        kw["mag_T_per_unit"] = unit_factor(MAG_UNITS, unit, "field", w + " unit (or 'counts')")

    if "acc" in doc:
        w = f"mapping {path}: [acc]"
        a = doc["acc"]
        kw["acc_columns"] = _three(a, w)
        fac = unit_factor(ACC_UNITS, _get(a, "unit", str, w, required=True), "acceleration", w + " unit")
        conv = _get(a, "convention", str, w, "specific_force")
        if conv not in ("specific_force", "gravity"):
            raise InputError(f"{w}: convention {conv!r}, expected 'specific_force' or 'gravity'")
        kw["acc_factor"] = fac if conv == "specific_force" else -fac
    if "gyro" in doc:
        w = f"mapping {path}: [gyro]"
        kw["gyro_columns"] = _three(doc["gyro"], w)
        kw["gyro_factor"] = unit_factor(GYRO_UNITS, _get(doc["gyro"], "unit", str, w, required=True),
                                        "angular-rate", w + " unit")
    if "gnss" in doc:
        w = f"mapping {path}: [gnss]"
        g = doc["gnss"]
        names = {}
        for key in ("longitude", "latitude", "altitude", "speed", "course", "course_sigma", "pos_sigma",
                    "speed_sigma", "fix"):
            v = _get(g, key, str, w, None, required=key in ("longitude", "latitude"))
            if v is not None:
                names[key] = v
        kw["gnss"] = names
        if "speed" in names or "speed_sigma" in names:
            kw["speed_factor"] = unit_factor(SPEED_UNITS, _get(g, "speed_unit", str, w, required=True),
                                             "speed", w + " speed_unit")
        elif "speed_unit" in g:
            raise InputError(f"{w}: 'speed_unit' without a 'speed' column")
        if "course" in names or "course_sigma" in names:
            kw["course_factor"] = unit_factor(ANGLE_UNITS, _get(g, "course_unit", str, w, required=True),
                                              "angle", w + " course_unit")
        elif "course_unit" in g:
            raise InputError(f"{w}: 'course_unit' without a 'course' column")
    if "mount" in doc:
        w = f"mapping {path}: [mount]"
        zyx = _get(doc["mount"], "R_body_from_phone_zyx_deg", list, w, required=True)
        if len(zyx) != 3 or not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in zyx):
            raise InputError(f"{w}: R_body_from_phone_zyx_deg must be 3 numbers [deg], got {zyx!r}")
        kw["R_body_from_phone"] = Rotation.from_euler("ZYX", zyx, degrees=True).as_matrix()
    return CsvMapping(**kw)


def load_mapped_csv(path, mapping) -> SensorLog:
    """Read the text log ``path`` as described by ``mapping`` (a TOML path or a :class:`CsvMapping`)."""
    m = mapping if isinstance(mapping, CsvMapping) else read_mapping(mapping)
    path = Path(path)
    tab = read_delimited(path, delimiter=m.delimiter, header_line=m.header_line or None,
                         names=m.columns or None, comment=m.comment)
    where = f"(mapping {m.path.name})"
    needed = [c for c in [m.time_column, *m.mag_columns, *m.acc_columns, *m.gyro_columns, *m.gnss.values()]
              if c is not None]
    tab.require(needed, f"named by {where}")
    meta = {"format": FORMAT_NAME, "source_file": path.name, "mapping_file": m.path.name, "rows": len(tab),
            "rows_without": {}, "mapping": m.extra}
    if m.time_column is None:
        t = np.arange(len(tab)) / m.rate_hz
        meta["time_from_rate_hz"] = m.rate_hz
    elif m.time_unit == "iso":
        t, meta["t0_utc"] = tab.iso_times(m.time_column)
    else:
        t = tab.numeric(m.time_column) * TIME_UNITS[m.time_unit]
        if m.time_epoch == "unix":
            meta["t0_utc"] = _dt.datetime.fromtimestamp(float(t[0]), _dt.timezone.utc).isoformat()
            t = t - t[0]
    if m.time_column is not None:
        t, n_moved = spread_repeated_times(path, t, tab.lines, m.time_column)
        if n_moved:
            meta["repeated_time_rows"] = n_moved
    if m.t0_utc is not None:
        meta["t0_utc"] = m.t0_utc
    b, _ = tab.vector(m.mag_columns)
    mag = Stream("mag", {"t_s": t, "b_T": b * m.mag_T_per_unit})

    def vec_stream(name, cols, key, factor):
        if not cols:
            return None
        v, present = tab.vector(cols, optional_rows=True)
        meta["rows_without"][name] = int((~present).sum())
        return Stream(name, {"t_s": t[present], key: v * factor}) if present.any() else None

    acc = vec_stream("acc", m.acc_columns, "f_mps2", m.acc_factor)
    gyro = vec_stream("gyro", m.gyro_columns, "w_radps", m.gyro_factor)
    gnss = None
    if m.gnss:
        g = m.gnss
        lonlat, fix = tab.vector([g["longitude"], g["latitude"]], optional_rows=True)
        n = len(tab)
        lon, lat = positions_deg(path, lonlat, fix, tab.lines, f"{g['longitude']!r}/{g['latitude']!r}")
        rows = np.ones(n, bool)  # rows that are GNSS samples
        if "fix" in g:
            flag = tab.numeric(g["fix"])
            bad = ~np.isin(flag, (0.0, 1.0))
            if bad.any():
                i = int(np.flatnonzero(bad)[0])
                raise InputError(f"{path}: line {tab.lines[i]}, column {g['fix']!r}: {flag[i]!r}, expected 0 or 1")
            rows = flag == 1.0
            meta["gnss_rows_between_fixes"] = int((~rows).sum())

        def col(key, factor=1.0, nonneg=False):
            if key not in g:
                return np.full(n, np.nan)
            v = np.where(fix, tab.numeric(g[key], allow_empty=True) * factor, np.nan)
            if nonneg and (v[rows] < 0).any():
                i = int(np.flatnonzero(rows & (v < 0))[0])
                raise InputError(f"{path}: line {tab.lines[i]}, column {g[key]!r}: negative value, expected >= 0")
            return v

        gnss = Stream("gnss", {k: v[rows] for k, v in {
            "t_s": t, "fix": fix, "lon_deg": lon, "lat_deg": lat, "alt_m": col("altitude"),
            "speed_mps": col("speed", m.speed_factor, True), "course_rad": col("course", m.course_factor),
            "pos_sigma_m": col("pos_sigma", 1.0, True), "speed_sigma_mps": col("speed_sigma", m.speed_factor, True),
            "course_sigma_rad": col("course_sigma", m.course_factor, True)}.items()})
        meta["gnss_rows_without_fix"] = int((~fix[rows]).sum())
    consts = {}
    if m.R_body_from_phone is not None:
        consts["R_body_from_phone"] = m.R_body_from_phone
        meta["mount_source"] = f"{m.path.name} [mount]"
    meta["ignored_columns"] = [c for c in tab.columns if c not in needed]
    return SensorLog(mag=mag, acc=acc, gyro=gyro, gnss=gnss, constants=consts, metadata=meta)

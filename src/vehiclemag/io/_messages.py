"""Shared parts of the message-log importers (ROS bags, PX4 ULog, ArduPilot DataFlash).

A message log is read one message at a time into a :class:`SampleBuffer` per stream
(an integer timestamp [ns] and a few floats per sample, so memory grows with the
samples kept, not with the file). :func:`assemble` puts the buffers on one clock
(seconds since the earliest kept sample), sorts each stream by its timestamp
(counting the samples that arrived out of order), refuses repeated timestamps, and
builds the :class:`~vehiclemag.sensing.sensor_log.SensorLog`.
"""

from __future__ import annotations

import datetime as _dt
import importlib
from array import array

import numpy as np

from vehiclemag.errors import InputError
from vehiclemag.sensing.sensor_log import SensorLog, Stream

#: GNSS columns of the ``gnss`` stream, in buffer order after ``fix``.
GNSS_COLUMNS = ("lon_deg", "lat_deg", "alt_m", "speed_mps", "course_rad", "pos_sigma_m", "speed_sigma_mps",
                "course_sigma_rad")
#: Stamps before this (2000-01-01) are not wall-clock UTC (boot time, simulated time).
_WALL_CLOCK_NS = 946_684_800 * 10**9


def require_module(name: str, fmt: str):
    """Import ``name`` (an optional dependency) or say how to install it."""
    try:
        return importlib.import_module(name)
    except ImportError:
        raise InputError(f"--format {fmt} needs the Python package {name!r}: pip install 'vehiclemag[robotics]'") \
            from None


def parse_options(options, allowed: dict, fmt: str) -> dict:
    """Check importer options (``--topic KEY=VALUE`` pairs): every key known, values as given."""
    opts = dict(options or {})
    unknown = sorted(set(opts) - set(allowed))
    if unknown:
        raise InputError(f"--format {fmt}: unknown option(s) {unknown}; expected "
                         + "; ".join(f"{k}: {v}" for k, v in allowed.items()))
    return opts


def option_choice(opts: dict, key: str, allowed, default, where: str):
    """``opts[key]`` (or ``default``), which must be one of ``allowed``."""
    v = opts.get(key, default)
    if v not in allowed:
        names = ", ".join(str(a) for a in allowed if a is not None)
        raise InputError(f"{where}: --topic {key}={v!r}, expected one of {names}")
    return v


def option_number(opts: dict, key: str, default, typ, where: str):
    """``opts[key]`` (or ``default``) converted with ``typ`` (int or float)."""
    try:
        return typ(opts.get(key, default))
    except ValueError:
        what = "an integer" if typ is int else "a number"
        raise InputError(f"{where}: --topic {key}={opts[key]!r}, expected {what}") from None


class SampleBuffer:
    """Samples of one stream as they are read: an int timestamp [ns] and ``width`` floats each.

    ``where`` names the source (topic or message) in errors.
    """

    def __init__(self, where: str, width: int):
        self.where = where
        self.width = width
        self._t = array("q")  # 8 bytes a stamp, 8 a value: the buffer holds what the log will
        self._v = array("d")
        self._blocks: list = []  # (t_ns (n,), values (n, width)) read as arrays

    def add(self, t_ns: int, values) -> None:
        self._t.append(t_ns)
        self._v.extend(values)

    def extend(self, t_ns, values) -> None:
        """Append a block of samples (a reader that decodes a whole message type at once)."""
        self._blocks.append((np.asarray(t_ns, dtype=np.int64), np.asarray(values, dtype=float).reshape(-1, self.width)))

    def __len__(self) -> int:
        return len(self._t) + sum(len(b[0]) for b in self._blocks)

    def arrays(self):
        """(t_ns (N,) int64, values (N, width) float), sorted by time; (reordered count) too."""
        t = np.concatenate([np.frombuffer(self._t, dtype=np.int64)] + [b[0] for b in self._blocks])
        v = np.concatenate([np.frombuffer(self._v, dtype=float).reshape(len(self._t), self.width)]
                           + [b[1] for b in self._blocks])
        order = np.argsort(t, kind="stable")
        reordered = int(np.count_nonzero(order != np.arange(len(t))))
        t, v = t[order], v[order]
        dup = np.flatnonzero(np.diff(t) == 0)
        if dup.size:
            i = int(order[dup[0] + 1])
            raise InputError(f"{self.where}: sample {i} repeats the timestamp {int(t[dup[0]])} ns of an earlier "
                             "sample; expected distinct timestamps")
        return t, v, reordered


def utc_iso(t_ns: int) -> str:
    return _dt.datetime.fromtimestamp(t_ns / 1e9, tz=_dt.timezone.utc).isoformat()


def assemble(buffers: dict, meta: dict, constants=None, *, utc_offset_ns: int | None = 0) -> SensorLog:
    """The SensorLog of ``buffers`` (stream name -> :class:`SampleBuffer`).

    Widths: ``mag`` 3 (b [T]), ``acc`` 3 (f [m/s²]), ``gyro`` 3 (w [rad/s]), ``gnss`` 1 + 8
    (fix, then :data:`GNSS_COLUMNS`). Time: seconds since the earliest sample of any
    stream; ``meta['t0_utc']`` is that instant when ``utc_offset_ns`` (UTC minus the
    stamps' clock) is known and the result is a wall-clock time.
    """
    mag = buffers.get("mag")
    if mag is None or len(mag) == 0:
        raise InputError(f"{meta.get('source_file', 'log')}: no magnetometer samples "
                         f"({mag.where if mag is not None else 'no magnetometer source'})")
    arrays = {n: b.arrays() for n, b in buffers.items() if b is not None and len(b)}
    t0 = min(int(a[0][0]) for a in arrays.values())
    meta.setdefault("sources", {})
    meta["reordered_samples"] = {n: a[2] for n, a in arrays.items()}
    streams = {}
    for name, (t_ns, v, _) in arrays.items():
        t = (t_ns - t0) * 1e-9
        if name != "gnss" and not np.isfinite(v).all():
            i = int(np.flatnonzero(~np.isfinite(v).all(axis=1))[0])
            raise InputError(f"{buffers[name].where}: sample {i} (in time order) holds {v[i].tolist()}; "
                             "expected finite numbers")
        meta["sources"].setdefault(name, buffers[name].where)
        if name == "mag":
            streams[name] = Stream("mag", {"t_s": t, "b_T": v}, copy=False)
        elif name == "acc":
            streams[name] = Stream("acc", {"t_s": t, "f_mps2": v}, copy=False)
        elif name == "gyro":
            streams[name] = Stream("gyro", {"t_s": t, "w_radps": v}, copy=False)
        elif name == "gnss":
            fix = v[:, 0] > 0.5
            bad = fix & ~((np.abs(v[:, 2]) <= 90) & (np.abs(v[:, 1]) <= 180))
            if bad.any():
                i = int(np.flatnonzero(bad)[0])
                raise InputError(f"{buffers[name].where}: fix {i} at longitude {v[i, 1]!r}, latitude {v[i, 2]!r}; "
                                 "expected a position in degrees")
            cols = {"t_s": t, "fix": fix}
            for j, key in enumerate(GNSS_COLUMNS, start=1):
                cols[key] = np.where(fix, v[:, j], np.nan)
            streams[name] = Stream("gnss", cols, copy=False)
            meta["gnss_rows_without_fix"] = int((~fix).sum())
    meta["t0_stamp_ns"] = t0
    if utc_offset_ns is not None and t0 + utc_offset_ns >= _WALL_CLOCK_NS:
        meta["t0_utc"] = utc_iso(t0 + utc_offset_ns)
    elif "t0_utc" not in meta:
        meta["t0_utc_missing"] = "the stamps are not wall-clock UTC; the Earth-field model date is today"
    return SensorLog(constants=constants or {}, metadata=meta, **streams)

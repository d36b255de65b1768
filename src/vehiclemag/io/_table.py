"""Shared helpers of the importers: a text table with line numbers, unit factors, checks.

Every error is an :class:`~vehiclemag.errors.InputError` naming the file, the line
(1-based, as an editor shows it) and the column, and saying what was expected.
Nothing is silently dropped: the importers record what they leave out in the log's
``metadata``.
"""

from __future__ import annotations

import datetime as _dt
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from vehiclemag.errors import InputError

#: Magnetic-field units -> tesla per unit.
MAG_UNITS = {"T": 1.0, "tesla": 1.0, "mT": 1e-3, "uT": 1e-6, "µT": 1e-6, "microtesla": 1e-6,
             "nT": 1e-9, "gauss": 1e-4, "G": 1e-4, "mG": 1e-7, "milligauss": 1e-7}
#: Acceleration units -> m/s² per unit (standard gravity for "g").
G0_MPS2 = 9.80665
ACC_UNITS = {"mps2": 1.0, "m/s2": 1.0, "m/s^2": 1.0, "m/s²": 1.0, "g": G0_MPS2}
#: Angular-rate units -> rad/s per unit.
GYRO_UNITS = {"radps": 1.0, "rad/s": 1.0, "degps": np.pi / 180.0, "deg/s": np.pi / 180.0}
#: Time units -> seconds per unit ("iso" is a datetime text, handled apart).
TIME_UNITS = {"s": 1.0, "ms": 1e-3, "us": 1e-6, "µs": 1e-6, "ns": 1e-9}
#: Speed units -> m/s per unit.
SPEED_UNITS = {"mps": 1.0, "m/s": 1.0, "kmh": 1.0 / 3.6, "km/h": 1.0 / 3.6, "mph": 0.44704, "knots": 0.514444}
#: Angle units -> rad per unit.
ANGLE_UNITS = {"deg": np.pi / 180.0, "rad": 1.0}


def parse_utc(text: str, where: str) -> _dt.datetime:
    """An ISO 8601 datetime (no zone = UTC) as an aware datetime; an InputError naming ``where``."""
    try:
        d = _dt.datetime.fromisoformat(str(text))
    except ValueError:
        raise InputError(f"{where}: {text!r} is not an ISO 8601 datetime (e.g. 2025-06-11 20:34:27+00:00)") from None
    return d.replace(tzinfo=_dt.timezone.utc) if d.tzinfo is None else d


def unit_factor(table: dict, unit, what: str, where: str) -> float:
    """Factor of ``unit`` in ``table``; an InputError listing the known units otherwise."""
    if not isinstance(unit, str) or unit not in table:
        raise InputError(f"{where}: unknown {what} unit {unit!r}; expected one of {sorted(table)}")
    return float(table[unit])


@dataclass(frozen=True)
class TextTable:
    """Cells of a delimited text file as strings, with the line number of each row.

    ``cells`` maps a column name to an (N,) object array of stripped strings
    ("" where the field is empty); ``lines`` (N,) holds each row's 1-based line number.
    """

    path: Path
    cells: dict
    lines: np.ndarray

    def __len__(self) -> int:
        return int(self.lines.shape[0])

    @property
    def columns(self) -> list:
        return list(self.cells)

    def require(self, names, what: str = "") -> None:
        missing = [c for c in names if c not in self.cells]
        if missing:
            extra = f" ({what})" if what else ""
            raise InputError(f"{self.path}: missing column(s) {missing}{extra}; the file has {self.columns}")

    def numeric(self, name: str, *, allow_empty: bool = False) -> np.ndarray:
        """Column ``name`` as float; empty fields become NaN only with ``allow_empty``."""
        self.require([name])
        raw = self.cells[name]
        try:  # fast path: every field a finite number
            fast = raw.astype(float)
            if np.isfinite(fast).all():
                return fast
        except ValueError:
            pass
        out = np.empty(len(raw), float)
        for i, s in enumerate(raw):
            if s == "":
                if not allow_empty:
                    raise InputError(f"{self.path}: line {self.lines[i]}, column {name!r}: empty field, "
                                     "expected a number")
                out[i] = np.nan
                continue
            try:
                v = float(s)
            except ValueError:
                raise InputError(f"{self.path}: line {self.lines[i]}, column {name!r}: {s!r} is not a "
                                 "number") from None
            if not np.isfinite(v):
                raise InputError(f"{self.path}: line {self.lines[i]}, column {name!r}: {s!r} is not a "
                                 "finite number")
            out[i] = v
        return out

    def iso_times(self, name: str) -> tuple[np.ndarray, str]:
        """Column ``name`` of ISO 8601 datetimes -> (seconds since the first row, first row as ISO UTC).

        A datetime without a zone is taken as UTC (said in the importer's metadata).
        """
        self.require([name])
        out = np.empty(len(self), float)
        t0 = None
        for i, s in enumerate(self.cells[name]):
            d = parse_utc(s, f"{self.path}: line {self.lines[i]}, column {name!r}")
            if t0 is None:
                t0 = d
            out[i] = (d - t0).total_seconds()
        return out, (t0.astimezone(_dt.timezone.utc).isoformat() if t0 is not None else "")

    def vector(self, names, *, optional_rows: bool = False):
        """Columns ``names`` stacked (N, k) as float.

        With ``optional_rows`` a row whose fields are ALL empty has no sample of this
        quantity (returned mask False); a row with some but not all fields empty is an
        error. Returns (values (M, k) of the present rows, mask (N,)).
        """
        cols = [self.numeric(n, allow_empty=optional_rows) for n in names]
        v = np.stack(cols, axis=1) if cols else np.empty((len(self), 0))
        nan = np.isnan(v)
        present = ~nan.any(axis=1)
        partial = nan.any(axis=1) & ~nan.all(axis=1)
        if partial.any():
            i = int(np.flatnonzero(partial)[0])
            empty = [n for n, m in zip(names, nan[i]) if m]
            raise InputError(f"{self.path}: line {self.lines[i]}, column(s) {empty}: empty while "
                             f"{[n for n in names if n not in empty]} hold values; expected all or none")
        return v[present], present


def read_delimited(path, *, delimiter: str | None = ",", header_line: int | None = 1,
                   names=None, comment: str | None = None) -> TextTable:
    """Read a text table. ``delimiter`` None splits on whitespace.

    ``header_line`` is the 1-based line holding the column names (data start on the
    next line); None means no header and ``names`` give the columns. Blank lines and
    lines starting with ``comment`` are skipped; every other line must have as many
    fields as there are columns.
    """
    path = Path(path)
    if not path.is_file():
        raise InputError(f"{path}: not found (expected a file)")
    try:
        text = path.read_text(encoding="utf-8-sig")
    except UnicodeDecodeError as err:
        raise InputError(f"{path}: not a UTF-8 text file ({err})") from None
    all_lines = text.splitlines()

    def split(line):
        fields = line.split() if delimiter is None else line.split(delimiter)
        return [f.strip() for f in fields]

    if header_line is not None:
        if header_line < 1 or header_line > len(all_lines):
            raise InputError(f"{path}: header line {header_line} does not exist ({len(all_lines)} lines)")
        names = split(all_lines[header_line - 1])
        start = header_line
    else:
        if names is None:
            raise InputError(f"{path}: no header line and no column names given")
        start = 0
    names = list(names)
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup or "" in names:
        raise InputError(f"{path}: line {header_line}: column names must be unique and non-empty, got {names}")
    rows, lines = [], []
    for k in range(start, len(all_lines)):
        line = all_lines[k]
        s = line.strip()
        if not s or (comment and s.startswith(comment)):
            continue
        fields = split(line)
        if len(fields) != len(names):
            raise InputError(f"{path}: line {k + 1}: {len(fields)} fields, expected {len(names)} ({names})")
        rows.append(fields)
        lines.append(k + 1)
    if not rows:
        raise InputError(f"{path}: no data rows")
    arr = np.array(rows, dtype=object)
    cells = {n: arr[:, j] for j, n in enumerate(names)}
    return TextTable(path, cells, np.array(lines, dtype=int))


def spread_repeated_times(path, t_s, lines, column: str) -> tuple[np.ndarray, int]:
    """Time stamps with runs of equal values spread out: (times, rows re-timed).

    A logger that stamps a burst of samples on *receipt* writes rows with one time and
    different readings. The last row of such a run keeps the stamp (it arrived then);
    the others are spread evenly back over the interval since the previous distinct stamp,
    ``t_prev + (k + 1) · (t - t_prev) / m`` for the ``m`` rows of the run (``k = 0..m-1``).
    A run at the start of the file takes the spacing of the next interval. A time that
    goes *back* is still an error (:func:`check_increasing`)."""
    t = np.asarray(t_s, float).copy()
    n = len(t)
    if n < 2:
        return t, 0
    check_increasing(path, t, lines, column, strict=False)
    starts = np.flatnonzero(np.concatenate([[True], np.diff(t) > 0]))
    ends = np.append(starts[1:], n)
    moved = 0
    for lo, hi in zip(starts, ends):
        m = hi - lo
        if m == 1:
            continue
        if lo > 0:
            t_prev = t[lo - 1]
        elif hi < n:
            t_prev = t[lo] - (t[hi] - t[lo])  # first run: assume the next interval's spacing
        else:
            raise InputError(f"{path}: column {column!r}: every row has the same time {t[lo]!r}")
        t[lo:hi] = t_prev + (np.arange(m) + 1) * (t[hi - 1] - t_prev) / m
        moved += m - 1
    return t, moved


def check_increasing(path, t_s, lines, column: str, *, strict: bool = True) -> None:
    """Strictly increasing time (``strict=False``: non-decreasing), else an InputError naming
    the line and column."""
    t = np.asarray(t_s, float)
    bad = np.flatnonzero(np.diff(t) <= 0) if strict else np.flatnonzero(np.diff(t) < 0)
    if bad.size:
        i = int(bad[0]) + 1
        raise InputError(f"{path}: line {lines[i]}, column {column!r}: time {t[i]!r} is not after the previous "
                         f"row's {t[i - 1]!r} (line {lines[i - 1]}); expected "
                         f"{'strictly increasing' if strict else 'non-decreasing'} time")


def positions_deg(path, lonlat, fix, lines, columns: str):
    """Longitude/latitude arrays (N,) [deg], NaN where there is no fix; a value outside
    [-180, 180] x [-90, 90] is an error naming the file, line and ``columns``."""
    n = len(fix)
    lon = np.full(n, np.nan)
    lat = np.full(n, np.nan)
    lon[fix], lat[fix] = lonlat[:, 0], lonlat[:, 1]
    bad = fix & ((np.abs(lat) > 90) | (np.abs(lon) > 180))
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        raise InputError(f"{path}: line {lines[i]}, columns {columns}: ({lon[i]}, {lat[i]}) "
                         "is not a position in degrees")
    return lon, lat

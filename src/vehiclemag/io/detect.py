"""``load_log(path, format=None)``: one entry point for every log format.

Known formats (:data:`KNOWN_FORMATS`, name -> loader taking the path):

=====================  ==============================================================
``vehiclemag-parquet``  a log written by :meth:`SensorLog.save_parquet`
``sensorlogger``        a merged Sensor Logger CSV (:mod:`.sensorlogger`)
``android-text``        an Android text recording folder (:mod:`.android_text`)
``ios-text``            an iOS text recording folder (:mod:`.android_text`)
=====================  ==============================================================

Any other delimited text log is read with a mapping TOML (:mod:`.csv_mapping`):
pass the mapping's path as ``format`` (``load_log("run.csv", format="run.toml")``).

Detection, when ``format`` is None, looks at the contents, not the file name:

* a file starting with the Parquet magic ``PAR1`` whose schema metadata has the
  ``vehiclemag`` key -> ``vehiclemag-parquet``;
* a folder (or a file inside it) with a headerless whitespace-numeric
  ``magnetometer.txt``: 7 fields per line -> ``android-text``; 4 fields and a
  ``description.txt`` -> ``ios-text``;
* a CSV whose header line has Sensor Logger's column names (``time``, ``mag_x/y/z``
  and ``bearing``, ``acc_x`` or ``gyro_x``) -> ``sensorlogger``.

Nothing else is guessed: a file that matches none raises an :class:`InputError`
that says what was seen and lists the known formats.
"""

from __future__ import annotations

from pathlib import Path

from vehiclemag.errors import InputError
from vehiclemag.sensing.sensor_log import load_parquet

from . import sensorlogger
from .android_text import field_count, load_android_text, load_ios_text, recording_folder
from .csv_mapping import load_mapped_csv

KNOWN_FORMATS = {
    "vehiclemag-parquet": load_parquet,
    "sensorlogger": sensorlogger.load_sensorlogger,
    "android-text": load_android_text,
    "ios-text": load_ios_text,
}
_MAPPING_HINT = "or a mapping TOML path as format= for any other delimited log (see vehiclemag.io.csv_mapping)"


def _known() -> str:
    return ", ".join(KNOWN_FORMATS) + f"; {_MAPPING_HINT}"


def _first_line(path: Path) -> str | None:
    try:
        with open(path, encoding="utf-8-sig") as fh:
            for line in fh:
                if line.strip():
                    return line.strip()
    except (OSError, UnicodeDecodeError):
        return None
    return None


def detect_format(path) -> str:
    """Name of the format of ``path`` (a key of :data:`KNOWN_FORMATS`); InputError if none matches."""
    p = Path(path)
    if not p.exists():
        raise InputError(f"log {p}: not found")
    seen = []
    if p.is_file():
        if p.stat().st_size == 0:
            raise InputError(f"log {p}: an empty file (0 bytes); expected a sensor log. Known formats: {_known()}")
        from vehiclemag.sensing.parquet_file import sniff

        kind, why = sniff(p)
        if kind == "damaged":
            raise InputError(f"log {p}: {why}; expected a whole Parquet file")
        if kind == "vehiclemag":
            return "vehiclemag-parquet"
        if kind == "other":
            raise InputError(f"log {p}: a Parquet file without 'vehiclemag' metadata (not written by "
                             f"vehiclemag). Known formats: {_known()}")
    folder = recording_folder(p)
    mag = folder / "magnetometer.txt"
    if (p.is_dir() or p.suffix == ".txt") and mag.is_file():
        n = field_count(mag)
        if n == 7:
            return "android-text"
        if n == 4 and (folder / "description.txt").is_file():
            return "ios-text"
        seen.append(f"{mag} has {n} whitespace numeric fields per line (7: Android; 4 with description.txt: iOS)")
    if p.is_file():
        line = _first_line(p)
        if line is None:
            seen.append("not a UTF-8 text file")
        else:
            fields = [f.strip() for f in line.split(",")]
            if sensorlogger.sniff(fields):
                return "sensorlogger"
            seen.append(f"first line {line[:120]!r}")
    elif not seen:
        seen.append("a folder without magnetometer.txt")
    raise InputError(f"log {p}: format not recognised ({'; '.join(seen)}). Known formats: {_known()}")


def load_log(path, format=None):
    """Read a log into a :class:`~vehiclemag.sensing.sensor_log.SensorLog`.

    ``format``: None (detect from the contents), a key of :data:`KNOWN_FORMATS`, or
    the path of a mapping TOML (:mod:`vehiclemag.io.csv_mapping`).
    """
    if format is None:
        format = detect_format(path)
    if isinstance(format, Path) or (isinstance(format, str) and format not in KNOWN_FORMATS
                                    and format.endswith(".toml")):
        return load_mapped_csv(path, format)
    if format not in KNOWN_FORMATS:
        raise InputError(f"log {path}: unknown format {format!r}. Known formats: {_known()}")
    return KNOWN_FORMATS[format](path)

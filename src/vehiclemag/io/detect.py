"""``load_log(path, format=None)``: one entry point for every log format.

Known formats (:data:`KNOWN_FORMATS`, name -> loader taking the path):

=====================  ==============================================================
``vehiclemag-parquet``  a log written by :meth:`SensorLog.save_parquet`
``sensorlogger``        a merged Sensor Logger CSV (:mod:`.sensorlogger`)
``android-text``        an Android text recording folder (:mod:`.android_text`)
``ios-text``            an iOS text recording folder (:mod:`.android_text`)
``rosbag``              a ROS 1 ``.bag``, ROS 2 ``.db3``/``.mcap`` or bag folder (:mod:`.rosbag`)
``ulog``                a PX4 ULog ``.ulg`` (:mod:`.ulog`)
``dataflash``           an ArduPilot DataFlash ``.bin`` (:mod:`.dataflash`)
=====================  ==============================================================

``options`` (CLI ``--topic KEY=VALUE``) choose topics and streams of the last three
(``{"mag": "/imu/mag"}``; each module's ``OPTIONS`` lists its keys).

Any other delimited text log is read with a mapping TOML (:mod:`.csv_mapping`):
pass the mapping's path as ``format`` (``load_log("run.csv", format="run.toml")``).
A TOML with a ``[rosbag]`` table maps a vendor message in a bag instead
(:mod:`.rosbag_mapping`).

Detection, when ``format`` is None, looks at the contents, not the file name:

* a file starting with the Parquet magic ``PAR1`` whose schema metadata has the
  ``vehiclemag`` key -> ``vehiclemag-parquet``;
* a folder (or a file inside it) with a headerless whitespace-numeric
  ``magnetometer.txt``: 7 fields per line -> ``android-text``; 4 fields and a
  ``description.txt`` -> ``ios-text``;
* a ROS 1 bag (``#ROSBAG V2.0``), an MCAP file, an SQLite file with rosbag2's
  ``topics``/``messages`` tables, or a folder with a rosbag2 ``metadata.yaml`` -> ``rosbag``;
* the ULog magic ``ULog 01 12 35`` -> ``ulog``; a first record ``A3 95 80`` of length 89
  (DataFlash's FMT) -> ``dataflash``;
* a CSV whose header line has Sensor Logger's column names (``time``, ``mag_x/y/z``
  and ``bearing``, ``acc_x`` or ``gyro_x``) -> ``sensorlogger``.

Nothing else is guessed: a file that matches none raises an :class:`InputError`
that says what was seen and lists the known formats.
"""

from __future__ import annotations

from pathlib import Path

from vehiclemag.errors import InputError
from vehiclemag.sensing.sensor_log import load_parquet

from . import dataflash, rosbag, sensorlogger, ulog
from .android_text import field_count, load_android_text, load_ios_text, recording_folder
from .csv_mapping import load_mapped_csv
from .rosbag_mapping import is_rosbag_mapping, read_rosbag_mapping

KNOWN_FORMATS = {
    "vehiclemag-parquet": load_parquet,
    "sensorlogger": sensorlogger.load_sensorlogger,
    "android-text": load_android_text,
    "ios-text": load_ios_text,
    "rosbag": rosbag.load_rosbag,
    "ulog": ulog.load_ulog,
    "dataflash": dataflash.load_dataflash,
}
#: Formats that take ``options`` (topic and stream choices).
WITH_OPTIONS = ("rosbag", "ulog", "dataflash")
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
    if rosbag.sniff(p):
        return "rosbag"
    if p.is_file():
        if p.stat().st_size == 0:
            raise InputError(f"log {p}: an empty file (0 bytes); expected a sensor log. Known formats: {_known()}")
        if ulog.sniff(p):
            return "ulog"
        if dataflash.sniff(p):
            return "dataflash"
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


def load_log(path, format=None, options=None):
    """Read a log into a :class:`~vehiclemag.sensing.sensor_log.SensorLog`.

    ``format``: None (detect from the contents), a key of :data:`KNOWN_FORMATS`, or
    the path of a mapping TOML (:mod:`vehiclemag.io.csv_mapping`, or
    :mod:`vehiclemag.io.rosbag_mapping` when it has a ``[rosbag]`` table).
    ``options``: topic/stream choices of the formats in :data:`WITH_OPTIONS`.
    """
    if format is None:
        format = detect_format(path)
    if isinstance(format, Path) or (isinstance(format, str) and format not in KNOWN_FORMATS
                                    and format.endswith(".toml")):
        if is_rosbag_mapping(format):
            return rosbag.load_rosbag(path, options, mapping=read_rosbag_mapping(format))
        _no_options(path, "a CSV mapping", options)
        return load_mapped_csv(path, format)
    if format not in KNOWN_FORMATS:
        raise InputError(f"log {path}: unknown format {format!r}. Known formats: {_known()}")
    if format in WITH_OPTIONS:
        return KNOWN_FORMATS[format](path, options)
    _no_options(path, format, options)
    return KNOWN_FORMATS[format](path)


def _no_options(path, what, options) -> None:
    if options:
        raise InputError(f"log {path}: --topic/--stream options {sorted(options)} apply to "
                         f"{', '.join(WITH_OPTIONS)} logs, not to {what}")

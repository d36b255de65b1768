"""Log import: every importer produces a :class:`vehiclemag.sensing.sensor_log.SensorLog`.

:func:`load_log` reads any known format (detected from the contents when not given),
:data:`KNOWN_FORMATS` lists them; a mapping TOML describes any other delimited log
(:mod:`.csv_mapping`). :func:`estimate_mount_orientation` estimates the unknown pose
of the phone in the car from GNSS and the accelerometer. Formats: ``docs/log-formats.md``.
"""

from .detect import KNOWN_FORMATS, detect_format, load_log
from .orientation import MountEstimate, estimate_mount_orientation

__all__ = ["KNOWN_FORMATS", "MountEstimate", "detect_format", "estimate_mount_orientation", "load_log"]

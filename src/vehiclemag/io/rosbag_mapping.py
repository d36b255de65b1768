"""A small TOML mapping for a vendor message in a ROS bag (text sentences or a custom type).

Passed as the format (``load_log("run.bag", format="vn100.toml")``; a TOML with a
``[rosbag]`` table is a bag mapping, any other TOML a CSV mapping). Every key not
listed here is an error naming the key and the file::

    [rosbag]
    topic = "/vectornav/raw"   # the topic carrying the vendor message (required)
    text = "data"              # a text message (std_msgs/String): the field holding one sentence;
                               # its fields are split at `delimiter`, field 0 is the sentence name
    delimiter = ","            # with text (default ",")
    sentence = "$VNYMR"        # with text: only sentences whose field 0 is this are read (others
                               # are counted in metadata['not_imported'])
    checksum = "nmea"          # with text, optional: the "*hh" XOR checksum after the last field is
                               # verified (a mismatch is an error naming the message)
    time = "header"            # "header" (header.stamp, default when the type has a header),
                               # "receive" (the bag's receive time; the default for a type
                               # without a header, e.g. std_msgs/String) or a field path of a
                               # Time field ("stamp")

    [mag]                      # required
    fields = [4, 5, 6]         # text: field indices; a message: field paths ("magnetic_field.x")
    unit = "gauss"             # uT, nT, mT, T, gauss, G, mG

    [acc]                      # optional
    fields = [7, 8, 9]
    unit = "mps2"              # mps2 or g
    convention = "specific_force"   # or "gravity" (points down at rest: the sign is flipped)

    [gyro]                     # optional
    fields = [10, 11, 12]
    unit = "radps"             # radps or degps

    [metadata]                 # free-form, copied to metadata['mapping'] (e.g. the sensor's axes)

A VN-100 ``$VNYMR`` sentence is ``$VNYMR,yaw,pitch,roll,magX,magY,magZ,accX,accY,accZ,
gyroX,gyroY,gyroZ*hh`` (gauss, m/s², rad/s, in the VN-100 body frame x forward, y right,
z down; the acceleration is the specific force): ``fields = [4, 5, 6]``, ``[7, 8, 9]``,
``[10, 11, 12]``. The sensor's axes are taken as the sensor ("phone") frame as given.
"""

from __future__ import annotations

import tomllib
from dataclasses import dataclass, field
from functools import reduce
from pathlib import Path

from vehiclemag.errors import InputError

from ._messages import SampleBuffer
from ._table import ACC_UNITS, GYRO_UNITS, MAG_UNITS, unit_factor

_SECTIONS = {
    "rosbag": {"topic", "text", "delimiter", "sentence", "checksum", "time"},
    "mag": {"fields", "unit"},
    "acc": {"fields", "unit", "convention"},
    "gyro": {"fields", "unit"},
    "metadata": None,
}
_UNITS = {"mag": (MAG_UNITS, "field"), "acc": (ACC_UNITS, "acceleration"), "gyro": (GYRO_UNITS, "angular-rate")}


def is_rosbag_mapping(path) -> bool:
    """True if the TOML at ``path`` has a ``[rosbag]`` table (else it is a CSV mapping)."""
    try:
        return "rosbag" in tomllib.loads(Path(path).read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, tomllib.TOMLDecodeError):
        return False


@dataclass
class RosMapping:
    """A validated bag mapping (see the module docstring); build with :func:`read_rosbag_mapping`."""

    path: Path
    topic: str
    text: str | None = None
    delimiter: str = ","
    sentence: str | None = None
    checksum: str | None = None
    time: str | None = None
    roles: dict = field(default_factory=dict)  # role -> (fields, factor)
    extra: dict = field(default_factory=dict)
    counts: dict = field(default_factory=dict)

    def buffers(self, where: str) -> dict:
        return {r: SampleBuffer(f"{where}: topic {self.topic!r} ({r} by mapping {self.path.name})", 3)
                for r in self.roles}

    def _stamp(self, msg, t_recv: int, use_receive: bool, where: str):
        mode = self.time or ("header" if hasattr(msg, "header") else "receive")
        if use_receive or mode == "receive":
            return t_recv, "receive time"
        st = _path_get(msg, "header.stamp" if mode == "header" else mode, where)
        ns = int(st.sec) * 1_000_000_000 + int(st.nanosec)
        if ns <= 0:
            raise InputError(f"{where}: {mode} stamp is zero; set time = \"receive\" in {self.path.name}")
        return ns, mode if mode != "header" else "header.stamp"

    def add(self, buffers: dict, msg, t_recv: int, use_receive: bool, where: str, topic: str, sources: dict):
        n = self.counts.setdefault("messages", 0)
        self.counts["messages"] = n + 1
        w = f"{where}: topic {topic!r} message {n}"
        t, src = self._stamp(msg, t_recv, use_receive, w)
        for role in self.roles:
            sources.setdefault(role, f"{src} (mapping {self.path.name})")
        if self.text is None:
            for role, (fields, factor) in self.roles.items():
                buffers[role].add(t, tuple(_number(_path_get(msg, f, w), f, w) * factor for f in fields))
            return
        line = str(_path_get(msg, self.text, w)).strip()
        if self.checksum == "nmea":
            line = _nmea_body(line, w)
        parts = line.split(self.delimiter)
        if self.sentence is not None and parts[0].strip() != self.sentence:
            key = f"other_sentences ({parts[0].strip()[:16]})"
            self.counts[key] = self.counts.get(key, 0) + 1
            return
        for role, (fields, factor) in self.roles.items():
            vals = []
            for i in fields:
                if i >= len(parts):
                    raise InputError(f"{w}: sentence {line[:80]!r} has {len(parts)} fields, the mapping "
                                     f"{self.path.name} reads field {i}")
                vals.append(_number(parts[i].strip(), f"field {i}", w) * factor)
            buffers[role].add(t, tuple(vals))


def _nmea_body(line: str, where: str) -> str:
    star = line.rfind("*")
    if star < 0 or not line.startswith("$"):
        raise InputError(f"{where}: {line[:80]!r} has no '$...*hh' checksum (checksum = \"nmea\")")
    body, given = line[1:star], line[star + 1:star + 3]
    want = reduce(lambda a, c: a ^ ord(c), body, 0)
    try:
        ok = int(given, 16) == want
    except ValueError:
        ok = False
    if not ok:
        raise InputError(f"{where}: checksum {given!r} of {line[:80]!r}, expected {want:02X}")
    return "$" + body


def _number(v, name, where) -> float:
    try:
        x = float(v)
    except (TypeError, ValueError):
        raise InputError(f"{where}: {name} = {v!r} is not a number") from None
    if x != x or x in (float("inf"), float("-inf")):
        raise InputError(f"{where}: {name} = {v!r} is not a finite number")
    return x


def _path_get(msg, dotted: str, where: str):
    obj = msg
    for part in dotted.split("."):
        name, _, idx = part.partition("[")
        if not hasattr(obj, name):
            have = [k for k in getattr(type(obj), "__dataclass_fields__", {}) if not k.isupper() and k[0] != "_"]
            raise InputError(f"{where}: the message has no field {dotted!r} ({name!r} not in {have})")
        obj = getattr(obj, name)
        if idx:
            obj = obj[int(idx.rstrip("]"))]
    return obj


def read_rosbag_mapping(path) -> RosMapping:
    """Parse and validate a bag mapping; errors name the file, the section and the key."""
    path = Path(path)
    try:
        doc = tomllib.loads(path.read_text(encoding="utf-8"))
    except OSError:
        raise InputError(f"mapping {path}: not found") from None
    except tomllib.TOMLDecodeError as err:
        raise InputError(f"mapping {path}: not valid TOML ({err})") from None
    for sec, value in doc.items():
        if sec not in _SECTIONS or not isinstance(value, dict):
            raise InputError(f"mapping {path}: unknown section/key {sec!r}; expected tables {sorted(_SECTIONS)}")
        allowed = _SECTIONS[sec]
        bad = sorted(set(value) - allowed) if allowed is not None else []
        if bad:
            raise InputError(f"mapping {path}: unknown key(s) {bad} in [{sec}]; expected one of {sorted(allowed)}")
    r = doc["rosbag"]
    w = f"mapping {path}: [rosbag]"
    if not isinstance(r.get("topic"), str) or not r["topic"]:
        raise InputError(f"{w}: 'topic' (the vendor message's topic) is required")
    text = r.get("text")
    for key in ("delimiter", "sentence", "checksum"):
        if key in r and text is None:
            raise InputError(f"{w}: {key!r} goes with 'text' (a text sentence message)")
    if r.get("checksum") not in (None, "nmea"):
        raise InputError(f"{w}: checksum {r['checksum']!r}, expected 'nmea'")
    delim = r.get("delimiter", ",")
    if not isinstance(delim, str) or len(delim) != 1:
        raise InputError(f"{w}: delimiter {delim!r}, expected one character")
    if "mag" not in doc:
        raise InputError(f"mapping {path}: missing section [mag] (the magnetometer fields and unit)")
    roles = {}
    for role in ("mag", "acc", "gyro"):
        if role not in doc:
            continue
        sec, ws = doc[role], f"mapping {path}: [{role}]"
        fields = sec.get("fields")
        kind = int if text is not None else str
        if not isinstance(fields, list) or len(fields) != 3 or not all(
                isinstance(f, kind) and not isinstance(f, bool) for f in fields):
            want = "3 field indices (text sentences)" if text is not None else "3 field paths (e.g. \"mag.x\")"
            raise InputError(f"{ws}: 'fields' must be {want}, got {fields!r}")
        if text is not None and min(fields) < 1:
            raise InputError(f"{ws}: field 0 is the sentence name; values start at field 1")
        table, what = _UNITS[role]
        factor = unit_factor(table, sec.get("unit"), what, ws + " unit")
        if role == "acc":
            conv = sec.get("convention", "specific_force")
            if conv not in ("specific_force", "gravity"):
                raise InputError(f"{ws}: convention {conv!r}, expected 'specific_force' or 'gravity'")
            factor = factor if conv == "specific_force" else -factor
        roles[role] = (tuple(fields), factor)
    if ("acc" in roles) != ("gyro" in roles):
        raise InputError(f"mapping {path}: give both [acc] and [gyro] or neither (they replace the Imu topic)")
    return RosMapping(path=path, topic=r["topic"], text=text, delimiter=delim, sentence=r.get("sentence"),
                      checksum=r.get("checksum"), time=r.get("time"), roles=roles,
                      extra=dict(doc.get("metadata", {})))

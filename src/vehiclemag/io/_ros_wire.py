"""The few numbers the bag importer needs from the standard messages, straight from their wire bytes.

A full deserialization builds every field of every message (orientation, covariances,
...) as Python objects: most of the import time of a bag. These messages have a fixed
layout after the header's ``frame_id`` string, so the stamp, the frame id and the
wanted doubles are unpacked at known offsets instead:

* ROS 1: little-endian, packed; ``Header`` = seq, sec, nsec (uint32), frame_id (uint32
  length + bytes).
* ROS 2 (CDR, little-endian encapsulation ``00 01``): ``Header`` = sec (int32), nanosec
  (uint32), frame_id (uint32 length including the NUL + bytes); every primitive aligned
  to its size counted from after the 4-byte encapsulation header.

:func:`extract` returns the same tuple as :func:`from_message` (which reads a
deserialized message); anything else (big-endian CDR, a short buffer) gives None and the
caller deserializes the message in full.
"""

from __future__ import annotations

import struct

_U32 = struct.Struct("<I")
_I32U32 = struct.Struct("<iI")
_3U32 = struct.Struct("<III")
#: role -> (doubles to read after the header, their indices in that block)
_D = {
    # MagneticField: magnetic_field (3)
    "mag": (3, (0, 1, 2)),
    # Imu: orientation (4), cov (9), angular_velocity (3), cov (9), linear_acceleration (3), cov (9)
    "imu": (37, (25, 26, 27, 28, 13, 14, 15, 16)),
    # TwistStamped: linear (3), angular (3)
    "twist": (6, (0, 1)),
    # TwistWithCovarianceStamped: twist (6), covariance (36)
    "twistcov": (42, (0, 1, 6, 13)),
}
_STRUCTS = {role: struct.Struct(f"<{n}d") for role, (n, _) in _D.items()}
_FIX = struct.Struct("<3d9dB")


def _header_ros1(raw: bytes):
    _, sec, nsec = _3U32.unpack_from(raw, 0)
    (n,) = _U32.unpack_from(raw, 12)
    return sec * 1_000_000_000 + nsec, raw[16:16 + n].decode(), 16 + n


def _header_cdr(raw: bytes):
    sec, nsec = _I32U32.unpack_from(raw, 4)
    (n,) = _U32.unpack_from(raw, 12)
    return sec * 1_000_000_000 + nsec, raw[16:16 + max(n - 1, 0)].decode(), 16 + n


def _align(pos: int, size: int, base: int) -> int:
    """Next offset aligned to ``size`` counted from ``base`` (CDR); ROS 1 passes size 1."""
    return base + ((pos - base + size - 1) // size) * size


def extract(role: str, msgtype: str, raw: bytes, ros2: bool):
    """(stamp_ns, frame_id, values) from the wire bytes, or None (see the module docstring)."""
    if ros2 and raw[:2] != b"\x00\x01":
        return None
    try:
        stamp, frame, pos = (_header_cdr if ros2 else _header_ros1)(raw)
        if role == "fix":
            status = struct.unpack_from("<b", raw, pos)[0]
            pos = _align(pos + 1, 2, 4) if ros2 else pos + 1
            pos = _align(pos + 2, 8, 4) if ros2 else pos + 2
            v = _FIX.unpack_from(raw, pos)
            return stamp, frame, (status, v[0], v[1], v[2], v[3], v[7], v[12])
        key = role if role != "vel" else ("twistcov" if msgtype.endswith("CovarianceStamped") else "twist")
        if ros2:
            pos = _align(pos, 8, 4)
        v = _STRUCTS[key].unpack_from(raw, pos)
        return stamp, frame, tuple(v[i] for i in _D[key][1])
    except (struct.error, UnicodeDecodeError, IndexError):
        return None


def from_message(role: str, msg):
    """The tuple of :func:`extract` from a deserialized message."""
    st = msg.header.stamp
    stamp = int(st.sec) * 1_000_000_000 + int(st.nanosec)
    if role == "mag":
        f = msg.magnetic_field
        vals = (f.x, f.y, f.z)
    elif role == "imu":
        a, w = msg.linear_acceleration, msg.angular_velocity
        vals = (a.x, a.y, a.z, msg.linear_acceleration_covariance[0], w.x, w.y, w.z, msg.angular_velocity_covariance[0])
    elif role == "fix":
        c = msg.position_covariance
        vals = (msg.status.status, msg.latitude, msg.longitude, msg.altitude, c[0], c[4], msg.position_covariance_type)
    else:
        cov = getattr(msg.twist, "covariance", None)
        lin = (msg.twist.twist if cov is not None else msg.twist).linear
        vals = (lin.x, lin.y) + ((cov[0], cov[7]) if cov is not None else ())
    return stamp, msg.header.frame_id, tuple(float(x) for x in vals)

"""Importer for ROS 1 bags (``.bag``) and ROS 2 bags (``.db3``, ``.mcap``, or a bag folder with
``metadata.yaml``), read with the pure-Python ``rosbags`` library (no ROS installation).

Messages are taken by type; a role's topic is chosen automatically when exactly one
topic has a type it takes, and ``topics={"mag": "/imu/mag"}`` (CLI ``--topic mag=/imu/mag``)
chooses it otherwise:

=========  ==============================================  =================================
role       message types                                   log stream / columns
=========  ==============================================  =================================
``mag``    ``sensor_msgs/MagneticField`` [T]               ``mag.b_T``
``imu``    ``sensor_msgs/Imu``                             ``acc.f_mps2`` (``linear_acceleration``,
                                                           REP-145: specific force, up at rest),
                                                           ``gyro.w_radps`` (``angular_velocity``);
                                                           a field whose covariance[0] is -1 is
                                                           "not provided" and not imported
``fix``    ``sensor_msgs/NavSatFix``                       ``gnss`` rows: ``fix`` = status >= 0,
                                                           lon/lat/alt, ``pos_sigma_m`` =
                                                           sqrt of the mean of the east and
                                                           north variances (NaN when the
                                                           covariance type is UNKNOWN)
``vel``    ``geometry_msgs/TwistStamped`` or               GNSS velocity in ENU (REP-105, as
           ``TwistWithCovarianceStamped``                  ``nmea_navsat_driver`` publishes it):
                                                           ``speed_mps`` = |v_EN|,
                                                           ``course_rad`` = atan2(v_E, v_N);
                                                           with covariance ``speed_sigma_mps`` =
                                                           sqrt of the mean E/N variance and
                                                           ``course_sigma_rad`` = speed sigma /
                                                           speed; matched to the fix with the
                                                           nearest stamp within ``vel_match_s``
=========  ==============================================  =================================

Frames: the axes of ``mag``/``acc``/``gyro`` are the message's ``header.frame_id``
frame, taken as the sensor ("phone") frame; the frame ids are reported in
``metadata['frame_ids']`` and must agree between ``mag`` and ``imu``. ROS frames follow
REP-103 (x forward, y left, z up; ENU for world frames). When the frame id is
``base_link`` (REP-105's vehicle frame, the same axes as vehiclemag's ISO 8855 body
frame) the mount is known, ``constants['R_body_from_phone'] = I``; for any other frame
the mount is estimated by the evaluation (``/tf`` is not read). Time: the header stamps
(the sample instants), not the bag's receive times, unless ``stamps="receive"``; a
message type without a header (``std_msgs/String``) uses the receive time, and
``metadata['time_sources']`` says which was used for each stream.

Vendor messages (a VN-100's ``$VNYMR`` sentences in a ``std_msgs/String``, or a
custom message type whose definition the bag carries) are read with a small TOML
mapping passed as the format (:mod:`.rosbag_mapping`); the standard roles above
still fill what the mapping leaves out.
"""

from __future__ import annotations

import math
import shutil
import tempfile
from contextlib import contextmanager
from pathlib import Path

import numpy as np

from vehiclemag.errors import InputError
from vehiclemag.sensing.sensor_log import SensorLog

from ._messages import SampleBuffer, assemble, option_choice, option_number, parse_options, require_module
from ._ros_wire import extract, from_message

FORMAT_NAME = "rosbag"
_ROLES = {
    "mag": ("sensor_msgs/msg/MagneticField",),
    "imu": ("sensor_msgs/msg/Imu",),
    "fix": ("sensor_msgs/msg/NavSatFix",),
    "vel": ("geometry_msgs/msg/TwistStamped", "geometry_msgs/msg/TwistWithCovarianceStamped"),
}
OPTIONS = {
    "mag": "topic of sensor_msgs/MagneticField", "imu": "topic of sensor_msgs/Imu",
    "fix": "topic of sensor_msgs/NavSatFix", "vel": "topic of TwistStamped/TwistWithCovarianceStamped",
    "stamps": "header (default) or receive",
    "vel_match_s": "largest stamp gap between a fix and its velocity [s] (default 0.1)",
}
ROS1_MAGIC = b"#ROSBAG V2.0"
MCAP_MAGIC = b"\x89MCAP0\r\n"
SQLITE_MAGIC = b"SQLite format 3\x00"
_BODY_FRAMES = ("base_link",)
_ROLE_NAME = {"mag": "magnetometer", "imu": "IMU", "fix": "GNSS fix", "vel": "GNSS velocity"}


def sniff(path) -> str | None:
    """The bag kind of ``path`` from its contents ('ros1', 'mcap', 'db3', 'dir') or None."""
    p = Path(path)
    if p.is_dir():
        meta = p / "metadata.yaml"
        if meta.is_file() and "rosbag2_bagfile_information" in meta.read_text(errors="replace")[:4000]:
            return "dir"
        return None
    try:
        with open(p, "rb") as fh:
            head = fh.read(16)
    except OSError:
        return None
    if head.startswith(ROS1_MAGIC):
        return "ros1"
    if head.startswith(MCAP_MAGIC):
        return "mcap"
    if head.startswith(SQLITE_MAGIC):
        import sqlite3

        try:
            with sqlite3.connect(f"file:{p}?mode=ro", uri=True) as con:
                names = {r[0] for r in con.execute("SELECT name FROM sqlite_master WHERE type='table'")}
        except sqlite3.Error:
            return None
        return "db3" if {"topics", "messages"} <= names else None
    return None


@contextmanager
def _named_for_reader(path: Path, kind: str):
    """``rosbags`` picks its reader by the suffix: a renamed file is linked under the right one."""
    suffix = {"ros1": ".bag", "mcap": ".mcap", "db3": ".db3"}.get(kind)
    if suffix is None or path.suffix == suffix:
        yield path
        return
    tmp = Path(tempfile.mkdtemp(prefix="vehiclemag-bag-"))
    try:
        link = tmp / (path.stem + suffix)
        link.symlink_to(path.resolve())
        yield link
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def choose_topics(topics: dict, wanted: dict, where: str, roles=_ROLES, skip=()) -> dict:
    """Role -> topic: the given one (checked) or the only topic of a taken type; None if absent."""
    chosen = {}
    for role, types in roles.items():
        if role in skip:
            continue
        if role in wanted:
            name = wanted[role]
            if name not in topics:
                raise InputError(f"{where}: topic {name!r} (--topic {role}={name}) is not in the bag; topics: "
                                 + ", ".join(f"{k} [{v}]" for k, v in sorted(topics.items())))
            if topics[name] not in types:
                raise InputError(f"{where}: topic {name!r} is {topics[name]}, expected {' or '.join(types)} "
                                 f"for the {_ROLE_NAME[role]}")
            chosen[role] = name
            continue
        cands = sorted(k for k, v in topics.items() if v in types)
        if len(cands) > 1:
            raise InputError(f"{where}: {len(cands)} topics could be the {_ROLE_NAME[role]} ({', '.join(cands)}); "
                             f"choose one with --topic {role}=TOPIC")
        chosen[role] = cands[0] if cands else None
    return chosen


def _open_reader(path: Path):
    from rosbags.highlevel import AnyReader
    from rosbags.typesys import Stores, get_typestore

    return AnyReader([path], default_typestore=get_typestore(Stores.LATEST))


def load_rosbag(path, topics=None, *, mapping=None) -> SensorLog:
    """Read a ROS 1 or ROS 2 bag (see the module docstring) into a SensorLog.

    ``topics``: options (``--topic KEY=VALUE``): role -> topic name, ``stamps`` and
    ``vel_match_s`` (:data:`OPTIONS`). ``mapping``: a
    :class:`~vehiclemag.io.rosbag_mapping.RosMapping` for a vendor message.
    """
    path = Path(path)
    if not path.exists():
        raise InputError(f"bag {path}: not found")
    kind = sniff(path)
    if kind is None:
        raise InputError(f"bag {path}: not a ROS bag (expected a ROS 1 '{ROS1_MAGIC.decode()}' file, an MCAP or "
                         "SQLite (.db3) rosbag2 file, or a folder with a rosbag2 metadata.yaml)")
    opts = parse_options(topics, OPTIONS, FORMAT_NAME)
    where = f"bag {path.name}"
    stamps = option_choice(opts, "stamps", ("header", "receive"), "header", where)
    vel_match_ns = int(option_number(opts, "vel_match_s", 0.1, float, where) * 1e9)
    opts = {k: v for k, v in opts.items() if k in _ROLES}
    require_module("rosbags", FORMAT_NAME)
    with _named_for_reader(path, kind) as rpath:
        try:
            reader = _open_reader(rpath)
            reader.open()
        except Exception as err:  # noqa: BLE001 - any unreadable bag is the user's file
            raise InputError(f"{where}: cannot be read as a {kind} bag ({err})") from None
        try:
            return _read(reader, path, where, kind, opts, stamps, vel_match_ns, mapping)
        finally:
            reader.close()


def _read(reader, path, where, kind, opts, stamps, vel_match_ns, mapping):
    topic_types = {name: info.msgtype for name, info in reader.topics.items()}
    skip = set(mapping.roles) if mapping is not None else set()
    # a mapping for mag/acc/gyro replaces the standard magnetometer / IMU topics it covers
    skip_roles = {"mag"} & skip
    if {"acc", "gyro"} <= skip:
        skip_roles.add("imu")
    chosen = choose_topics(topic_types, opts, where, skip=skip_roles)
    if chosen.get("mag") is None and "mag" not in skip:
        raise InputError(f"{where}: no sensor_msgs/MagneticField topic (and no mapping for the magnetometer); "
                         "topics: " + ", ".join(f"{k} [{v}]" for k, v in sorted(topic_types.items())))
    use_receive = stamps == "receive"
    buffers = {}
    frame_ids = {}
    time_sources = {}
    by_topic = {}
    for role, name in chosen.items():
        if name is not None:
            by_topic.setdefault(name, []).append(role)
    if mapping is not None:
        if mapping.topic not in topic_types:
            raise InputError(f"{where}: topic {mapping.topic!r} of mapping {mapping.path.name} is not in the bag; "
                             "topics: " + ", ".join(sorted(topic_types)))
        by_topic.setdefault(mapping.topic, []).append("mapping")
    if "mag" in chosen and chosen["mag"]:
        buffers["mag"] = SampleBuffer(f"{where}: topic {chosen['mag']!r}", 3)
    if chosen.get("imu"):
        buffers["acc"] = SampleBuffer(f"{where}: topic {chosen['imu']!r} (linear_acceleration)", 3)
        buffers["gyro"] = SampleBuffer(f"{where}: topic {chosen['imu']!r} (angular_velocity)", 3)
    fixes = SampleBuffer(f"{where}: topic {chosen['fix']!r}", 5) if chosen.get("fix") else None
    vels = SampleBuffer(f"{where}: topic {chosen['vel']!r}", 3) if chosen.get("vel") else None
    mapped = mapping.buffers(where) if mapping is not None else {}
    counts = {"imu_acc_not_provided": 0, "imu_gyro_not_provided": 0}
    conns = [c for c in reader.connections if c.topic in by_topic]
    deser = reader.deserialize
    ros2 = kind != "ros1"
    for conn, t_recv, raw in reader.messages(connections=conns):
        roles = by_topic[conn.topic]
        if "mapping" in roles:
            mapping.add(mapped, deser(raw, conn.msgtype), t_recv, use_receive, where, conn.topic, time_sources)
            roles = [r for r in roles if r != "mapping"]
            if not roles:
                continue
        for role in roles:
            got = extract(role, conn.msgtype, raw, ros2) or from_message(role, deser(raw, conn.msgtype))
            stamp, frame, v = got
            if use_receive:
                t = t_recv
            elif stamp <= 0:
                raise InputError(f"{where}: topic {conn.topic!r}: header.stamp is 0.000000000: the driver does not "
                                 "stamp its messages; read the receive times with --topic stamps=receive")
            else:
                t = stamp
            frame_ids.setdefault(conn.topic, frame)
            if role == "mag":
                buffers["mag"].add(t, v)
            elif role == "imu":
                if v[3] == -1.0:
                    counts["imu_acc_not_provided"] += 1
                else:
                    buffers["acc"].add(t, v[:3])
                if v[7] == -1.0:
                    counts["imu_gyro_not_provided"] += 1
                else:
                    buffers["gyro"].add(t, v[4:7])
            elif role == "fix":
                status, lat, lon, alt, c0, c4, ctype = v
                sig = math.sqrt(0.5 * (c0 + c4)) if ctype > 0 else math.nan
                fixes.add(t, (1.0 if status >= 0 else 0.0, lon, lat, alt, sig))
            else:
                sv = math.sqrt(0.5 * (v[2] + v[3])) if len(v) == 4 and v[2] > 0 else math.nan
                vels.add(t, (v[0], v[1], sv))
    for role in ("mag", "imu"):
        if chosen.get(role):
            time_sources[role] = "receive time" if use_receive else "header.stamp"
    buffers.update(mapped)
    if fixes is not None:
        buffers["gnss"] = _gnss_buffer(fixes, vels, vel_match_ns, counts)
        time_sources["gnss"] = "receive time" if use_receive else "header.stamp"
    meta = {"format": FORMAT_NAME, "bag_kind": kind, "source_file": path.name, "topics": chosen,
            "topic_types": topic_types, "frame_ids": frame_ids, "time_sources": time_sources,
            "axes": "the message frame (REP-103: x forward, y left, z up) taken as the sensor frame",
            "not_imported": counts}
    if mapping is not None:
        counts.update(mapping.counts)
        meta["mapping_file"] = mapping.path.name
        meta["mapping"] = mapping.extra
    consts = {}
    sensor_frames = {frame_ids[chosen[r]] for r in ("mag", "imu") if chosen.get(r) and chosen[r] in frame_ids}
    if len(sensor_frames) > 1:
        raise InputError(f"{where}: the magnetometer ({chosen['mag']}) and the IMU ({chosen['imu']}) are in "
                         f"different frames {sorted(sensor_frames)}; expected one sensor frame (vehiclemag does "
                         "not read /tf)")
    if sensor_frames and sensor_frames <= set(_BODY_FRAMES) and mapping is None:
        consts["R_body_from_phone"] = np.eye(3)
        meta["mount_source"] = "frame_id base_link (REP-105 vehicle frame = ISO 8855 body axes)"
    # stamps are UNIX time (a wall clock) unless the bag was recorded in simulated time
    return assemble(buffers, meta, consts, utc_offset_ns=0)


def _gnss_buffer(fixes: SampleBuffer, vels: SampleBuffer | None, match_ns: int, counts) -> SampleBuffer:
    """One GNSS row per fix; speed/course from the velocity with the nearest stamp within ``match_ns``."""
    tf, vf, _ = fixes.arrays()
    n = len(tf)
    speed = np.full(n, np.nan)
    course = np.full(n, np.nan)
    ssig = np.full(n, np.nan)
    if vels is not None and len(vels):
        tv, vv, _ = vels.arrays()
        j = np.clip(np.searchsorted(tv, tf), 1, max(len(tv) - 1, 1)) if len(tv) > 1 else np.zeros(n, int)
        if len(tv) > 1:
            j = np.where(np.abs(tv[j - 1] - tf) <= np.abs(tv[j] - tf), j - 1, j)
        ok = np.abs(tv[j] - tf) <= match_ns
        e, nn, s = vv[j, 0], vv[j, 1], vv[j, 2]
        speed = np.where(ok, np.hypot(e, nn), np.nan)
        course = np.where(ok, np.mod(np.arctan2(e, nn), 2 * np.pi), np.nan)
        ssig = np.where(ok, s, np.nan)
        counts["fixes_without_velocity"] = int((~ok).sum())
    else:
        counts["fixes_without_velocity"] = n
    with np.errstate(divide="ignore", invalid="ignore"):
        csig = np.where(speed > 0, ssig / speed, np.inf)
    csig = np.where(np.isnan(ssig) | np.isnan(speed), np.nan, csig)
    out = SampleBuffer(fixes.where, 9)
    out.extend(tf, np.column_stack([vf[:, :4], speed, course, vf[:, 4], ssig, csig]))
    return out

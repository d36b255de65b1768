"""ROS bag importer on bags the tests write from known signals (rosbags' ROS 1 and ROS 2 writers)."""

from __future__ import annotations

import shutil

import numpy as np
import pytest

from tests._robotics_logs import T0_NS, frd_drive, real_like, write_bag
from vehiclemag.errors import InputError
from vehiclemag.io import detect_format, load_log
from vehiclemag.io.rosbag import load_rosbag


@pytest.fixture(scope="module")
def ref():
    return real_like(frd_drive(n=400))


def _same(log, ref):
    for name in ("mag", "acc", "gyro", "gnss"):
        a, b = getattr(log, name), getattr(ref, name)
        assert len(a) == len(b), name
        for key in b.columns:
            np.testing.assert_allclose(np.asarray(a[key], float), np.asarray(b[key], float), rtol=0, atol=1e-12,
                                       err_msg=f"{name}.{key}")


@pytest.mark.parametrize("kind", ["ros1", "mcap", "db3"])
def test_each_container_reads_back_the_signals(kind, ref, tmp_path):
    p = write_bag(ref, tmp_path / ("a.bag" if kind == "ros1" else "a"), kind)
    paths = [p] if kind == "ros1" else [p, next(p.glob(f"*.{kind}"))]  # rosbag2: the folder and the file
    for path in paths:
        assert detect_format(path) == "rosbag"
        log = load_log(path)
        _same(log, ref)
        m = log.metadata
        assert m["topics"] == {"mag": "/imu/mag", "imu": "/imu/data", "fix": "/fix", "vel": "/vel"}
        assert m["frame_ids"]["/imu/mag"] == "imu_link" and m["frame_ids"]["/fix"] == "gps_antenna"
        assert m["time_sources"] == {"mag": "header.stamp", "imu": "header.stamp", "gnss": "header.stamp"}
        assert m["t0_utc"] == "2025-06-15T08:00:00+00:00" and m["t0_stamp_ns"] == T0_NS
        assert "R_body_from_phone" not in log.constants  # imu_link: the mount is not known


@pytest.mark.parametrize("kind", ["ros1", "db3"])
def test_wire_decoding_matches_full_deserialization(kind, ref, tmp_path):
    """The fast path (values at their wire offsets) against rosbags' deserializer, every message;
    also a TwistStamped without covariance and a NavSatFix with an odd-length frame id."""
    from rosbags.highlevel import AnyReader
    from rosbags.typesys import Stores, get_typestore

    from vehiclemag.io._ros_wire import extract, from_message

    ts = get_typestore(Stores.ROS1_NOETIC if kind == "ros1" else Stores.ROS2_HUMBLE)
    T = ts.types
    st = T["builtin_interfaces/msg/Time"](sec=1_749_974_400, nanosec=123)
    hdr = (T["std_msgs/msg/Header"](seq=0, stamp=st, frame_id="gps_antenna") if kind == "ros1"
           else T["std_msgs/msg/Header"](stamp=st, frame_id="gps_antenna"))
    V = T["geometry_msgs/msg/Vector3"]
    tw = T["geometry_msgs/msg/TwistStamped"](header=hdr, twist=T["geometry_msgs/msg/Twist"](
        linear=V(x=1.5, y=-2.5, z=0.1), angular=V(x=0.0, y=0.0, z=0.0)))
    p = write_bag(ref, tmp_path / ("a.bag" if kind == "ros1" else "a"), kind,
                  extra=[("/vel_plain", "geometry_msgs/msg/TwistStamped", [(0.5, tw)])])
    roles = {"/imu/mag": "mag", "/imu/data": "imu", "/fix": "fix", "/vel": "vel", "/vel_plain": "vel"}
    n = 0
    with AnyReader([p]) as reader:
        for conn, _, raw in reader.messages():
            role = roles[conn.topic]
            fast = extract(role, conn.msgtype, raw, kind != "ros1")
            assert fast == from_message(role, reader.deserialize(raw, conn.msgtype)), conn.topic
            n += 1
    assert n == 2 * len(ref) + 2 * len(ref.gnss) + 1


def test_renamed_file_is_detected_and_read(ref, tmp_path):
    p = write_bag(ref, tmp_path / "a", "mcap")
    renamed = shutil.copy(next(p.glob("*.mcap")), tmp_path / "drive.dat")
    assert detect_format(renamed) == "rosbag"
    _same(load_log(renamed), ref)
    one = shutil.copy(write_bag(ref, tmp_path / "b.bag", "ros1"), tmp_path / "b.log")
    assert load_log(one).metadata["bag_kind"] == "ros1"


def test_receive_times_when_asked(ref, tmp_path):
    p = write_bag(ref, tmp_path / "a.bag", receive_delay_s=0.005)
    log = load_log(p, options={"stamps": "receive"})
    assert log.metadata["time_sources"]["mag"] == "receive time"
    assert log.metadata["t0_stamp_ns"] == T0_NS + 5_000_000
    np.testing.assert_allclose(log.mag.t_s, ref.mag.t_s, atol=1e-12)  # the same delay on every message


def test_base_link_frame_gives_the_mount(ref, tmp_path):
    log = load_log(write_bag(ref, tmp_path / "a.bag", frame_id="base_link"))
    np.testing.assert_array_equal(log.constants["R_body_from_phone"], np.eye(3))
    assert "REP-105" in log.metadata["mount_source"]


def _extra_mag(ref, topic="/mag2"):
    """Two MagneticField messages on a second topic, frame "mag2"."""
    from rosbags.typesys import Stores, get_typestore

    T = get_typestore(Stores.ROS1_NOETIC).types
    Header, Time, V = T["std_msgs/msg/Header"], T["builtin_interfaces/msg/Time"], T["geometry_msgs/msg/Vector3"]

    def msg(t):
        ns = T0_NS + round(t * 1e9)
        return T["sensor_msgs/msg/MagneticField"](
            header=Header(seq=0, stamp=Time(sec=ns // 10**9, nanosec=ns % 10**9), frame_id="mag2"),
            magnetic_field=V(x=1e-5, y=0.0, z=0.0), magnetic_field_covariance=np.zeros(9))

    return [(topic, "sensor_msgs/msg/MagneticField", [(t, msg(t)) for t in (0.1, 0.2)])]


def test_ambiguous_topics_named_and_chosen(ref, tmp_path):
    p = write_bag(ref, tmp_path / "a.bag", extra=_extra_mag(ref))
    with pytest.raises(InputError, match=r"2 topics could be the magnetometer \(/imu/mag, /mag2\).*--topic mag="):
        load_log(p)
    _same(load_log(p, options={"mag": "/imu/mag"}), ref)
    with pytest.raises(InputError, match=r"different frames \['imu_link', 'mag2'\]"):
        load_log(p, options={"mag": "/mag2"})


def test_wrong_or_missing_topic(ref, tmp_path):
    p = write_bag(ref, tmp_path / "a.bag")
    with pytest.raises(InputError, match=r"'/fix' is sensor_msgs/msg/NavSatFix, expected "
                                         r"sensor_msgs/msg/MagneticField for the magnetometer"):
        load_log(p, options={"mag": "/fix"})
    with pytest.raises(InputError, match=r"topic '/nope' .* not in the bag; topics: /fix \[sensor_msgs/msg/NavSatFix"):
        load_log(p, options={"mag": "/nope"})
    with pytest.raises(InputError, match=r"unknown option\(s\) \['magnet'\]"):
        load_log(p, options={"magnet": "/imu/mag"})
    with pytest.raises(InputError, match=r"stamps='wall', expected one of header, receive"):
        load_log(p, options={"stamps": "wall"})
    with pytest.raises(InputError, match="apply to rosbag, ulog, dataflash logs, not to sensorlogger"):
        load_log(p, format="sensorlogger", options={"mag": "/imu/mag"})


def test_no_magnetometer_topic(ref, tmp_path):
    q = _without(write_bag(ref, tmp_path / "a.bag"), tmp_path / "nomag.bag", "/imu/mag")
    with pytest.raises(InputError, match=r"no sensor_msgs/MagneticField topic.*topics: /fix \["):
        load_log(q)


def _without(p, q, topic):
    """Copy the ROS 1 bag ``p`` to ``q`` leaving out ``topic``."""
    from rosbags.rosbag1 import Reader, Writer

    with Reader(p) as r, Writer(q) as w:
        conns = {c.id: w.add_connection(c.topic, c.msgtype, msgdef=c.msgdef.data, md5sum=c.digest)
                 for c in r.connections if c.topic != topic}
        for c, t, raw in r.messages():
            if c.id in conns:
                w.write(conns[c.id], t, raw)
    return q


def test_velocity_matching(ref, tmp_path):
    p = write_bag(ref, tmp_path / "a.bag")
    log = load_rosbag(p, {"vel_match_s": "0"})  # the same stamps match exactly
    assert log.metadata["not_imported"]["fixes_without_velocity"] == 0
    with pytest.raises(InputError, match=r"vel_match_s='soon', expected a number"):
        load_rosbag(p, {"vel_match_s": "soon"})
    log = load_log(_without(p, tmp_path / "novel.bag", "/vel"))
    assert log.metadata["not_imported"]["fixes_without_velocity"] == len(ref.gnss)
    assert np.isnan(log.gnss["course_rad"]).all() and np.isfinite(log.gnss["lat_deg"]).all()


def test_zero_header_stamp_is_an_error(ref, tmp_path):
    p = write_bag(ref, tmp_path / "a.bag", extra=_extra_mag(ref, "/mag0"))
    from rosbags.rosbag1 import Reader, Writer
    from rosbags.typesys import Stores, get_typestore

    ts = get_typestore(Stores.ROS1_NOETIC)
    q = tmp_path / "zero.bag"
    with Reader(p) as r, Writer(q) as w:
        conns = {c.id: w.add_connection(c.topic, c.msgtype, typestore=ts) for c in r.connections}
        for c, t, raw in r.messages():
            if c.topic == "/imu/mag":
                msg = ts.deserialize_ros1(raw, c.msgtype)
                msg.header.stamp.sec, msg.header.stamp.nanosec = 0, 0
                raw = ts.serialize_ros1(msg, c.msgtype)
            w.write(conns[c.id], t, raw)
    with pytest.raises(InputError, match=r"topic '/imu/mag': header.stamp is 0.000000000.*--topic stamps=receive"):
        load_log(q, options={"mag": "/imu/mag"})
    assert len(load_log(q, options={"mag": "/imu/mag", "stamps": "receive"})) == len(ref)


def test_not_a_bag(tmp_path):
    (tmp_path / "x.bag").write_bytes(b"not a bag at all")
    with pytest.raises(InputError, match="not a ROS bag"):
        load_rosbag(tmp_path / "x.bag")
    with pytest.raises(InputError, match="not found"):
        load_rosbag(tmp_path / "missing.bag")

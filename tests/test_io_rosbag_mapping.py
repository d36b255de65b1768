"""Vendor messages in a bag through a TOML mapping: VN-100 $VNYMR sentences in std_msgs/String, and a
custom message type whose definition the bag carries."""

from __future__ import annotations

from functools import reduce

import numpy as np
import pytest

from tests._robotics_logs import T0_NS, frd_drive, real_like, write_bag
from vehiclemag.errors import InputError
from vehiclemag.io import load_log

VN_TOML = """
mag = {fields = [4, 5, 6], unit = "gauss"}
acc = {fields = [7, 8, 9], unit = "mps2"}
gyro = {fields = [10, 11, 12], unit = "radps"}
metadata = {sensor = "VN-100, body frame x forward, y right, z down"}

[rosbag]
topic = "/vectornav/raw"
text = "data"
sentence = "$VNYMR"
checksum = "nmea"
"""

CUSTOM_DEF = """std_msgs/Header header
geometry_msgs/Vector3 magnetic
geometry_msgs/Vector3 accel
geometry_msgs/Vector3 gyro
"""


@pytest.fixture(scope="module")
def ref():
    return real_like(frd_drive(n=400))


def _sentence(body: str) -> str:
    return f"${body}*{reduce(lambda a, c: a ^ ord(c), body, 0):02X}"


def _vnymr_messages(ref, corrupt_at=None):
    from rosbags.typesys import Stores, get_typestore

    String = get_typestore(Stores.ROS1_NOETIC).types["std_msgs/msg/String"]
    out = []
    for i, (t, b, f, w) in enumerate(zip(ref.mag.t_s, ref.mag["b_T"], ref.acc["f_mps2"], ref.gyro["w_radps"])):
        vals = [10.0, 1.0, -2.0, *(b * 1e4), *f, *w]
        line = _sentence("VNYMR," + ",".join(repr(float(v)) for v in vals))
        if i == corrupt_at:
            line = line[:-2] + "00"
        out.append((t, String(data=line)))
        if i % 50 == 0:  # another sentence type on the same topic
            out.append((t + 1e-4, String(data=_sentence("VNQMR,0,0,0,1"))))
    return out


def _vn_bag(ref, tmp_path, corrupt_at=None):
    # the same drive's GNSS beside the sensor sentences, the standard Imu/mag topics dropped
    return write_bag(ref, tmp_path / "vn.bag", topics=("/unused_mag", "/unused_imu", "/fix", "/vel"),
                     extra=[("/vectornav/raw", "std_msgs/msg/String", _vnymr_messages(ref, corrupt_at))])


def test_vnymr_sentences(ref, tmp_path):
    toml = tmp_path / "vn100.toml"
    toml.write_text(VN_TOML)
    p = _vn_bag(ref, tmp_path)
    log = load_log(p, format=str(toml))
    # sentences carry no header: the receive time (2 ms after the written instant)
    assert log.metadata["time_sources"]["mag"].startswith("receive time")
    np.testing.assert_allclose(log.mag["b_T"], ref.mag["b_T"], rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(log.acc["f_mps2"], ref.acc["f_mps2"], rtol=1e-12)
    np.testing.assert_allclose(log.gyro["w_radps"], ref.gyro["w_radps"], rtol=1e-12)
    # the GNSS keeps its header stamps: the sentences sit 2 ms later on the shared clock
    np.testing.assert_allclose(log.mag.t_s - log.gnss.t_s[0], ref.mag.t_s - ref.gnss.t_s[0] + 0.002, atol=1e-9)
    assert log.metadata["not_imported"]["other_sentences ($VNQMR)"] == 8
    assert log.metadata["mapping"]["sensor"].startswith("VN-100") and len(log.gnss) == len(ref.gnss)


def test_vnymr_bad_checksum_names_the_message(ref, tmp_path):
    toml = tmp_path / "vn100.toml"
    toml.write_text(VN_TOML)
    p = _vn_bag(ref, tmp_path, corrupt_at=7)
    with pytest.raises(InputError, match=r"topic '/vectornav/raw' message 8: checksum '00' of '\$VNYMR,"):
        load_log(p, format=toml)  # message 8: the VNQMR sentence after sample 0 counts too


@pytest.mark.parametrize("old, new, match", [
    ('unit = "gauss"', 'unit = "gauss", scale = 2', r"unknown key\(s\) \['scale'\] in \[mag\]"),
    ('topic = "/vectornav/raw"', 'topic = "/vn"', r"topic '/vn' of mapping bad.toml is not in the bag"),
    ("fields = [4, 5, 6]", "fields = [4, 5, 60]", r"has 13 fields, the mapping bad.toml reads field 60"),
    ("fields = [4, 5, 6]", 'fields = ["a", "b", "c"]', r"\[mag\]: 'fields' must be 3 field indices"),
    ("fields = [4, 5, 6]", "fields = [0, 5, 6]", r"field 0 is the sentence name"),
    ('checksum = "nmea"', 'checksum = "crc16"', r"checksum 'crc16', expected 'nmea'"),
])
def test_mapping_errors(ref, tmp_path, old, new, match):
    p = _vn_bag(ref, tmp_path)
    bad = tmp_path / "bad.toml"
    bad.write_text(VN_TOML.replace(old, new))
    with pytest.raises(InputError, match=match):
        load_log(p, format=bad)


def test_custom_message_type(ref, tmp_path):
    from rosbags.typesys import Stores, get_types_from_msg, get_typestore

    ts = get_typestore(Stores.ROS1_NOETIC)
    ts.register(get_types_from_msg(CUSTOM_DEF, "vendor_msgs/msg/MagImu"))
    T = ts.types
    Header, Time, V = T["std_msgs/msg/Header"], T["builtin_interfaces/msg/Time"], T["geometry_msgs/msg/Vector3"]
    msgs = []
    for t, b, f, w in zip(ref.mag.t_s, ref.mag["b_T"], ref.acc["f_mps2"], ref.gyro["w_radps"]):
        ns = T0_NS + round(t * 1e9)
        msgs.append((t, T["vendor_msgs/msg/MagImu"](
            header=Header(seq=0, stamp=Time(sec=ns // 10**9, nanosec=ns % 10**9), frame_id="vn100"),
            magnetic=V(x=b[0] * 1e9, y=b[1] * 1e9, z=b[2] * 1e9), accel=V(x=f[0], y=f[1], z=f[2]),
            gyro=V(x=w[0], y=w[1], z=w[2]))))
    from rosbags.rosbag1 import Writer

    p = tmp_path / "custom.bag"
    with Writer(p) as wr:
        conn = wr.add_connection("/vn/imu", "vendor_msgs/msg/MagImu", typestore=ts)
        for t, m in msgs:
            wr.write(conn, T0_NS + round(t * 1e9) + 1_000_000, ts.serialize_ros1(m, "vendor_msgs/msg/MagImu"))
    toml = tmp_path / "custom.toml"
    toml.write_text('[rosbag]\ntopic = "/vn/imu"\n[mag]\nfields = ["magnetic.x", "magnetic.y", "magnetic.z"]\n'
                    'unit = "nT"\n[acc]\nfields = ["accel.x", "accel.y", "accel.z"]\nunit = "mps2"\n'
                    '[gyro]\nfields = ["gyro.x", "gyro.y", "gyro.z"]\nunit = "radps"\n')
    log = load_log(p, format=toml)
    assert log.metadata["time_sources"]["mag"].startswith("header.stamp")
    np.testing.assert_allclose(log.mag["b_T"], ref.mag["b_T"], rtol=1e-12)
    np.testing.assert_allclose(log.mag.t_s, ref.mag.t_s, atol=1e-9)
    assert log.gnss is None
    toml.write_text(toml.read_text().replace("magnetic.z", "magnetic.w"))
    with pytest.raises(InputError, match=r"message 0: the message has no field 'magnetic.w' "
                                         r"\('w' not in \['x', 'y', 'z'\]"):
        load_log(p, format=toml)

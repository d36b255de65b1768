"""Writers of small robotics logs from known signals: ROS bags (through ``rosbags``' writers), and
minimal PX4 ULog and ArduPilot DataFlash writers following the public format specifications
(ULog: docs.px4.io "ULog File Format"; DataFlash: ArduPilot's LogStructure, FMT-described
binary records). Used by the importer tests and the importer benchmark.
"""

from __future__ import annotations

import struct
from pathlib import Path

import numpy as np

from vehiclemag.sensing.sensor_log import SensorLog, Stream

#: Wall-clock start of the written logs [ns] (2025-06-15 08:00:00 UTC).
T0_NS = 1_749_974_400 * 10**9
#: FRD (x forward, y right, z down) in the ISO 8855 body frame: the autopilots' sensor axes.
R_BODY_FROM_FRD = np.diag([1.0, -1.0, -1.0])
_GPS_EPOCH_S = 315_964_800  # 1980-01-06 in UNIX seconds
_LEAP_S = 18


def real_like(log: SensorLog, *, constants=None) -> SensorLog:
    """The streams of a simulated log as a real log would hold them (no truth), on the grid every
    format represents exactly: times to the microsecond from the earliest sample, the field to
    0.1 µT (DataFlash milligauss), positions to 1e-7°, altitude and accuracies to 1 cm. The course
    sigma is the speed sigma over the speed (what the importers derive it as), the speed sigma the
    simulated course sigma times the speed, to 1 cm/s."""
    t0 = min(float(s.t_s[0]) for s in log.streams().values())

    def t(s):
        return np.round((s.t_s - t0) * 1e6) / 1e6

    g = log.gnss
    speed = np.asarray(g["speed_mps"], float)
    ssig = np.round(np.asarray(g["course_sigma_rad"]) * speed, 2)
    gnss = Stream("gnss", {
        "t_s": t(g), "fix": np.asarray(g["fix"], bool), "lon_deg": np.round(g["lon_deg"], 7),
        "lat_deg": np.round(g["lat_deg"], 7), "alt_m": np.round(g["alt_m"], 2), "speed_mps": speed,
        "course_rad": np.asarray(g["course_rad"], float), "pos_sigma_m": np.round(g["pos_sigma_m"], 2),
        "speed_sigma_mps": ssig, "course_sigma_rad": ssig / speed})
    return SensorLog(
        mag=Stream("mag", {"t_s": t(log.mag), "b_T": np.round(log.mag["b_T"] * 1e7) / 1e7}),
        acc=Stream("acc", {"t_s": t(log.acc), "f_mps2": log.acc["f_mps2"]}),
        gyro=Stream("gyro", {"t_s": t(log.gyro), "w_radps": log.gyro["w_radps"]}),
        gnss=gnss, constants=constants or {}, metadata={"t0_utc": "2025-06-15T08:00:00+00:00"})


def _ns(t_s) -> np.ndarray:
    return T0_NS + np.round(np.asarray(t_s) * 1e9).astype(np.int64)


# ---------------------------------------------------------------------------- ROS bags
def write_bag(log: SensorLog, path, kind: str = "ros1", *, frame_id: str = "imu_link", receive_delay_s=0.002,
              topics=("/imu/mag", "/imu/data", "/fix", "/vel"), extra=()) -> Path:
    """Write ``log`` as a bag: MagneticField, Imu, NavSatFix and TwistWithCovarianceStamped (ENU
    velocity) messages, stamped with the sample times, received ``receive_delay_s`` later.
    ``kind``: "ros1" (``path`` is the .bag), "mcap" or "db3" (``path`` is the rosbag2 folder).
    ``extra``: (topic, msgtype, [(t_s, msg)]) of further messages. Returns the bag path."""
    from rosbags.typesys import Stores, get_typestore

    ros1 = kind == "ros1"
    ts = get_typestore(Stores.ROS1_NOETIC if ros1 else Stores.ROS2_HUMBLE)
    T = ts.types
    Time, Vec = T["builtin_interfaces/msg/Time"], T["geometry_msgs/msg/Vector3"]
    Quat = T["geometry_msgs/msg/Quaternion"]
    Header = T["std_msgs/msg/Header"]

    def header(t_ns, frame):
        st = Time(sec=int(t_ns // 10**9), nanosec=int(t_ns % 10**9))
        return Header(seq=0, stamp=st, frame_id=frame) if ros1 else Header(stamp=st, frame_id=frame)

    def vec(v):
        return Vec(x=float(v[0]), y=float(v[1]), z=float(v[2]))

    z9 = np.zeros(9)
    no9 = np.array([-1.0] + [0.0] * 8)
    msgs = []  # (receive ns, topic, msgtype, msg)
    t_mag, t_acc, t_gps = _ns(log.mag.t_s), _ns(log.acc.t_s), _ns(log.gnss.t_s)
    MF = T["sensor_msgs/msg/MagneticField"]
    for k, b in zip(t_mag, log.mag["b_T"]):
        msgs.append((k, topics[0], MF.__msgtype__, MF(header=header(k, frame_id), magnetic_field=vec(b),
                                                     magnetic_field_covariance=z9)))
    Imu = T["sensor_msgs/msg/Imu"]
    for k, f, w in zip(t_acc, log.acc["f_mps2"], log.gyro["w_radps"]):
        msgs.append((k, topics[1], Imu.__msgtype__, Imu(
            header=header(k, frame_id), orientation=Quat(x=0.0, y=0.0, z=0.0, w=1.0), orientation_covariance=no9,
            angular_velocity=vec(w), angular_velocity_covariance=z9, linear_acceleration=vec(f),
            linear_acceleration_covariance=z9)))
    Fix, Status = T["sensor_msgs/msg/NavSatFix"], T["sensor_msgs/msg/NavSatStatus"]
    TwC, Tw, TwS = (T["geometry_msgs/msg/TwistWithCovarianceStamped"], T["geometry_msgs/msg/Twist"],
                    T["geometry_msgs/msg/TwistWithCovariance"])
    g = log.gnss
    for i, k in enumerate(t_gps):
        ps = float(g["pos_sigma_m"][i]) ** 2
        fix = bool(g["fix"][i])
        msgs.append((k, topics[2], Fix.__msgtype__, Fix(
            header=header(k, "gps_antenna"), status=Status(status=0 if fix else -1, service=1),
            latitude=float(g["lat_deg"][i]), longitude=float(g["lon_deg"][i]), altitude=float(g["alt_m"][i]),
            position_covariance=np.array([ps, 0, 0, 0, ps, 0, 0, 0, 4 * ps]), position_covariance_type=2)))
        v, c, sv = float(g["speed_mps"][i]), float(g["course_rad"][i]), float(g["speed_sigma_mps"][i]) ** 2
        cov = np.zeros(36)
        cov[0] = cov[7] = sv
        cov[14] = sv
        msgs.append((k, topics[3], TwC.__msgtype__, TwC(
            header=header(k, "gps_antenna"), twist=TwS(twist=Tw(linear=vec((v * np.sin(c), v * np.cos(c), 0.0)),
                                                        angular=vec((0.0, 0.0, 0.0))), covariance=cov))))
    for topic, msgtype, items in extra:
        for t_s, m in items:
            msgs.append((int(_ns(t_s)), topic, msgtype, m))
    delay = int(round(receive_delay_s * 1e9))
    msgs.sort(key=lambda m: m[0])
    path = Path(path)
    if ros1:
        from rosbags.rosbag1 import Writer

        writer = Writer(path)
        ser = ts.serialize_ros1
    else:
        from rosbags.rosbag2 import StoragePlugin, Writer

        writer = Writer(path, version=9, storage_plugin=StoragePlugin.MCAP if kind == "mcap" else StoragePlugin.SQLITE3)
        ser = ts.serialize_cdr
    conns = {}
    with writer:
        for k, topic, msgtype, m in msgs:
            if topic not in conns:
                conns[topic] = writer.add_connection(topic, msgtype, typestore=ts)
            writer.write(conns[topic], int(k) + delay, ser(m, msgtype))
    return path


# ---------------------------------------------------------------------------- ULog
_ULOG_TYPES = {"uint64_t": "Q", "int64_t": "q", "uint32_t": "I", "int32_t": "i", "uint16_t": "H", "int16_t": "h",
               "uint8_t": "B", "int8_t": "b", "float": "f", "double": "d", "bool": "?"}


def _ulog_msg(kind: str, payload: bytes) -> bytes:
    return struct.pack("<HB", len(payload), ord(kind)) + payload


def write_ulog(path, topics: dict, params: dict, *, start_us: int = 1_000_000) -> Path:
    """A ULog file. ``topics``: name -> (fields [(type, name)], rows [tuple]) with the first field
    ``uint64_t timestamp`` [µs]; array fields as ``("float[3]", "x")`` take a 3-tuple.
    ``params``: name -> float (written ``float``) or int (``int32_t``). A topic key ``name#k`` is
    instance (multi id) ``k`` of ``name``."""
    out = bytearray(b"ULog\x01\x12\x35\x01" + struct.pack("<Q", start_us))
    out += _ulog_msg("B", bytes(40))
    for name, value in params.items():
        key = (f"int32_t {name}" if isinstance(value, int) else f"float {name}").encode()
        out += _ulog_msg("P", bytes([len(key)]) + key + struct.pack("<i" if isinstance(value, int) else "<f", value))
    packers = {}
    formats = set()
    for msg_id, (key, (fields, _)) in enumerate(topics.items()):
        name, _, multi = key.partition("#")
        if name not in formats:
            out += _ulog_msg("F", f"{name}:{''.join(f'{t} {n};' for t, n in fields)}".encode())
            formats.add(name)
        fmt = "<"
        for t, _ in fields:
            base, _, count = t.partition("[")
            fmt += (count.rstrip("]") if count else "") + _ULOG_TYPES[base]
        packers[key] = (msg_id, struct.Struct(fmt))
    for key, (msg_id, _) in packers.items():
        name, _, multi = key.partition("#")
        out += _ulog_msg("A", struct.pack("<BH", int(multi or 0), msg_id) + name.encode())
    records = []
    for name, (fields, rows) in topics.items():
        msg_id, st = packers[name]
        for row in rows:
            flat = []
            for v in row:
                flat.extend(v if isinstance(v, (tuple, list, np.ndarray)) else [v])
            records.append((int(row[0]), _ulog_msg("D", struct.pack("<H", msg_id) + st.pack(*flat))))
    records.sort(key=lambda r: r[0])
    out += b"".join(r[1] for r in records)
    Path(path).write_bytes(bytes(out))
    return Path(path)


def ulog_topics(log: SensorLog, *, frd=True, boot_us=5_000_000):
    """The PX4 topics of ``log`` (sensor axes given; FRD expected by the importer):
    sensor_mag [gauss], sensor_combined, vehicle_gps_position (SensorGps, v1.14+ field names)."""
    def us(t):
        return boot_us + np.round(np.asarray(t) * 1e6).astype(np.int64)

    mag_rows = [(int(k), int(k), 1, *(float(x) for x in b * 1e4), 25.0, 0) for k, b in
                zip(us(log.mag.t_s), log.mag["b_T"])]
    comb = [(int(k), tuple(w), 4000, 0, tuple(f), 4000) for k, w, f in
            zip(us(log.acc.t_s), log.gyro["w_radps"], log.acc["f_mps2"])]
    g = log.gnss
    gps = []
    for i, k in enumerate(us(g.t_s)):
        c = float(np.angle(np.exp(1j * g["course_rad"][i])))
        v = float(g["speed_mps"][i])
        gps.append((int(k), int(T0_NS // 1000 + round(g.t_s[i] * 1e6)), float(g["lat_deg"][i]),
                    float(g["lon_deg"][i]), float(g["alt_m"][i]), float(g["pos_sigma_m"][i]), 1.0,
                    float(g["speed_sigma_mps"][i]), float(g["course_sigma_rad"][i]), 3 if g["fix"][i] else 0,
                    v, v * np.cos(c), v * np.sin(c), 0.0, c))
    return {
        "sensor_mag": ([("uint64_t", "timestamp"), ("uint64_t", "timestamp_sample"), ("uint32_t", "device_id"),
                        ("float", "x"), ("float", "y"), ("float", "z"), ("float", "temperature"),
                        ("uint32_t", "error_count")], mag_rows),
        "sensor_combined": ([("uint64_t", "timestamp"), ("float[3]", "gyro_rad"), ("uint32_t", "gyro_integral_dt"),
                             ("int32_t", "accelerometer_timestamp_relative"), ("float[3]", "accelerometer_m_s2"),
                             ("uint32_t", "accelerometer_integral_dt")], comb),
        "vehicle_gps_position": ([("uint64_t", "timestamp"), ("uint64_t", "time_utc_usec"), ("double", "latitude_deg"),
                                  ("double", "longitude_deg"), ("double", "altitude_msl_m"), ("float", "eph"),
                                  ("float", "epv"), ("float", "s_variance_m_s"), ("float", "c_variance_rad"),
                                  ("uint8_t", "fix_type"), ("float", "vel_m_s"), ("float", "vel_n_m_s"),
                                  ("float", "vel_e_m_s"), ("float", "vel_d_m_s"), ("float", "cog_rad")], gps),
    }


# ---------------------------------------------------------------------------- DataFlash
_DF_TYPES = {"Q": ("Q", 1), "q": ("q", 1), "B": ("B", 1), "b": ("b", 1), "h": ("h", 1), "H": ("H", 1),
             "i": ("i", 1), "I": ("I", 1), "f": ("f", 1), "d": ("d", 1), "L": ("i", 1e7), "e": ("i", 100),
             "c": ("h", 100), "C": ("H", 100), "n": ("4s", None), "N": ("16s", None), "Z": ("64s", None)}
#: Message name -> (type id, format, columns), as ArduPilot 4.x logs them.
DF_MESSAGES = {
    "PARM": (64, "QNf", "TimeUS,Name,Value"),
    "MAG": (65, "QBhhhhhhhhhBI", "TimeUS,I,MagX,MagY,MagZ,OfsX,OfsY,OfsZ,MOX,MOY,MOZ,Health,S"),
    "IMU": (66, "QBffffffIIfBBHH", "TimeUS,I,GyrX,GyrY,GyrZ,AccX,AccY,AccZ,EG,EA,T,GH,AH,GHz,AHz"),
    "GPS": (67, "QBBIHBcLLeffffB", "TimeUS,I,Status,GMS,GWk,NSats,HDop,Lat,Lng,Alt,Spd,GCrs,VZ,Yaw,U"),
    "GPA": (68, "QBCCCCfBIH", "TimeUS,I,VDop,HAcc,VAcc,SAcc,YAcc,VV,SMS,Delta"),
}


class DataFlashWriter:
    """FMT records first, then data records ``A3 95 <type> <fields>`` in the order given."""

    def __init__(self, messages=DF_MESSAGES):
        self.messages = messages
        self.out = bytearray()
        self.structs = {}
        self.out += b"\xa3\x95\x80" + struct.pack("<BB4s16s64s", 0x80, 89, b"FMT", b"BBnNZ",
                                                 b"Type,Length,Name,Format,Columns")
        for name, (tid, fmt, cols) in messages.items():
            st = struct.Struct("<" + "".join(_DF_TYPES[c][0] for c in fmt))
            self.structs[name] = (tid, fmt, st)
            self.out += b"\xa3\x95\x80" + struct.pack("<BB4s16s64s", tid, 3 + st.size, name.encode(), fmt.encode(),
                                                     cols.encode())

    def write(self, name, *values):
        tid, fmt, st = self.structs[name]
        packed = []
        for c, v in zip(fmt, values):
            scale = _DF_TYPES[c][1]
            packed.append(v.encode() if scale is None else (int(round(v * scale)) if scale != 1 or c not in "fd"
                                                             else float(v)))
        self.out += bytes([0xA3, 0x95, tid]) + st.pack(*packed)


def write_dataflash(log: SensorLog, path, *, params=None, offsets_mG=(0, 0, 0), boot_us=5_000_000) -> Path:
    """Write ``log`` (sensor axes FRD) as a DataFlash .bin: PARM records, then MAG (the corrected
    field ArduPilot logs, ``MagX = raw + offsets`` here with the identity matrix), IMU, GPS and GPA
    records in time order."""
    w = DataFlashWriter()
    params = dict({"COMPASS_OFS_X": offsets_mG[0], "COMPASS_OFS_Y": offsets_mG[1], "COMPASS_OFS_Z": offsets_mG[2],
                   "COMPASS_DIA_X": 1.0, "COMPASS_DIA_Y": 1.0, "COMPASS_DIA_Z": 1.0, "COMPASS_ODI_X": 0.0,
                   "COMPASS_ODI_Y": 0.0, "COMPASS_ODI_Z": 0.0, "COMPASS_SCALE": 1.0}, **(params or {}))
    for name, value in params.items():
        w.write("PARM", boot_us - 1000, name, float(value))

    def us(t):
        return boot_us + np.round(np.asarray(t) * 1e6).astype(np.int64)

    recs = []
    for k, b in zip(us(log.mag.t_s), log.mag["b_T"]):
        mg = np.round(b * 1e7).astype(int) + np.asarray(offsets_mG)
        recs.append((int(k), 0, ("MAG", int(k), 0, *map(int, mg), *offsets_mG, 0, 0, 0, 1, int(k))))
    for k, wv, f in zip(us(log.acc.t_s), log.gyro["w_radps"], log.acc["f_mps2"]):
        recs.append((int(k), 1, ("IMU", int(k), 0, *map(float, wv), *map(float, f), 0, 0, 25.0, 1, 1, 400, 400)))
    g = log.gnss

    def v(key, i):  # a receiver without a fix logs zeros
        x = float(g[key][i])
        return x if np.isfinite(x) else 0.0

    for i, k in enumerate(us(g.t_s)):
        gps_s = T0_NS / 1e9 + round(float(g.t_s[i]) * 1e6) / 1e6 - _GPS_EPOCH_S + _LEAP_S
        wk, ms = int(gps_s // 604800), int(round((gps_s % 604800) * 1000))
        recs.append((int(k), 2, ("GPS", int(k), 0, 3 if g["fix"][i] else 1, ms, wk, 12, 0.8, v("lat_deg", i),
                                 v("lon_deg", i), v("alt_m", i), v("speed_mps", i),
                                 float(np.degrees(v("course_rad", i))), 0.0, 0.0, 1)))
        recs.append((int(k), 3, ("GPA", int(k), 0, 1.0, v("pos_sigma_m", i), 1.0, v("speed_sigma_mps", i), 0.0, 1,
                                 ms, 200)))
    recs.sort(key=lambda r: (r[0], r[1]))
    for _, _, rec in recs:
        w.write(*rec)
    Path(path).write_bytes(bytes(w.out))
    return Path(path)


def frd_drive(n=4000, rate_hz=40.0, seed=5):
    """A simulated drive (free space, AK09916, circles at 8 m/s) with the sensor axes FRD: the
    autopilots' frame, so the importers' mount ``diag(1, -1, -1)`` is the true one."""
    from scipy.spatial.transform import Rotation

    from tests._drives import circle_drive
    from vehiclemag.sensing.earth_field import EarthField
    from vehiclemag.sensing.simulate import simulate
    from vehiclemag.vehicle.mount import Mount

    mount = Mount("frd", "dashboard", Rotation.from_matrix(R_BODY_FROM_FRD), "frd", "autopilot axes FRD")
    ef = EarthField.constant(50e-6, np.radians(12.0), np.radians(65.0))
    return simulate(None, mount, circle_drive(n=n, rate_hz=rate_hz), "AK09916", seed=seed, earth_field=ef)

"""Importer for PX4 ULog files (``.ulg``), read with ``pyulog`` (only the topics used are decoded).

==========================  ======================================================================
uORB topic (``--topic``)    log stream / columns
==========================  ======================================================================
``sensor_mag`` (``mag=``,   ``mag.b_T`` [gauss -> T] at ``timestamp_sample``: the **raw** reading
default)                    (before PX4's CAL_MAG calibration), in the sensor frame
``vehicle_magnetometer``    ``mag.b_T`` from ``magnetometer_ga``: PX4's **calibrated** field in the
(``mag=``)                  body frame; ``metadata['mag_source']`` says which was read
``sensor_combined``         ``acc.f_mps2`` (``accelerometer_m_s2``, at ``timestamp`` +
(``imu=``, default)         ``accelerometer_timestamp_relative``), ``gyro.w_radps`` (``gyro_rad``)
``vehicle_imu`` (``imu=``)  ``delta_velocity / delta_velocity_dt`` and ``delta_angle /
                            delta_angle_dt`` at ``timestamp_sample``
``vehicle_gps_position``    ``gnss``: ``fix`` = ``fix_type`` >= 3 (3D); ``latitude_deg``,
(``gps=``)                  ``longitude_deg``, ``altitude_msl_m`` (or the older ``lat``/``lon``
                            [1e-7 deg], ``alt`` [mm]); ``vel_m_s``, ``cog_rad``; ``eph`` ->
                            ``pos_sigma_m``; ``s_variance_m_s`` -> ``speed_sigma_mps``;
                            ``c_variance_rad`` -> ``course_sigma_rad`` (PX4 documents both as
                            accuracies, 1-sigma, despite the names)
==========================  ======================================================================

Frames: PX4's body frame is FRD (x forward, y right, z down); the accelerometer gives the
specific force (z = -9.8 m/s² at rest). The streams are taken as one sensor frame, with the
mount ``R_body_from_phone = diag(1, -1, -1)`` (FRD in vehiclemag's x forward, y left, z up
body frame). The raw ``sensor_mag`` is in the magnetometer's own frame: it is read only when
the log's rotation parameters say that frame is the body frame (``CAL_MAGn_ROT`` 0, or -1 /
internal with ``SENS_BOARD_ROT`` 0); a rotated magnetometer is an error that says to read
``vehicle_magnetometer`` instead. Time: microseconds since boot; ``metadata['t0_utc']``
from the first fix's ``time_utc_usec``. Multi-instance topics: instance ``mag_instance`` /
``imu_instance`` (default the only one; several without a choice is an error).

The autopilot's own calibration (``CAL_MAGn_ID/XOFF/YOFF/ZOFF/XSCALE/.../XODIAG/...``) is
reported in ``metadata['autopilot_calibration']`` in vehiclemag's terms: PX4 corrects
``b = S (raw - offset)``, so ``hard_iron = offset`` and ``soft_iron_inv = S`` (sensor frame).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from vehiclemag.errors import InputError

from ._messages import SampleBuffer, assemble, option_choice, option_number, parse_options, require_module

FORMAT_NAME = "ulog"
MAGIC = b"ULog\x01\x12\x35"
R_BODY_FROM_FRD = np.diag([1.0, -1.0, -1.0])
OPTIONS = {"mag": "sensor_mag (raw, default) or vehicle_magnetometer (calibrated)",
           "imu": "sensor_combined (default) or vehicle_imu", "gps": "vehicle_gps_position (default) or sensor_gps",
           "mag_instance": "multi-instance index of the magnetometer topic",
           "imu_instance": "multi-instance index of the IMU topic"}
_MAG = ("sensor_mag", "vehicle_magnetometer")
_IMU = ("sensor_combined", "vehicle_imu")
_GPS = ("vehicle_gps_position", "sensor_gps")
_GAUSS_T = 1e-4


def sniff(path) -> bool:
    try:
        with open(path, "rb") as fh:
            return fh.read(7) == MAGIC
    except OSError:
        return False


def _pick(datasets: dict, name: str, instance, where: str, what: str):
    """The dataset ``name`` (instance given, or the only one)."""
    inst = sorted(datasets.get(name, {}))
    if not inst:
        return None
    if instance is None:
        if len(inst) > 1:
            raise InputError(f"{where}: topic {name!r} has instances {inst}; choose one with "
                             f"--topic {what}_instance=N")
        return datasets[name][inst[0]]
    if instance not in inst:
        raise InputError(f"{where}: topic {name!r} has no instance {instance} (instances {inst})")
    return datasets[name][instance]


def _col(d, name: str, where: str, topic: str):
    if name not in d.data:
        raise InputError(f"{where}: topic {topic!r} has no field {name!r}; fields: {sorted(d.data)}")
    return np.asarray(d.data[name])


def _vec(d, base: str, where, topic):
    return np.stack([_col(d, f"{base}[{i}]", where, topic).astype(float) for i in range(3)], axis=1)


def calibration_params(params: dict) -> dict:
    """PX4's magnetometer calibrations in vehiclemag's terms, by CAL_MAG index."""
    out = {}
    for n in range(4):
        p = f"CAL_MAG{n}_"
        if p + "XOFF" not in params:
            continue
        off = np.array([params.get(p + a + "OFF", 0.0) for a in "XYZ"], float)
        d = [params.get(p + a + "SCALE", 1.0) for a in "XYZ"]
        o = [params.get(p + a + "ODIAG", 0.0) for a in "XYZ"]
        S = np.array([[d[0], o[0], o[1]], [o[0], d[1], o[2]], [o[1], o[2], d[2]]], float)
        out[n] = {"source": f"PX4 {p}*", "device_id": int(params.get(p + "ID", 0)),
                  "rotation": int(params.get(p + "ROT", -1)), "hard_iron_uT": (off * _GAUSS_T * 1e6).tolist(),
                  "soft_iron_inv": S.tolist(), "frame": "the magnetometer's sensor frame (before CAL_MAGn_ROT)"}
    return out


def load_ulog(path, topics=None):
    """Read a PX4 ULog (see the module docstring) into a SensorLog; ``topics``: :data:`OPTIONS`."""
    path = Path(path)
    if not path.is_file():
        raise InputError(f"ULog {path}: not found (expected a file)")
    if not sniff(path):
        raise InputError(f"ULog {path}: does not start with the ULog magic 'ULog\\x01\\x12\\x35'")
    opts = parse_options(topics, OPTIONS, FORMAT_NAME)
    where = f"ULog {path.name}"
    choice = {"mag": option_choice(opts, "mag", _MAG, "sensor_mag", where),
              "imu": option_choice(opts, "imu", _IMU + (None,), None, where),
              "gps": option_choice(opts, "gps", _GPS + (None,), None, where)}
    inst = {k: option_number(opts, k, None, int, where) for k in ("mag_instance", "imu_instance") if k in opts}
    pyulog = require_module("pyulog", FORMAT_NAME)
    wanted = [choice["mag"], *(_IMU if choice["imu"] is None else [choice["imu"]]),
              *(_GPS if choice["gps"] is None else [choice["gps"]])]
    try:
        ulog = pyulog.ULog(str(path), message_name_filter_list=wanted)
    except Exception as err:  # noqa: BLE001 - pyulog's errors for a damaged file
        raise InputError(f"{where}: cannot be read as a ULog ({err})") from None
    data = {}
    for d in ulog.data_list:
        data.setdefault(d.name, {})[d.multi_id] = d
    params = dict(ulog.initial_parameters)
    meta = {"format": FORMAT_NAME, "source_file": path.name, "topics_in_file": sorted(data),
            "axes": "PX4 FRD (x forward, y right, z down)", "not_imported": {}}
    buffers = {}

    mag = _pick(data, choice["mag"], inst.get("mag_instance"), where, "mag")
    if mag is None:
        other = [m for m in _MAG if m != choice["mag"]]
        raise InputError(f"{where}: no {choice['mag']!r} messages (the magnetometer); topics in the file: "
                         f"{sorted(data) or 'none of those read'}"
                         + (f"; try --topic mag={other[0]}" if other else ""))
    w = f"{where}: topic {choice['mag']!r}"
    t_mag = _col(mag, "timestamp_sample" if "timestamp_sample" in mag.data else "timestamp", where, choice["mag"])
    if choice["mag"] == "sensor_mag":
        b = np.stack([_col(mag, a, where, "sensor_mag").astype(float) for a in "xyz"], axis=1)
        meta["mag_source"] = "raw (sensor_mag, before PX4's calibration)"
    else:
        b = _vec(mag, "magnetometer_ga", where, choice["mag"])
        meta["mag_source"] = "calibrated (vehicle_magnetometer, PX4's CAL_MAG applied, body frame)"
    buf = SampleBuffer(w, 3)
    buf.extend(t_mag.astype(np.int64) * 1000, b * _GAUSS_T)
    buffers["mag"] = buf
    device = int(_col(mag, "device_id", where, choice["mag"])[0]) if "device_id" in mag.data else None

    cals = calibration_params(params)
    meta["autopilot_calibration"] = {"autopilot": "PX4", "calibrations": {str(k): v for k, v in cals.items()}}
    match = [k for k, v in cals.items() if device is not None and v["device_id"] == device]
    if match:
        meta["autopilot_calibration"]["instance_of_this_magnetometer"] = match[0]
    if choice["mag"] == "sensor_mag":
        board = int(params.get("SENS_BOARD_ROT", 0))
        if match:
            rot = cals[match[0]]["rotation"]
            eff, name = (board, "SENS_BOARD_ROT") if rot < 0 else (rot, f"CAL_MAG{match[0]}_ROT")
            if eff != 0:
                raise InputError(f"{where}: the raw magnetometer (sensor_mag, device {device}) is rotated from the "
                                 f"body frame ({name} = {eff}) and vehiclemag does not apply PX4 rotations; read "
                                 "the calibrated body-frame field with --topic mag=vehicle_magnetometer")
            meta["mag_frame"] = f"body FRD ({name} = 0)"
        else:
            meta["mag_frame"] = ("taken as body FRD: no CAL_MAGn_ID matches the magnetometer's device id, so its "
                                 "rotation is not known from the log")

    imu_name = choice["imu"] or next((n for n in _IMU if n in data), None)
    if imu_name is not None and imu_name in data:
        d = _pick(data, imu_name, inst.get("imu_instance"), where, "imu")
        wi = f"{where}: topic {imu_name!r}"
        acc, gyro = SampleBuffer(wi + " (accelerometer)", 3), SampleBuffer(wi + " (gyroscope)", 3)
        if imu_name == "sensor_combined":
            t = _col(d, "timestamp", where, imu_name).astype(np.int64)
            rel = _col(d, "accelerometer_timestamp_relative", where, imu_name).astype(np.int64)
            ok = rel != 0x7FFFFFFF  # RELATIVE_TIMESTAMP_INVALID: no accelerometer sample in this message
            meta["not_imported"]["sensor_combined_without_accelerometer"] = int((~ok).sum())
            acc.extend((t[ok] + rel[ok]) * 1000, _vec(d, "accelerometer_m_s2", where, imu_name)[ok])
            gyro.extend(t * 1000, _vec(d, "gyro_rad", where, imu_name))
        else:
            t = _col(d, "timestamp_sample", where, imu_name).astype(np.int64) * 1000
            dv_dt = _col(d, "delta_velocity_dt", where, imu_name).astype(float) * 1e-6
            da_dt = _col(d, "delta_angle_dt", where, imu_name).astype(float) * 1e-6
            if (dv_dt <= 0).any() or (da_dt <= 0).any():
                i = int(np.flatnonzero((dv_dt <= 0) | (da_dt <= 0))[0])
                raise InputError(f"{wi}: message {i} has a zero integration interval (delta_*_dt)")
            acc.extend(t, _vec(d, "delta_velocity", where, imu_name) / dv_dt[:, None])
            gyro.extend(t, _vec(d, "delta_angle", where, imu_name) / da_dt[:, None])
        buffers["acc"], buffers["gyro"] = acc, gyro
    utc_offset = None
    gps_name = choice["gps"] or next((n for n in _GPS if n in data), None)
    if gps_name is not None and gps_name in data:
        d = next(iter(data[gps_name].values())) if len(data[gps_name]) == 1 else _pick(data, gps_name, 0, where, "gps")
        buffers["gnss"], utc_offset = _gnss(d, f"{where}: topic {gps_name!r}", where, gps_name)
    meta["topics"] = {"mag": choice["mag"], "imu": imu_name if "acc" in buffers else None,
                      "gps": gps_name if "gnss" in buffers else None}
    return assemble(buffers, meta, {"R_body_from_phone": R_BODY_FROM_FRD}, utc_offset_ns=utc_offset)


def _gnss(d, w, where, name):
    t = _col(d, "timestamp", where, name).astype(np.int64)
    if "latitude_deg" in d.data:
        lat, lon = _col(d, "latitude_deg", where, name), _col(d, "longitude_deg", where, name)
        alt = _col(d, "altitude_msl_m", where, name)
    else:
        lat, lon = _col(d, "lat", where, name) * 1e-7, _col(d, "lon", where, name) * 1e-7
        alt = _col(d, "alt", where, name) * 1e-3
    fix = _col(d, "fix_type", where, name) >= 3
    course = np.mod(_col(d, "cog_rad", where, name).astype(float), 2 * np.pi)
    cols = [fix.astype(float), lon, lat, alt, _col(d, "vel_m_s", where, name), course, _col(d, "eph", where, name),
            _col(d, "s_variance_m_s", where, name), _col(d, "c_variance_rad", where, name)]
    buf = SampleBuffer(w, 9)
    buf.extend(t * 1000, np.stack([np.asarray(c, float) for c in cols], axis=1))
    utc_offset = None
    if "time_utc_usec" in d.data:
        utc = _col(d, "time_utc_usec", where, name).astype(np.int64)
        ok = np.flatnonzero(fix & (utc > 0))
        if ok.size:
            utc_offset = int(utc[ok[0]] - t[ok[0]]) * 1000
    return buf, utc_offset

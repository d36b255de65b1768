"""``Trajectory``: where the vehicle is, which way it points and how it moves, sample by sample.

Made by :func:`vehiclemag.drive.resample.resample` from a SUMO drive; saved and
loaded as Parquet by :func:`save_parquet` / :func:`load_parquet`.

Parquet columns (one row per sample; degrees only here, at the edge):

==================  =====  ============================================================
column              unit   meaning
==================  =====  ============================================================
t_s                 s      SUMO simulation time of the sample
segment             -      index of the continuous piece (a teleport starts a new one)
x_m, y_m, z_m       m      body origin in network coordinates (grid east/north, up)
lon_deg, lat_deg    deg    WGS84 geodetic longitude/latitude of the body origin
alt_m               m      height above the WGS84 ellipsoid
heading_deg         deg    true heading, clockwise from true north, [0, 360)
pitch_deg           deg    nose up positive (road slope)
roll_deg            deg    right side down positive (body roll in turns)
speed_mps           m/s    ground speed along the path
accel_long_mps2     m/s²   longitudinal acceleration (d speed / dt)
accel_lat_mps2      m/s²   lateral acceleration along body +y (left), = -speed * yaw rate
yaw_rate_dps        deg/s  d(heading)/dt: positive turning right (clockwise seen from above)
convergence_deg     deg    meridian convergence: heading = grid heading + convergence
neighbour_*         lists  neighbours of the latest SUMO step at or before t_s (see below)
==================  =====  ============================================================

Parquet metadata (key ``vehiclemag``, JSON): network, routes, scenario, seed,
step_length_s, rate_hz, ego_id, projection, breaks, end_reason, limits, ...
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field, fields
from pathlib import Path

import numpy as np

from vehiclemag.errors import InputError
from vehiclemag.sensing.parquet_file import META_KEY, read_table
from vehiclemag.frames import attitude, heading_coverage

_G = 9.80665


@dataclass(frozen=True)
class Trajectory:
    """An ego drive resampled to a sensor clock. Arrays have length N (one per sample).

    Frames and units (DESIGN §2, :mod:`vehiclemag.frames`): SI inside.

    t_s : (N,) [s] sample times (SUMO time; strictly increasing, gaps only between segments).
    segment : (N,) int, continuous piece index; a teleport starts a new segment.
    x_m, y_m, z_m : (N,) [m] body origin (ground below the front-axle centre) in network
        coordinates: x grid-east, y grid-north of the net's projection, z up. The
        net's grid axes differ from local ENU by the meridian convergence (below).
    lon_deg, lat_deg : (N,) [deg] WGS84 geodetic position of the body origin.
    alt_m : (N,) [m] height above the WGS84 ellipsoid.
    heading_rad : (N,) [rad] true heading, clockwise from true north, in [0, 2pi).
    pitch_rad : (N,) [rad] nose up positive, from the road slope.
    roll_rad : (N,) [rad] right side down positive; ``roll = roll_gradient * accel_lat``.
    speed_mps : (N,) [m/s] ground speed along the path (>= 0).
    accel_long_mps2 : (N,) [m/s²] d(speed)/dt.
    accel_lat_mps2 : (N,) [m/s²] lateral (centripetal) acceleration along body +y (left):
        ``-speed * yaw_rate`` (negative in a right turn).
    yaw_rate_rps : (N,) [rad/s] d(heading)/dt, positive turning right. NB: the body-frame
        angular rate about +z (ISO 8855, z up; what a gyro reads on level road) is
        ``-yaw_rate_rps``.
    convergence_rad : (N,) [rad] meridian convergence gamma: heading = grid heading + gamma.
    neighbour_offsets : (N+1,) int; neighbours of sample i are rows
        ``neighbour_offsets[i]:neighbour_offsets[i+1]`` of the neighbour arrays, taken from
        the latest SUMO step at or before ``t_s[i]`` (held, not interpolated).
    neighbour_id, neighbour_class : (M,) str; SUMO vehicle id and vehicle class
        (``passenger``, ``truck``, ``bus``, ...).
    neighbour_x_m, neighbour_y_m : (M,) [m] neighbour vehicle centre, network coordinates.
    neighbour_heading_rad : (M,) [rad] neighbour true heading.
    neighbour_length_m : (M,) [m].
    metadata : dict (JSON-able): network, routes, scenario, seed, step_length_s, rate_hz,
        ego_id, projection, breaks [(t_s, reason, detail)], end_reason, limits.
    """

    t_s: np.ndarray
    segment: np.ndarray
    x_m: np.ndarray
    y_m: np.ndarray
    z_m: np.ndarray
    lon_deg: np.ndarray
    lat_deg: np.ndarray
    alt_m: np.ndarray
    heading_rad: np.ndarray
    pitch_rad: np.ndarray
    roll_rad: np.ndarray
    speed_mps: np.ndarray
    accel_long_mps2: np.ndarray
    accel_lat_mps2: np.ndarray
    yaw_rate_rps: np.ndarray
    convergence_rad: np.ndarray
    neighbour_offsets: np.ndarray
    neighbour_id: np.ndarray
    neighbour_class: np.ndarray
    neighbour_x_m: np.ndarray
    neighbour_y_m: np.ndarray
    neighbour_heading_rad: np.ndarray
    neighbour_length_m: np.ndarray
    metadata: dict = field(default_factory=dict)

    def __post_init__(self):
        n = len(self.t_s)
        for f in fields(self):
            v = getattr(self, f.name)
            if isinstance(v, np.ndarray):
                v.setflags(write=False)
                if f.name in _SAMPLE_FIELDS and len(v) != n:
                    raise InputError(f"Trajectory.{f.name}: {len(v)} samples, expected {n} (as t_s)")
        if len(self.neighbour_offsets) != n + 1:
            raise InputError(f"Trajectory.neighbour_offsets: length {len(self.neighbour_offsets)}, expected {n + 1}")

    def __len__(self):
        return len(self.t_s)

    def attitude(self):
        """``R_world_from_body`` per sample (scipy Rotation), from true heading, pitch, roll."""
        return attitude(self.heading_rad, self.pitch_rad, self.roll_rad)

    def neighbours(self, i: int) -> dict:
        """The neighbours of sample ``i`` as a dict of arrays."""
        a, b = self.neighbour_offsets[i], self.neighbour_offsets[i + 1]
        return {k: getattr(self, f"neighbour_{k}")[a:b] for k in ("id", "class", "x_m", "y_m", "heading_rad",
                                                                  "length_m")}

    def summary(self) -> dict:
        """Duration, distance, heading coverage, extremes, teleports (degrees at this edge)."""
        return summarize(self)


_SAMPLE_FIELDS = ("segment", "x_m", "y_m", "z_m", "lon_deg", "lat_deg", "alt_m", "heading_rad", "pitch_rad",
                  "roll_rad", "speed_mps", "accel_long_mps2", "accel_lat_mps2", "yaw_rate_rps", "convergence_rad")
_NEIGHBOUR_FIELDS = ("neighbour_id", "neighbour_class", "neighbour_x_m", "neighbour_y_m", "neighbour_heading_rad",
                     "neighbour_length_m")


def summarize(traj: Trajectory) -> dict:
    t = traj.t_s
    seg = traj.segment
    same = seg[1:] == seg[:-1]
    dt = np.diff(t)
    distance = float(np.sum(0.5 * (traj.speed_mps[1:] + traj.speed_mps[:-1]) * dt * same))
    duration = float(np.sum(dt * same))
    md = traj.metadata
    return {
        "samples": len(traj),
        "duration_s": duration,
        "distance_m": distance,
        "heading_coverage": heading_coverage(traj.heading_rad),
        "max_yaw_rate_dps": float(np.degrees(np.max(np.abs(traj.yaw_rate_rps)))) if len(traj) else 0.0,
        "max_lateral_accel_mps2": float(np.max(np.abs(traj.accel_lat_mps2))) if len(traj) else 0.0,
        "max_speed_mps": float(np.max(traj.speed_mps)) if len(traj) else 0.0,
        "teleports": int(sum(1 for b in md.get("breaks", []) if b[1] == "teleport")
                         + (md.get("end_reason") == "teleport")),
        "segments": int(seg.max() - seg.min() + 1) if len(traj) else 0,
        "limits_exceeded_s": md.get("limits_exceeded_s", 0.0),
        "end_reason": md.get("end_reason", ""),
        "breaks": md.get("breaks", []),
    }


# --------------------------------------------------------------------------- Parquet
_DEG_COLUMNS = {"heading_deg": "heading_rad", "pitch_deg": "pitch_rad", "roll_deg": "roll_rad",
                "convergence_deg": "convergence_rad"}
_PLAIN_COLUMNS = ("t_s", "segment", "x_m", "y_m", "z_m", "lon_deg", "lat_deg", "alt_m", "speed_mps",
                  "accel_long_mps2", "accel_lat_mps2")
_NEIGHBOUR_COLUMNS = {"neighbour_id": "neighbour_id", "neighbour_class": "neighbour_class",
                      "neighbour_x_m": "neighbour_x_m", "neighbour_y_m": "neighbour_y_m",
                      "neighbour_heading_deg": "neighbour_heading_rad", "neighbour_length_m": "neighbour_length_m"}
_META_KEY = META_KEY
FORMAT = "vehiclemag.drive.trajectory/1"


def save_parquet(traj: Trajectory, path) -> Path:
    """Write ``traj`` to ``path`` (Parquet, zstd); columns as in the module docstring."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    cols = {}
    for name in _PLAIN_COLUMNS:
        cols[name] = pa.array(np.asarray(getattr(traj, name)))
    for name, src in _DEG_COLUMNS.items():
        cols[name] = pa.array(np.degrees(getattr(traj, src)))
    cols["yaw_rate_dps"] = pa.array(np.degrees(traj.yaw_rate_rps))
    offsets = pa.array(np.asarray(traj.neighbour_offsets, dtype=np.int32))
    for name, src in _NEIGHBOUR_COLUMNS.items():
        values = getattr(traj, src)
        if src == "neighbour_heading_rad":
            values = np.degrees(values)
        values = pa.array(values.tolist() if values.dtype == object else values,
                          type=pa.string() if values.dtype == object else pa.float64())
        cols[name] = pa.ListArray.from_arrays(offsets, values)
    table = pa.table(cols)
    meta = dict(traj.metadata, format=FORMAT)
    table = table.replace_schema_metadata({_META_KEY: json.dumps(meta).encode()})
    path = Path(path)
    pq.write_table(table, path, compression="zstd")
    return path


def load_parquet(path) -> Trajectory:
    """Read a trajectory written by :func:`save_parquet` (checks the columns and format)."""
    path = Path(path)
    table, meta = read_table(path, "trajectory file", FORMAT)
    needed = list(_PLAIN_COLUMNS) + list(_DEG_COLUMNS) + ["yaw_rate_dps"] + list(_NEIGHBOUR_COLUMNS)
    missing = [c for c in needed if c not in table.column_names]
    if missing:
        raise InputError(f"trajectory file {path}: missing columns {missing}")
    kw = {}
    for name in _PLAIN_COLUMNS:
        kw[name] = table.column(name).to_numpy()
    for name, dst in _DEG_COLUMNS.items():
        kw[dst] = np.radians(table.column(name).to_numpy())
    kw["yaw_rate_rps"] = np.radians(table.column("yaw_rate_dps").to_numpy())
    first = table.column("neighbour_x_m").combine_chunks()
    kw["neighbour_offsets"] = first.offsets.to_numpy().astype(np.int64)
    for name, dst in _NEIGHBOUR_COLUMNS.items():
        flat = table.column(name).combine_chunks().flatten()
        if dst in ("neighbour_id", "neighbour_class"):
            kw[dst] = np.asarray(flat.to_pylist(), dtype=object)
        else:
            kw[dst] = flat.to_numpy(zero_copy_only=False).astype(float)
    kw["neighbour_heading_rad"] = np.radians(kw["neighbour_heading_rad"])
    meta.pop("format", None)
    return Trajectory(metadata=meta, **kw)

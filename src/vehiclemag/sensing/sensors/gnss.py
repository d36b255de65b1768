"""GNSS receiver: position, speed and course over ground at 1-10 Hz, with outages.

Velocity: the true horizontal velocity (speed along the true heading, local ENU) plus
white noise of ``speed_sigma_mps`` per horizontal axis; the receiver reports
speed = |v| and course = atan2(v_east, v_north), so the course noise grows as the
speed falls, sigma_course ≈ sigma_v / speed (at standstill the course is random), and
reports ``course_sigma_rad = min(pi, sigma_v / speed)`` like Android's
``bearingAccuracy``. Position: the truth plus a first-order Gauss-Markov error of
``pos_sigma_m`` per horizontal axis (correlation time ``pos_tau_s``; multipath and
atmosphere drift slowly), converted to lon/lat with the local metres per degree and
added to the network x/y as well.

Outages: two seeded alternating on/off processes with exponential durations, OR-ed:
urban-canyon dropouts (frequent, short) and tunnels (rare, long). During an outage
``fix`` is False and every measured value is NaN.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np
from scipy.signal import lfilter

from vehiclemag.errors import InputError

_M_PER_DEG_LAT = 111_132.0  # at mid latitudes; the error is metres, so 1 % here is centimetres


@dataclass(frozen=True)
class GnssSpec:
    """A receiver. rate_hz in [1, 10]; sigmas 1-sigma; mean durations of the outage processes [s]
    (a mean on-time of 0 disables that process)."""

    name: str = "phone GNSS"
    rate_hz: float = 1.0
    pos_sigma_m: float = 3.0
    pos_tau_s: float = 30.0
    speed_sigma_mps: float = 0.15
    canyon_mean_fix_s: float = 120.0
    canyon_mean_outage_s: float = 5.0
    tunnel_mean_fix_s: float = 1800.0
    tunnel_mean_outage_s: float = 40.0
    source: str = ""

    def __post_init__(self):
        if not 1.0 <= self.rate_hz <= 10.0:
            raise InputError(f"GNSS {self.name}: rate_hz {self.rate_hz!r} outside 1-10 Hz")
        for f in ("pos_sigma_m", "pos_tau_s", "speed_sigma_mps", "canyon_mean_fix_s", "canyon_mean_outage_s",
                  "tunnel_mean_fix_s", "tunnel_mean_outage_s"):
            v = getattr(self, f)
            if not (np.isfinite(v) and v >= 0):
                raise InputError(f"GNSS {self.name}: {f} must be >= 0, got {v!r}")

    def ideal(self) -> "GnssSpec":
        return GnssSpec("ideal GNSS", self.rate_hz, 0.0, self.pos_tau_s, 0.0, 0.0, 0.0, 0.0, 0.0, "ideal")

    def as_dict(self) -> dict:
        return asdict(self)


def epochs(t_s, rate_hz: float) -> np.ndarray:
    """Indices of trajectory samples at the GNSS epochs: the first sample at or after each
    multiple of 1/rate from the start (unique, in order)."""
    t = np.asarray(t_s, float)
    if len(t) == 0:
        return np.zeros(0, int)
    grid = np.arange(t[0], t[-1] + 1e-9, 1.0 / rate_hz)
    idx = np.searchsorted(t, grid - 1e-9)
    idx = idx[idx < len(t)]
    return np.unique(idx)


def _on_off(rng: np.random.Generator, t_s, mean_on_s: float, mean_off_s: float) -> np.ndarray:
    """True where an alternating renewal process (exponential on/off durations) is 'off'."""
    t = np.asarray(t_s, float)
    out = np.zeros(len(t), bool)
    if mean_on_s <= 0 or mean_off_s <= 0 or len(t) == 0:
        return out
    span = t[-1] - t[0]
    n = int(2 * span / (mean_on_s + mean_off_s)) + 8
    while True:
        on = rng.exponential(mean_on_s, n)
        off = rng.exponential(mean_off_s, n)
        ends = np.cumsum(np.stack([on, off], 1).ravel())
        if ends[-1] > span:
            break
        n *= 2
    phase = np.searchsorted(ends, t - t[0], side="right")
    return (phase % 2) == 1


def simulate_gnss(spec: GnssSpec, traj, rng: np.random.Generator) -> dict:
    """GNSS stream columns at the epochs of ``traj`` (see the module docstring).

    Returns a dict of arrays: t_s, fix, lon_deg, lat_deg, alt_m, x_m, y_m, speed_mps, course_rad,
    pos_sigma_m, speed_sigma_mps, course_sigma_rad, and ``index`` (the trajectory rows)."""
    idx = epochs(traj.t_s, spec.rate_hz)
    n = len(idx)
    t = np.asarray(traj.t_s, float)[idx]
    rng_vel, rng_pos, rng_canyon, rng_tunnel = rng.spawn(4)
    psi = np.asarray(traj.heading_rad, float)[idx]
    v = np.asarray(traj.speed_mps, float)[idx]
    ve = v * np.sin(psi) + rng_vel.standard_normal(n) * spec.speed_sigma_mps
    vn = v * np.cos(psi) + rng_vel.standard_normal(n) * spec.speed_sigma_mps
    speed = np.hypot(ve, vn)
    course = np.mod(np.arctan2(ve, vn), 2 * np.pi)
    with np.errstate(divide="ignore"):
        course_sigma = np.minimum(np.pi, spec.speed_sigma_mps / speed) if spec.speed_sigma_mps > 0 else np.zeros(n)
    # Gauss-Markov position error per axis (exact discretization for a uniform step)
    dt = 1.0 / spec.rate_hz
    if spec.pos_sigma_m > 0 and n:
        phi = np.exp(-dt / spec.pos_tau_s) if spec.pos_tau_s > 0 else 0.0
        drive = rng_pos.standard_normal((n, 2)) * spec.pos_sigma_m * np.sqrt(1 - phi**2)
        drive[0] = rng_pos.standard_normal(2) * spec.pos_sigma_m
        err = lfilter([1.0], [1.0, -phi], drive, axis=0)
    else:
        err = np.zeros((n, 2))
    lat = np.asarray(traj.lat_deg, float)[idx]
    m_per_deg_lon = _M_PER_DEG_LAT * np.cos(np.radians(lat))
    cols = {
        "t_s": t,
        "lon_deg": np.asarray(traj.lon_deg, float)[idx] + err[:, 0] / m_per_deg_lon,
        "lat_deg": lat + err[:, 1] / _M_PER_DEG_LAT,
        "alt_m": np.asarray(traj.alt_m, float)[idx] + rng_pos.standard_normal(n) * 1.5 * spec.pos_sigma_m,
        "x_m": np.asarray(traj.x_m, float)[idx] + err[:, 0],
        "y_m": np.asarray(traj.y_m, float)[idx] + err[:, 1],
        "speed_mps": speed,
        "course_rad": course,
        "pos_sigma_m": np.full(n, spec.pos_sigma_m),
        "speed_sigma_mps": np.full(n, spec.speed_sigma_mps),
        "course_sigma_rad": course_sigma,
    }
    outage = _on_off(rng_canyon, t, spec.canyon_mean_fix_s, spec.canyon_mean_outage_s) | \
        _on_off(rng_tunnel, t, spec.tunnel_mean_fix_s, spec.tunnel_mean_outage_s)
    for k in cols:
        if k != "t_s":
            cols[k] = np.where(outage, np.nan, cols[k])
    cols["fix"] = ~outage
    cols["index"] = idx
    return cols

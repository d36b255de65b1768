"""Accelerometer and gyroscope: what drives them and what the parts do to it.

Drive (:func:`specific_force_body` and :func:`angular_rate_body`, body frame, from a
:class:`vehiclemag.drive.trajectory.Trajectory`):

* specific force f = a − g: the vehicle's longitudinal acceleration along body x and
  its centripetal (lateral) acceleration along body y, plus gravity's reaction
  ``R_world_from_body⁻¹ · (0, 0, +g)`` which carries the slope (pitch) and roll. At rest
  on level road f = (0, 0, +g): it points up.
* angular rate: the Euler-angle rates of the attitude of :func:`vehiclemag.frames.attitude`
  (intrinsic z-y-x with angles (pi/2 − heading, −pitch, roll)) mapped to body axes:
  with alpha' = −yaw rate, beta' = −pitch rate, gamma' = roll rate,
  w = (gamma' − alpha' sin beta, beta' cos gamma + alpha' cos beta sin gamma,
  −beta' sin gamma + alpha' cos beta cos gamma). On level road w_z = −yaw rate
  (turning right is a negative rotation about body z up).

Part model, sensor frame: ``y = diag(1 + s) · M · x + b + b_rw(t) + noise``, quantized and
clipped at the range (flagged): M the misalignment matrix (small angles), s the scale
errors, b the initial bias (turn-on offset), b_rw a random walk (bias instability).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

from vehiclemag.errors import InputError
from vehiclemag.sensing.sensors._triad import Attitude, check_positive, misalignment_matrix, output_stage, random_walk, white_noise_sigma

#: Standard gravity [m/s^2] (the local value differs by < 0.3 %).
G0 = 9.80665


@dataclass(frozen=True)
class InertialSpec:
    """Data-sheet figures of an accelerometer [m/s^2] or gyroscope [rad/s] triad (``unit``).

    full_scale : range per axis [unit]; resolution : LSB [unit]; noise_density [unit/sqrt(Hz)];
    bias : 1-sigma turn-on offset [unit]; bias_random_walk [unit/sqrt(s)]; scale_error : 1-sigma
    relative [-]; misalignment_rad : 1-sigma cross-axis angles [rad]; max_rate_hz [Hz].
    """

    name: str
    kind: str  # "accelerometer" or "gyroscope"
    full_scale: float
    resolution: float = 0.0
    noise_density: float = 0.0
    bias: float = 0.0
    bias_random_walk: float = 0.0
    scale_error: float = 0.0
    misalignment_rad: float = 0.0
    max_rate_hz: float = 1000.0
    source: str = ""

    def __post_init__(self):
        if self.kind not in ("accelerometer", "gyroscope"):
            raise InputError(f"{self.name}: kind must be accelerometer or gyroscope, got {self.kind!r}")
        check_positive(f"{self.name}.full_scale", self.full_scale, allow_zero=False, allow_inf=True)
        for f in ("resolution", "noise_density", "bias", "bias_random_walk", "scale_error", "misalignment_rad"):
            check_positive(f"{self.name}.{f}", getattr(self, f))

    @property
    def unit(self) -> str:
        return "m/s^2" if self.kind == "accelerometer" else "rad/s"

    def ideal(self) -> "InertialSpec":
        return InertialSpec(f"{self.name} (ideal)", self.kind, np.inf, max_rate_hz=np.inf, source="ideal")

    def as_dict(self) -> dict:
        return dict(asdict(self), unit=self.unit)

    def realize(self, rng: np.random.Generator) -> "InertialSensor":
        return InertialSensor(self, misalignment_rad=rng.standard_normal(3) * self.misalignment_rad,
                              scale=1.0 + rng.standard_normal(3) * self.scale_error,
                              bias=rng.standard_normal(3) * self.bias)


@dataclass(frozen=True, eq=False)
class InertialSensor:
    """One realized triad."""

    spec: InertialSpec
    misalignment_rad: np.ndarray
    scale: np.ndarray
    bias: np.ndarray

    @property
    def gain(self) -> np.ndarray:
        """diag(1 + s) · M (3, 3)."""
        return np.diag(self.scale) @ misalignment_matrix(self.misalignment_rad)

    def as_dict(self) -> dict:
        return {"part": self.spec.name, "misalignment_rad": self.misalignment_rad.tolist(),
                "scale": self.scale.tolist(), "bias": self.bias.tolist(), "gain": self.gain.tolist()}

    def measure(self, x, t_s, rng: np.random.Generator, rate_hz: float, sensor_from_input=None):
        """Readings of the true input ``x`` (N, 3) [unit] sampled at ``t_s``.

        sensor_from_input : (3, 3) rotation taking ``x`` into the sensor frame, when ``x`` is
            given in another frame (default: ``x`` is in the sensor frame); it is folded into
            the gain, so the input is multiplied by one matrix.
        Returns (readings (N, 3), saturated (N,), bias drift (N, 3) or None)."""
        if rate_hz > self.spec.max_rate_hz * (1 + 1e-9):
            raise InputError(f"{self.spec.kind} {self.spec.name}: rate {rate_hz:g} Hz exceeds its maximum "
                             f"{self.spec.max_rate_hz:g} Hz")
        t = np.asarray(t_s, float)
        drift = random_walk(rng, t, self.spec.bias_random_walk)
        gain = self.gain if sensor_from_input is None else self.gain @ np.asarray(sensor_from_input, float)
        fs = None if np.isinf(self.spec.full_scale) else self.spec.full_scale
        # clean = gain x + bias + drift, formed block by block inside the output stage
        out, sat = output_stage(x, rng, noise_sigma=white_noise_sigma(self.spec.noise_density, rate_hz),
                                resolution=self.spec.resolution, full_scale=fs, gain=gain,
                                offsets=(self.bias,) if drift is None else (self.bias, drift))
        return out, sat, drift


def _segment_gradient(values, t_s, segment) -> np.ndarray:
    """d values / dt within each continuous segment (one-sided at segment ends), along the last
    axis of ``values`` (N,) or (k, N): several series share one call (and its spacing terms)."""
    v = np.asarray(values, float)
    out = np.zeros_like(v)
    seg = np.asarray(segment)
    n = v.shape[-1]
    if n < 2:
        return out
    cuts = np.flatnonzero(np.diff(seg) != 0) + 1
    for a, b in zip(np.concatenate([[0], cuts]), np.concatenate([cuts, [n]])):
        if b - a >= 2:
            out[..., a:b] = np.gradient(v[..., a:b], t_s[a:b], axis=-1)
    return out


def specific_force_body(traj, R_world_from_body=None) -> np.ndarray:
    """Specific force (N, 3) in the body frame [m/s^2] (module docstring).

    ``R_world_from_body``: a :class:`vehiclemag.sensing.sensors._triad.Attitude` (default: the trajectory's)."""
    R = _attitude(traj, R_world_from_body)
    f = R.up_in_body(G0)
    f[:, 0] += traj.accel_long_mps2
    f[:, 1] += traj.accel_lat_mps2
    return f


def angular_rate_body(traj, R_world_from_body=None) -> np.ndarray:
    """Angular rate (N, 3) in the body frame [rad/s] from heading/pitch/roll and their rates.

    ``R_world_from_body``: the trajectory's :class:`vehiclemag.sensing.sensors._triad.Attitude`, whose
    cosines and sines of beta = -pitch and gamma = roll are reused (default: computed)."""
    R = _attitude(traj, R_world_from_body)
    a_dot = -np.asarray(traj.yaw_rate_rps, float)
    pitch_dot, g_dot = _segment_gradient(np.stack([traj.pitch_rad, traj.roll_rad]), traj.t_s, traj.segment)
    b_dot = -pitch_dot
    cb, sb, cg, sg = R.cb, R.sb, R.cg, R.sg
    out = np.empty((len(a_dot), 3))
    a_cb = a_dot * cb
    np.subtract(g_dot, a_dot * sb, out=out[:, 0])
    np.add(b_dot * cg, a_cb * sg, out=out[:, 1])
    np.add(-b_dot * sg, a_cb * cg, out=out[:, 2])
    return out


def _attitude(traj, R_world_from_body) -> Attitude:
    if R_world_from_body is None:
        return Attitude(traj.heading_rad, traj.pitch_rad, traj.roll_rad)
    return R_world_from_body

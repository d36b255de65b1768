"""Vehicle heading from corrected magnetometer vectors.

Frames (:mod:`vehiclemag.frames`): the corrected field is given in the sensor
(phone) frame, ``R_body_from_sensor`` is the mount, and the *level* frame is the
body frame turned about its lateral axes until z points up: x forward
(horizontal), y left, z up. In it the Earth field is
``(B_h cos(ψ - D), B_h sin(ψ - D), -B sin I)``, so the true heading is

    ψ = atan2(b_left, b_forward) + D        (clockwise from true north)

with declination ``D`` (positive east) and inclination ``I``.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial.transform import Rotation

from vehiclemag.errors import InputError
from vehiclemag.frames import wrap_2pi


def _as_n3(name, v, n=None):
    a = np.asarray(v, dtype=float)
    if a.ndim == 1:
        a = a[None, :]
    if a.ndim != 2 or a.shape[1] != 3 or (n is not None and a.shape[0] not in (1, n)):
        raise InputError(f"{name}: expected shape (N, 3), got {np.shape(v)}")
    return a


def _zero_phase_lowpass(t_s, x, tau_s):
    """Forward-backward first-order low-pass (time constant ``tau_s`` [s]) on (N, k),
    started from the mean of the first ``3 tau_s`` so that the first samples do not
    carry their own vehicle acceleration."""
    t = np.asarray(t_s, float)
    alpha = 1.0 - np.exp(-np.diff(t) / tau_s)
    y = np.array(x, float)
    y[0] = y[t - t[0] <= 3.0 * tau_s].mean(axis=0)
    for i in range(1, y.shape[0]):
        y[i] = y[i - 1] + alpha[i - 1] * (y[i] - y[i - 1])
    for i in range(y.shape[0] - 2, -1, -1):
        y[i] = y[i + 1] + alpha[i] * (y[i] - y[i + 1])
    return y


def gravity_dir_from_specific_force(t_s, f_mps2, *, tau_s: float = 2.0, a_sensor_mps2=None):
    """Unit gravity direction (pointing down) in the sensor frame, (N, 3).

    An accelerometer measures the specific force ``f = a - g`` (``a`` the vehicle's
    acceleration, ``g`` gravity, both in the sensor frame), so ``g = a - f``. Vehicle
    acceleration is kept out in two ways: a known ``a_sensor_mps2`` (N, 3) (e.g. from
    GNSS speed changes and yaw rate × speed, rotated into the sensor frame) is used
    directly; what remains is suppressed by a zero-phase first-order low-pass with
    time constant ``tau_s`` [s] (braking and cornering last seconds and average out;
    use a longer ``tau_s`` when the attitude of the phone is fixed on its mount).
    ``tau_s = 0`` disables the low-pass.
    """
    f = _as_n3("f_mps2", f_mps2)
    g = -f if a_sensor_mps2 is None else _as_n3("a_sensor_mps2", a_sensor_mps2, f.shape[0]) - f
    if tau_s > 0 and g.shape[0] > 1:
        g = _zero_phase_lowpass(t_s, g, tau_s)
    norm = np.linalg.norm(g, axis=1)
    if np.any(norm < 1.0):
        i = int(np.flatnonzero(norm < 1.0)[0])
        raise InputError(f"f_mps2: gravity estimate is {norm[i]:.3g} m/s² at sample {i} (free fall?)")
    return g / norm[:, None]


def level_frame(b_body_T, *, gravity_dir_body=None, pitch_rad=None, roll_rad=None):
    """Field vectors (N, 3) from the body frame to the level frame.

    Tilt from ``gravity_dir_body`` (N, 3 unit, down), or from a known attitude
    (``pitch_rad``, ``roll_rad``, the conventions of :func:`vehiclemag.frames.attitude`),
    or none (body assumed level).
    """
    b = _as_n3("b_body_T", b_body_T)
    if gravity_dir_body is not None:
        up = -_as_n3("gravity_dir_body", gravity_dir_body, b.shape[0])
        up = up / np.linalg.norm(up, axis=1, keepdims=True)
        x = np.array([1.0, 0.0, 0.0])
        fwd = x - (up @ x)[:, None] * up
        nf = np.linalg.norm(fwd, axis=1, keepdims=True)
        if np.any(nf < 1e-6):
            raise InputError("gravity_dir_body: body x axis is vertical, heading undefined")
        fwd = fwd / nf
        left = np.cross(up, fwd)
        shape = (b.shape[0], 3)
        fwd, left, up = (np.broadcast_to(v, shape) for v in (fwd, left, up))
        return np.stack([np.einsum("ij,ij->i", b, fwd), np.einsum("ij,ij->i", b, left),
                         np.einsum("ij,ij->i", b, up)], axis=1)
    if pitch_rad is not None or roll_rad is not None:
        th, ph = np.broadcast_arrays(np.asarray(0.0 if pitch_rad is None else pitch_rad, float),
                                     np.asarray(0.0 if roll_rad is None else roll_rad, float))
        angles = np.stack([np.zeros_like(th), -th, ph], axis=-1).reshape(-1, 3)
        return Rotation.from_euler("ZYX", angles).apply(b)
    return b


def heading_from_field(b_T, *, R_body_from_sensor=None, gravity_dir_sensor=None,
                       pitch_rad=None, roll_rad=None, declination_rad: float = 0.0):
    """True heading [rad, in [0, 2π)] from corrected field vectors ``b_T`` (N, 3) [T].

    ``R_body_from_sensor`` (3, 3) or a scipy ``Rotation`` (default identity: the
    vectors are already in the body frame, e.g. a GNSS-aided result). Tilt:
    ``gravity_dir_sensor`` (N, 3, down, sensor frame) or known ``pitch_rad``/``roll_rad``
    of the body, else level. ``declination_rad`` positive east turns magnetic into true
    heading.
    """
    b = _as_n3("b_T", b_T)
    if R_body_from_sensor is None:
        R = np.eye(3)
    elif isinstance(R_body_from_sensor, Rotation):
        R = R_body_from_sensor.as_matrix()
    else:
        R = np.asarray(R_body_from_sensor, float)
    b_body = b @ R.T
    g_body = None if gravity_dir_sensor is None else _as_n3("gravity_dir_sensor", gravity_dir_sensor) @ R.T
    lv = level_frame(b_body, gravity_dir_body=g_body, pitch_rad=pitch_rad, roll_rad=roll_rad)
    return wrap_2pi(np.arctan2(lv[:, 1], lv[:, 0]) + declination_rad)

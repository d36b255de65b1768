"""Synthetic calibration drives with known parameters, for the calibration tests.

Measurement model (docs/architecture.md, "Drives and sensors"; in the phone frame):
``b_meas = W · b_earth_phone + hard_iron + noise``, with
``b_earth_phone = R_phone_from_body · R_world_from_body(ψ, θ, φ)ᵀ · b_earth_world``
(:func:`vehiclemag.frames.attitude`). Every random draw comes from the given
``numpy.random.Generator``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from vehiclemag.estimation.calibration import CalibrationData
from vehiclemag.frames import attitude

G_MPS2 = 9.80665
#: Phone flat, screen up, top of the screen forward: phone y = body x, phone x = body -y.
R_BODY_FROM_PHONE_FLAT = np.array([[0.0, 1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])


def earth_field_enu_T(total_T=50e-6, inclination_rad=np.deg2rad(60.0), declination_rad=np.deg2rad(4.0)):
    """ENU Earth field [T]: horizontal part toward magnetic north, down by the inclination."""
    bh = total_T * np.cos(inclination_rad)
    return np.array([bh * np.sin(declination_rad), bh * np.cos(declination_rad),
                     -total_T * np.sin(inclination_rad)])


@dataclass
class Truth:
    heading_rad: np.ndarray
    pitch_rad: np.ndarray
    roll_rad: np.ndarray
    W: np.ndarray
    hard_iron_T: np.ndarray
    R_body_from_phone: np.ndarray
    b_earth_phone_T: np.ndarray  # (N,3) true field in the phone frame
    b_earth_world_T: np.ndarray

    @property
    def W_inv(self):
        return np.linalg.inv(self.W)


def symmetric_soft_iron(rng, *, strength=0.15, plane_only=False):
    """A random symmetric positive-definite W = I + E with |E| ~ strength."""
    e = rng.normal(scale=strength / 2, size=(3, 3))
    e = 0.5 * (e + e.T)
    if plane_only:
        e[2, :] = e[:, 2] = 0.0
    return np.eye(3) + e


def make_drive(rng, *, n=3600, heading_rad=None, pitch_rad=0.0, roll_rad=0.0, W=None,
               hard_iron_T=(0.0, 0.0, 0.0), R_body_from_phone=R_BODY_FROM_PHONE_FLAT,
               sigma_T=0.1e-6, total_T=50e-6, inclination_rad=np.deg2rad(60.0),
               declination_rad=np.deg2rad(4.0), dt_s=0.1, speed_mps=10.0,
               course_sigma_rad=np.deg2rad(1.0), with_model=True):
    """(CalibrationData, Truth) for ``n`` samples; headings uniform on the circle
    in random order unless given."""
    if heading_rad is None:
        heading_rad = rng.uniform(0.0, 2 * np.pi, n)
    elif np.ndim(heading_rad) == 1:
        n = len(heading_rad)
    heading = np.broadcast_to(np.asarray(heading_rad, float), (n,)).copy()
    pitch = np.broadcast_to(np.asarray(pitch_rad, float), (n,)).copy()
    roll = np.broadcast_to(np.asarray(roll_rad, float), (n,)).copy()
    W = np.eye(3) if W is None else np.asarray(W, float)
    c = np.asarray(hard_iron_T, float)
    if c.ndim == 1:
        c = np.broadcast_to(c, (n, 3))
    bw = earth_field_enu_T(total_T, inclination_rad, declination_rad)
    R_wb = attitude(heading, pitch, roll).as_matrix()  # (N,3,3)
    R_pb = np.asarray(R_body_from_phone, float).T
    R_pw = R_pb @ np.transpose(R_wb, (0, 2, 1))
    b_phone = R_pw @ bw
    g_phone = R_pw @ np.array([0.0, 0.0, -1.0])
    b_meas = b_phone @ W.T + c + rng.normal(scale=sigma_T, size=(n, 3))
    course = heading + rng.normal(scale=course_sigma_rad, size=n)
    data = CalibrationData(
        t_s=np.arange(n) * dt_s, b_T=b_meas, gravity_dir=g_phone, f_mps2=-G_MPS2 * g_phone,
        course_rad=np.mod(course, 2 * np.pi), course_sigma_rad=np.full(n, course_sigma_rad),
        speed_mps=np.broadcast_to(np.asarray(speed_mps, float), (n,)).copy(),
        b_earth_total_T=total_T if with_model else None,
        inclination_rad=inclination_rad if with_model else None,
        declination_rad=declination_rad if with_model else None,
    )
    return data, Truth(heading, pitch, roll, W, np.asarray(hard_iron_T, float),
                       np.asarray(R_body_from_phone, float), b_phone, bw)

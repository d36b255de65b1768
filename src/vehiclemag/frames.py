"""Frames, angles and unit constants: defined here once for the whole package.

World frame ``world``
    East-North-Up (ENU): x east, y north, z up [m]. It matches a SUMO network's
    x/y (after the network's projection) with z up. Geomagnetic models give
    North-East-Down (NED); convert with :func:`ned_to_enu` in one place only
    (the Earth-field module).

Body frame ``body``
    ISO 8855 vehicle axes: x forward, y left, z up [m]. Origin on the ground
    plane, below the centre of the front axle. Vehicle TOML files and meshes
    are given in this frame.

Phone frame ``phone``
    Android sensor axes: x to the right of the screen, y up the screen, z out of
    the screen (towards the user). A mount is the pose of the phone frame in the
    body frame, ``R_body_from_phone``.

Attitude of the body in the world
    heading ``psi`` [rad]: clockwise from true north, in [0, 2*pi); the body x
    axis points along ``(sin psi, cos psi, 0)`` in ENU when level.
    pitch ``theta`` [rad]: positive nose up (climbing a road).
    roll ``phi`` [rad]: rotation about the body x (forward) axis by the right-hand
    rule, i.e. positive with the right side down (ISO 8855 sign).
    ``R_world_from_body = Rz(pi/2 - psi) * Ry(-theta) * Rx(phi)`` (intrinsic z-y-x).

Magnetic heading = true heading - declination (declination positive east).
Angles wrap with :func:`wrap_pi` to (-pi, pi] for errors and
:func:`wrap_2pi` to [0, 2*pi) for headings; :func:`heading_coverage` is the share of
the full turn a set of angles visits (of a drive's headings, or of a field's in-plane angle).

Vectors carry their frame in their name: ``b_body_T``, ``b_earth_world_T``,
``b_phone_T``; rotation names read right to left: ``R_world_from_body``
maps a body-frame vector into the world frame.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial.transform import Rotation

#: Tesla per microtesla, for the edges (CLI, reports, plots) only.
T_PER_UT = 1e-6
#: Vacuum permeability [T m / A] (CODATA 2018 value used by magpylib).
MU0 = 1.25663706212e-6


def wrap_pi(angle_rad):
    """Wrap angles [rad] to (-pi, pi]."""
    a = np.asarray(angle_rad, dtype=float)
    w = np.mod(a + np.pi, 2.0 * np.pi) - np.pi
    return np.where(w == -np.pi, np.pi, w)


def wrap_2pi(angle_rad):
    """Wrap angles [rad] to [0, 2*pi)."""
    w = np.mod(np.asarray(angle_rad, dtype=float), 2.0 * np.pi)
    return np.where(w >= 2.0 * np.pi, 0.0, w)


#: Heading coverage counts these equal bins of the full turn (10° each).
N_HEADING_BINS = 36


def heading_coverage(angle_rad, n_bins: int = N_HEADING_BINS) -> float:
    """Share of the ``n_bins`` equal bins of the full turn holding at least one of the angles [rad].

    >>> heading_coverage(np.radians([0.0, 5.0, 95.0, 185.0, -5.0]))   # bins 0, 9, 18 and 35 of 36
    0.1111111111111111
    >>> heading_coverage(np.linspace(0.0, 2 * np.pi, 1000))
    1.0
    """
    a = np.mod(np.asarray(angle_rad, dtype=float), 2 * np.pi)
    if a.size == 0:
        return 0.0
    bins = np.minimum((a / (2 * np.pi) * n_bins).astype(int), n_bins - 1)
    return float(np.unique(bins).size) / n_bins


def attitude(heading_rad, pitch_rad=0.0, roll_rad=0.0) -> Rotation:
    """``R_world_from_body`` for heading/pitch/roll [rad] (conventions above).

    Arguments broadcast; the result holds one rotation per sample.
    """
    psi, theta, phi = np.broadcast_arrays(
        np.asarray(heading_rad, dtype=float),
        np.asarray(pitch_rad, dtype=float),
        np.asarray(roll_rad, dtype=float),
    )
    angles = np.stack([np.pi / 2 - psi, -theta, phi], axis=-1)
    return Rotation.from_euler("ZYX", angles.reshape(-1, 3) if angles.ndim > 1 else angles)


def heading_pitch_roll(R_world_from_body: Rotation):
    """Inverse of :func:`attitude`: (heading [0, 2pi), pitch, roll) [rad]."""
    zyx = np.atleast_2d(R_world_from_body.as_euler("ZYX"))
    heading = wrap_2pi(np.pi / 2 - zyx[:, 0])
    pitch = -zyx[:, 1]
    roll = zyx[:, 2]
    if R_world_from_body.single:
        return float(heading[0]), float(pitch[0]), float(roll[0])
    return heading, pitch, roll


def ned_to_enu(v_ned):
    """Convert vectors (..., 3) from North-East-Down to East-North-Up."""
    v = np.asarray(v_ned, dtype=float)
    return np.stack([v[..., 1], v[..., 0], -v[..., 2]], axis=-1)


def enu_to_ned(v_enu):
    """Convert vectors (..., 3) from East-North-Up to North-East-Down."""
    v = np.asarray(v_enu, dtype=float)
    return np.stack([v[..., 1], v[..., 0], -v[..., 2]], axis=-1)


def heading_from_horizontal_enu(v_world):
    """Heading [rad, 0..2pi) of the horizontal part of ENU vectors (..., 3).

    Clockwise from north: ``atan2(east, north)``.
    """
    v = np.asarray(v_world, dtype=float)
    return wrap_2pi(np.arctan2(v[..., 0], v[..., 1]))

"""Tilt compensation of a 2D (sensor-plane) calibration: relative to the plane it was fitted in.

A 2D fit in two sensor axes treats their plane as the level plane. When the sensor sits
tilted on its mount (a dashboard sensor at 7.7°, a windshield phone tilted back 20°), the
readings of a yaw-only calibration drive still trace an ellipse in that plane: the
horizontal field projected on it, plus the vertical field's in-plane part, a constant that
the fit takes into its centre. Its corrected in-plane field is therefore already the
horizontal field at the training attitude. Compensating the full per-sample tilt (gravity
against the sensor axes) would take the vertical field's in-plane part out a second time:
``B sin I · sin(tilt)``, 6 µT of a 19.5 µT horizontal field at 7.7° in Boston, ~18° of heading.

So a sensor-frame 2D result is tilt-compensated with gravity *relative to the plane's
attitude*: every gravity vector is turned by the rotation that takes the training part's mean
gravity onto the plane's normal. What remains is the car's roll and pitch about that
attitude (road slope, body roll in turns), which is what the 2D fit did not see.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial.transform import Rotation

from vehiclemag.estimation.calibration import CalibrationResult


def sensor_plane_fit(result: CalibrationResult) -> bool:
    """True for a usable sensor-frame planar result whose third axis is a pass-through (unit
    gain, no offset, no coupling): a fit that took its sensor plane for the level plane. A
    planar fit in a level basis of its own (the magnitude fit) is not one."""
    axes = result.plane_axes
    if axes is None or not result.usable or result.output_frame != "sensor":
        return False
    q = [k for k in range(3) if k not in tuple(axes)][0]
    S = np.asarray(result.soft_iron_inv, float)
    return bool(S[q, q] == 1.0 and np.asarray(result.hard_iron_T, float)[q] == 0.0
                and not np.any(S[q, list(axes)] != 0) and not np.any(S[list(axes), q] != 0))


def plane_level_rotation(plane_axes, gravity_train) -> np.ndarray | None:
    """Rotation (3, 3) taking the mean training gravity onto the normal of the sensor plane
    ``plane_axes`` (the sign of the mean gravity kept); None without gravity."""
    if plane_axes is None or gravity_train is None:
        return None
    q = [k for k in range(3) if k not in tuple(plane_axes)][0]
    gm = np.asarray(gravity_train, float).mean(axis=0)
    gm /= np.linalg.norm(gm)
    target = np.zeros(3)
    target[q] = 1.0 if gm[q] >= 0 else -1.0
    rot, _ = Rotation.align_vectors(target[None, :], gm[None, :])
    return rot.as_matrix()


def relative_gravity(plane_axes, gravity_train, gravity):
    """``gravity`` (N, 3) turned by :func:`plane_level_rotation` (unchanged when that is None)."""
    R = plane_level_rotation(plane_axes, gravity_train)
    if R is None or gravity is None:
        return gravity
    return np.asarray(gravity, float) @ R.T


__all__ = ["plane_level_rotation", "relative_gravity", "sensor_plane_fit"]

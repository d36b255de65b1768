"""A user's calibrator in fifteen lines: level by the mean gravity, fit a circle, scale to the model.

    vehiclemag check smoke --calibrator examples/calibrators/level_circle.py:fit
"""

import numpy as np


def fit(b_T, data):
    if len(b_T) < 20 or np.ptp(b_T, axis=0).max() < 1e-6:
        return {"status": "refused", "reason": "fewer than 20 samples, or readings that never change"}
    up = -data.gravity_dir_sensor().mean(axis=0)
    up /= np.linalg.norm(up)
    e1 = np.cross(up, [1.0, 0, 0] if abs(up[0]) < 0.9 else [0, 1.0, 0])
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(up, e1)
    u, v = b_T @ e1, b_T @ e2
    A = np.column_stack([2 * u, 2 * v, np.ones_like(u)])
    (a, b, k), *_ = np.linalg.lstsq(A, u**2 + v**2, rcond=None)
    radius = np.sqrt(k + a**2 + b**2)
    horizontal_T = data.b_earth_total_T * np.cos(data.inclination_rad)
    return np.eye(3) * horizontal_T / radius, a * e1 + b * e2

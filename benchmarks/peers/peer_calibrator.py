"""Peer calibrators from PyPI run through vehiclemag's external-program protocol (benchmark only).

    PYTHON peer_calibrator.py METHOD INPUT.csv META.json RESULT.json

METHOD: magyc_ellipsoid (magyc.ellipsoid_fit), magyc_sphere (magyc.sphere_fit), magyc_ls and
magyc_nls (magyc's magnetometer + gyroscope methods), lsq_ellipse (the lsq-ellipse package's
2D fit, applied in the plane normal to the mean gravity). Run with an interpreter that has those
packages (``pip install magyc lsq-ellipse``, which pins numpy < 2, so not the project's own
environment): it is the point of the protocol that the calibrator's code and environment are
not vehiclemag's.
"""

import csv
import json
import sys

import numpy as np


def _read(path):
    with open(path, newline="") as fh:
        rows = list(csv.DictReader(fh))
    cols = {k: np.array([float(r[k]) if r[k] != "" else np.nan for r in rows]) for k in rows[0]}
    return cols


def _triad(cols, prefix, suffix=""):
    return np.column_stack([cols[f"{prefix}_{a}{suffix}"] for a in "xyz"])


def _level_basis(cols):
    up = -_triad(cols, "gravity").mean(axis=0)
    up /= np.linalg.norm(up)
    e1 = np.cross(up, [1.0, 0, 0] if abs(up[0]) < 0.9 else [0, 1.0, 0])
    e1 /= np.linalg.norm(e1)
    return e1, np.cross(up, e1), up


def fit(method, cols, meta):
    m = _triad(cols, "mag", "_uT")
    if method in ("magyc_ellipsoid", "magyc_sphere"):
        import magyc

        if method == "magyc_ellipsoid":
            hi, si, _ = magyc.ellipsoid_fit(m)
            return np.linalg.inv(si), hi
        hi, radius = magyc.sphere_fit(m)[:2]
        return np.eye(3), hi
    if method in ("magyc_ls", "magyc_nls"):
        import magyc

        fn = getattr(magyc, method)
        hi, si = fn(m, _triad(cols, "gyro", "_radps"), cols["t_s"])[:2]
        return np.linalg.inv(si), hi
    if method == "lsq_ellipse":
        from ellipse import LsqEllipse

        e1, e2, up = _level_basis(cols)
        uv = np.column_stack([m @ e1, m @ e2])
        centre, width, height, phi = LsqEllipse().fit(uv).as_parameters()
        R = np.array([[np.cos(phi), -np.sin(phi)], [np.sin(phi), np.cos(phi)]])
        r = np.sqrt(width * height)
        w_inv_2 = R @ np.diag([r / width, r / height]) @ R.T  # the ellipse to a circle of the same area
        B = np.column_stack([e1, e2, up])  # sensor <- (level u, v, up)
        w_inv = B @ np.block([[w_inv_2, np.zeros((2, 1))], [np.zeros((1, 2)), np.ones((1, 1))]]) @ B.T
        c = centre[0] * e1 + centre[1] * e2
        return w_inv, c
    raise SystemExit(f"unknown method {method!r}")


def main():
    method, inp, meta_path, out = sys.argv[1:5]
    cols = _read(inp)
    with open(meta_path) as fh:
        meta = json.load(fh)
    try:
        w_inv, c = fit(method, cols, meta)
    except Exception as err:  # report the peer's own failure through the protocol
        result = {"status": "refused", "reason": f"{method} failed: {type(err).__name__}: {err}"}
    else:
        result = {"status": "ok", "soft_iron_inv": np.asarray(w_inv, float).tolist(),
                  "hard_iron_uT": np.asarray(c, float).ravel().tolist()}
    with open(out, "w") as fh:
        json.dump(result, fh)


if __name__ == "__main__":
    main()

"""Nonlinear calibration constrained by the Earth-field model's strength and inclination.

Let ``m_i = S (b_i - c)`` be the corrected field in the sensor frame and ``ĝ_i`` the
unit gravity direction (down) in the same frame. The Earth field makes the angle
``90° - I`` with the downward vertical (inclination ``I`` positive below the horizon),
i.e. ``m·ĝ = B sin I`` (and ``90° + I`` with the accelerometer's specific force, which
points up). The fit solves, by ``scipy.optimize.least_squares``,

    min Σ (|m_i| - B)² + Σ (m_i·ĝ_i - B sin I)²      (second term only with gravity)

Two forms, chosen from the spread of the readings (see ``EllipsoidCalibrator``):

* ``"3d"`` (readings cover many orientations): ``c`` (3) and a symmetric ``S`` (6),
  started from the 3D ellipsoid fit.
* ``"planar"`` (a ground vehicle that yaws; needs gravity): in a level frame
  ``L`` (z up, from the mean gravity) the readings are ``x = W_L b_L + c_L`` with
  ``b_L = (B_h u(ψ), B_v)``, ``B_h = B cos I``, ``B_v = -B sin I``. Yaw-only data
  sample ``b_L`` on a horizontal circle, so what is **observable** is the image of
  that circle: the first two columns of ``W_L`` (their top 2x2 block symmetric, the
  rotation about the vertical being a heading offset no magnetometer-only fit
  sees) and the combination ``d = W_L[:, 2]·B_v + c_L``. The response to the
  vertical field ``W_L[:, 2]`` and the vertical hard iron are **not** separately
  observable. We set ``W_L[:, 2] = (0, 0, 1)`` and ``c_L = d - (0, 0, B_v)``; the
  correction is then exact for level driving, and road tilt shows the error of
  that assumption. Residuals are ``|m_h| - B_h`` and ``m_v - B_v``: 5 + 3 parameters.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
from scipy.optimize import least_squares

from vehiclemag.errors import InputError

from ._conic import sqrtm_spd
from .base import Calibrator, CalibratorTags
from .data import CalibrationData
from .diagnostics import DEFAULT_RULES, AcceptanceRules, diagnose_3d, matrix_condition, plane_axes_from_spread
from .ellipse2d import fit_ellipse_2d
from .ellipsoid3d import fit_ellipsoid_3d, principal_spreads
from .result import CalibrationResult

FORMS = ("auto", "3d", "planar")


def _sym(p):
    return np.array([[p[0], p[3], p[4]], [p[3], p[1], p[5]], [p[4], p[5], p[2]]])


def level_basis(gravity_dir_sensor) -> np.ndarray:
    """Rows ``Q`` (3, 3) of a level frame in sensor coordinates: z up = -mean gravity,
    x the sensor axis most nearly horizontal, projected; ``x_L = Q x_sensor``."""
    g = np.asarray(gravity_dir_sensor, float).mean(axis=0)
    up = -g / np.linalg.norm(g)
    k = int(np.argmin(np.abs(up)))
    e1 = np.eye(3)[k] - up[k] * up
    e1 /= np.linalg.norm(e1)
    return np.stack([e1, np.cross(up, e1), up])


def level_components(v_T, gravity_dir, q) -> np.ndarray:
    """Components (N, 2) of sensor-frame vectors (N, 3) on the per-sample level axes:
    ``e1`` = ``q[0]`` (the level basis, :func:`level_basis`) projected ⊥ each sample's
    vertical (−gravity), and ``e2 = up × e1`` — the tilt compensation of every heading."""
    v = np.asarray(v_T, float)
    up = -np.asarray(gravity_dir, float)
    up = up / np.linalg.norm(up, axis=1, keepdims=True)
    e1 = q[0] - (up @ q[0])[:, None] * up
    e1 /= np.linalg.norm(e1, axis=1, keepdims=True)
    e2 = np.cross(up, e1)
    return np.column_stack([np.einsum("ij,ij->i", v, e1), np.einsum("ij,ij->i", v, e2)])


def fit_magnitude_3d(b_T, b_total_T, *, gravity_dir=None, inclination_rad=None, init=None):
    """3D form on readings (N, 3) [T]. Returns (S (3,3), c (3,), least_squares result)."""
    b = np.asarray(b_T, float) / b_total_T  # work in units of the model field
    use_dip = gravity_dir is not None and inclination_rad is not None
    g = np.asarray(gravity_dir, float) if use_dip else None
    sin_i = np.sin(inclination_rad) if use_dip else 0.0
    if init is None:
        f = fit_ellipsoid_3d(b_T, model="sym")
        if f is None:
            s0, c0 = np.eye(3), b.mean(axis=0)
        else:
            s0, c0 = sqrtm_spd(f.m_per_T2) * b_total_T, f.centre_T / b_total_T
    else:
        s0, c0 = init[0], np.asarray(init[1]) / b_total_T
    p0 = np.concatenate([c0, np.diag(s0), [s0[0, 1], s0[0, 2], s0[1, 2]]])
    basis = [_sym(np.eye(6)[k]) for k in range(6)]

    def fun(p):
        d = b - p[:3]
        m = d @ _sym(p[3:]).T
        r = [np.linalg.norm(m, axis=1) - 1.0]
        if use_dip:
            r.append(np.einsum("ij,ij->i", m, g) - sin_i)
        return np.concatenate(r)

    def jac(p):
        s = _sym(p[3:])
        d = b - p[:3]
        m = d @ s.T
        nm = m / np.linalg.norm(m, axis=1, keepdims=True)
        rows = [np.hstack([-nm @ s] + [np.einsum("ij,ij->i", nm, d @ e.T)[:, None] for e in basis])]
        if use_dip:
            rows.append(np.hstack([-g @ s] + [np.einsum("ij,ij->i", g, d @ e.T)[:, None] for e in basis]))
        return np.vstack(rows)

    sol = least_squares(fun, p0, jac=jac, method="lm")
    return _sym(sol.x[3:]), sol.x[:3] * b_total_T, sol


def fit_magnitude_planar(b_T, b_total_T, inclination_rad, gravity_dir):
    """Planar form (module docstring). Returns (S (3,3), c (3,), result, free radius)."""
    q = level_basis(gravity_dir)
    x = np.asarray(b_T, float) @ q.T / b_total_T
    bh, bv = np.cos(inclination_rad), -np.sin(inclination_rad)
    e = fit_ellipse_2d(x[:, :2], method="ml")
    if e is None:
        return None
    a0 = e.a_T / bh
    p0 = np.array([a0[0, 0], a0[0, 1], a0[1, 1], 0.0, 0.0, e.centre_T[0], e.centre_T[1], x[:, 2].mean()])

    def unpack(p):
        w = np.array([[p[0], p[1], 0.0], [p[1], p[2], 0.0], [p[3], p[4], 1.0]])
        c = p[5:8] - np.array([0.0, 0.0, bv])
        return w, c

    def fun(p):
        w, c = unpack(p)
        m = (x - c) @ np.linalg.inv(w).T
        return np.concatenate([np.hypot(m[:, 0], m[:, 1]) - bh, m[:, 2] - bv])

    sol = least_squares(fun, p0, method="lm", x_scale="jac")
    w, c = unpack(sol.x)
    s_sensor = q.T @ np.linalg.inv(w) @ q
    return s_sensor, q.T @ c * b_total_T, sol, e.radius_T * b_total_T, q


class MagnitudeCalibrator(Calibrator):
    """Field-strength (and inclination) constrained nonlinear calibration.

    Parameters
    ----------
    form : "auto" (planar when the readings are nearly planar), "3d" or "planar"
    use_inclination : use the dip constraint when gravity is known (3d form)
    min_spread_ratio : planarity threshold of the "auto" choice
    rules : AcceptanceRules
    """

    name = "magnitude"

    def tags(self) -> CalibratorTags:
        return CalibratorTags(geometry=self.form if self.form in ("planar", "3d") else "auto",
                              needs_earth_model=True)

    def __init__(self, *, form: str = "auto", use_inclination: bool = True,
                 min_spread_ratio: float = 0.2, rules: AcceptanceRules = DEFAULT_RULES):
        self.form = form
        self.use_inclination = use_inclination
        self.min_spread_ratio = min_spread_ratio
        self.rules = rules

    def _fit(self, data: CalibrationData) -> CalibrationResult:
        if self.form not in FORMS:
            raise InputError(f"MagnitudeCalibrator.form: {self.form!r} not in {FORMS}")
        form = self.form
        #: the form fitted ("planar" or "3d"; None when refused before choosing)
        self.form_ = None
        if data.b_earth_total_T is None:
            return CalibrationResult.refused(f"magnitude-{form}", "needs the Earth-field model "
                                             "total intensity (b_earth_total_T)")
        sp = principal_spreads(data.b_T)
        if form == "auto":
            form = "planar" if sp[2] < self.min_spread_ratio * sp[0] else "3d"
        name = f"magnitude-{form}"
        self.form_ = form
        # a planar fit is compared on the two sensor axes of the plane of rotation
        axes = plane_axes_from_spread(data.b_T) if form == "planar" else None
        g = data.gravity_dir_sensor()
        params = {"form": form, "principal_spreads_T": sp}
        if form == "planar":
            if g is None or data.inclination_rad is None:
                return CalibrationResult.refused(
                    name, "planar (yaw-only) data: the vertical is unobservable without gravity "
                    "direction and inclination", params=params, plane_axes=axes)
            out = fit_magnitude_planar(data.b_T, data.b_earth_total_T, data.inclination_rad, g)
            if out is None:
                return CalibrationResult.refused(name, "the horizontal readings define no ellipse",
                                                 params=params, plane_axes=axes)
            s, c, sol, free_radius, q = out
            model_r = data.b_horizontal_model_T
            corrected_l = (data.b_T - c) @ s.T @ q.T
            params["unobservable"] = ("response to the vertical field (third column of W in the "
                                      "level frame) and the vertical hard iron separately")
            params["level_basis"] = q
            diag = diagnose_3d(corrected_l, radius_T=data.b_earth_total_T, model_radius_T=model_r,
                               condition_number=np.nan, soft_iron_inv=s, up_sensor=[0, 0, 1.0])
            res = np.hypot(corrected_l[:, 0], corrected_l[:, 1]) - model_r
            rms = float(np.sqrt(np.mean(res**2)))
        else:
            use_dip = self.use_inclination and g is not None and data.inclination_rad is not None
            s, c, sol = fit_magnitude_3d(data.b_T, data.b_earth_total_T,
                                         gravity_dir=g if use_dip else None,
                                         inclination_rad=data.inclination_rad if use_dip else None)
            f = fit_ellipsoid_3d(data.b_T, model="sym")
            free_radius = f.radius_T if f is not None else np.nan
            model_r = data.b_earth_total_T
            corrected = (data.b_T - c) @ s.T
            params["used_inclination"] = use_dip
            diag = diagnose_3d(corrected, radius_T=model_r, model_radius_T=model_r,
                               condition_number=np.nan,
                               soft_iron_inv=s, up_sensor=None if g is None else -g.mean(axis=0))
            rms = float(np.sqrt(np.mean(sol.fun[: data.n] ** 2))) * model_r
        try:
            jcond = float(np.linalg.cond(sol.jac))
        except np.linalg.LinAlgError:
            jcond = float("inf")
        # radius check on the unconstrained fit that started the solver
        diag = replace(diag, residual_rms_T=rms, field_radius_T=float(free_radius),
                       condition_number=jcond, soft_iron_condition=matrix_condition(s))
        params.update({"nfev": sol.nfev, "solver_status": sol.status})
        status, why = self.rules.judge(diag)
        if not sol.success and status != "refused":
            status, why = "refused", f"least_squares did not converge: {sol.message}"
        if status == "refused":
            return CalibrationResult.refused(name, why, diagnostics=diag, params=params, plane_axes=axes)
        return CalibrationResult(name, status, why, s, c, params, diag, plane_axes=axes)

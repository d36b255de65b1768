"""Gyroscope-aided planar calibration: the gyroscope links the headings of the samples.

A magnetometer-only ellipse fit must find the field's azimuth of every sample together
with the calibration (the angles are nuisance parameters); a ground vehicle's gyroscope
measures how the heading *changes* between samples. Integrating its rate about the
vertical gives every sample's heading up to one constant (and a slow drift from the
residual bias), so the readings become a linear regression (Kok & Schön 2016 use the
gyroscope the same way, with a full 3D orientation, in a maximum-likelihood calibration;
a car mostly yaws, so the planar version is what the data can support):

    p_i = A · (cos φ_i, sin φ_i) + c,      φ_i = (1 + k) θ_i + β (t_i − t_0),

with ``p_i`` the readings' components on the per-sample level axes (``Q``, rows e1, e2,
up, the level basis of the mean gravity, :func:`.magnitude.level_basis`, with e1 projected
⊥ each sample's vertical, as the headings are computed later), ``θ_i = −∫ ω_up dt`` the gyro-integrated heading change,
``β`` the rate bias and ``k`` the scale error of the gyroscope about the vertical (three
calibration loops are 1,080° of heading: a 1 % scale error would be 11°; grids in β on
growing windows, each followed by Nelder–Mead on both, see :func:`_search_angles`; for
given (k, β) the rest is ordinary least squares), ``A``
2×2 general (soft iron in the plane, the field strength and the unknown heading offset)
and ``c`` the hard iron in the plane. The result maps readings to vectors whose azimuth
in ``Q`` is ``φ`` up to a constant: with the left polar factors ``A = P U``,
``S = Qᵀ diag(B_h P⁻¹, 1) Q`` (the rotation ``U`` is left out so that the later per-sample
tilt compensation works in the frame of the fit),
the vertical hard iron completed from the model (the mean vertical field is
``−B sin I``). A GNSS course fixes the offset (:class:`.aligned.GnssAlignedCalibrator`
with ``shape="gyro"``); without it the heading offset is unknown, as for any planar fit
that cannot see the rotation part of the soft iron.

What it adds over the ellipse: the angles are measured, not fitted, so an arc of
headings determines the calibration (the fit needs ``min_span_rad`` of gyro-integrated
heading, default 120°, where the ellipse fits need 70 % heading coverage), and the
regression is linear. What limits it: a bias drift faster than ``β`` models, and the
tilt errors that the per-sample level projection carries.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
from scipy.linalg import polar
from scipy.optimize import minimize

from .base import Calibrator, CalibratorTags
from .data import CalibrationData
from .diagnostics import DEFAULT_RULES, AcceptanceRules, heading_coverage, plane_axes_from_spread
from .magnitude import level_basis, level_components
from .result import CalibrationResult, Diagnostics


def relative_heading(t_s, gyro_radps, gravity_dir) -> np.ndarray:
    """Gyro-integrated heading change (N,) [rad] from the first sample: ``−∫ ω_up dt``
    (trapezoidal), ``ω_up = −ω · ĝ`` with ``ĝ`` the per-sample gravity (down)."""
    w_up = -np.einsum("ij,ij->i", np.asarray(gyro_radps, float), np.asarray(gravity_dir, float))
    t = np.asarray(t_s, float)
    return -np.concatenate([[0.0], np.cumsum(0.5 * (w_up[1:] + w_up[:-1]) * np.diff(t))])


def _residual_ss(p_T, phi_rad) -> float:
    """Residual sum of squares of :func:`fit_planar_known_angles` by the normal equations
    (the regressors cos, sin, 1 are well conditioned), for the parameter search."""
    c, s = np.cos(phi_rad), np.sin(phi_rad)
    n = len(phi_rad)
    XtX = np.array([[c @ c, c @ s, c.sum()], [c @ s, s @ s, s.sum()], [c.sum(), s.sum(), n]])
    Xtp = np.stack([c @ p_T, s @ p_T, p_T.sum(axis=0)])
    coef = np.linalg.solve(XtX, Xtp)
    return float(np.sum(p_T * p_T) - np.sum(coef * Xtp))


def _search_angles(cost, t_rel, max_drift_radps, *, first_window_s=300.0, grid_max=4000):
    """Gyro scale error and rate bias (k, β) minimizing ``cost``. The cost has local minima
    ~2π/T apart in β (T the time span) and a scale error stretches the angles by k times the
    heading turned, so both are found on growing windows: the first ``first_window_s`` with a
    grid in β over the whole range (k = 0), each next window 4x longer with a grid within ±2
    minima spacings of the last β; after each grid Nelder–Mead on (k, β) in that window.
    Grids are 1/10 of a spacing; windows use at most ``grid_max`` evenly spaced samples."""
    T = float(t_rel[-1]) if len(t_rel) else 0.0
    lo, hi = -max_drift_radps, max_drift_radps
    window = min(first_window_s, T)
    k = 0.0
    while True:
        rows = np.flatnonzero(t_rel <= window + 1e-9)
        rows = rows[:: max(1, len(rows) // grid_max)]
        spacing = 2 * np.pi / max(window, 1e-9)
        step = min(max_drift_radps / 20, spacing / 10)
        grid = np.arange(lo, hi + step / 2, step)
        beta = float(grid[int(np.argmin([cost((k, x), rows) for x in grid]))])
        last = window >= T  # intermediate windows only need the basin: a looser polish
        opt = minimize(lambda x: cost(x, rows), x0=[k, beta], method="Nelder-Mead",
                       options={"xatol": 1e-6 if last else 1e-4, "fatol": 0.0, "maxfev": 400 if last else 120,
                                "initial_simplex": [[k, beta], [k + 0.01, beta], [k, beta + step]]})
        k, beta = (float(v) for v in opt.x)
        if last:
            return k, beta, step
        window = min(4 * window, T)
        lo, hi = beta - 2 * spacing / 4, beta + 2 * spacing / 4


def fit_planar_known_angles(p_T, phi_rad):
    """Least squares of level-plane readings (N, 2) on ``(cos φ, sin φ, 1)``:
    (A (2, 2), c (2,), residuals (N, 2))."""
    X = np.column_stack([np.cos(phi_rad), np.sin(phi_rad), np.ones(len(phi_rad))])
    coef, *_ = np.linalg.lstsq(X, p_T, rcond=None)
    return coef[:2].T, coef[2], p_T - X @ coef


#: Fewer samples than this are refused (three regressors, two search parameters).
MIN_SAMPLES = 10


class GyroAidedCalibrator(Calibrator):
    """Planar calibration with the gyro-integrated heading as the sample angles.

    Parameters
    ----------
    max_drift_radps : search range of the rate bias β [rad/s] (±; phone gyroscopes: ±5°/s).
        The bias and scale are constant over the fit: a long log whose bias wanders
        (bias instability) leaves a growing residual, calibrate it in windows.
    max_scale_error : refuse a fitted gyro scale error ``k`` beyond this [-].
    min_span_rad : refuse below this range of gyro-integrated heading [rad].
    rules : AcceptanceRules (residual, radius against the model, conditioning).
    """

    name = "gyro-aided"
    _tags = CalibratorTags(geometry="planar", crlb_param_set="affine", heading_reference="gyro", needs_gyro=True,
                           needs_earth_model=True)

    def __init__(self, *, max_drift_radps: float = np.radians(6.0), max_scale_error: float = 0.05,
                 min_span_rad: float = np.radians(120.0), rules: AcceptanceRules = DEFAULT_RULES):
        self.max_drift_radps = max_drift_radps
        self.max_scale_error = max_scale_error
        self.min_span_rad = min_span_rad
        self.rules = rules

    def _fit(self, data: CalibrationData) -> CalibrationResult:
        name = self.name
        if data.gyro_radps is None:
            return CalibrationResult.refused(name, "needs the gyroscope")
        g = data.gravity_dir_sensor()
        if g is None:
            return CalibrationResult.refused(name, "needs the gravity direction (accelerometer)")
        if None in (data.b_earth_total_T, data.inclination_rad):
            return CalibrationResult.refused(name, "needs the Earth-field model (total intensity, inclination)")
        if data.n < MIN_SAMPLES:  # the search's normal equations are singular on a handful of samples
            return CalibrationResult.refused(name, f"only {data.n} samples, need {MIN_SAMPLES}")
        theta = relative_heading(data.t_s, data.gyro_radps, g)
        q = level_basis(g)
        b = np.asarray(data.b_T, float)
        bh = float(data.b_earth_total_T * np.cos(data.inclination_rad))
        b_up = -float(data.b_earth_total_T * np.sin(data.inclination_rad))  # the field points down
        c_up = float((b @ q[2]).mean() - b_up)
        # tilt-compensated, per sample (as the headings are computed later, see
        # aligned.level_azimuth), around the vertical hard iron completed from the model
        p = level_components(b - c_up * q[2], g, q)
        t_rel = data.t_s - data.t_s[0]

        def cost(x, rows=slice(None)):
            k, beta = x
            return _residual_ss(p[rows], (1.0 + k) * theta[rows] + beta * t_rel[rows])

        k, beta, step = _search_angles(cost, t_rel, self.max_drift_radps)
        if data.n > 4000:  # the search used a subsample: polish on up to 50,000 evenly spaced samples
            polish = slice(None, None, max(1, data.n // 50_000))
            opt = minimize(lambda x: cost(x, polish), x0=[k, beta], method="Nelder-Mead",
                           options={"xatol": 1e-7, "fatol": 0.0, "maxfev": 200,
                                    "initial_simplex": [[k, beta], [k + 1e-3, beta], [k, beta + step / 10]]})
            k, beta = (float(v) for v in opt.x)
        if abs(k) > self.max_scale_error:
            return CalibrationResult.refused(
                name, f"fitted gyro scale error {k:+.1%} beyond ±{self.max_scale_error:.0%}",
                params={"gyro_scale_error": k, "drift_radps": beta})
        phi = (1.0 + k) * theta + beta * t_rel
        A, c2, res = fit_planar_known_angles(p, phi)
        span = float(phi.max() - phi.min())  # with the fitted bias and scale taken out
        if span < self.min_span_rad:
            return CalibrationResult.refused(
                name, f"the gyro-integrated heading spans {np.degrees(span):.0f}°, need "
                f"{np.degrees(self.min_span_rad):.0f}°", params={"heading_span_rad": span})
        sv = np.linalg.svd(A, compute_uv=False)
        X = np.column_stack([np.cos(phi), np.sin(phi), np.ones(data.n)])
        fitted_r = float(np.sqrt(abs(np.linalg.det(A))))
        # the in-plane residual of the regression (the readings' own noise when the model holds)
        diag = Diagnostics(heading_coverage=heading_coverage(phi), residual_rms_T=float(np.sqrt(np.mean(
            np.sum(res**2, axis=1)) / 2)), field_radius_T=fitted_r, model_radius_T=bh,
            condition_number=float(np.linalg.cond(X)), soft_iron_condition=float(sv[0] / sv[1]) if sv[1] > 0
            else np.inf, n_samples=data.n)
        params = {"drift_radps": beta, "gyro_scale_error": k, "heading_span_rad": span, "level_basis": q, "A_T": A}
        # the heading-span gate replaces the coverage rules (an arc is enough when angles are known)
        rules = replace(self.rules, min_heading_coverage_refuse=0.0, min_heading_coverage_flag=0.0)
        status, why = rules.judge(diag)
        if status == "refused":
            return CalibrationResult.refused(name, why or "singular fit", diagnostics=diag, params=params)
        # A = P U (left polar): keep the symmetric P (the soft iron in the plane); the rotation
        # U (the gyro's arbitrary heading zero plus the soft iron's rotation) stays out of the
        # map, so the per-sample tilt compensation of the output, which adds the vertical field
        # times the tilt unrotated, sees the frame it was fitted in; stage 2 (the GNSS course)
        # or the user supplies the constant heading offset
        _, P_left = polar(A, side="left")
        M = np.eye(3)
        M[:2, :2] = bh * np.linalg.inv(P_left)
        S = q.T @ M @ q
        c = q.T @ np.array([c2[0], c2[1], c_up])
        # compared on the two sensor axes of the plane of rotation
        return CalibrationResult(name, status, why, S, c, params, diag, plane_axes=plane_axes_from_spread(b))


__all__ = ["GyroAidedCalibrator", "fit_planar_known_angles", "relative_heading"]

"""The Cramér-Rao bound on each method's heading RMSE at the scored test samples.

:func:`vehiclemag.estimation.crlb.crlb_heading` for the training geometry and the test
headings, with the noise of the :class:`.protocol.Setting` and the parameter set the
calibrator declares (its tags): ``"ellipse"`` for a magnetometer-only shape (the headings
are nuisance parameters), ``"affine"`` when the fit knows the headings (GNSS-aided: at
the gated GNSS fixes; gyroscope-aided: at every training sample). A constant rotation
fitted to the GNSS course (``rotation_from_gnss``) adds its own bound,
:func:`rotation_crlb_var` (independent information: the variances add).

On a simulated log the geometry is the true field of the training samples; on a real log
the method's own corrected training field (GNSS-aided: the model field at the gated
courses). A 3D fit is only accepted on data that are not planar; it is bounded with the
planar (ellipse) geometry of the phone's plane of largest spread. The bound covers noise
and parameter estimation only: currents, traffic, bias drift and tilt errors push a
method's ratio RMSE / bound above 1.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from vehiclemag.estimation.calibration import CalibrationData, CalibrationResult
from vehiclemag.estimation.calibration.diagnostics import plane_axes_from_spread
from vehiclemag.estimation.calibration.gnss_aided import earth_field_level_T, gate_course
from vehiclemag.estimation.crlb import crlb_heading

from .truth import TruthParameters

#: Gates of the GNSS course where the affine bound takes the headings as known.
COURSE_GATES = {"min_speed_mps": 5.0, "max_course_sigma_rad": np.radians(3.0)}


@dataclass(frozen=True, eq=False)
class BoundInputs:
    """What the bound of one method needs.

    kind : "planar", "3d" or "body_level" (:mod:`.truth`).
    param_set : "ellipse" or "affine"; heading_reference : "gnss_course" or "gyro"
        (where an affine fit knows the headings); rotation : a GNSS rotation on top.
    result : the method's result (the geometry on a real log); axes : its sensor plane.
    truth : the simulated log's truth, or None.
    train, test : the parts; score_rows : the scored test samples; reference_rad : their
        reference headings; sigma_T : the magnetometer noise per axis.
    """

    kind: str
    param_set: str
    heading_reference: str | None
    rotation: bool
    result: CalibrationResult | None
    axes: tuple[int, int] | None
    truth: TruthParameters | None
    train: CalibrationData
    test: CalibrationData
    score_rows: np.ndarray
    reference_rad: np.ndarray
    sigma_T: float


def rotation_crlb_var(train: CalibrationData, *, min_speed_mps=5.0, max_course_sigma_rad=np.radians(3.0),
                      course_correlation_s=1.0) -> float | None:
    """CRLB variance [rad²] of a constant heading rotation estimated from the GNSS course of the
    training part: each independent course value (one per ``course_correlation_s``) is a
    Gaussian measurement of the heading with its reported sigma, so ``1 / Σ 1/σ_k²``."""
    if train.course_rad is None:
        return None
    use = gate_course(train.course_rad, train.course_sigma_rad, train.speed_mps,
                      min_speed_mps=min_speed_mps, max_course_sigma_rad=max_course_sigma_rad)
    if use.sum() < 2:
        return None
    dt = float(np.median(np.diff(train.t_s)))
    s = np.maximum(np.asarray(train.course_sigma_rad, float)[use], 1e-6)
    info = float(np.sum(dt / course_correlation_s / s**2))
    return 1.0 / info if info > 0 else None


def heading_bound(b: BoundInputs) -> float | None:
    """CRLB on the heading RMSE at the scored test samples [rad], or None (module docstring)."""
    base = _shape_bound(b)
    if not b.rotation:
        return base
    var_rot = rotation_crlb_var(b.train)
    if base is None or var_rot is None:
        return None
    return float(np.sqrt(base**2 + var_rot))


def _shape_bound(b: BoundInputs) -> float | None:
    if not np.isfinite(b.sigma_T) or b.sigma_T <= 0:
        return None
    train, test, truth, rows = b.train, b.test, b.truth, b.score_rows
    axes = plane_axes_from_spread(train.b_T) if b.kind == "3d" else b.axes
    p = list(axes)
    known_everywhere = b.heading_reference == "gyro"
    if truth is not None:
        if b.param_set == "affine":
            use = gate_course(train.course_rad, train.course_sigma_rad, train.speed_mps, **COURSE_GATES) \
                if train.course_rad is not None and not known_everywhere else np.ones(train.n, bool)
            if use.sum() < 10:
                return None
            A = truth.W_eff @ truth.R_bp.T
            w2 = A[np.ix_(p, [0, 1])]
            bf = truth.b_body_train[use][:, :2]
            bt = truth.b_body_test[rows][:, :2]
        else:
            w2 = truth.W_eff[np.ix_(p, p)]
            bf = truth.b_phone_train[:, p]
            bt = truth.b_phone_test[rows][:, p]
        return crlb_heading(bf, w2, b.sigma_T, bt, param_set=b.param_set).heading_rmse_rad
    # a real log: the geometry from the method's own estimate
    res = b.result
    if res is None or not res.usable:
        return None
    S = np.asarray(res.soft_iron_inv, float)
    if b.param_set == "affine":
        use = gate_course(train.course_rad, train.course_sigma_rad, train.speed_mps, **COURSE_GATES)
        if use.sum() < 10:
            return None
        bf = earth_field_level_T(train.course_rad[use], train.b_earth_total_T, train.inclination_rad,
                                 train.declination_rad)[:, :2]
        bt = earth_field_level_T(b.reference_rad, train.b_earth_total_T, train.inclination_rad,
                                 train.declination_rad)[:, :2]
        w2 = np.linalg.inv(S)[np.ix_(p, [0, 1])]
        return crlb_heading(bf, w2, b.sigma_T, bt, param_set=b.param_set).heading_rmse_rad
    if res.output_frame == "body_level":  # corrected field in the level vehicle frame
        bf = res.apply(train.b_T)[:, :2]
        bt = res.apply(test.b_T[rows])[:, :2]
        w2 = np.linalg.inv(S)[np.ix_(p, [0, 1])]
        return crlb_heading(bf, w2, b.sigma_T, bt, param_set=b.param_set).heading_rmse_rad
    bf = res.apply(train.b_T)[:, p]
    bt = res.apply(test.b_T[rows])[:, p]
    w2 = np.linalg.inv(S[np.ix_(p, p)])  # x_p = c_p + w2 · (corrected in-plane field)
    return crlb_heading(bf, w2, b.sigma_T, bt, param_set=b.param_set).heading_rmse_rad

"""Least-squares ellipse fits in a sensor plane (2D hard + symmetric soft iron).

* ``"algebraic"``: the direct ellipse-specific conic fit of Fitzgibbon, Pilu &
  Fisher (1999) in Halir & Flusser's (1998) numerically stable form, on data
  normalised to zero mean and unit RMS radius. Closed form, but biased as the
  noise grows (DESIGN.md §4).
* ``"ml"`` (default): maximum-likelihood refinement for i.i.d. Gaussian noise,
  i.e. the orthogonal-distance fit ``min Σ|x_i - c - A u(φ_i)|²`` over the centre
  ``c``, the symmetric map ``A`` and one angle per sample, by Gauss-Newton with
  the angles eliminated (Schur complement), started from the algebraic fit.

Soft iron is modelled as a symmetric matrix: a rotation part of the true
distortion is not observable from the shape of the ellipse (it is a heading
offset; see the GNSS-aided method). The inverse soft iron is
``r · A⁻¹`` (``r · sqrtm(M)`` for the algebraic fit), with ``r`` the model's
horizontal intensity ``B cos I`` when given and ``scale_to_model`` is set, else the
fitted radius ``sqrt(det A)``: the corrected readings lie on a circle of radius ``r``.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from vehiclemag.errors import InputError

from ._conic import geometric_fit, halir_flusser, sqrtm_spd
from .base import Calibrator, CalibratorTags
from .data import CalibrationData
from .diagnostics import DEFAULT_RULES, AcceptanceRules, diagnose_plane, embed_plane, plane_axes_from_spread
from .result import CalibrationResult

METHODS = ("ml", "algebraic")


@dataclass(frozen=True)
class EllipseFit:
    """Array-level 2D ellipse fit: ``x = centre + A u(φ)``."""

    centre_T: np.ndarray  # (2,) [T]
    a_T: np.ndarray  # (2, 2) symmetric forward map [T]
    radius_T: float  # sqrt(det A) [T]
    condition: float
    iterations: int
    converged: bool
    cost_T2: float  # sum of squared orthogonal residuals [T²] (ml) or NaN

    def soft_iron_inv(self, radius_T: float | None = None) -> np.ndarray:
        """(2, 2) inverse soft iron mapping the ellipse to a circle of ``radius_T``
        (default: the fitted radius)."""
        r = self.radius_T if radius_T is None else radius_T
        return r * np.linalg.inv(self.a_T)


def fit_ellipse_2d(b_plane_T, *, method: str = "ml", max_iter: int = 50) -> EllipseFit | None:
    """Fit an ellipse to readings ``b_plane_T`` (N, 2) [T]; None if they define none."""
    v = np.asarray(b_plane_T, float)
    if v.ndim != 2 or v.shape[1] != 2 or v.shape[0] < 5:
        raise InputError(f"fit_ellipse_2d: expected (N >= 5, 2) readings, got {v.shape}")
    if method not in METHODS:
        raise InputError(f"fit_ellipse_2d: method {method!r} not in {METHODS}")
    scale = float(np.sqrt(np.mean(np.sum((v - v.mean(0)) ** 2, axis=1))))
    if not scale > 0:
        return None
    alg = halir_flusser(v[:, 0], v[:, 1])
    if alg is None:
        return None
    centre, m, cond = alg
    a0 = np.linalg.inv(sqrtm_spd(m))
    if method == "algebraic":
        return EllipseFit(centre, a0, float(np.sqrt(np.linalg.det(a0))), cond, 0, True, float("nan"))
    # work in units of the data scale so that tolerances are relative
    xs = v / scale
    c, a, _, cost, _, it, conv = geometric_fit(xs, centre / scale, a0 / scale, max_iter=max_iter)
    det = np.linalg.det(a)
    if not np.all(np.isfinite(a)) or det <= 0 or np.any(np.linalg.eigvalsh(a) <= 0):
        return None
    return EllipseFit(c * scale, a * scale, float(np.sqrt(det)) * scale, cond, it, conv, cost * scale**2)


class EllipseCalibrator(Calibrator):
    """2D least-squares ellipse calibration (hard iron 2 + symmetric soft iron 3).

    Parameters
    ----------
    method : "ml" (default) or "algebraic"
    plane_axes : (int, int) or None
        Sensor axes of the plane; None picks the two with the largest spread.
    scale_to_model : bool
        Scale the corrected radius to the model's horizontal intensity when known.
    max_iter : int
        Gauss-Newton iterations of the ML refinement.
    rules : AcceptanceRules
    """

    name = "ellipse2d"
    _tags = CalibratorTags(geometry="planar")

    def __init__(self, *, method: str = "ml", plane_axes: tuple[int, int] | None = None,
                 scale_to_model: bool = True, max_iter: int = 50,
                 rules: AcceptanceRules = DEFAULT_RULES):
        self.method = method
        self.plane_axes = plane_axes
        self.scale_to_model = scale_to_model
        self.max_iter = max_iter
        self.rules = rules

    def _fit(self, data: CalibrationData) -> CalibrationResult:
        name = f"ellipse2d-{self.method}"
        axes = tuple(self.plane_axes) if self.plane_axes is not None else plane_axes_from_spread(data.b_T)
        params = {"plane_axes": axes}
        v = data.b_T[:, list(axes)]
        fit = fit_ellipse_2d(v, method=self.method, max_iter=self.max_iter)
        if fit is None:
            return CalibrationResult.refused(name, "the readings do not define an ellipse "
                                             "(too few headings or degenerate data)", params=params,
                                             plane_axes=axes)
        model_r = data.b_horizontal_model_T
        radius = model_r if (self.scale_to_model and model_r is not None) else fit.radius_T
        m2 = fit.soft_iron_inv(radius)
        corrected = (v - fit.centre_T) @ m2.T
        diag = diagnose_plane(corrected, radius_T=radius, model_radius_T=model_r,
                              condition_number=fit.condition, soft_iron_inv_2x2=m2)
        # the radius check compares the *fitted* radius, not the one we scaled to
        diag = replace(diag, field_radius_T=fit.radius_T,
                       residual_rms_T=diag.residual_rms_T * fit.radius_T / radius)
        status, reason = self.rules.judge(diag)
        if self.method == "ml" and not fit.converged:
            status = "refused" if status == "refused" else "flagged"
            reason = "; ".join(filter(None, [reason, f"ML refinement not converged in {fit.iterations} iterations"]))
        params.update({"fitted_radius_T": fit.radius_T, "iterations": fit.iterations,
                       "forward_map_T": fit.a_T})
        if status == "refused":
            return CalibrationResult.refused(name, reason, diagnostics=diag, params=params, plane_axes=axes)
        m, c = embed_plane(m2, fit.centre_T, axes)
        return CalibrationResult(name, status, reason, m, c, params, diag, plane_axes=axes)

"""The source paper's calibration, as written (Bakırcı 2020, Eqs. 1-6).

1. Hard iron (Eq. 1): offsets ``((max + min)/2)`` per sensor axis of the plane.
2. Soft iron angle (Eqs. 2-3): the farthest centred reading ``(x1, y1)`` from the
   centre gives the major semi-axis ``a = sqrt(x1² + y1²)`` and
   ``θ = arcsin(y1 / a)``.
3. Rotation (Eqs. 4-5): ``v1 = R v`` with ``R = [[cos θ, sin θ], [-sin θ, cos θ]]``
   aligns the major axis with the first axis.
4. Scale (Eq. 6): ``σ = b / a`` applied to the major axis turns the ellipse into a
   circle of radius ``b`` (the minor semi-axis).

Ambiguities in the paper and how they are resolved here:

* Eq. 1 calls the offsets ``a`` and ``b``; Eqs. 2 and 6 reuse ``a`` and ``b`` for the
  semi-axes. Here the offsets are ``hard_iron`` and ``a``, ``b`` are semi-axes.
* ``arcsin(y1/a)`` lies in [-90°, 90°] and is the axis angle only when ``x1 >= 0``.
  The ellipse is symmetric about its centre, so the farthest point's mirror
  ``(-x1, -y1)`` is as far: we take whichever of the two has ``x >= 0``, which is
  ``θ = arcsin(y1/a)`` with the sign of ``y1`` flipped when ``x1 < 0`` (otherwise a
  farthest point at 150° would give θ = 30° instead of -30°).
* The paper does not say how ``b`` is measured. We use the min/max rule of Eq. 1
  on the rotated minor axis: ``b = (max y1' - min y1')/2``, keeping ``a`` from Eq. 2.
* The paper stops in the rotated frame. Staying there would turn every heading by
  θ, so we rotate back: ``soft_iron_inv = Rᵀ · diag(σ, 1) · R``, i.e.
  ``R(-θ) diag(σ, 1) R(θ)`` in the usual counter-clockwise notation.
* The paper works in "the horizontal plane" of the sensor ("tilt compensation must
  be applied if necessary"). Here the plane is two sensor axes (``plane_axes``),
  by default the two with the largest spread of the readings; the third axis
  passes through uncorrected.

The fit has no absolute scale: the corrected field radius is ``b``, not the
Earth-field model (headings do not depend on it).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from vehiclemag.errors import InputError

from .base import Calibrator, CalibratorTags
from .data import CalibrationData
from .diagnostics import DEFAULT_RULES, AcceptanceRules, diagnose_plane, embed_plane, plane_axes_from_spread
from .result import CalibrationResult


@dataclass(frozen=True)
class PaperFit:
    """Array-level result of :func:`paper_fit` (2D, in the plane's axes)."""

    hard_iron_T: np.ndarray  # (2,) [T], Eq. 1
    theta_rad: float  # Eq. 3
    major_T: float  # a, Eq. 2 [T]
    minor_T: float  # b [T]
    sigma: float  # Eq. 6
    soft_iron_inv: np.ndarray  # (2, 2) = Rᵀ diag(σ, 1) R

    def apply(self, b_plane_T) -> np.ndarray:
        return (np.asarray(b_plane_T, float) - self.hard_iron_T) @ self.soft_iron_inv.T


def paper_rotation(theta_rad: float) -> np.ndarray:
    """Eq. 4: ``[[cos θ, sin θ], [-sin θ, cos θ]]`` (rotates by -θ)."""
    c, s = np.cos(theta_rad), np.sin(theta_rad)
    return np.array([[c, s], [-s, c]])


def paper_fit(b_plane_T) -> PaperFit:
    """Eqs. 1-6 of the paper on 2D readings ``b_plane_T`` (N, 2) [T]."""
    v = np.asarray(b_plane_T, dtype=float)
    if v.ndim != 2 or v.shape[1] != 2 or v.shape[0] < 3:
        raise InputError(f"paper_fit: expected (N >= 3, 2) readings, got {v.shape}")
    offset = 0.5 * (v.max(axis=0) + v.min(axis=0))  # Eq. 1
    vc = v - offset
    r2 = np.einsum("ij,ij->i", vc, vc)
    x1, y1 = vc[int(np.argmax(r2))]
    a = float(np.hypot(x1, y1))  # Eq. 2
    if a == 0.0:
        raise InputError("paper_fit: all readings coincide")
    if x1 < 0:  # the mirror point (-x1, -y1) is the one arcsin describes
        y1 = -y1
    theta = float(np.arcsin(np.clip(y1 / a, -1.0, 1.0)))  # Eq. 3
    R = paper_rotation(theta)  # Eq. 4
    v1 = vc @ R.T  # Eq. 5, v1 = R v per sample
    b = 0.5 * float(v1[:, 1].max() - v1[:, 1].min())
    sigma = b / a  # Eq. 6
    m = R.T @ np.diag([sigma, 1.0]) @ R
    return PaperFit(offset, theta, a, b, sigma, m)


class PaperCalibrator(Calibrator):
    """The source paper's min/max + rotate + scale method (2D).

    Parameters
    ----------
    plane_axes : (int, int) or None
        Sensor axes of the plane of rotation; None picks the two axes with the
        largest spread of the readings.
    rules : AcceptanceRules
        Refusal/flag thresholds.
    """

    name = "paper"
    _tags = CalibratorTags(geometry="planar", absolute_scale=False)

    def __init__(self, *, plane_axes: tuple[int, int] | None = None,
                 rules: AcceptanceRules = DEFAULT_RULES):
        self.plane_axes = plane_axes
        self.rules = rules

    def _fit(self, data: CalibrationData) -> CalibrationResult:
        axes = tuple(self.plane_axes) if self.plane_axes is not None else plane_axes_from_spread(data.b_T)
        fit = paper_fit(data.b_T[:, list(axes)])
        corrected = fit.apply(data.b_T[:, list(axes)])
        diag = diagnose_plane(corrected, radius_T=fit.minor_T, model_radius_T=data.b_horizontal_model_T,
                              condition_number=np.nan, soft_iron_inv_2x2=fit.soft_iron_inv)
        status, reason = self.rules.judge(diag)
        m, c = embed_plane(fit.soft_iron_inv, fit.hard_iron_T, axes)
        params = {"plane_axes": axes, "theta_rad": fit.theta_rad, "sigma": fit.sigma,
                  "major_T": fit.major_T, "minor_T": fit.minor_T}
        if status == "refused":
            return CalibrationResult.refused(self.name, reason, diagnostics=diag, params=params, plane_axes=axes)
        return CalibrationResult(self.name, status, reason, m, c, params, diag, plane_axes=axes)

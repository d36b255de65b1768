"""3D ellipsoid fits (MATLAB ``magcal``-like soft-iron models) with a planarity check.

Models of the inverse soft iron ``S`` (the corrected field is ``S (b - c)``):

* ``"eye"``: ``S = s·I`` (hard iron only; a sphere), linear least squares on
  ``|x|² = 2 c·x + k``.
* ``"diag"``: ``S`` diagonal, quadric ``Σ q_k x_k² + n·x + d = 0``.
* ``"sym"``: ``S`` symmetric, the general quadric ``xᵀQx + n·x + d = 0``.

The quadrics are fitted by total least squares (the smallest right singular vector
of the design matrix) on data normalised to zero mean and unit RMS radius, then
``c = -Q⁻¹n/2``, ``M = Q / (cᵀQc - d)`` (positive definite for an ellipsoid),
``S = r · sqrtm(M)``. Scale convention: ``r`` is the fitted radius
``det(M)^(-1/6)`` (the geometric mean of the semi-axes, so ``det S = 1`` like
``magcal``'s expected field strength), or the model's total intensity when
``scale_to_model`` and the model are given.

``"auto"`` fits all three and takes the simplest whose residual RMS is within
``auto_tolerance`` (default 5 %) of the best valid one (``magcal`` takes the
smallest residual; the tolerance avoids fitting noise with extra parameters).

A ground vehicle mostly yaws, so its readings lie near a plane (a circle) and the
ellipsoid through them is not determined. The fit is refused when the smallest
principal spread of the readings is below ``min_spread_ratio`` of the largest (and,
given ``noise_sigma_T``, below ``min_spread_sigmas`` noise sigmas).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from vehiclemag.errors import InputError

from ._conic import sqrtm_spd
from .base import Calibrator, CalibratorTags
from .data import CalibrationData
from .diagnostics import DEFAULT_RULES, AcceptanceRules, diagnose_3d, residual_rms
from .result import CalibrationResult

MODELS = ("eye", "diag", "sym")


@dataclass(frozen=True)
class EllipsoidFit:
    """Array-level 3D fit: ``(x - centre)ᵀ M (x - centre) = 1``."""

    model: str
    centre_T: np.ndarray  # (3,)
    m_per_T2: np.ndarray  # (3, 3)
    radius_T: float  # det(M)^(-1/6)
    condition: float
    residual_rms_T: float  # of |S(x - c)| - r with r the fitted radius

    def soft_iron_inv(self, radius_T: float | None = None) -> np.ndarray:
        r = self.radius_T if radius_T is None else radius_T
        return r * sqrtm_spd(self.m_per_T2)


def principal_spreads(b_T) -> np.ndarray:
    """Standard deviations (3,) of the readings along their principal axes, descending [T]."""
    b = np.asarray(b_T, float)
    return np.linalg.svd(b - b.mean(axis=0), compute_uv=False) / np.sqrt(b.shape[0])


def fit_ellipsoid_3d(b_T, *, model: str = "sym") -> EllipsoidFit | None:
    """Fit an ellipsoid of the given model to readings (N, 3) [T]; None if none fits."""
    b = np.asarray(b_T, float)
    if b.ndim != 2 or b.shape[1] != 3 or b.shape[0] < 10:
        raise InputError(f"fit_ellipsoid_3d: expected (N >= 10, 3) readings, got {b.shape}")
    if model not in MODELS:
        raise InputError(f"fit_ellipsoid_3d: model {model!r} not in {MODELS}")
    mean = b.mean(axis=0)
    s = float(np.sqrt(np.mean(np.sum((b - mean) ** 2, axis=1))))
    if not s > 0:
        return None
    u = (b - mean) / s
    x, y, z = u.T
    one = np.ones_like(x)
    if model == "eye":
        d = np.stack([2 * x, 2 * y, 2 * z, one], axis=1)
        sol, *_ = np.linalg.lstsq(d, np.sum(u * u, axis=1), rcond=None)
        cu, k = sol[:3], sol[3]
        r2 = k + cu @ cu
        if not r2 > 0:
            return None
        m_u = np.eye(3) / r2
        cond = float(np.linalg.cond(d))
    else:
        if model == "diag":
            d = np.stack([x * x, y * y, z * z, x, y, z, one], axis=1)
        else:
            d = np.stack([x * x, y * y, z * z, 2 * x * y, 2 * x * z, 2 * y * z, x, y, z, one], axis=1)
        _, sv, vt = np.linalg.svd(d, full_matrices=False)
        beta = vt[-1]
        cond = float(sv[0] / sv[-2])  # the gap that pins the null vector
        if model == "diag":
            q = np.diag(beta[:3])
            n, dd = beta[3:6], beta[6]
        else:
            q = np.array([[beta[0], beta[3], beta[4]], [beta[3], beta[1], beta[5]],
                          [beta[4], beta[5], beta[2]]])
            n, dd = beta[6:9], beta[9]
        try:
            cu = -0.5 * np.linalg.solve(q, n)
        except np.linalg.LinAlgError:
            return None
        kk = cu @ q @ cu - dd
        if kk == 0:
            return None
        m_u = q / kk
    if np.any(np.linalg.eigvalsh(m_u) <= 0):
        return None
    centre = mean + s * cu
    m = m_u / s**2
    radius = float(np.linalg.det(m) ** (-1.0 / 6.0))
    sinv = radius * sqrtm_spd(m)
    res = residual_rms((b - centre) @ sinv.T, radius)
    return EllipsoidFit(model, centre, m, radius, cond, res)


class EllipsoidCalibrator(Calibrator):
    """3D hard + soft iron from readings that cover many orientations.

    Parameters
    ----------
    model : "eye", "diag", "sym" or "auto"
    scale_to_model : bool — corrected radius = model total intensity when known.
    min_spread_ratio : refuse when smallest/largest principal spread is below this.
    noise_sigma_T : optional noise level [T]; then also refuse when the smallest
        spread is below ``min_spread_sigmas`` times it.
    min_spread_sigmas : see ``noise_sigma_T``.
    auto_tolerance : relative residual tolerance of the "auto" choice.
    rules : AcceptanceRules
    """

    name = "ellipsoid3d"
    _tags = CalibratorTags(geometry="3d")

    def __init__(self, *, model: str = "auto", scale_to_model: bool = True,
                 min_spread_ratio: float = 0.2, noise_sigma_T: float | None = None,
                 min_spread_sigmas: float = 10.0, auto_tolerance: float = 0.05,
                 rules: AcceptanceRules = DEFAULT_RULES):
        self.model = model
        self.scale_to_model = scale_to_model
        self.min_spread_ratio = min_spread_ratio
        self.noise_sigma_T = noise_sigma_T
        self.min_spread_sigmas = min_spread_sigmas
        self.auto_tolerance = auto_tolerance
        self.rules = rules

    def _planarity_reason(self, data):
        sp = principal_spreads(data.b_T)
        ratio = sp[2] / sp[0] if sp[0] > 0 else 0.0
        bad = ratio < self.min_spread_ratio
        if self.noise_sigma_T is not None:
            bad |= sp[2] < self.min_spread_sigmas * self.noise_sigma_T
        if not bad:
            return None, sp
        msg = (f"readings are nearly planar (principal spreads {sp[0] * 1e6:.2f}, {sp[1] * 1e6:.2f}, "
               f"{sp[2] * 1e6:.2f} µT; ratio {ratio:.3f} < {self.min_spread_ratio}): a 3D ellipsoid "
               "is not determined by yaw-only data; use a 2D or magnitude/GNSS-constrained method")
        g = data.gravity_dir_sensor()
        if g is not None:
            gm = g.mean(axis=0)
            gm /= np.linalg.norm(gm)
            tilt = np.degrees(np.arccos(np.clip(g @ gm, -1, 1)))
            msg += f"; tilt range {tilt.max():.1f}° from the mean gravity direction"
        return msg, sp

    def _fit(self, data: CalibrationData) -> CalibrationResult:
        name = f"ellipsoid3d-{self.model}"
        if self.model not in MODELS + ("auto",):
            raise InputError(f"EllipsoidCalibrator.model: {self.model!r} not in {MODELS + ('auto',)}")
        reason, spreads = self._planarity_reason(data)
        params = {"principal_spreads_T": spreads}
        if reason:
            return CalibrationResult.refused(name, reason, params=params)
        models = MODELS if self.model == "auto" else (self.model,)
        fits = {m: fit_ellipsoid_3d(data.b_T, model=m) for m in models}
        valid = {m: f for m, f in fits.items()
                 if f is not None and f.condition <= self.rules.max_condition_refuse}
        if not valid:
            return CalibrationResult.refused(name, "the readings define no ellipsoid of model(s) "
                                             f"{', '.join(models)}", params=params)
        if self.model == "auto":
            best = min(f.residual_rms_T for f in valid.values())
            chosen = next(f for m, f in valid.items()
                          if f.residual_rms_T <= best * (1 + self.auto_tolerance) + 1e-15)
            params["auto_residuals_T"] = {m: f.residual_rms_T for m, f in valid.items()}
        else:
            chosen = valid[self.model]
        params["model"] = chosen.model
        params["fitted_radius_T"] = chosen.radius_T
        model_r = data.b_earth_total_T
        radius = model_r if (self.scale_to_model and model_r is not None) else chosen.radius_T
        sinv = chosen.soft_iron_inv(radius)
        corrected = (data.b_T - chosen.centre_T) @ sinv.T
        g = data.gravity_dir_sensor()
        diag = diagnose_3d(corrected, radius_T=radius, model_radius_T=model_r,
                           condition_number=chosen.condition, soft_iron_inv=sinv,
                           up_sensor=None if g is None else -g.mean(axis=0))
        diag = replace(diag, field_radius_T=chosen.radius_T, residual_rms_T=chosen.residual_rms_T)
        status, why = self.rules.judge(diag)
        if status == "refused":
            return CalibrationResult.refused(name, why, diagnostics=diag, params=params)
        return CalibrationResult(name, status, why, sinv, chosen.centre_T, params, diag)

"""Online (recursive) 2D calibration: recursive least squares with forgetting.

The linearised model is the conic through the in-plane readings ``(x, y)``
(in units of ``scale_T``):

    x² = θ · h,   h = (-xy, -y², -x, -y, -1),   θ = (B, C, D, E, F)

i.e. ``x² + Bxy + Cy² + Dx + Ey + F = 0``, an ellipse with centre
``c = -K⁻¹ (D, E)``, ``K = [[2, B], [B, 2C]]``. Each sample updates θ by RLS:

    k = P h / (λ + hᵀ P h),   θ ← θ + k (x² - hᵀθ),   P ← (P - k hᵀP) / λ + Q

Forgetting ``λ < 1`` (effective memory ``1/(1 - λ)`` samples) and the random-walk
process noise ``Q = q·I`` let the estimate follow slow changes (a bias random
walk) and recover from steps (a current switched on). The centre covariance is
reported as ``σ_e² J P Jᵀ`` (``σ_e²`` an exponentially weighted mean of the a-priori
equation errors, ``J = ∂c/∂θ``); with forgetting this overstates the covariance
by up to a factor ``1 + λ``. The estimate counts as converged when the centre
sigma (RMS of both axes) is below ``converged_sigma_T`` and the readings seen so far
cover ``min_coverage`` of the 10° heading bins about the current centre.

Causal use (:meth:`OnlineCalibrator.estimates_before`): after ``fit`` over a whole log,
the a-priori estimate before every sample (the estimate after all earlier samples),
i.e. what a phone running the recursion would have had at that time.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from vehiclemag.errors import InputError

from ._conic import conic_to_centre_matrix, sqrtm_spd
from .base import Calibrator, CalibratorTags
from .data import CalibrationData
from .diagnostics import DEFAULT_RULES, AcceptanceRules, N_HEADING_BINS, diagnose_plane, embed_plane
from .result import CalibrationResult

_TWO_PI = 2.0 * math.pi
_atan2 = math.atan2
_BIN_SCALE = N_HEADING_BINS / _TWO_PI
_ROWS = (0, 5, 10, 15, 20)
#: P is symmetric: the update computes its upper triangle (15 entries) and mirrors it
_UPPER = [(5 * r + c, r, c) for r in range(5) for c in range(r, 5)]
_FROM_UPPER = [[k for k, (_, rr, cc) in enumerate(_UPPER) if (rr, cc) == (min(r, c), max(r, c))][0]
               for r in range(5) for c in range(5)]

_THETA0 = np.array([0.0, 1.0, 0.0, 0.0, -1.0])  # unit circle at the origin


def centres_from_theta(theta):
    """Centres (..., 2) of conics θ (..., 5) in the units of the fit."""
    t = np.asarray(theta, float)
    k = np.stack([np.stack([np.full(t.shape[:-1], 2.0), t[..., 0]], -1),
                  np.stack([t[..., 0], 2 * t[..., 1]], -1)], -2)
    return np.linalg.solve(k, -t[..., 2:4, None])[..., 0]


def centre_jacobian(theta):
    """∂c/∂θ (2, 5) at one θ."""
    b, c2 = theta[0], theta[1]
    k = np.array([[2.0, b], [b, 2 * c2]])
    ki = np.linalg.inv(k)
    cen = -ki @ theta[2:4]
    j = np.zeros((2, 5))
    j[:, 0] = -ki @ (np.array([[0, 1.0], [1, 0]]) @ cen)
    j[:, 1] = -ki @ (np.array([[0, 0], [0, 2.0]]) @ cen)
    j[:, 2] = -ki[:, 0]
    j[:, 3] = -ki[:, 1]
    return j


@dataclass(frozen=True, eq=False)
class CausalEstimates:
    """Per-sample a-priori estimates of a causal calibrator (sensor frame, SI).

    t_s : (N,) the samples' times.
    plane_axes : the two sensor axes of the plane.
    centre_T : (N, 2) in-plane hard iron before each sample [T] (NaN where ``valid`` is False).
    soft_iron_inv : (N, 2, 2) in-plane inverse soft iron before each sample (NaN likewise).
    valid : (N,) the estimate before the sample is an ellipse.
    method : the method name of the results built by :meth:`result_at`.
    """

    t_s: np.ndarray
    plane_axes: tuple[int, int]
    centre_T: np.ndarray
    soft_iron_inv: np.ndarray
    valid: np.ndarray
    method: str

    def apply(self, b_T, rows=None) -> np.ndarray:
        """Readings ``b_T`` (M, 3) of samples ``rows`` (M indices; default all) corrected in the plane
        with the estimate before each; samples without one pass through; the third axis unchanged."""
        rows = slice(None) if rows is None else rows
        cen, sinv, valid = self.centre_T[rows], self.soft_iron_inv[rows], self.valid[rows]
        bt = np.array(b_T, dtype=float)
        p = list(self.plane_axes)
        v = bt[:, p] - np.where(valid[:, None], cen, 0.0)
        bt[:, p] = np.where(valid[:, None], np.einsum("nij,nj->ni", np.nan_to_num(sinv), v), bt[:, p])
        return bt

    def result_at(self, k: int) -> CalibrationResult | None:
        """The estimate before sample ``k`` as a result (the plane embedded), or None if it is no ellipse."""
        if not self.valid[k]:
            return None
        mm, cc = embed_plane(self.soft_iron_inv[k], self.centre_T[k], self.plane_axes)
        return CalibrationResult(self.method, "ok", "", mm, cc, {"plane_axes": self.plane_axes},
                                 plane_axes=self.plane_axes)


def causal_states(theta, unit_T: float, radius_T: float):
    """A-priori in-plane inverse soft iron (N, 2, 2) and centre (N, 2) [T] from the conics θ (N, 5)
    after each sample (in units of ``unit_T``), scaled to a corrected radius ``radius_T``;
    NaN where the estimate is not an ellipse yet."""
    th = np.asarray(theta, float)
    prior = np.vstack([np.full((1, 5), np.nan), th[:-1]])  # estimate before each sample
    b, cc = prior[:, 0], prior[:, 1]
    d, e, f = prior[:, 2], prior[:, 3], prior[:, 4]
    n = len(prior)
    cen = np.full((n, 2), np.nan)
    sinv = np.full((n, 2, 2), np.nan)
    with np.errstate(all="ignore"):
        det4 = 4 * cc - b * b
        ok = np.isfinite(det4) & (det4 > 0)
        cx = (b * e - 2 * cc * d) / det4
        cy = (b * d - 2 * e) / det4
        k = -(cx * cx + b * cx * cy + cc * cy * cy + d * cx + e * cy + f)
        q = np.stack([np.stack([np.ones(n), b / 2], -1), np.stack([b / 2, cc], -1)], -2)
        m = q / k[:, None, None]
        tr = m[:, 0, 0] + m[:, 1, 1]
        dt = m[:, 0, 0] * m[:, 1, 1] - m[:, 0, 1] ** 2
        ok &= (k > 0) & (dt > 0) & (tr > 0)
        sd = np.sqrt(dt)
        root = (m + sd[:, None, None] * np.eye(2)) / np.sqrt(tr + 2 * sd)[:, None, None]  # sqrtm of 2x2 SPD
    cen[ok] = np.stack([cx, cy], -1)[ok] * unit_T
    sinv[ok] = root[ok] * (radius_T / unit_T)
    return cen, sinv


@dataclass(frozen=True)
class OnlineState:
    """The estimate after one update (SI, plane axes)."""

    n: int
    hard_iron_T: np.ndarray  # (2,)
    hard_iron_sigma_T: float
    converged: bool


class OnlineCalibrator(Calibrator):
    """Recursive 2D ellipse calibration, sample by sample.

    Parameters
    ----------
    plane_axes : (int, int) sensor axes; None in ``fit`` picks the two of largest
        spread, ``update`` without ``fit`` uses (0, 1).
    forgetting : λ in (0, 1].
    process_noise : q, random-walk variance per sample added to P's diagonal.
    scale_T : unit of the internal regression [T]; None: model ``B cos I`` in ``fit``,
        else 30 µT.
    p0 : initial P (times identity).
    converged_sigma_T : convergence threshold of the centre sigma [T].
    min_coverage : heading coverage needed for convergence.
    cov_every : compute the centre covariance every this many samples.
    rules : AcceptanceRules for the final result.
    """

    name = "online-rls"
    _tags = CalibratorTags(geometry="planar", causal=True)

    def __init__(self, *, plane_axes: tuple[int, int] | None = None, forgetting: float = 0.998,
                 process_noise: float = 0.0, scale_T: float | None = None, p0: float = 100.0,
                 converged_sigma_T: float = 0.5e-6, min_coverage: float = 0.9, cov_every: int = 10,
                 rules: AcceptanceRules = DEFAULT_RULES):
        self.plane_axes = plane_axes
        self.forgetting = forgetting
        self.process_noise = process_noise
        self.scale_T = scale_T
        self.p0 = p0
        self.converged_sigma_T = converged_sigma_T
        self.min_coverage = min_coverage
        self.cov_every = cov_every
        self.rules = rules

    # ------------------------------------------------------------- recursion
    # The recursion runs on Python floats: for 5 parameters this is several times
    # faster than numpy's per-call overhead (the benchmark target is 20 µs/sample).
    def reset(self, *, plane_axes=None, scale_T=None):
        """Start a new recursion (called by ``fit``; ``update`` calls it on first use)."""
        if not 0 < self.forgetting <= 1:
            raise InputError(f"OnlineCalibrator.forgetting: {self.forgetting} not in (0, 1]")
        self.axes_ = tuple(plane_axes or self.plane_axes or (0, 1))
        self.unit_T_ = float(scale_T or self.scale_T or 30e-6)
        self._th = [float(v) for v in _THETA0]
        self._P = [self.p0 if r == c else 0.0 for r in range(5) for c in range(5)]
        self._trace_max = 5.0 * self.p0
        self.err2_ = 0.0
        self.n_ = 0
        self.sigma_T_ = float("inf")
        self._bins = [False] * N_HEADING_BINS
        self._nbins = 0
        self._cx = self._cy = 0.0
        self.converged_ = False
        return self

    @property
    def theta_(self) -> np.ndarray:
        """Current conic coefficients (B, C, D, E, F)."""
        return np.array(self._th)

    @property
    def P_(self) -> np.ndarray:
        return np.array(self._P).reshape(5, 5)

    def _step(self, bi: float, bj: float):
        x = bi / self.unit_T_
        y = bj / self.unit_T_
        h0, h1, h2, h3 = -x * y, -y * y, -x, -y  # h4 = -1
        th, P, lam = self._th, self._P, self.forgetting
        ph = [P[r] * h0 + P[r + 1] * h1 + P[r + 2] * h2 + P[r + 3] * h3 - P[r + 4] for r in _ROWS]
        e = x * x - (th[0] * h0 + th[1] * h1 + th[2] * h2 + th[3] * h3 - th[4])
        inv = 1.0 / (lam + ph[0] * h0 + ph[1] * h1 + ph[2] * h2 + ph[3] * h3 - ph[4])
        ke = e * inv
        self._th = [t + p * ke for t, p in zip(th, ph)]
        # anti-windup: no forgetting once P is back at its initial size (unexcited directions)
        il = 1.0 / lam if P[0] + P[6] + P[12] + P[18] + P[24] < self._trace_max else 1.0
        up = [(P[k] - ph[r] * ph[c] * inv) * il for k, r, c in _UPPER]
        P = [up[k] for k in _FROM_UPPER]
        if self.process_noise:
            q = self.process_noise
            for d in (0, 6, 12, 18, 24):
                P[d] += q
        self._P = P
        self.err2_ += (1.0 - lam if lam < 1 else 1.0 / (self.n_ + 1)) * (e * e - self.err2_)
        self.n_ += 1
        if self._nbins < N_HEADING_BINS:
            b = int((_atan2(y - self._cy, x - self._cx) % _TWO_PI) * _BIN_SCALE) % N_HEADING_BINS
            if not self._bins[b]:
                self._bins[b] = True
                self._nbins += 1
        if self.n_ % self.cov_every == 0:
            self._refresh()

    def update(self, b_T) -> OnlineState:
        """One reading ``b_T`` (3,) [T] in the sensor frame; returns the new estimate."""
        if not hasattr(self, "_th"):
            self.reset()
        self._step(float(b_T[self.axes_[0]]), float(b_T[self.axes_[1]]))
        return OnlineState(self.n_, self.centre_T(), self.sigma_T_, self.converged_)

    def _refresh(self):
        theta = self.theta_
        if 4 * theta[1] - theta[0] ** 2 <= 0:  # not an ellipse yet
            self.sigma_T_ = float("inf")
            self.converged_ = False
            return
        j = centre_jacobian(theta)
        cov = self.err2_ * (j @ self.P_ @ j.T)
        self.sigma_T_ = float(np.sqrt(max(np.trace(cov), 0.0))) * self.unit_T_
        self._cx, self._cy = centres_from_theta(theta)
        cover = self._nbins / N_HEADING_BINS
        self.converged_ = bool(self.sigma_T_ < self.converged_sigma_T and cover >= self.min_coverage)

    def centre_T(self) -> np.ndarray:
        """Current in-plane hard iron (2,) [T]."""
        return centres_from_theta(self.theta_) * self.unit_T_

    # ----------------------------------------------------------------- batch
    def _fit(self, data: CalibrationData) -> CalibrationResult:
        from .diagnostics import plane_axes_from_spread

        axes = tuple(self.plane_axes) if self.plane_axes is not None else plane_axes_from_spread(data.b_T)
        self.reset(plane_axes=axes, scale_T=self.scale_T or data.b_horizontal_model_T)
        n = data.n
        thetas, sigma, conv = [], [], []
        i, j = axes
        bi, bj = data.b_T[:, i].tolist(), data.b_T[:, j].tolist()
        step = self._step
        for t in range(n):
            step(bi[t], bj[t])
            thetas.append(self._th)  # a new list every step
            sigma.append(self.sigma_T_)
            conv.append(self.converged_)
        thetas, sigma, conv = np.array(thetas), np.array(sigma), np.array(conv, bool)
        b = data.b_T
        with np.errstate(all="ignore"):
            valid = 4 * thetas[:, 1] - thetas[:, 0] ** 2 > 0
            centres = np.full((n, 2), np.nan)
            centres[valid] = centres_from_theta(thetas[valid]) * self.unit_T_
        first = int(np.argmax(conv)) if conv.any() else None
        self.trajectory_ = {"t_s": data.t_s.copy(), "hard_iron_T": centres, "hard_iron_sigma_T": sigma,
                            "converged": conv, "theta": thetas}
        self.t_converged_s_ = None if first is None else float(data.t_s[first])
        #: corrected in-plane radius of the per-sample estimates [T] (the model's, else the unit)
        self.radius_T_ = float(data.b_horizontal_model_T or self.unit_T_)
        params = {"plane_axes": axes, "t_converged_s": self.t_converged_s_,
                  "hard_iron_sigma_T": self.sigma_T_}
        name = self.name
        cm = conic_to_centre_matrix(np.concatenate([[1.0], self.theta_]))
        if cm is None:
            return CalibrationResult.refused(name, "the recursion has not reached an ellipse", params=params,
                                             plane_axes=axes)
        centre = cm[0] * self.unit_T_
        m = cm[1] / self.unit_T_**2
        fitted_r = float(np.linalg.det(m) ** -0.25)
        model_r = data.b_horizontal_model_T
        radius = model_r if model_r is not None else fitted_r
        m2 = radius * sqrtm_spd(m)
        window = n if self.forgetting == 1 else min(n, int(round(1.0 / (1.0 - self.forgetting))))
        v = b[-window:, list(axes)]
        diag = diagnose_plane((v - centre) @ m2.T, radius_T=radius, model_radius_T=model_r,
                              condition_number=float(np.linalg.cond(self.P_)), soft_iron_inv_2x2=m2)
        diag = replace(diag, field_radius_T=fitted_r, residual_rms_T=diag.residual_rms_T * fitted_r / radius)
        status, why = self.rules.judge(replace(diag, condition_number=np.nan))
        if status != "refused" and not self.converged_:
            status, why = "flagged", "; ".join(filter(None, [why, "not converged at the last sample"]))
        if status == "refused":
            return CalibrationResult.refused(name, why, diagnostics=diag, params=params, plane_axes=axes)
        mm, c = embed_plane(m2, centre, axes)
        return CalibrationResult(name, status, why, mm, c, params, diag, plane_axes=axes)

    def estimates_before(self) -> CausalEstimates:
        """The estimate before each sample of the data given to ``fit`` (module docstring)."""
        if not hasattr(self, "trajectory_"):
            raise InputError("OnlineCalibrator.estimates_before: call fit(data) first")
        cen, sinv = causal_states(self.trajectory_["theta"], self.unit_T_, self.radius_T_)
        return CausalEstimates(self.trajectory_["t_s"], self.axes_, cen, sinv, np.isfinite(cen).all(axis=1),
                               self.name)

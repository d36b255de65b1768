"""Parameter errors of a calibration against a simulated log's truth.

The truth is the log's effective parameters (``soft_iron_eff``; the mean of
``hard_iron_eff_T`` plus the mean circuit field over the training part: the circuits'
fields and traffic are disturbances, not parameters). Like is compared with like, by the
kind of fit (:func:`truth_errors`):

* ``"3d"`` (ellipsoid, magnitude-3d): the full 3D offset; soft iron against the symmetric
  polar factor ``P`` of ``W⁻¹ = U P`` (a symmetric fit determines ``W⁻¹`` only up to ``U``).
* ``"planar"`` (paper, ellipse, online, magnitude-planar): the in-plane block on the fit's
  two sensor axes ``p`` (``⊥`` the third): the readings of a yaw-only drive are
  ``x_p = W_pp b_p + (c_p + W_p⊥ b_⊥)`` with the out-of-plane field ``b_⊥`` constant, so the
  centre that can be estimated is ``c_p + W_p⊥ b̄_⊥`` (``b̄_⊥`` the mean true out-of-plane
  field of the training part) and the shape ``W_pp`` (soft iron: symmetric polar factors of
  the 2x2 inverses). An estimate's own 3x3 map is reduced the same way. A fit without an
  absolute scale (its tags) is first scaled onto the truth by least squares.
* ``"body_level"`` (GNSS-aided and -aligned): the map includes the mount, so the truth is
  transformed likewise, ``A = W_eff R_body_from_phoneᵀ``; the observable block is the
  response to the horizontal field ``A[p, :2]`` (compared without polar reduction: the
  rotation is observed) and the centre ``c_p + A[p, 2] b̄_up``.

Errors: hard iron ``‖b̂ - b‖``, soft iron ``‖Ŵ⁻¹ - W⁻¹‖₂ · |B_earth|`` [T].
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.linalg import polar

from vehiclemag.estimation.calibration import CalibrationResult

KINDS = ("planar", "3d", "body_level")


@dataclass(frozen=True, eq=False)
class TruthParameters:
    """The true effective parameters and fields of a simulated log (SI)."""

    W_eff: np.ndarray  # (3, 3) effective soft iron
    c: np.ndarray  # (3,) mean effective hard iron of the training part [T]
    b_total_T: float  # mean true field magnitude of the training part [T]
    R_bp: np.ndarray  # the mount used for the headings
    b_perp_mean_T: np.ndarray  # (3,) mean true Earth field, phone frame, training part [T]
    b_up_mean_T: float  # mean vertical true Earth field, body frame, training part [T]
    b_phone_train: np.ndarray  # (N_train, 3) true Earth field, phone frame [T]
    b_phone_test: np.ndarray
    b_body_train: np.ndarray  # (N_train, 3) true Earth field, body frame [T]
    b_body_test: np.ndarray


def truth_parameters(log, rows, train_mask, R_bp) -> TruthParameters | None:
    """The truth of ``log`` for the samples ``rows`` (log magnetometer rows) split by
    ``train_mask``; None without the effective parameters in the log's constants."""
    if "soft_iron_eff" not in log.constants:
        return None
    tr_idx = rows[train_mask]
    b_phone = np.asarray(log.truth["b_earth_phone_T"], float)
    b_body = np.asarray(log.truth["b_earth_body_T"], float)
    c_true = np.asarray(log.truth["hard_iron_eff_T"], float)[tr_idx].mean(axis=0)
    if "currents_A" in log.truth and "circuits_eff_T_per_A" in log.constants:
        cur = np.asarray(log.truth["currents_A"], float)[tr_idx] @ np.asarray(log.constants["circuits_eff_T_per_A"])
        c_true = c_true + cur.mean(axis=0)  # the mean circuit field of the training part is an offset too
    te_idx = rows[~np.asarray(train_mask, bool)]
    return TruthParameters(W_eff=np.asarray(log.constants["soft_iron_eff"], float), c=c_true,
                           b_total_T=float(np.linalg.norm(b_phone[tr_idx], axis=1).mean()), R_bp=R_bp,
                           b_perp_mean_T=b_phone[tr_idx].mean(axis=0), b_up_mean_T=float(b_body[tr_idx, 2].mean()),
                           b_phone_train=b_phone[tr_idx], b_phone_test=b_phone[te_idx],
                           b_body_train=b_body[tr_idx], b_body_test=b_body[te_idx])


def _sym_factor(m_inv):
    """Symmetric polar factor P of ``m_inv = U P``."""
    return polar(np.asarray(m_inv, float), side="right")[1]


def truth_errors(kind: str, result: CalibrationResult, axes, truth: TruthParameters, *,
                 absolute_scale: bool = True) -> tuple[float, float]:
    """(hard-iron error [T], soft-iron error [T]) of a usable result (module docstring)."""
    W = truth.W_eff
    c = truth.c
    btot = truth.b_total_T
    S = np.asarray(result.soft_iron_inv, float)
    ch = np.asarray(result.hard_iron_T, float)
    if kind == "3d":
        return float(np.linalg.norm(ch - c)), float(np.linalg.norm(S - _sym_factor(np.linalg.inv(W)), 2) * btot)
    p = list(axes)
    q = [k for k in range(3) if k not in axes][0]
    if kind == "body_level":
        A = W @ truth.R_bp.T
        Ah = np.linalg.inv(S)
        c_true = c[p] + A[p, 2] * truth.b_up_mean_T
        c_est = ch[p] + Ah[p, 2] * truth.b_up_mean_T
        s_true = np.linalg.inv(A[np.ix_(p, [0, 1])])
        s_est = np.linalg.inv(Ah[np.ix_(p, [0, 1])])
        return float(np.linalg.norm(c_est - c_true)), float(np.linalg.norm(s_est - s_true, 2) * btot)
    bq = truth.b_perp_mean_T[q]
    Wh = np.linalg.inv(S)
    c_true = c[p] + W[p, q] * bq
    c_est = ch[p] + Wh[p, q] * bq
    s_true = _sym_factor(np.linalg.inv(W[np.ix_(p, p)]))
    s_est = _sym_factor(np.linalg.inv(Wh[np.ix_(p, p)]))
    scale = 1.0
    if not absolute_scale:  # least-squares scale onto the truth (metrics.soft_iron_error_uT)
        scale = float(np.sum(s_est * s_true) / np.sum(s_est * s_est))
    return float(np.linalg.norm(c_est - c_true)), float(np.linalg.norm(scale * s_est - s_true, 2) * btot)

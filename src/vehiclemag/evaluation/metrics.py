"""Error metrics for calibrations and headings (µT and degrees at this edge)."""

from __future__ import annotations

import numpy as np

from vehiclemag.frames import wrap_pi


def heading_errors_rad(heading_est_rad, heading_true_rad):
    """Heading errors wrapped to (-π, π] [rad]."""
    return wrap_pi(np.asarray(heading_est_rad, float) - np.asarray(heading_true_rad, float))


def heading_error_stats_deg(heading_est_rad, heading_true_rad) -> dict:
    """RMSE, 95th percentile of |e|, max |e| and mean e, in degrees."""
    e = np.rad2deg(heading_errors_rad(heading_est_rad, heading_true_rad))
    a = np.abs(e)
    return {"rmse_deg": float(np.sqrt(np.mean(e * e))), "p95_abs_deg": float(np.percentile(a, 95)),
            "max_abs_deg": float(a.max()), "mean_deg": float(e.mean())}


def heading_rmse_deg(heading_est_rad, heading_true_rad) -> float:
    return heading_error_stats_deg(heading_est_rad, heading_true_rad)["rmse_deg"]


def hard_iron_error_uT(hard_iron_est_T, hard_iron_true_T) -> float:
    """``‖b̂ - b‖`` [µT]."""
    d = np.asarray(hard_iron_est_T, float) - np.asarray(hard_iron_true_T, float)
    return float(np.linalg.norm(d) * 1e6)


def _scaled(w_inv_est, w_inv_true, match_scale):
    we = np.asarray(w_inv_est, float)
    wt = np.asarray(w_inv_true, float)
    if match_scale:  # least-squares scale: for methods without an absolute scale
        we = we * (np.sum(we * wt) / np.sum(we * we))
    return we, wt


def soft_iron_error_uT(w_inv_est, w_inv_true, b_earth_T, *, match_scale: bool = False) -> float:
    """``‖Ŵ⁻¹ - W⁻¹‖₂ · |B_earth|`` [µT] (the paper's δ(s + d_si), as a matrix norm).

    ``b_earth_T`` is the field magnitude [T] or a vector. ``match_scale`` first scales
    Ŵ⁻¹ by the least-squares factor onto W⁻¹ (for methods whose corrected radius is
    not the Earth field, e.g. the paper's, which maps to the minor semi-axis).
    """
    we, wt = _scaled(w_inv_est, w_inv_true, match_scale)
    return float(np.linalg.norm(we - wt, 2) * np.linalg.norm(b_earth_T) * 1e6)


def soft_iron_error_per_axis_uT(w_inv_est, w_inv_true, b_earth_T, *, match_scale: bool = False):
    """Per output axis: ``‖row_k(Ŵ⁻¹ - W⁻¹)‖ · |B_earth|`` [µT], the structure of the
    paper's Table 1 columns δ(s + d_si)_x, δ(s + d_si)_y."""
    we, wt = _scaled(w_inv_est, w_inv_true, match_scale)
    return np.linalg.norm(we - wt, axis=1) * np.linalg.norm(b_earth_T) * 1e6

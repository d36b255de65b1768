"""The circle-survey fits, the same for real and simulated logs: a car's circles as a 2D ellipse.

Two fits of the horizontal magnetometer (body x forward, y left; tesla) of a car driving
slow circles:

* :func:`survey_fit`: the robust ellipse of the real-car circle survey: a direct
  (Fitzgibbon / Halir-Flusser) ellipse with equal weight per ``sector_deg`` heading
  sector (heading of the reading round the fitted centre), then the readings whose radial
  residual exceeds ``trim_sigma`` robust sigmas (1.4826 MAD) dropped and the fit
  repeated (twice). It gives the hard iron ``|c|``, the axis ratio ``a/b``, the radius
  ``sqrt(ab)`` and the radial residual RMS (equal weight per sector). The survey's own
  fit also starts from a least-median-of-squares estimate, which this one does not.
* :func:`naive_fit`: the baseline of the real logs: the same direct ellipse on every
  reading, unweighted, untrimmed.

A fit is applied to a drive as ``(x_c, y_c) = M^(1/2) (m - c)`` (``(m - c)^T M (m - c) = 1``
on the ellipse), heading ``atan2(y_c, x_c)`` + declination, no tilt compensation; it is
scored against the GNSS course at the fixes at ``min_speed_mps`` or faster
(:func:`heading_rmse_deg`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from vehiclemag.errors import InputError
from vehiclemag.estimation.calibration._conic import halir_flusser, sqrtm_spd


@dataclass(frozen=True)
class CircleFit:
    """``(m - c)^T M (m - c) = 1``: centre_T (2,), M (2, 2) [1/T^2]; residual_T the radial
    residual RMS (equal weight per heading sector) [T]; n_used the readings kept."""

    centre_T: np.ndarray
    M: np.ndarray
    residual_T: float
    n_used: int

    @property
    def semi_axes_T(self) -> tuple[float, float]:
        lam = np.linalg.eigvalsh(self.M)
        return float(1.0 / np.sqrt(lam[0])), float(1.0 / np.sqrt(lam[1]))

    @property
    def hard_iron_T(self) -> float:
        return float(np.linalg.norm(self.centre_T))

    @property
    def axis_ratio(self) -> float:
        a, b = self.semi_axes_T
        return a / b

    @property
    def radius_T(self) -> float:
        a, b = self.semi_axes_T
        return float(np.sqrt(a * b))

    def corrected(self, b_h_T) -> np.ndarray:
        """(N, 2): readings mapped onto the unit circle, ``M^(1/2) (m - c)``."""
        return (np.asarray(b_h_T, float) - self.centre_T) @ sqrtm_spd(self.M)

    def headings_rad(self, b_h_T, declination_rad: float = 0.0) -> np.ndarray:
        u = self.corrected(b_h_T)
        return np.arctan2(u[:, 1], u[:, 0]) + declination_rad


def _weighted_conic(x, y, w):
    fit = halir_flusser(x, y, w)
    return None if fit is None else fit[:2]


def _sectors(b_h, centre, sector_deg):
    ang = np.degrees(np.arctan2(b_h[:, 1] - centre[1], b_h[:, 0] - centre[0])) % 360.0
    return np.floor(ang / sector_deg).astype(int)


def _sector_weights(sector):
    counts = np.bincount(sector)
    return 1.0 / counts[sector]


def _radial_residual(b_h, centre, M):
    u = (b_h - centre) @ sqrtm_spd(M)
    lam = np.linalg.eigvalsh(M)
    return (np.linalg.norm(u, axis=1) - 1.0) / np.sqrt(np.sqrt(lam[0] * lam[1]))


def _sector_rms(res, sector):
    means = [np.mean(res[sector == k] ** 2) for k in np.unique(sector)]
    return float(np.sqrt(np.mean(means)))


def _check(b_h_T):
    b = np.asarray(b_h_T, float)
    if b.ndim != 2 or b.shape[1] != 2 or len(b) < 10 or not np.all(np.isfinite(b)):
        raise InputError(f"circle fit: expected (N >= 10, 2) finite horizontal readings [T], got {b.shape}")
    return b


def naive_fit(b_h_T, sector_deg: float = 10.0) -> CircleFit | None:
    """The direct ellipse on every reading, unweighted (None if the readings define none)."""
    b = _check(b_h_T)
    fit = _weighted_conic(b[:, 0], b[:, 1], np.ones(len(b)))
    if fit is None:
        return None
    c, M = fit
    sector = _sectors(b, c, sector_deg)
    return CircleFit(c, M, _sector_rms(_radial_residual(b, c, M), sector), len(b))


def survey_fit(b_h_T, *, sector_deg: float = 10.0, trim_sigma: float = 3.5, rounds: int = 2) -> CircleFit | None:
    """The robust, sector-weighted ellipse of the module docstring (None if none fits)."""
    b = _check(b_h_T)
    keep = np.ones(len(b), bool)
    start = _weighted_conic(b[:, 0], b[:, 1], np.ones(len(b)))
    if start is None:
        return None
    c, M = start
    for _ in range(rounds + 1):
        sector = _sectors(b, c, sector_deg)
        fit = _weighted_conic(b[keep, 0], b[keep, 1], _sector_weights(sector[keep]))
        if fit is None:
            return None
        c, M = fit
        res = _radial_residual(b, c, M)
        sigma = 1.4826 * np.median(np.abs(res[keep] - np.median(res[keep])))
        new_keep = np.abs(res - np.median(res[keep])) <= trim_sigma * max(sigma, 1e-15)
        if np.array_equal(new_keep, keep) or new_keep.sum() < 10:
            break
        keep = new_keep
    sector = _sectors(b, c, sector_deg)
    return CircleFit(c, M, _sector_rms(_radial_residual(b[keep], c, M), sector[keep]), int(keep.sum()))


def heading_rmse_deg(fit: CircleFit, t_mag_s, b_h_T, fixes_t_s, course_rad, speed_mps, *,
                     declination_rad: float = 0.0, min_speed_mps: float = 5.0, max_match_s: float = 0.05):
    """(RMSE [deg], fixes scored): the heading of ``fit`` at the magnetometer sample nearest each
    GNSS fix (within ``max_match_s``) at ``min_speed_mps`` or faster against its course."""
    t = np.asarray(t_mag_s, float)
    ft = np.asarray(fixes_t_s, float)
    ok = np.isfinite(course_rad) & (np.asarray(speed_mps, float) >= min_speed_mps)
    j = np.clip(np.searchsorted(t, ft), 1, len(t) - 1)
    j = np.where(np.abs(t[j - 1] - ft) < np.abs(t[j] - ft), j - 1, j)
    ok &= np.abs(t[j] - ft) <= max_match_s
    if not ok.any():
        return float("nan"), 0
    psi = fit.headings_rad(np.asarray(b_h_T, float)[j[ok]], declination_rad)
    err = np.angle(np.exp(1j * (psi - np.asarray(course_rad, float)[ok])))
    return float(np.degrees(np.sqrt(np.mean(err**2)))), int(ok.sum())

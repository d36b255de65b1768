"""The field as logged, when the log's magnetometer is already calibrated (by the phone's OS).

Sensor Logger's ``Magnetometer`` is the OS-calibrated field: the OS removes the hard iron it
has learned and recalibrates during a drive (steps of tens of µT). A fit of our own on such
readings fits the OS's calibration history; a fixed calibration across one of its steps is
wrong on one side of it. What stays consistent is the OS's own calibration at every moment,
so this "calibrator" passes the readings through (identity) after checking that they are a
calibrated field: their size against the Earth-field model and its spread (a hard iron left
in makes ``|b|`` swing with the heading), and, where the headings driven cover the circle
(the coverage the fits need), the centre of the horizontal field (the mean of the 10°-bin
means, so uneven sampling does not move it) near zero. Nothing is fitted, so a partial
turn is no reason to refuse. Its heading offset (the phone's yaw on its mount, the soft iron's
rotation) comes from the GNSS course: ``GnssAlignedCalibrator(shape=AsLoggedCalibrator())``.

Since nothing is fitted, the premise (the OS's calibration holds) is one about the readings
wherever they are used, not only where it was checked: :func:`judge_calibrated_field` is the
magnitude part of the check, which the evaluation repeats on the part it scores
(``CalibratorTags.input_calibrated``).
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from .base import Calibrator, CalibratorTags
from .data import CalibrationData
from .diagnostics import DEFAULT_RULES, N_HEADING_BINS, AcceptanceRules, heading_coverage
from .magnitude import level_basis, level_components
from .result import CalibrationResult, Diagnostics


def judge_calibrated_field(b_T, b_model_T: float, rules: AcceptanceRules = DEFAULT_RULES):
    """(status, reason, Diagnostics) of readings ``b_T`` (N, 3) as a calibrated field: their
    median magnitude against the Earth-field model ``b_model_T`` and their spread about it (a
    hard iron left in makes ``|b|`` swing with the heading), by ``rules`` with the radius
    error's flag threshold as the refusal (a calibrated field has the model's magnitude: one
    off by more than that is a field the log did not calibrate) and no coverage rule."""
    mag = np.linalg.norm(np.asarray(b_T, float), axis=1)
    r = float(np.median(mag))
    diag = Diagnostics(heading_coverage=1.0, residual_rms_T=float(np.sqrt(np.mean((mag - r) ** 2))),
                       field_radius_T=r, model_radius_T=float(b_model_T), condition_number=float("nan"),
                       soft_iron_condition=1.0, n_samples=len(mag))
    status, why = replace(rules, min_heading_coverage_refuse=0.0, min_heading_coverage_flag=0.0,
                          max_radius_error_refuse=rules.max_radius_error_flag).judge(diag)
    # nothing is fitted here: the "radius" the rules judge is the readings' median magnitude
    why = why.replace("fitted field radius", "median field magnitude")
    return status, why, diag


class AsLoggedCalibrator(Calibrator):
    """Identity calibration of an already calibrated field, refused when the readings are not one.

    Parameters
    ----------
    max_centre_fraction : refuse when the horizontal field's centre is further than this share
        of its radius from zero (a hard iron the log did not remove).
    rules : AcceptanceRules (coverage, radius against the model, residual of the magnitude).
    """

    name = "as-logged"
    _tags = CalibratorTags(geometry="3d", needs_earth_model=True, input_calibrated=True)

    def __init__(self, *, max_centre_fraction: float = 0.25, rules: AcceptanceRules = DEFAULT_RULES):
        self.max_centre_fraction = max_centre_fraction
        self.rules = rules

    def _fit(self, data: CalibrationData) -> CalibrationResult:
        name = self.name
        if data.b_earth_total_T is None:
            return CalibrationResult.refused(name, "needs the Earth-field model (total intensity)")
        g = data.gravity_dir_sensor()
        if g is None:
            return CalibrationResult.refused(name, "needs the gravity direction (accelerometer)")
        b = np.asarray(data.b_T, float)
        h = level_components(b, g, level_basis(g))
        ang = np.arctan2(h[:, 1], h[:, 0])
        bins = np.minimum((np.mod(ang, 2 * np.pi) / (2 * np.pi) * N_HEADING_BINS).astype(int), N_HEADING_BINS - 1)
        means = np.array([h[bins == k].mean(axis=0) for k in np.unique(bins)])
        centre = means.mean(axis=0)
        r_h = float(np.median(np.hypot(h[:, 0], h[:, 1])))
        status, why, diag = judge_calibrated_field(b, float(data.b_earth_total_T), self.rules)
        diag = replace(diag, heading_coverage=heading_coverage(ang))
        params = {"horizontal_centre_T": centre, "horizontal_radius_T": r_h}
        off = float(np.hypot(*centre))
        covered = diag.heading_coverage >= self.rules.min_heading_coverage_refuse
        if covered and r_h > 0 and off > self.max_centre_fraction * r_h:
            msg = (f"the readings are not a calibrated field: the horizontal field's centre is {off * 1e6:.1f} µT "
                   f"from zero ({off / r_h:.0%} of its {r_h * 1e6:.1f} µT radius > {self.max_centre_fraction:.0%})")
            status, why = "refused", "; ".join([m for m in (why if status == "refused" else "", msg) if m])
        if status == "refused":
            return CalibrationResult.refused(name, why, diagnostics=diag, params=params)
        return CalibrationResult(name, status, why, np.eye(3), np.zeros(3), params, diag)


__all__ = ["AsLoggedCalibrator", "judge_calibrated_field"]

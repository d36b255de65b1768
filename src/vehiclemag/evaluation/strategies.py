"""How a method is fitted and turned into headings, by what its calibrator declares.

* :class:`BatchStrategy` (``causal`` tag False): fit on the training part, apply the one
  result to both parts. A planar sensor-frame result gets its pass-through third axis
  completed from the model's vertical field first
  (:func:`vehiclemag.estimation.calibration.vertical.complete_vertical`), so tilt
  compensation does not mix its raw hard iron into the horizontal field, and its tilt is
  compensated relative to the attitude it was fitted at (:mod:`.plane_tilt`).
* :class:`CausalStrategy` (``causal`` tag True): the calibrator runs over the whole log,
  sample by sample; every sample is corrected with the estimate *before* it
  (``estimates_before()``), i.e. what a phone would have had at that time; its parameter
  errors are those of the estimate at the cut, its bound uses its final result. When the
  final result is refused its causal scores go to the details only.

Headings (:func:`headings`, :func:`vehiclemag.estimation.heading.heading_from_field`):
corrected field -> body frame with the mount -> level frame by tilt compensation ->
``atan2(b_left, b_forward) + declination``. A ``body_level`` result is already in the level
vehicle frame: its gravity is turned with its own ``R_body_from_sensor``.

The kind of comparison against the truth and of the bound (:func:`comparison_kind`):
``"body_level"`` for level-frame output, else ``"planar"`` when the result has a plane,
else ``"3d"``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from vehiclemag.errors import InputError
from vehiclemag.estimation.calibration import CalibrationResult, Calibrator, CalibratorTags
from vehiclemag.estimation.calibration.diagnostics import plane_axes_from_spread
from vehiclemag.estimation.calibration.vertical import complete_vertical, out_of_plane_axis, vertical_offset_T
from vehiclemag.estimation.heading import heading_from_field

from .plane_tilt import relative_gravity, sensor_plane_fit
from .protocol import Setting


def comparison_kind(tags: CalibratorTags, result: CalibrationResult) -> str:
    """``"body_level"``, ``"planar"`` or ``"3d"`` (module docstring)."""
    if tags.output_frame == "body_level":
        return "body_level"
    return "planar" if result.plane_axes is not None else "3d"


def comparison_axes(kind: str, result: CalibrationResult, s: Setting) -> tuple[int, int] | None:
    """The sensor plane the truth and the bound are compared in (None for 3D)."""
    if kind == "3d":
        return None
    return result.plane_axes if result.plane_axes is not None else plane_axes_from_spread(s.train.b_T)


def headings(result: CalibrationResult, b_T, R_bp, gravity, declination) -> np.ndarray:
    """Headings [rad] of readings ``b_T`` corrected by ``result`` (module docstring)."""
    m = result.apply(b_T)
    if result.output_frame == "body_level":
        u = result.R_body_from_sensor
        g = None if gravity is None or u is None else gravity @ np.asarray(u).T
        return heading_from_field(m, gravity_dir_sensor=g, declination_rad=declination)
    return heading_from_field(m, R_body_from_sensor=R_bp, gravity_dir_sensor=gravity, declination_rad=declination)


@dataclass
class Run:
    """A fitted method's headings on both parts and the results its errors and bound use."""

    heading_train_rad: np.ndarray
    heading_test_rad: np.ndarray
    params_result: CalibrationResult | None  # for the parameter errors
    bound_result: CalibrationResult | None  # for the bound's geometry on a real log
    scored: bool = True  # False: causal scores of a final refusal, details only
    causal: bool = False
    details: dict = field(default_factory=dict)


class BatchStrategy:
    """Fit on the training part, one result for every sample."""

    causal = False

    def fit(self, cal: Calibrator, s: Setting) -> CalibrationResult:
        return cal.fit(s.train).result_

    def run(self, cal: Calibrator, res: CalibrationResult, s: Setting) -> Run | None:
        if not res.usable:
            return None
        g_train, g_test = s.g_train, s.g_test
        if sensor_plane_fit(res):  # levelled at the training attitude: tilt relative to it (.plane_tilt)
            g_train, g_test = (relative_gravity(res.plane_axes, s.g_train, g) for g in (s.g_train, s.g_test))
        used = complete_vertical(res, s.train, g_train) if g_test is not None else res
        return Run(headings(used, s.train.b_T, s.R_bp, g_train, s.declination_rad),
                   headings(used, s.test.b_T, s.R_bp, g_test, s.declination_rad), res, res)


class CausalStrategy:
    """Run over the whole log; each sample corrected with the estimate before it."""

    causal = True

    def fit(self, cal: Calibrator, s: Setting) -> CalibrationResult:
        return cal.fit(s.data).result_

    def run(self, cal: Calibrator, res: CalibrationResult, s: Setting) -> Run | None:
        try:
            est = cal.estimates_before()
        except InputError:
            return None
        n_train = s.train.n  # the training part is the first samples of the log
        q = out_of_plane_axis(est.plane_axes)
        # the recursion fits the sensor plane: tilt relative to its training attitude (.plane_tilt)
        g_train, g_test = (relative_gravity(est.plane_axes, s.g_train, g) for g in (s.g_train, s.g_test))
        offset = None
        if (g_test is not None and g_train is not None and s.data.inclination_rad is not None
                and s.data.b_earth_total_T is not None):
            offset = vertical_offset_T(s.train, g_train, q)

        def part_headings(part, rows, g):
            bt = est.apply(part.b_T, rows)
            if offset is not None:
                bt[:, q] -= offset
            return heading_from_field(bt, R_body_from_sensor=s.R_bp, gravity_dir_sensor=g,
                                      declination_rad=s.declination_rad)

        test_rows = np.arange(n_train, s.data.n)
        details = {"not_an_ellipse_yet_share": float(1 - est.valid[test_rows].mean()),
                   "t_converged_s": getattr(cal, "t_converged_s_", None)}
        # the estimate at the cut (before the first test sample), for the parameter errors
        return Run(part_headings(s.train, np.arange(n_train), g_train), part_headings(s.test, test_rows, g_test),
                   est.result_at(n_train), res, scored=res.usable, causal=True, details=details)


def strategy_for(tags: CalibratorTags):
    return CausalStrategy() if tags.causal else BatchStrategy()

"""Calibration of a distorted magnetometer: data in, :class:`CalibrationResult` out.

One module per family; each has a :class:`Calibrator` class (keyword-only
configuration, ``fit(data) -> self``, learned ``result_``) and an array-level
function twin:

========================  ==========================  =============================
module                    class                       function twin
========================  ==========================  =============================
paper                     PaperCalibrator             paper_fit
ellipse2d                 EllipseCalibrator           fit_ellipse_2d
ellipsoid3d               EllipsoidCalibrator         fit_ellipsoid_3d
magnitude                 MagnitudeCalibrator         fit_magnitude_3d / _planar
gnss_aided                GnssAidedCalibrator         fit_gnss_affine
gyro_aided                GyroAidedCalibrator         fit_planar_known_angles
aligned                   GnssAlignedCalibrator       align_heading_gnss (stage 2)
online                    OnlineCalibrator            (``update`` per sample)
as_logged                 AsLoggedCalibrator          (identity, checked)
========================  ==========================  =============================

Each class declares what it is (:class:`CalibratorTags`, ``tags()``); named configurations
are in :mod:`.registry` (``register`` adds a user's), and :func:`.checks.check_calibrator`
checks any calibrator against the contract.
"""

from .data import CalibrationData
from .result import CalibrationRefusedError, CalibrationResult, Diagnostics
from .diagnostics import DEFAULT_RULES, AcceptanceRules, heading_coverage
from .base import Calibrator, CalibratorTags
from .paper import PaperCalibrator, paper_fit
from .ellipse2d import EllipseCalibrator, fit_ellipse_2d
from .ellipsoid3d import EllipsoidCalibrator, fit_ellipsoid_3d
from .magnitude import MagnitudeCalibrator, fit_magnitude_3d, fit_magnitude_planar
from .gnss_aided import GnssAidedCalibrator, earth_field_level_T, fit_gnss_affine, gate_course
from .online import OnlineCalibrator
from .gyro_aided import GyroAidedCalibrator, fit_planar_known_angles, relative_heading
from .aligned import GnssAlignedCalibrator, align_heading_gnss, level_azimuth
from .as_logged import AsLoggedCalibrator
from .vertical import complete_vertical
from .registry import DEFAULT_METHODS, make_calibrator, register, registered, resolve_calibrators
from .checks import CalibratorCheckError, check_calibrator

__all__ = [
    "AsLoggedCalibrator",
    "AcceptanceRules", "CalibrationData", "CalibrationRefusedError", "CalibrationResult",
    "Calibrator", "CalibratorCheckError", "CalibratorTags", "DEFAULT_METHODS", "DEFAULT_RULES", "Diagnostics", "EllipseCalibrator", "EllipsoidCalibrator",
    "GnssAidedCalibrator", "GnssAlignedCalibrator", "GyroAidedCalibrator", "MagnitudeCalibrator", "OnlineCalibrator", "PaperCalibrator",
    "earth_field_level_T", "fit_ellipse_2d", "fit_ellipsoid_3d", "fit_gnss_affine",
    "align_heading_gnss", "fit_magnitude_3d", "fit_magnitude_planar", "gate_course", "heading_coverage",
    "fit_planar_known_angles", "level_azimuth", "paper_fit", "relative_heading",
    "check_calibrator", "complete_vertical", "make_calibrator", "register", "registered", "resolve_calibrators",
]

"""The common interface of the calibrators (scikit-learn estimator contract).

A calibrator is configured by keyword-only arguments that ``__init__`` stores
unchanged; ``fit(data)`` validates nothing but the type (``CalibrationData`` is
validated at construction), sets the learned attribute ``result_`` (a
:class:`~vehiclemag.estimation.calibration.result.CalibrationResult`, possibly a refusal)
and returns ``self``. Each method also has an array-level function twin.

A calibrator declares what it is in :class:`CalibratorTags` (``tags()``): the geometry it
fits, the frame its corrected field is in, the parameter set of its Cramér-Rao bound,
whether it is causal, and which inputs it needs. The evaluation dispatches on these
declarations and on the typed fields of the result (``plane_axes``,
``R_body_from_sensor``), never on a method's name; :func:`.checks.check_calibrator`
verifies that a calibrator keeps the contract and that its tags agree with its results.
"""

from __future__ import annotations

import inspect
from dataclasses import dataclass
from typing import ClassVar

from vehiclemag.errors import InputError

from .data import CalibrationData
from .result import CalibrationResult

GEOMETRIES = ("planar", "3d", "auto", "level")
OUTPUT_FRAMES = ("sensor", "body_level")
CRLB_PARAM_SETS = ("ellipse", "affine")
HEADING_REFERENCES = (None, "gnss_course", "gyro")


@dataclass(frozen=True)
class CalibratorTags:
    """What a calibrator is, declared (compare scikit-learn's estimator tags).

    geometry : ``"planar"`` (a plane of two sensor axes: the result's ``plane_axes``),
        ``"3d"`` (all three axes; ``plane_axes`` None), ``"auto"`` (planar or 3D as the
        data decide; the result says which) or ``"level"`` (the horizontal field in the
        level vehicle frame, ``output_frame="body_level"``).
    output_frame : ``"sensor"`` or ``"body_level"`` (then the result carries
        ``R_body_from_sensor``, the mount as the calibration sees it).
    crlb_param_set : parameter set of :func:`vehiclemag.estimation.crlb.crlb_heading`:
        ``"ellipse"`` (magnetometer-only shape: the headings are nuisance parameters) or
        ``"affine"`` (the headings are known at the samples named by ``heading_reference``).
    heading_reference : what gives the fit its headings: ``"gnss_course"`` (the gated GNSS
        fixes), ``"gyro"`` (every sample, linked by the gyroscope) or None.
    rotation_from_gnss : a constant heading rotation is estimated from the GNSS course on
        top of the shape (its bound adds to the shape's).
    causal : the estimate before each sample is available (``estimates_before()``); the
        calibrator runs over a whole log without seeing later samples.
    needs_gnss, needs_gyro, needs_earth_model : inputs without which it refuses.
    input_calibrated : the readings must already be calibrated (a phone OS's field); an
        uncalibrated one is refused.
    absolute_scale : the corrected field has the Earth field's size (False: only its shape,
        e.g. the source paper's minor semi-axis).
    """

    geometry: str = "planar"
    output_frame: str = "sensor"
    crlb_param_set: str = "ellipse"
    heading_reference: str | None = None
    rotation_from_gnss: bool = False
    causal: bool = False
    needs_gnss: bool = False
    needs_gyro: bool = False
    needs_earth_model: bool = False
    absolute_scale: bool = True
    input_calibrated: bool = False

    def __post_init__(self):
        for name, value, allowed in (("geometry", self.geometry, GEOMETRIES),
                                     ("output_frame", self.output_frame, OUTPUT_FRAMES),
                                     ("crlb_param_set", self.crlb_param_set, CRLB_PARAM_SETS),
                                     ("heading_reference", self.heading_reference, HEADING_REFERENCES)):
            if value not in allowed:
                raise ValueError(f"CalibratorTags.{name}: {value!r} not in {allowed}")

    @property
    def crlb_label(self) -> str:
        """The bound's parameter set as reported: ``"ellipse"``, ``"affine"``, ``"…+rotation"``."""
        return self.crlb_param_set + ("+rotation" if self.rotation_from_gnss else "")


class Calibrator:
    """Base class: subclasses implement ``_fit(data) -> CalibrationResult`` and declare ``_tags``."""

    name: ClassVar[str] = ""
    _tags: ClassVar[CalibratorTags] = CalibratorTags()

    def fit(self, data: CalibrationData) -> "Calibrator":
        if not isinstance(data, CalibrationData):
            raise InputError(
                f"{type(self).__name__}.fit: expected CalibrationData, got {type(data).__name__}"
            )
        self.result_: CalibrationResult = self._fit(data)
        return self

    def _fit(self, data: CalibrationData) -> CalibrationResult:  # pragma: no cover
        raise NotImplementedError

    def tags(self) -> CalibratorTags:
        """What this calibrator is (may depend on its configuration)."""
        return self._tags

    # typed learned attributes, read from the fitted result
    @property
    def plane_axes_(self) -> tuple[int, int] | None:
        """The two sensor axes of the fitted plane (planar fits), else None."""
        return self.result_.plane_axes

    @property
    def R_body_from_sensor_(self):
        """The mount as the calibration sees it (``body_level`` output), else None."""
        return self.result_.R_body_from_sensor

    @classmethod
    def _param_names(cls) -> list[str]:
        sig = inspect.signature(cls.__init__)
        return [p.name for p in sig.parameters.values() if p.kind == p.KEYWORD_ONLY]

    def get_params(self) -> dict:
        """The configuration, as given to ``__init__``."""
        return {name: getattr(self, name) for name in self._param_names()}

    def clone(self) -> "Calibrator":
        """An unfitted calibrator of the same class and configuration."""
        return type(self)(**self.get_params())

    def __repr__(self) -> str:
        args = ", ".join(f"{k}={v!r}" for k, v in self.get_params().items())
        return f"{type(self).__name__}({args})"

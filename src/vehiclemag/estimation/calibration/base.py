"""The common interface of the calibrators (scikit-learn estimator contract).

A calibrator is configured by keyword-only arguments that ``__init__`` stores
unchanged; ``fit(data)`` validates nothing but the type (``CalibrationData`` is
validated at construction), sets the learned attribute ``result_`` (a
:class:`~vehiclemag.estimation.calibration.result.CalibrationResult`, possibly a refusal)
and returns ``self``. Each method also has an array-level function twin.
"""

from __future__ import annotations

import inspect
from typing import ClassVar

from vehiclemag.errors import InputError

from .data import CalibrationData
from .result import CalibrationResult


class Calibrator:
    """Base class: subclasses implement ``_fit(data) -> CalibrationResult``."""

    name: ClassVar[str] = ""

    def fit(self, data: CalibrationData) -> "Calibrator":
        if not isinstance(data, CalibrationData):
            raise InputError(
                f"{type(self).__name__}.fit: expected CalibrationData, got {type(data).__name__}"
            )
        self.result_: CalibrationResult = self._fit(data)
        return self

    def _fit(self, data: CalibrationData) -> CalibrationResult:  # pragma: no cover
        raise NotImplementedError

    @classmethod
    def _param_names(cls) -> list[str]:
        sig = inspect.signature(cls.__init__)
        return [p.name for p in sig.parameters.values() if p.kind == p.KEYWORD_ONLY]

    def get_params(self) -> dict:
        """The configuration, as given to ``__init__``."""
        return {name: getattr(self, name) for name in self._param_names()}

    def __repr__(self) -> str:
        args = ", ".join(f"{k}={v!r}" for k, v in self.get_params().items())
        return f"{type(self).__name__}({args})"

"""Users' own calibrators, scored exactly like the built-in ones.

Three forms, each a :class:`~vehiclemag.estimation.calibration.base.Calibrator`:

* a class of the user's following the calibrator interface (``fit(data) -> self``,
  ``result_``), named ``module:Class`` (or a file ``path/to/file.py:Class``) or registered
  under the entry-point group ``vehiclemag.calibrators``;
* a plain function ``fit(b_T, data) -> (soft_iron_inv (3, 3), hard_iron_T (3,))``
  wrapped by :class:`FunctionCalibrator` (``data`` is the
  :class:`~vehiclemag.estimation.calibration.data.CalibrationData` of the training part:
  accelerometer, gyroscope, GNSS course and the Earth-field model beside the readings);
* an external program (firmware compiled for the host, MATLAB, C++, Rust...) run through
  the file protocol of :mod:`vehiclemag.estimation.calibration.external`.

A user's calibrator that returns nonsense (wrong shapes, NaN, a singular matrix) or raises is
*refused* with a reason that names the calibrator and what was wrong: a bug in a user's code
is a failing check, never a crash of the bench and never a silent "ok".

:func:`load_calibrator` turns the text a user types (``--calibrator``, a suite's
``calibrator`` key) into a calibrator.
"""

from __future__ import annotations

import importlib
import importlib.metadata
import importlib.util
import sys
from pathlib import Path

import numpy as np

from vehiclemag.errors import InputError

from .base import Calibrator, CalibratorTags
from .data import CalibrationData
from .diagnostics import diagnose_3d
from .result import CalibrationResult

#: Entry-point group under which installed packages register calibrators.
ENTRY_POINT_GROUP = "vehiclemag.calibrators"


def result_from_map(name: str, soft_iron_inv, hard_iron_T, data: CalibrationData, *,
                    status: str = "ok", reason: str = "", output_frame: str = "sensor") -> CalibrationResult:
    """A :class:`CalibrationResult` from a user's map, checked, with the project's diagnostics.

    The map is ``b_corrected = soft_iron_inv @ (b - hard_iron_T)``. Bad shapes or
    non-finite numbers give a refusal that says which; an invertible map is required
    (a singular one would hide a heading axis).
    """
    if status not in ("ok", "flagged", "refused"):
        return CalibrationResult(name, "refused", f"{name}: status {status!r} is not ok, flagged or refused")
    if status == "refused":
        return CalibrationResult(name, "refused", reason or f"{name}: refused without a reason")
    try:
        m = np.asarray(soft_iron_inv, dtype=float)
        c = np.asarray(hard_iron_T, dtype=float)
    except (TypeError, ValueError) as err:
        return CalibrationResult(name, "refused", f"{name}: result is not numeric ({err})")
    if m.shape != (3, 3):
        return CalibrationResult(name, "refused", f"{name}: soft_iron_inv has shape {m.shape}, expected (3, 3)")
    if c.shape != (3,):
        return CalibrationResult(name, "refused", f"{name}: hard_iron has shape {c.shape}, expected (3,)")
    if not (np.isfinite(m).all() and np.isfinite(c).all()):
        return CalibrationResult(name, "refused", f"{name}: result holds NaN or infinite values")
    sv = np.linalg.svd(m, compute_uv=False)
    if sv[-1] <= 1e-9 * sv[0] or sv[0] == 0.0:
        return CalibrationResult(name, "refused", f"{name}: soft_iron_inv is singular (singular values {sv})")
    corrected = (data.b_T - c) @ m.T
    radius = float(np.median(np.linalg.norm(corrected, axis=1)))
    diag = diagnose_3d(corrected, radius_T=radius, model_radius_T=data.b_earth_total_T,
                       condition_number=float("nan"), soft_iron_inv=m)
    return CalibrationResult(name, status, reason, m, c, params={"user": True}, diagnostics=diag,
                             output_frame=output_frame)


class FunctionCalibrator(Calibrator):
    """A plain function as a calibrator: ``fn(b_T, data) -> (soft_iron_inv, hard_iron_T)``.

    ``fn`` may also return a dict with ``soft_iron_inv``, ``hard_iron_T`` and optionally
    ``status`` / ``reason``, or a :class:`CalibrationResult`. Readings are in tesla in the
    sensor frame (N, 3); the offset it returns is in tesla too.
    """

    #: A user's map is a full 3x3 map in the sensor frame, judged against the 3D truth;
    #: its bound is the magnetometer-only (ellipse) one.
    _tags = CalibratorTags(geometry="3d")

    def __init__(self, *, fn=None, name: str = "user_function"):
        self.fn = fn
        self.name = name

    def _fit(self, data: CalibrationData) -> CalibrationResult:
        if not callable(self.fn):
            raise InputError(f"FunctionCalibrator {self.name!r}: fn is not callable ({self.fn!r})")
        try:
            out = self.fn(np.array(data.b_T), data)
        except Exception as err:  # the user's code failing is a refusal the check reports
            return CalibrationResult(self.name, "refused",
                                     f"{self.name}: the function raised {type(err).__name__}: {err}")
        return _interpret(self.name, out, data)


def _interpret(name: str, out, data: CalibrationData) -> CalibrationResult:
    if isinstance(out, CalibrationResult):
        return out
    if isinstance(out, dict):
        missing = [k for k in ("soft_iron_inv", "hard_iron_T") if k not in out]
        if missing and out.get("status") != "refused":
            return CalibrationResult(name, "refused", f"{name}: result lacks {', '.join(missing)}")
        return result_from_map(name, out.get("soft_iron_inv"), out.get("hard_iron_T"), data,
                               status=str(out.get("status", "ok")), reason=str(out.get("reason", "")))
    if isinstance(out, tuple) and len(out) == 2:
        return result_from_map(name, out[0], out[1], data)
    return CalibrationResult(name, "refused", f"{name}: returned {type(out).__name__}, expected "
                             "(soft_iron_inv, hard_iron_T), a dict or a CalibrationResult")


def _import_target(spec: str):
    """``module:attr`` or ``path/file.py:attr`` -> the attribute (current folder importable)."""
    mod_name, _, attr = spec.rpartition(":")
    if not mod_name or not attr:
        raise InputError(f"--calibrator {spec!r}: expected module:Name or file.py:Name")
    try:
        if mod_name.endswith(".py"):
            path = Path(mod_name)
            if not path.is_file():
                raise InputError(f"--calibrator {spec!r}: file {path} not found")
            unique = f"vehiclemag_user_{abs(hash(str(path.resolve())))}"
            module_spec = importlib.util.spec_from_file_location(unique, path)
            module = importlib.util.module_from_spec(module_spec)
            sys.modules[unique] = module
            module_spec.loader.exec_module(module)
        else:
            if "" not in sys.path and str(Path.cwd()) not in sys.path:
                sys.path.insert(0, str(Path.cwd()))
            module = importlib.import_module(mod_name)
    except InputError:
        raise
    except Exception as err:
        raise InputError(f"--calibrator {spec!r}: importing {mod_name} failed: {type(err).__name__}: {err}") from err
    if not hasattr(module, attr):
        raise InputError(f"--calibrator {spec!r}: {mod_name} has no attribute {attr!r}")
    return getattr(module, attr)


def _from_object(obj, label: str) -> Calibrator:
    if isinstance(obj, Calibrator):
        return obj
    if isinstance(obj, type) and issubclass(obj, Calibrator):
        try:
            return obj()
        except TypeError as err:
            raise InputError(f"--calibrator {label!r}: {obj.__name__}() needs arguments ({err}); "
                             "give an instance or defaults for every parameter") from err
    if isinstance(obj, type) and hasattr(obj, "fit"):
        raise InputError(f"--calibrator {label!r}: {obj.__name__} does not derive from "
                         "vehiclemag.estimation.calibration.base.Calibrator")
    if callable(obj):
        return FunctionCalibrator(fn=obj, name=getattr(obj, "__name__", label))
    raise InputError(f"--calibrator {label!r}: {type(obj).__name__} is neither a Calibrator nor a function")


def load_calibrator(spec) -> Calibrator:
    """The calibrator a user names.

    ``spec``: a :class:`Calibrator` (returned as is), a built-in method name, a TOML file
    describing an external program (:mod:`~vehiclemag.estimation.calibration.external`),
    ``module:Name`` / ``file.py:Name`` (a Calibrator class or instance, or a fit function),
    or the name of an entry point in the group ``vehiclemag.calibrators``.
    """
    if isinstance(spec, Calibrator):
        return spec
    if callable(spec) and not isinstance(spec, str):
        return _from_object(spec, getattr(spec, "__name__", "function"))
    if not isinstance(spec, str) or not spec.strip():
        raise InputError(f"--calibrator: expected a name, module:Name or a TOML file, got {spec!r}")
    spec = spec.strip()
    from vehiclemag.evaluation.evaluate import METHODS, make_calibrator

    if spec in METHODS:
        return make_calibrator(spec)
    if spec.endswith(".toml"):
        from .external import ExternalCalibrator

        return ExternalCalibrator.from_toml(spec)
    if ":" in spec:
        return _from_object(_import_target(spec), spec)
    eps = [ep for ep in importlib.metadata.entry_points(group=ENTRY_POINT_GROUP) if ep.name == spec]
    if eps:
        try:
            obj = eps[0].load()
        except Exception as err:
            raise InputError(f"--calibrator {spec!r}: loading entry point {eps[0].value} failed: {err}") from err
        return _from_object(obj, spec)
    raise InputError(f"--calibrator {spec!r}: not a built-in method ({', '.join(METHODS)}), not a .toml "
                     f"file, not module:Name, and no entry point {spec!r} in group {ENTRY_POINT_GROUP}")

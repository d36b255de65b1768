"""The calibrator contract, checked: :func:`check_calibrator` (compare scikit-learn's
``check_estimator``).

It runs a calibrator on small synthetic data sets with known parameters (a level drive in
circles with GNSS course, gyroscope and the Earth-field model; for 3D fits a phone turned
through many orientations) and on degenerate ones, and verifies:

* configuration: ``get_params`` returns the keyword-only ``__init__`` arguments and a
  calibrator rebuilt from them (``clone``) has the same configuration and gives the same
  result on the same data (fits are deterministic);
* ``fit`` returns ``self`` and sets ``result_``, a :class:`.result.CalibrationResult` whose
  ``params`` are JSON-serializable;
* the tags are valid and agree with the result: the declared output frame, a plane for a
  planar fit and none for a 3D one, a rotation ``R_body_from_sensor`` for level-frame
  output, per-sample estimates for a causal one; a usable result applies to readings and
  gives finite vectors, a refused one has a reason and refuses to apply;
* refusals: without an input the tags say it needs (GNSS, gyroscope, Earth-field model)
  and on degenerate data (all readings equal; a few samples) it refuses with a reason or
  raises :class:`vehiclemag.errors.InputError` with a message, never another exception.

A user's calibrator passes it by subclassing :class:`.base.Calibrator`, declaring its
tags and filling the typed fields of its results.
"""

from __future__ import annotations

import json
from dataclasses import replace

import numpy as np
from scipy.spatial.transform import Rotation

from vehiclemag.errors import InputError, VehiclemagError

from .base import Calibrator, CalibratorTags
from .data import CalibrationData
from .result import CalibrationRefusedError, CalibrationResult

B_TOTAL_T, INCLINATION_RAD, DECLINATION_RAD = 50e-6, np.radians(60.0), np.radians(4.0)


class CalibratorCheckError(VehiclemagError, AssertionError):
    """A calibrator broke the contract; the message lists every failed check."""


def _distortion(rng):
    w = np.eye(3) + 0.08 * rng.standard_normal((3, 3))
    return 0.5 * (w + w.T), rng.uniform(-30e-6, 30e-6, 3)


def level_drive_data(*, n: int = 6000, rate_hz: float = 50.0, seed: int = 0,
                     calibrated: bool = False) -> CalibrationData:
    """A level drive in circles (yaw rate 0.3 ± 0.15 rad/s, 10 m/s) with a mounted, distorted phone:
    readings, gravity, accelerometer, gyroscope, GNSS course (0.5° sigma) and the Earth-field model.
    The yaw rate varies so that a gyroscope's scale error and rate bias are separable.
    ``calibrated``: no distortion (what a phone OS's calibrated field would be)."""
    from .gnss_aided import earth_field_level_T

    rng = np.random.default_rng(seed)
    t = np.arange(n) / rate_hz
    period = 40.0
    yaw_rate = 0.3 + 0.15 * np.sin(2 * np.pi * t / period)
    psi = np.mod(0.4 + 0.3 * t + 0.15 * period / (2 * np.pi) * (1 - np.cos(2 * np.pi * t / period)), 2 * np.pi)
    R_bp = Rotation.from_euler("zyx", [25.0, 2.0, -3.0], degrees=True).as_matrix()  # phone -> body
    b_body = earth_field_level_T(psi, B_TOTAL_T, INCLINATION_RAD, DECLINATION_RAD)
    W, c = _distortion(rng)
    if calibrated:
        W, c = np.eye(3), np.zeros(3)
    b = (b_body @ R_bp) @ W.T + c + 0.1e-6 * rng.standard_normal((n, 3))
    down = np.array([0.0, 0.0, -1.0]) @ R_bp
    w_body = np.column_stack([np.zeros(n), np.zeros(n), -yaw_rate])  # heading clockwise, z up
    w_phone = w_body @ R_bp + 1e-4 * rng.standard_normal((n, 3))
    return CalibrationData(t_s=t, b_T=b, gravity_dir=np.tile(down, (n, 1)), f_mps2=np.tile(-9.81 * down, (n, 1)),
                           gyro_radps=w_phone, course_rad=psi, course_sigma_rad=np.full(n, np.radians(0.5)),
                           speed_mps=np.full(n, 10.0), b_earth_total_T=B_TOTAL_T, inclination_rad=INCLINATION_RAD,
                           declination_rad=DECLINATION_RAD)


def tumble_data(*, n: int = 2000, seed: int = 0) -> CalibrationData:
    """A phone turned through random orientations (no GNSS, no gyroscope): a 3D ellipsoid."""
    rng = np.random.default_rng(seed)
    R = Rotation.random(n, random_state=seed)
    bh = B_TOTAL_T * np.cos(INCLINATION_RAD)
    b_world = np.array([bh * np.sin(DECLINATION_RAD), bh * np.cos(DECLINATION_RAD),
                        -B_TOTAL_T * np.sin(INCLINATION_RAD)])
    W, c = _distortion(rng)
    b = R.inv().apply(b_world) @ W.T + c + 0.1e-6 * rng.standard_normal((n, 3))
    return CalibrationData(t_s=np.arange(n) / 50.0, b_T=b, gravity_dir=R.inv().apply([0.0, 0.0, -1.0]),
                           b_earth_total_T=B_TOTAL_T, inclination_rad=INCLINATION_RAD,
                           declination_rad=DECLINATION_RAD)


def _same(a, b) -> bool:
    try:
        return bool(np.array_equal(np.asarray(a), np.asarray(b), equal_nan=True))
    except (TypeError, ValueError):
        return repr(a) == repr(b)


def _json_default(obj):
    if isinstance(obj, (np.ndarray, np.generic)):  # arrays and numpy scalars
        return obj.tolist()
    raise TypeError(f"{type(obj).__name__} is not JSON-serializable")


class _Checker:
    def __init__(self, calibrator: Calibrator):
        self.cal = calibrator
        self.label = type(calibrator).__name__
        self.failures: list[str] = []

    def fail(self, msg: str) -> None:
        self.failures.append(msg)

    def fit(self, cal: Calibrator, data: CalibrationData, what: str):
        """``cal.fit(data)``: the calibrator, or None after recording a failure."""
        try:
            out = cal.fit(data)
        except InputError as err:
            if not str(err):
                self.fail(f"{what}: InputError without a message")
            return None
        except Exception as err:  # noqa: BLE001 -- the point is to catch what a fit must not raise
            self.fail(f"{what}: fit raised {type(err).__name__}: {err}")
            return None
        if out is not cal:
            self.fail(f"{what}: fit did not return self")
            return None
        if not isinstance(getattr(cal, "result_", None), CalibrationResult):
            self.fail(f"{what}: fit did not set result_ to a CalibrationResult")
            return None
        return cal

    def params(self) -> None:
        cal = self.cal
        names = cal._param_names()
        got = cal.get_params()
        if list(got) != names:
            self.fail(f"get_params keys {list(got)} are not the keyword-only __init__ arguments {names}")
        try:
            twin = cal.clone()
        except Exception as err:  # noqa: BLE001
            self.fail(f"clone (type(c)(**c.get_params())) raised {type(err).__name__}: {err}")
            return
        if type(twin) is not type(cal) or twin is cal:
            self.fail("clone did not give a new calibrator of the same class")
        bad = [k for k, v in twin.get_params().items() if not _same(v, got.get(k))]
        if bad:
            self.fail(f"parameters {bad} do not round-trip through __init__")
        repr(cal)

    def tags(self) -> CalibratorTags | None:
        try:
            tags = self.cal.tags()
        except Exception as err:  # noqa: BLE001
            self.fail(f"tags() raised {type(err).__name__}: {err}")
            return None
        if not isinstance(tags, CalibratorTags):
            self.fail(f"tags() returned {type(tags).__name__}, not CalibratorTags")
            return None
        if (tags.output_frame == "body_level") != (tags.geometry == "level"):
            self.fail(f"geometry {tags.geometry!r} and output frame {tags.output_frame!r} disagree "
                      "(level-frame output is the 'level' geometry)")
        if tags.crlb_param_set == "affine" and tags.heading_reference is None:
            self.fail("an 'affine' bound needs a heading_reference (gnss_course or gyro)")
        return tags

    def result_agrees(self, tags: CalibratorTags, cal: Calibrator, data: CalibrationData, what: str) -> None:
        r = cal.result_
        try:
            json.dumps(r.params, default=_json_default, allow_nan=True)
        except (TypeError, ValueError) as err:
            self.fail(f"{what}: result params are not JSON-serializable ({err})")
        if r.output_frame != tags.output_frame:
            self.fail(f"{what}: output frame {r.output_frame!r}, tags say {tags.output_frame!r}")
        if not r.usable:
            if not r.reason:
                self.fail(f"{what}: a refusal without a reason")
            try:
                r.apply(data.b_T[:2])
                self.fail(f"{what}: a refused result applied without CalibrationRefusedError")
            except CalibrationRefusedError:
                pass
            self.fail(f"{what}: refused clean data it declares to handle ({r.reason})")
            return
        if tags.geometry == "planar" and r.plane_axes is None:
            self.fail(f"{what}: tagged planar but the result has no plane_axes")
        if tags.geometry in ("3d", "level") and r.plane_axes is not None and tags.output_frame == "sensor":
            self.fail(f"{what}: tagged {tags.geometry} but the result has plane_axes {r.plane_axes}")
        if tags.output_frame == "body_level":
            R = r.R_body_from_sensor
            if R is None:
                self.fail(f"{what}: level-frame output without R_body_from_sensor")
            elif not (np.allclose(R @ R.T, np.eye(3), atol=1e-9) and np.linalg.det(R) > 0):
                self.fail(f"{what}: R_body_from_sensor is not a rotation")
        elif r.R_body_from_sensor is not None:
            self.fail(f"{what}: sensor-frame output with an R_body_from_sensor")
        m = r.apply(data.b_T)
        if m.shape != data.b_T.shape or not np.isfinite(m).all():
            self.fail(f"{what}: apply gave shape {m.shape} or non-finite values")
        if tags.causal:
            est = getattr(cal, "estimates_before", None)
            if est is None:
                self.fail(f"{what}: tagged causal but has no estimates_before()")
            else:
                e = est()
                if len(e.t_s) != data.n or len(e.valid) != data.n or not e.valid.any():
                    self.fail(f"{what}: estimates_before() does not give an estimate per sample")
                elif e.apply(data.b_T).shape != data.b_T.shape:
                    self.fail(f"{what}: the causal estimates do not apply to the readings")

    def deterministic(self, cal: Calibrator, data: CalibrationData, what: str) -> None:
        twin = self.fit(self.cal.clone(), data, what + " (clone)")
        if twin is None:
            return
        a, b = cal.result_, twin.result_
        if a.status != b.status or not _same(a.soft_iron_inv, b.soft_iron_inv) or not _same(a.hard_iron_T,
                                                                                             b.hard_iron_T):
            self.fail(f"{what}: a clone fitted on the same data gave a different result")

    def refuses(self, data: CalibrationData, what: str) -> None:
        cal = self.fit(self.cal.clone(), data, what)
        if cal is None:
            return
        r = cal.result_
        if r.usable:
            self.fail(f"{what}: did not refuse (status {r.status})")
        elif not r.reason:
            self.fail(f"{what}: a refusal without a reason")


def check_calibrator(calibrator: Calibrator, *, seed: int = 0) -> None:
    """Check ``calibrator`` against the contract (module docstring); raises
    :class:`CalibratorCheckError` listing every failure, returns None when it passes."""
    if not isinstance(calibrator, Calibrator):
        raise InputError(f"check_calibrator: expected a Calibrator, got {type(calibrator).__name__}")
    ck = _Checker(calibrator)
    ck.params()
    tags = ck.tags()
    if tags is not None:
        data = (level_drive_data(seed=seed, calibrated=True) if tags.input_calibrated else
                tumble_data(seed=seed) if tags.geometry == "3d" else level_drive_data(seed=seed))
        what = "on " + ("3D tumble data" if tags.geometry == "3d" else "a level drive")
        cal = ck.fit(calibrator.clone(), data, what)
        if cal is not None:
            ck.result_agrees(tags, cal, data, what)
            ck.deterministic(cal, data, what)
        level = level_drive_data(seed=seed, calibrated=tags.input_calibrated)
        needs = {"needs_gnss": dict(course_rad=None, course_sigma_rad=None, speed_mps=None),
                 "needs_gyro": dict(gyro_radps=None),
                 "needs_earth_model": dict(b_earth_total_T=None, inclination_rad=None, declination_rad=None)}
        for tag, drop in needs.items():
            if getattr(tags, tag):
                ck.refuses(replace(level if tags.geometry != "3d" else data, **drop),
                           f"without the input it {tag.replace('_', ' ')}")
        n = 300
        flat = replace(level.slice(slice(0, n)), b_T=np.tile(level.b_T[0], (n, 1)))
        ck.refuses(flat, "on readings that never change")
        ck.refuses(level.slice(slice(0, 4)), "on four samples")
    if ck.failures:
        raise CalibratorCheckError(f"{ck.label} breaks the calibrator contract:\n  " + "\n  ".join(ck.failures))

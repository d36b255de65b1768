"""Evaluate every calibrator on a log: calibrate on the first part, score headings on the rest.

``evaluate_log(log, methods="all", train_fraction=0.3)`` -> :class:`Evaluation`
(``.as_dict()`` is the JSON of ``vehiclemag evaluate --json``).

Protocol
--------
* **Split by time.** The log's magnetometer clock is cut at
  ``t0 + train_fraction · (t_end - t0)`` of *valid* time (gaps longer than 20 sample
  intervals, at least 1 s, do not count and are reported; :func:`.train_log.split_time`),
  or, with a separate ``train_log``, at the junction of the two (:mod:`.train_log`):
  every calibrator is fitted on the samples
  before the cut, every score is computed on the samples after it. Nothing derived
  from the test part (not even the gravity low-pass or the mount estimate) enters a
  fit, and nothing is scored on the data it was fitted on. Saturated magnetometer
  samples are left out of both parts.
* **Reference.** A simulated log (with a ``truth`` stream): the true heading at every
  test sample (``reference = "truth"``). A real log: the GNSS course over ground at
  the GNSS fixes of the test part where the speed is at least ``min_speed_mps`` and
  the course 1-sigma at most ``max_course_sigma_deg`` (``reference = "gnss_course"``);
  each such fix is scored against the heading estimate at the nearest magnetometer
  sample (within ``max_match_s``), so ``samples`` is the number of gated fixes scored.
* **Heading** (:func:`vehiclemag.estimation.heading.heading_from_field`): corrected field ->
  body frame with the mount ``R_body_from_phone`` -> level frame by tilt compensation
  -> ``atan2(b_left, b_forward) + declination``. The mount is the log's known one
  (``constants["R_body_from_phone"]``, a simulated log) or, on a real log, estimated
  on the training part with :func:`vehiclemag.io.orientation.estimate_mount_orientation`
  (reported in :attr:`Evaluation.notes`). Tilt (``tilt="auto"``, default: ``"imu"``
  when the log has a gyroscope): gravity from the accelerometer-and-gyroscope filter of
  :mod:`vehiclemag.estimation.tilt` — the gyroscope carries the body roll and pitch, the
  accelerometer (with the vehicle's own acceleration taken out: longitudinal ``dv/dt``
  from the GNSS speed, lateral ``v · ω_up``) the long-term level; the filter runs
  forward through the whole log (causal: no test sample reaches a training estimate)
  and is smoothed within each part. ``tilt="accelerometer"``: the same specific force
  with the vehicle acceleration removed, and the rest suppressed by a zero-phase
  low-pass (``tilt_tau_s``) on each part separately (no leakage across the
  cut). ``tilt="truth"`` uses the true attitude (simulated logs only); ``tilt="none"``
  assumes the vehicle level. A GNSS-aided result is already in the level vehicle
  frame; its gravity is rotated with the rotation part of its own map.
* **Online estimator.** It runs over the whole log, sample by sample; each test
  sample is corrected with the estimate *before* it (the a-priori estimate after
  all earlier samples), i.e. what a phone would have had at that time. Its
  parameter errors are those of the estimate at the cut.

Metrics per method (µT and degrees at this edge)
------------------------------------------------
heading RMSE / p95 |e| / max |e| over the scored samples; with truth also the
hard-iron error ``‖b̂ - b‖`` and soft-iron error ``‖Ŵ⁻¹ - W⁻¹‖₂ · |B_earth|`` against
the log's true effective parameters (``soft_iron_eff``, the mean of
``hard_iron_eff_T`` over the training part; the circuits' fields and traffic are
disturbances, not parameters). Like is compared with like (:func:`_truth_errors`):

* 3D methods (ellipsoid, magnitude-3d): full 3D offset; soft iron against the
  symmetric polar factor ``P`` of ``W⁻¹ = U P`` (a symmetric fit determines ``W⁻¹``
  only up to the rotation ``U``).
* planar methods (paper, ellipse, online, magnitude-planar): the in-plane block on the
  fit's two sensor axes ``p`` (``⊥`` the third): the readings of a yaw-only drive are
  ``x_p = W_pp b_p + (c_p + W_p⊥ b_⊥)`` with the out-of-plane field ``b_⊥`` constant,
  so the centre that can be estimated is ``c_p + W_p⊥ b̄_⊥`` (``b̄_⊥`` the mean true
  out-of-plane field of the training part) and the shape ``W_pp`` (soft iron: symmetric
  polar factors of the 2x2 inverses). An estimate's own 3x3 map is reduced the same way.
* GNSS-aided (output frame ``body_level``): its map includes the mount, so the truth is
  transformed likewise, ``A = W_eff R_body_from_phoneᵀ``; the observable block is the
  response to the horizontal field ``A[p, :2]`` (compared without polar reduction: the
  rotation is observed) and the centre ``c_p + A[p, 2] b̄_up``.

CRLB: :func:`vehiclemag.estimation.crlb.crlb_heading` for the training geometry (the true in-plane
field of the training samples) and the test headings, the noise from the sensor spec
in the log metadata (white noise plus quantization) or, for a real log, estimated from
the second differences of the training readings, and the parameter set of the method
(``"ellipse"`` for the magnetometer-only methods, ``"affine"`` for GNSS-aided). Each
method's ``crlb_ratio`` = its heading RMSE / the bound. On a real log the geometry is
the method's own corrected training field (GNSS-aided: the model field at the gated
courses). The bound covers noise and parameter estimation only: currents, traffic, bias
drift and tilt errors push the ratio above 1.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np
from scipy.linalg import polar

from vehiclemag.estimation.calibration import (CalibrationData, CalibrationResult, EllipseCalibrator, EllipsoidCalibrator,
                                    GnssAidedCalibrator, GnssAlignedCalibrator, MagnitudeCalibrator,
                                    OnlineCalibrator, PaperCalibrator)
from vehiclemag.estimation.calibration.gnss_aided import gate_course
from vehiclemag.estimation.crlb import crlb_heading
from vehiclemag.errors import InputError
from vehiclemag.frames import wrap_pi
from vehiclemag.estimation.tilt import gravity_from_imu, vehicle_acceleration
from vehiclemag.estimation.heading import gravity_dir_from_specific_force, heading_from_field

#: Method name -> (factory of the calibrator, CRLB parameter set, comparison kind).
_METHODS = {
    "paper": (lambda: PaperCalibrator(), "ellipse", "planar"),
    "ellipse": (lambda: EllipseCalibrator(method="ml"), "ellipse", "planar"),
    "ellipse_algebraic": (lambda: EllipseCalibrator(method="algebraic"), "ellipse", "planar"),
    "ellipsoid": (lambda: EllipsoidCalibrator(model="auto"), "ellipse", "3d"),
    "ellipsoid_eye": (lambda: EllipsoidCalibrator(model="eye"), "ellipse", "3d"),
    "ellipsoid_diag": (lambda: EllipsoidCalibrator(model="diag"), "ellipse", "3d"),
    "ellipsoid_sym": (lambda: EllipsoidCalibrator(model="sym"), "ellipse", "3d"),
    "magnitude": (lambda: MagnitudeCalibrator(), "ellipse", "auto"),
    "gnss_aided": (lambda: GnssAidedCalibrator(), "affine", "body_level"),
    # two-stage: magnitude shape, then the constant rotation from the GNSS course (issue 5, item 7)
    "gnss_aligned": (lambda: GnssAlignedCalibrator(shape="magnitude"), "ellipse+rotation", "body_level"),
    "gnss_aligned_ellipse": (lambda: GnssAlignedCalibrator(shape="ellipse"), "ellipse+rotation", "body_level"),
    # the gyroscope links the sample headings (the shape is a linear fit with known angles:
    # the "affine" bound on the training samples), the GNSS course fixes their offset
    "gyro_aligned": (lambda: GnssAlignedCalibrator(shape="gyro"), "affine+rotation", "body_level"),
    # λ = 0.9999: a memory of 10,000 samples (100 s at 100 Hz). The calibrator's default 0.998
    # (5 s) forgets the calibration loop on the first straight and scores 19° on the fixed drive.
    "online": (lambda: OnlineCalibrator(forgetting=0.9999), "ellipse", "planar"),
}
#: Every method name :func:`evaluate_log` knows.
METHODS = tuple(_METHODS)
#: What ``methods="all"`` runs (the ellipsoid model variants are available by name).
TILT_MODES = ("auto", "imu", "accelerometer", "truth", "none")

DEFAULT_METHODS = ("paper", "ellipse", "ellipse_algebraic", "ellipsoid", "magnitude", "gnss_aided", "gnss_aligned",
                   "gyro_aligned", "online")
#: Keys of one method in :meth:`Evaluation.as_dict` (the ``evaluate --json`` contract).
METRIC_KEYS = ("status", "reason", "heading_rmse_deg", "heading_p95_deg", "heading_max_deg",
               "hard_iron_error_uT", "soft_iron_error_uT", "crlb_heading_rmse_deg", "crlb_ratio")
REFERENCES = ("truth", "gnss_course")


def resolve_methods(methods) -> tuple[str, ...]:
    """``"all"``, a comma-separated string or a sequence of names -> tuple of names (checked)."""
    if methods is None or (isinstance(methods, str) and methods.strip() == "all"):
        return DEFAULT_METHODS
    names = [m.strip() for m in methods.split(",")] if isinstance(methods, str) else list(methods)
    names = [n for n in names if n]
    if not names:
        raise InputError("evaluate: no methods given")
    unknown = [n for n in names if n not in _METHODS]
    if unknown:
        raise InputError(f"evaluate: unknown method(s) {', '.join(unknown)}; known: all, {', '.join(METHODS)}")
    return tuple(dict.fromkeys(names))


def make_calibrator(name: str):
    """A fresh calibrator for a method name of :data:`METHODS`."""
    return _METHODS[resolve_methods([name])[0]][0]()


@dataclass
class MethodEvaluation:
    """Scores of one method (SI inside; ``as_dict`` in degrees / µT)."""

    name: str
    status: str
    reason: str = ""
    heading_rmse_rad: float | None = None
    heading_p95_rad: float | None = None
    heading_max_rad: float | None = None
    hard_iron_error_T: float | None = None
    soft_iron_error_T: float | None = None
    crlb_heading_rmse_rad: float | None = None
    param_set: str = "ellipse"
    n_scored: int = 0
    result: CalibrationResult | None = None
    details: dict = field(default_factory=dict)

    @property
    def crlb_ratio(self) -> float | None:
        if self.heading_rmse_rad is None or not self.crlb_heading_rmse_rad:
            return None
        return self.heading_rmse_rad / self.crlb_heading_rmse_rad

    def as_dict(self) -> dict[str, Any]:
        def deg(v):
            return None if v is None or not np.isfinite(v) else float(np.degrees(v))

        def ut(v):
            return None if v is None or not np.isfinite(v) else float(v * 1e6)

        ratio = self.crlb_ratio
        return {"status": self.status, "reason": self.reason,
                "heading_rmse_deg": deg(self.heading_rmse_rad), "heading_p95_deg": deg(self.heading_p95_rad),
                "heading_max_deg": deg(self.heading_max_rad),
                "hard_iron_error_uT": ut(self.hard_iron_error_T), "soft_iron_error_uT": ut(self.soft_iron_error_T),
                "crlb_heading_rmse_deg": deg(self.crlb_heading_rmse_rad),
                "crlb_ratio": None if ratio is None or not np.isfinite(ratio) else float(ratio)}


@dataclass
class Evaluation:
    """All methods on one log. ``as_dict()`` -> ``{"reference", "samples", "methods": {...}}``."""

    reference: str
    samples: int
    methods: dict
    train_fraction: float
    t_split_s: float
    n_train: int
    n_test: int
    noise_sigma_T: float
    noise_source: str
    mount_source: str
    tilt: str
    notes: list = field(default_factory=list)
    mount_estimate: Any = None
    train_log: bool = False

    def as_dict(self, *, details: bool = False) -> dict[str, Any]:
        out = {"reference": self.reference, "samples": int(self.samples),
               "methods": {n: m.as_dict() for n, m in self.methods.items()}}
        if details:
            out["details"] = _json_clean(self.details())
        return out

    def details(self) -> dict[str, Any]:
        """Everything beside the contract: split, noise, mount, tilt, notes, per-method extras."""
        d = {"train_fraction": self.train_fraction, "t_split_s": self.t_split_s, "n_train": self.n_train,
             "n_test": self.n_test, "noise_sigma_uT": self.noise_sigma_T * 1e6, "noise_source": self.noise_source,
             "mount": self.mount_source, "tilt": self.tilt, "notes": list(self.notes), "methods": {}}
        if self.mount_estimate is not None:
            me = self.mount_estimate
            d["mount_estimate"] = {"status": me.status, "reason": me.reason,
                                   "zyx_deg": np.asarray(me.zyx_deg).tolist(),
                                   "yaw_sigma_deg": me.yaw_sigma_deg, "tilt_sigma_deg": me.tilt_sigma_deg}
        for n, m in self.methods.items():
            r = m.result
            d["methods"][n] = dict(m.details, calibrator=None if r is None else r.method, param_set=m.param_set,
                                   n_scored=m.n_scored,
                                   diagnostics=None if r is None or r.diagnostics is None else r.diagnostics.as_dict())
        return d

    def best(self) -> str | None:
        """Name of the usable method with the lowest heading RMSE."""
        scored = [(m.heading_rmse_rad, n) for n, m in self.methods.items() if m.heading_rmse_rad is not None]
        return min(scored)[1] if scored else None

    def table(self) -> str:
        """A plain-text table for the terminal."""
        head = (f"{'method':<18} {'status':<8} {'RMSE°':>7} {'p95°':>7} {'max°':>7} {'hard µT':>8} "
                f"{'soft µT':>8} {'CRLB°':>7} {'ratio':>6}")
        lines = [f"reference: {self.reference}, {self.samples} samples scored; trained on the first "
                 f"{self.train_fraction:.0%} ({self.n_train} samples, t < {self.t_split_s:.1f} s)"
                 if not self.train_log else f"reference: {self.reference}, {self.samples} samples scored; trained on "
                 f"a separate log ({self.n_train} samples)", head,
                 "-" * len(head)]

        def f(v, w, p=2):
            return f"{'-':>{w}}" if v is None else f"{v:>{w}.{p}f}"

        for n, m in self.methods.items():
            d = m.as_dict()
            lines.append(f"{n:<18} {d['status']:<8} {f(d['heading_rmse_deg'], 7)} {f(d['heading_p95_deg'], 7)} "
                         f"{f(d['heading_max_deg'], 7)} {f(d['hard_iron_error_uT'], 8)} "
                         f"{f(d['soft_iron_error_uT'], 8)} {f(d['crlb_heading_rmse_deg'], 7)} "
                         f"{f(d['crlb_ratio'], 6)}")
        for n, m in self.methods.items():
            if m.reason:
                lines.append(f"  {n}: {m.status}: {m.reason}")
        lines += [f"note: {x}" for x in self.notes]
        return "\n".join(lines)


# ---------------------------------------------------------------------------- helpers
def _json_clean(obj):
    """Plain JSON types; non-finite floats -> None."""
    if isinstance(obj, dict):
        return {str(k): _json_clean(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_json_clean(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return _json_clean(obj.tolist())
    if isinstance(obj, (np.generic,)):
        obj = obj.item()
    if isinstance(obj, float) and not np.isfinite(obj):
        return None
    return obj


def noise_sigma_from_metadata(log) -> float | None:
    """Per-axis magnetometer noise [T] from the sensor spec in the log metadata
    (white noise at the log's rate plus quantization ``q²/12``), or None."""
    cfg = log.metadata.get("config", {}) if isinstance(log.metadata, dict) else {}
    spec = cfg.get("sensors", {}).get("magnetometer") if isinstance(cfg.get("sensors"), dict) else None
    rate = cfg.get("rate_hz")
    if not spec or not rate or spec.get("noise_density_T_rtHz") is None:
        return None
    nd = np.asarray(spec["noise_density_T_rtHz"], float)
    q = float(spec.get("resolution_T") or 0.0)
    var = float(np.mean(nd**2)) * float(rate) / 2.0 + q * q / 12.0
    return float(np.sqrt(var))


def noise_sigma_from_readings(b_T) -> float:
    """Per-axis white noise [T] estimated from second differences (``Var Δ²x = 6σ²`` for
    white noise; the slow signal cancels), median-based (robust to steps), mean over axes."""
    b = np.asarray(b_T, float)
    if len(b) < 5:
        return float("nan")
    d2 = np.diff(b, 2, axis=0)
    mad = np.median(np.abs(d2 - np.median(d2, axis=0)), axis=0) * 1.4826
    return float(np.sqrt(np.mean(mad**2) / 6.0))


def earth_model_for(log) -> tuple[dict, str | None]:
    """IGRF-14 figures (``b_earth_total_T``, ``inclination_rad``, ``declination_rad``) at the
    median GNSS fix of a log without an Earth-field model, on the date of ``metadata["t0_utc"]``
    (else today); ({}, note) when the log has no positions."""
    import datetime as dt

    from vehiclemag.sensing.earth_field import igrf

    g = log.gnss
    if g is None or "lon_deg" not in g or "lat_deg" not in g:
        return {}, "no Earth-field model and no GNSS position: model-based methods refuse"
    lon, lat = np.asarray(g["lon_deg"], float), np.asarray(g["lat_deg"], float)
    ok = np.isfinite(lon) & np.isfinite(lat)
    if not ok.any():
        return {}, "no Earth-field model and no GNSS fix: model-based methods refuse"
    alt = np.asarray(g["alt_m"], float)[ok] if "alt_m" in g else np.zeros(int(ok.sum()))
    alt = float(np.nanmedian(alt)) if np.isfinite(alt).any() else 0.0
    t0 = log.metadata.get("t0_utc")
    try:
        date = dt.datetime.fromisoformat(str(t0)).date() if t0 else dt.date.today()
    except ValueError:
        date = dt.date.today()
    ef = igrf(float(np.median(lon[ok])), float(np.median(lat[ok])), alt, date)
    kw = {"b_earth_total_T": float(np.mean(ef.total_T)), "inclination_rad": float(np.mean(ef.inclination_rad)),
          "declination_rad": float(np.mean(ef.declination_rad))}
    return kw, (f"Earth-field model: IGRF-14 at the median GNSS fix on {date} (|B| {kw['b_earth_total_T'] * 1e6:.1f} µT, "
                f"I {np.degrees(kw['inclination_rad']):.1f}°, D {np.degrees(kw['declination_rad']):.1f}°)")


def _body_acceleration(data: CalibrationData, R_bp) -> np.ndarray | None:
    """Vehicle acceleration in the phone frame (N, 3) [m/s²] from GNSS speed and gyro yaw rate
    (:func:`vehiclemag.estimation.tilt.vehicle_acceleration`; zero where there is no GNSS
    speed), or None without GNSS speed."""
    a = vehicle_acceleration(data.t_s, data.speed_mps, data.gyro_radps, R_bp)
    return None if a is None else np.nan_to_num(a, nan=0.0)


def gravity_for(data: CalibrationData, R_bp, *, tilt: str, tau_s: float, truth_gravity=None):
    """Gravity direction (N, 3, down) in the phone frame for one part of the log, or None
    (``tilt`` "accelerometer", "truth" or "none"; the IMU filter runs over both parts at
    once, see :func:`gravity_parts`)."""
    if tilt == "none":
        return None
    if tilt == "truth":
        return truth_gravity
    if data.f_mps2 is None:
        return None
    a = _body_acceleration(data, R_bp) if R_bp is not None else None
    return gravity_dir_from_specific_force(data.t_s, data.f_mps2, tau_s=tau_s, a_sensor_mps2=a)


def resolve_tilt(tilt: str, data: CalibrationData) -> str:
    """``"auto"`` -> ``"imu"`` when the log has accelerometer and gyroscope, else ``"accelerometer"``
    (``tilt`` one of :data:`TILT_MODES`, checked by the caller)."""
    if tilt == "auto":
        return "imu" if data.f_mps2 is not None and data.gyro_radps is not None else "accelerometer"
    if tilt == "imu" and (data.f_mps2 is None or data.gyro_radps is None):
        raise InputError("evaluate: tilt='imu' needs accelerometer and gyroscope streams")
    return tilt


def gravity_parts(data: CalibrationData, train_mask, R_bp, *, tilt: str, tau_s: float, truth=None):
    """Gravity (down, phone frame) on the training and the test part, and a description.

    ``tilt="imu"``: :func:`vehiclemag.estimation.tilt.gravity_from_imu` over the whole log,
    causal across the cut and smoothed within each part (nothing from the test part
    reaches a training estimate). Otherwise :func:`gravity_for` on each part separately.
    ``truth``: the true gravity (train, test) for ``tilt="truth"``."""
    train_mask = np.asarray(train_mask, bool)
    if tilt == "imu":
        n_train = int(train_mask.sum())
        if not (train_mask[:n_train].all() and not train_mask[n_train:].any()):
            raise InputError("evaluate: the training part must be the first samples of the log")
        est = gravity_from_imu(data.t_s, data.f_mps2, data.gyro_radps, R_bp, speed_mps=data.speed_mps,
                               course_rad=data.course_rad, parts=[n_train])
        desc = est.description
        if data.speed_mps is None:
            desc += " (no GNSS speed: vehicle acceleration unknown, measurement noise inflated)"
        return est.gravity_dir[:n_train], est.gravity_dir[n_train:], desc
    train, test = data.slice(train_mask), data.slice(~train_mask)
    tg_train, tg_test = truth if truth is not None else (None, None)
    g_train = gravity_for(train, R_bp, tilt=tilt, tau_s=tau_s, truth_gravity=tg_train)
    g_test = gravity_for(test, R_bp, tilt=tilt, tau_s=tau_s, truth_gravity=tg_test)
    desc = {"accelerometer": f"accelerometer, GNSS/gyro vehicle acceleration removed, low-pass "
                             f"tau {tau_s:g} s", "truth": "true attitude", "none": "level"}[tilt]
    if tilt == "accelerometer" and data.speed_mps is None:
        desc = f"accelerometer, low-pass tau {tau_s:g} s (no GNSS speed to remove accelerations)"
    return g_train, g_test, desc


def complete_vertical(result: CalibrationResult, train: CalibrationData, gravity_train) -> CalibrationResult:
    """A 2D result with its out-of-plane sensor axis completed for tilt compensation.

    A 2D method passes its third sensor axis through uncorrected (unit gain, zero offset),
    so the vertical channel carries its raw hard iron (tens of µT); tilt compensation would
    mix that into the horizontal field. The completion sets that axis' offset so that the
    mean corrected field along it over the training part equals the model's vertical field
    projected on it, ``B sin I · ĝ_q`` (ĝ the mean gravity direction, down; the horizontal
    field averages out over the headings of a calibration drive). Unit gain is kept.
    Returns ``result`` unchanged when the model or gravity is missing or the result is not 2D.
    """
    from dataclasses import replace

    axes = result.params.get("plane_axes")
    if (axes is None or gravity_train is None or train.b_earth_total_T is None or train.inclination_rad is None
            or not result.usable or result.output_frame != "sensor"):
        return result
    q = [k for k in range(3) if k not in tuple(axes)][0]
    S = np.asarray(result.soft_iron_inv, float)
    c = np.array(result.hard_iron_T, float)
    if S[q, q] != 1.0 or c[q] != 0.0 or np.any(S[q, list(axes)] != 0):
        return result
    g = np.asarray(gravity_train, float).mean(axis=0)
    g /= np.linalg.norm(g)
    c[q] = float(train.b_T[:, q].mean() - train.b_earth_total_T * np.sin(train.inclination_rad) * g[q])
    return replace(result, hard_iron_T=c, params=dict(result.params, vertical_completed=True))


def _headings(result: CalibrationResult, b_T, R_bp, gravity, declination):
    m = result.apply(b_T)
    if result.output_frame == "body_level":
        u = result.params.get("R_body_from_sensor_est")
        g = None if gravity is None or u is None else gravity @ np.asarray(u).T
        return heading_from_field(m, gravity_dir_sensor=g, declination_rad=declination)
    return heading_from_field(m, R_body_from_sensor=R_bp, gravity_dir_sensor=gravity, declination_rad=declination)


def _stats(err):
    a = np.abs(err)
    return float(np.sqrt(np.mean(err**2))), float(np.percentile(a, 95)), float(a.max())


def _sym_factor(m_inv):
    """Symmetric polar factor P of ``m_inv = U P``."""
    return polar(np.asarray(m_inv, float), side="right")[1]


def _plane_axes(result: CalibrationResult, b_T):
    if "plane_axes" in result.params:
        return tuple(int(a) for a in result.params["plane_axes"])
    from vehiclemag.estimation.calibration.diagnostics import plane_axes_from_spread

    return plane_axes_from_spread(b_T)


def _truth_errors(kind, result: CalibrationResult, axes, truth: dict):
    """(hard-iron error [T], soft-iron error [T]) of a usable result (see module docstring)."""
    W = truth["W_eff"]
    c = truth["c"]
    btot = truth["b_total_T"]
    S = np.asarray(result.soft_iron_inv, float)
    ch = np.asarray(result.hard_iron_T, float)
    if kind == "3d":
        return float(np.linalg.norm(ch - c)), float(np.linalg.norm(S - _sym_factor(np.linalg.inv(W)), 2) * btot)
    p = list(axes)
    q = [k for k in range(3) if k not in axes][0]
    if kind == "body_level":
        A = W @ truth["R_bp"].T
        Ah = np.linalg.inv(S)
        c_true = c[p] + A[p, 2] * truth["b_up_mean_T"]
        c_est = ch[p] + Ah[p, 2] * truth["b_up_mean_T"]
        s_true = np.linalg.inv(A[np.ix_(p, [0, 1])])
        s_est = np.linalg.inv(Ah[np.ix_(p, [0, 1])])
        return float(np.linalg.norm(c_est - c_true)), float(np.linalg.norm(s_est - s_true, 2) * btot)
    bq = truth["b_perp_mean_T"][q]
    Wh = np.linalg.inv(S)
    c_true = c[p] + W[p, q] * bq
    c_est = ch[p] + Wh[p, q] * bq
    s_true = _sym_factor(np.linalg.inv(W[np.ix_(p, p)]))
    s_est = _sym_factor(np.linalg.inv(Wh[np.ix_(p, p)]))
    scale = 1.0
    if result.method == "paper":  # no absolute scale: least-squares scale onto the truth (metrics.soft_iron_error_uT)
        scale = float(np.sum(s_est * s_true) / np.sum(s_est * s_est))
    return float(np.linalg.norm(c_est - c_true)), float(np.linalg.norm(scale * s_est - s_true, 2) * btot)


def _online_states(cal: OnlineCalibrator, data: CalibrationData, radius_T):
    """Per-sample a-priori 2D inverse soft iron (N, 2, 2) and centre (N, 2) from the RLS trajectory;
    NaN where the estimate is not an ellipse yet."""
    th = np.asarray(cal.trajectory_["theta"], float)
    prior = np.vstack([np.full((1, 5), np.nan), th[:-1]])  # estimate before each sample
    b, cc = prior[:, 0], prior[:, 1]
    d, e, f = prior[:, 2], prior[:, 3], prior[:, 4]
    unit = cal.unit_T_
    n = len(prior)
    cen = np.full((n, 2), np.nan)
    sinv = np.full((n, 2, 2), np.nan)
    with np.errstate(all="ignore"):
        det4 = 4 * cc - b * b
        ok = np.isfinite(det4) & (det4 > 0)
        cx = (b * e - 2 * cc * d) / det4
        cy = (b * d - 2 * e) / det4
        k = -(cx * cx + b * cx * cy + cc * cy * cy + d * cx + e * cy + f)
        q = np.stack([np.stack([np.ones(n), b / 2], -1), np.stack([b / 2, cc], -1)], -2)
        m = q / k[:, None, None]
        tr = m[:, 0, 0] + m[:, 1, 1]
        dt = m[:, 0, 0] * m[:, 1, 1] - m[:, 0, 1] ** 2
        ok &= (k > 0) & (dt > 0) & (tr > 0)
        sd = np.sqrt(dt)
        root = (m + sd[:, None, None] * np.eye(2)) / np.sqrt(tr + 2 * sd)[:, None, None]  # sqrtm of 2x2 SPD
    cen[ok] = np.stack([cx, cy], -1)[ok] * unit
    sinv[ok] = root[ok] * (radius_T / unit)
    return cen, sinv


# ---------------------------------------------------------------------------- main
def evaluate_log(log, methods="all", train_fraction: float = 0.3, *, tilt: str = "auto",
                 tilt_tau_s: float = 5.0, mount=None, min_speed_mps: float = 5.0,
                 max_course_sigma_deg: float = 3.0, max_match_s: float = 0.05,
                 noise_sigma_T: float | None = None, train_log=None) -> Evaluation:
    """Calibrate each method on the first ``train_fraction`` of ``log`` (by time), score on the rest.

    log : :class:`~vehiclemag.sensing.sensor_log.SensorLog` (simulated with truth, or a real log).
    methods : ``"all"`` (:data:`DEFAULT_METHODS`), a comma-separated string or a list of
        :data:`METHODS`.
    train_fraction : share of the log's duration used for calibration, in (0, 1).
    tilt : ``"auto"`` (default: ``"imu"`` with a gyroscope, else ``"accelerometer"``),
        ``"imu"``, ``"accelerometer"``, ``"truth"`` (simulated logs) or ``"none"``.
    tilt_tau_s : time constant of the gravity low-pass of ``tilt="accelerometer"`` [s].
    mount : ``R_body_from_phone`` (3, 3) to use; default the log's known mount or, on a
        real log, the estimate on the training part.
    min_speed_mps, max_course_sigma_deg : gates of the GNSS-course reference (real logs).
    max_match_s : largest gap between a GNSS fix and the magnetometer sample scored against it.
    noise_sigma_T : magnetometer noise for the CRLB [T]; default from the metadata or the data.
    train_log : a separate :class:`SensorLog` to calibrate on (same mount); then every method is
        fitted on all of it and scored on all of ``log`` (:mod:`.train_log`), and
        ``train_fraction`` is not used.

    Refused methods are reported with their status and reason and null metrics.
    """
    names = resolve_methods(methods)
    if not 0.0 < float(train_fraction) < 1.0:
        raise InputError(f"evaluate: train_fraction {train_fraction!r} must be in (0, 1)")
    if tilt not in TILT_MODES:
        raise InputError(f"evaluate: tilt {tilt!r} not in {', '.join(TILT_MODES)}")
    has_truth = log.truth is not None and "heading_rad" in log.truth
    if tilt == "truth" and not has_truth:
        raise InputError("evaluate: tilt='truth' needs a simulated log (truth stream)")
    notes = []
    t_cut = None
    if train_log is not None:
        from .train_log import join_for_training

        log, t_cut, join_notes = join_for_training(train_log, log)
        notes += join_notes
    from vehiclemag.sensing.gnss_course import with_course_sigma

    log, sigma_note = with_course_sigma(log)
    if sigma_note:
        notes.append(sigma_note)

    model_kw = {}
    if not log.metadata.get("earth_field"):
        model_kw, note = earth_model_for(log)
        if note:
            notes.append(note)
    data_all = log.to_calibration_data(drop_saturated=False, use_truth_attitude=tilt == "truth", **model_kw)
    keep = np.ones(data_all.n, bool)
    if "saturated" in log.mag:
        keep &= ~np.asarray(log.mag["saturated"], bool)
    idx_all = np.flatnonzero(keep)
    if len(idx_all) < 20:
        raise InputError(f"evaluate: only {len(idx_all)} unsaturated magnetometer samples")
    data = data_all.slice(keep)
    t = data.t_s
    if t_cut is not None:
        t_split = float(t_cut)
    else:
        from .train_log import split_time

        t_split, gaps = split_time(t, train_fraction)
        if gaps:
            longest = max(gaps, key=lambda g: g[1])
            notes.append(f"{len(gaps)} gap(s) in the magnetometer clock, {sum(g[1] for g in gaps):.0f} s in all "
                         f"(longest {longest[1]:.0f} s at t = {longest[0]:.0f} s): not counted in the split")
    train_mask = t < t_split
    test_mask = ~train_mask
    if train_mask.sum() < 10 or test_mask.sum() < 10:
        raise InputError(f"evaluate: too few samples on one side of the split at t = {t_split:.1f} s "
                         f"({int(train_mask.sum())} training, {int(test_mask.sum())} scored)")
    train, test = data.slice(train_mask), data.slice(test_mask)
    if keep.sum() < len(keep):
        notes.append(f"{len(keep) - int(keep.sum())} saturated magnetometer samples left out")
    if data.declination_rad is None:
        notes.append("no declination in the log: headings are magnetic (declination 0)")
    decl = float(data.declination_rad or 0.0)

    # ---- mount
    mount_est = None
    if mount is not None:
        R_bp, mount_source = np.asarray(mount, float), "given"
    elif "R_body_from_phone" in log.constants:
        R_bp, mount_source = np.asarray(log.constants["R_body_from_phone"], float), "known (log constants)"
    else:
        from vehiclemag.io.orientation import estimate_mount_orientation

        mount_est = estimate_mount_orientation(log, (float(log.mag.t_s[0]) - 1.0, t_split))
        if mount_est.usable:
            R_bp = np.asarray(mount_est.R_body_from_phone, float)
            mount_source = "estimated on the training part (io.orientation)"
            notes.append("mount orientation unknown: estimated on the training part with "
                         f"io.orientation (z-y-x {np.round(mount_est.zyx_deg, 1).tolist()} deg, "
                         f"yaw sigma {mount_est.yaw_sigma_deg:.1f} deg)")
        else:
            R_bp = np.eye(3)
            mount_source = "identity (estimate refused)"
            notes.append(f"mount orientation unknown and its estimate refused ({mount_est.reason}); "
                         "the identity is used: magnetometer-only headings carry the unknown mount yaw")

    # ---- gravity per part
    tilt = resolve_tilt(tilt, data)
    truth_g = (train.gravity_dir, test.gravity_dir) if tilt == "truth" else None
    g_train, g_test, tilt_desc = gravity_parts(data, train_mask, R_bp, tilt=tilt, tau_s=tilt_tau_s, truth=truth_g)
    if tilt in ("accelerometer", "imu") and g_test is None:
        notes.append("no accelerometer: headings assume a level vehicle")
    # the fits get the same gravity (the accelerometer's, vehicle acceleration removed, unless the
    # true attitude is used); tilt="none" only makes the headings assume a level vehicle
    g_fit = g_train if g_train is not None else gravity_for(train, R_bp, tilt="accelerometer", tau_s=tilt_tau_s)
    if g_fit is not None and train.gravity_dir is None:
        from dataclasses import replace

        train = replace(train, gravity_dir=g_fit)

    # ---- reference on the test part
    if has_truth:
        reference = "truth"
        t_idx = idx_all[test_mask]
        psi_ref = np.asarray(log.truth["heading_rad"], float)[t_idx]
        score_rows = np.arange(test.n)
    else:
        if log.gnss is None or "course_rad" not in log.gnss:
            raise InputError("evaluate: a log without truth needs GNSS course as the reference")
        reference = "gnss_course"
        g = log.gnss
        gt = np.asarray(g.t_s, float)
        sig = np.asarray(g["course_sigma_rad"], float) if "course_sigma_rad" in g else np.zeros(len(gt))
        ok = gate_course(g["course_rad"], sig, g["speed_mps"], min_speed_mps=min_speed_mps,
                         max_course_sigma_rad=np.radians(max_course_sigma_deg))
        if "fix" in g:
            ok &= np.asarray(g["fix"], bool)
        ok &= gt >= t_split
        j = np.clip(np.searchsorted(test.t_s, gt), 1, test.n - 1)
        nearest = np.where(np.abs(test.t_s[j - 1] - gt) <= np.abs(test.t_s[j] - gt), j - 1, j)
        ok &= np.abs(test.t_s[nearest] - gt) <= max_match_s
        score_rows = nearest[ok]
        psi_ref = np.asarray(g["course_rad"], float)[ok]
        notes.append(f"reference: GNSS course at {int(ok.sum())} test fixes with speed >= {min_speed_mps:g} m/s "
                     f"and course sigma <= {max_course_sigma_deg:g} deg")
    n_scored = int(len(score_rows))

    # ---- noise
    if noise_sigma_T is not None:
        sigma, noise_source = float(noise_sigma_T), "given"
    else:
        sigma = noise_sigma_from_metadata(log)
        noise_source = "sensor spec (log metadata)"
        if sigma is None:
            sigma, noise_source = noise_sigma_from_readings(train.b_T), "estimated from the training readings"

    # ---- truth parameters
    truth = None
    if has_truth and "soft_iron_eff" in log.constants:
        tr_idx = idx_all[train_mask]
        b_phone = np.asarray(log.truth["b_earth_phone_T"], float)
        b_body = np.asarray(log.truth["b_earth_body_T"], float)
        c_true = np.asarray(log.truth["hard_iron_eff_T"], float)[tr_idx].mean(axis=0)
        if "currents_A" in log.truth and "circuits_eff_T_per_A" in log.constants:
            cur = np.asarray(log.truth["currents_A"], float)[tr_idx] @ np.asarray(log.constants["circuits_eff_T_per_A"])
            c_true = c_true + cur.mean(axis=0)  # the mean circuit field of the training part is an offset too
        truth = {"W_eff": np.asarray(log.constants["soft_iron_eff"], float), "c": c_true,
                 "b_total_T": float(np.linalg.norm(b_phone[tr_idx], axis=1).mean()),
                 "R_bp": R_bp, "b_perp_mean_T": b_phone[tr_idx].mean(axis=0),
                 "b_up_mean_T": float(b_body[tr_idx, 2].mean()),
                 "b_phone_train": b_phone[tr_idx], "b_phone_test": b_phone[idx_all[test_mask]],
                 "b_body_train": b_body[tr_idx], "b_body_test": b_body[idx_all[test_mask]]}
    n_scored_note = None if n_scored else "no test sample can be scored"
    if n_scored_note:
        notes.append(n_scored_note)

    out = {}
    for name in names:
        factory, param_set, kind = _METHODS[name]
        me = MethodEvaluation(name=name, status="refused", param_set=param_set)
        out[name] = me
        cal = factory()
        try:
            if name == "online":
                cal.fit(data)
            else:
                cal.fit(train)
        except (InputError, np.linalg.LinAlgError, ValueError) as err:
            me.reason = f"fit failed: {err}"
            continue
        res = cal.result_
        me.result = res
        me.status, me.reason = res.status, res.reason
        if name != "online" and not res.usable:
            continue
        ck = kind
        if kind == "auto":
            ck = "planar" if res.params.get("form") == "planar" else "3d"
        axes = _plane_axes(res, train.b_T) if ck != "3d" else None
        # headings on the test part
        if name == "online":
            if not hasattr(cal, "trajectory_"):
                continue
            r = data.b_horizontal_model_T or cal.unit_T_
            cen, sinv = _online_states(cal, data, r)
            cen, sinv = cen[test_mask], sinv[test_mask]
            bt = test.b_T.copy()
            p = list(cal.axes_)
            valid = np.isfinite(cen).all(axis=1)
            v = bt[:, p] - np.where(valid[:, None], cen, 0.0)
            corr = np.where(valid[:, None], np.einsum("nij,nj->ni", np.nan_to_num(sinv), v), bt[:, p])
            bt[:, p] = corr
            if g_test is not None and g_train is not None and data.inclination_rad is not None:
                q = [k for k in range(3) if k not in p][0]
                gm = g_train.mean(axis=0) / np.linalg.norm(g_train.mean(axis=0))
                bt[:, q] -= train.b_T[:, q].mean() - data.b_earth_total_T * np.sin(data.inclination_rad) * gm[q]
            psi = heading_from_field(bt, R_body_from_sensor=R_bp, gravity_dir_sensor=g_test, declination_rad=decl)
            me.details["not_an_ellipse_yet_share"] = float(1 - valid.mean())
            me.details["t_converged_s"] = cal.t_converged_s_
            # the estimate at the cut, as a result, for the parameter errors
            k = int(np.searchsorted(data.t_s, t_split))
            cen_all, sinv_all = _online_states(cal, data, r)
            if np.isfinite(cen_all[k]).all():
                from vehiclemag.estimation.calibration.diagnostics import embed_plane

                mm, cc = embed_plane(sinv_all[k], cen_all[k], tuple(p))
                res = CalibrationResult("online-rls", "ok", "", mm, cc, {"plane_axes": tuple(p)})
            else:
                res = None
        else:
            used = complete_vertical(res, train, g_train) if g_test is not None else res
            psi = _headings(used, test.b_T, R_bp, g_test, decl)
        e = wrap_pi(psi[score_rows] - psi_ref)
        if name == "online" and not me.result.usable:
            if len(e):  # the causal scores of a recursion that ends refused: details only
                me.details["causal_heading_rmse_deg"] = float(np.degrees(np.sqrt(np.mean(e**2))))
            continue
        if len(e):
            me.heading_rmse_rad, me.heading_p95_rad, me.heading_max_rad = _stats(e)
            me.details["heading_mean_deg"] = float(np.degrees(np.mean(e)))
        me.n_scored = len(e)
        # parameter errors
        if truth is not None and res is not None and res.usable:
            me.hard_iron_error_T, me.soft_iron_error_T = _truth_errors(ck, res, axes, truth)
        # CRLB
        try:
            me.crlb_heading_rmse_rad = _crlb(name, ck, res if name != "online" else me.result, axes, truth, train,
                                            test, score_rows, sigma, R_bp, g_train, g_test, decl, psi_ref)
        except (np.linalg.LinAlgError, ValueError, InputError) as err:
            me.details["crlb_error"] = str(err)
    return Evaluation(reference=reference, samples=n_scored, methods=out, train_fraction=float(train_fraction),
                      t_split_s=t_split, n_train=train.n, n_test=test.n, noise_sigma_T=float(sigma),
                      noise_source=noise_source, mount_source=mount_source, tilt=tilt_desc, notes=notes,
                      mount_estimate=mount_est, train_log=train_log is not None)


def _rotation_crlb_var(train: CalibrationData, *, min_speed_mps=5.0, max_course_sigma_rad=np.radians(3.0),
                       course_correlation_s=1.0) -> float | None:
    """CRLB variance [rad²] of a constant heading rotation estimated from the GNSS course of the
    training part: each independent course value (one per ``course_correlation_s``) is a
    Gaussian measurement of the heading with its reported sigma, so ``1 / Σ 1/σ_k²``."""
    if train.course_rad is None:
        return None
    use = gate_course(train.course_rad, train.course_sigma_rad, train.speed_mps,
                      min_speed_mps=min_speed_mps, max_course_sigma_rad=max_course_sigma_rad)
    if use.sum() < 2:
        return None
    dt = float(np.median(np.diff(train.t_s)))
    s = np.maximum(np.asarray(train.course_sigma_rad, float)[use], 1e-6)
    info = float(np.sum(dt / course_correlation_s / s**2))
    return 1.0 / info if info > 0 else None


def _crlb(name, kind, res, axes, truth, train, test, score_rows, sigma, R_bp, g_train, g_test, decl, psi_ref):
    """CRLB on the heading RMSE at the scored test samples [rad], or None.

    Parameter set ``"ellipse+rotation"`` (the GNSS-aligned methods): the ``ellipse`` bound of
    the shape fit plus the bound of the rotation from the GNSS course; ``"affine+rotation"``
    (gyro_aligned: the angles known from the gyroscope at every training sample): the
    ``affine`` bound on all training samples plus the same rotation bound
    (:func:`_rotation_crlb_var`), independent information, so the variances add."""
    if _METHODS[name][1] in ("ellipse+rotation", "affine+rotation"):
        shape_set = _METHODS[name][1].split("+")[0]
        base = _crlb_base(name, "planar", res, axes, truth, train, test, score_rows, sigma, R_bp, g_train, g_test,
                          decl, psi_ref, param_set=shape_set, all_train=shape_set == "affine")
        var_rot = _rotation_crlb_var(train)
        if base is None or var_rot is None:
            return None
        return float(np.sqrt(base**2 + var_rot))
    return _crlb_base(name, kind, res, axes, truth, train, test, score_rows, sigma, R_bp, g_train, g_test, decl,
                      psi_ref, param_set=_METHODS[name][1])


def _crlb_base(name, kind, res, axes, truth, train, test, score_rows, sigma, R_bp, g_train, g_test, decl, psi_ref,
               *, param_set, all_train=False):
    if not np.isfinite(sigma) or sigma <= 0:
        return None
    if kind == "3d":
        # a 3D fit is only accepted on data that are not planar; bound it with the planar (ellipse)
        # geometry of the horizontal plane of the phone (the axes of largest spread)
        from vehiclemag.estimation.calibration.diagnostics import plane_axes_from_spread

        axes = plane_axes_from_spread(train.b_T)
    p = list(axes)
    if truth is not None:
        if param_set == "affine":
            # the headings are known at the gated GNSS fixes (gnss_aided) or, from the gyroscope,
            # at every training sample (all_train: gyro_aligned)
            use = gate_course(train.course_rad, train.course_sigma_rad, train.speed_mps,
                              min_speed_mps=5.0, max_course_sigma_rad=np.radians(3.0)) \
                if train.course_rad is not None and not all_train else np.ones(train.n, bool)
            if use.sum() < 10:
                return None
            A = truth["W_eff"] @ truth["R_bp"].T
            w2 = A[np.ix_(p, [0, 1])]
            bf = truth["b_body_train"][use][:, :2]
            bt = truth["b_body_test"][score_rows][:, :2]
        else:
            w2 = truth["W_eff"][np.ix_(p, p)]
            bf = truth["b_phone_train"][:, p]
            bt = truth["b_phone_test"][score_rows][:, p]
        return crlb_heading(bf, w2, sigma, bt, param_set=param_set).heading_rmse_rad
    # a real log: the geometry from the method's own estimate
    if res is None or not res.usable:
        return None
    S = np.asarray(res.soft_iron_inv, float)
    if param_set == "affine":
        from vehiclemag.estimation.calibration.gnss_aided import earth_field_level_T

        use = gate_course(train.course_rad, train.course_sigma_rad, train.speed_mps,
                          min_speed_mps=5.0, max_course_sigma_rad=np.radians(3.0))
        if use.sum() < 10:
            return None
        bf = earth_field_level_T(train.course_rad[use], train.b_earth_total_T, train.inclination_rad,
                                 train.declination_rad)[:, :2]
        bt = earth_field_level_T(psi_ref, train.b_earth_total_T, train.inclination_rad,
                                 train.declination_rad)[:, :2]
        w2 = np.linalg.inv(S)[np.ix_(p, [0, 1])]
        return crlb_heading(bf, w2, sigma, bt, param_set=param_set).heading_rmse_rad
    if res.output_frame == "body_level":  # corrected field in the level vehicle frame
        bf = res.apply(train.b_T)[:, :2]
        bt = res.apply(test.b_T[score_rows])[:, :2]
        w2 = np.linalg.inv(S)[np.ix_(p, [0, 1])]
        return crlb_heading(bf, w2, sigma, bt, param_set=param_set).heading_rmse_rad
    bf = res.apply(train.b_T)[:, p]
    bt = res.apply(test.b_T[score_rows])[:, p]
    w2 = np.linalg.inv(S[np.ix_(p, p)])  # x_p = c_p + w2 · (corrected in-plane field)
    return crlb_heading(bf, w2, sigma, bt, param_set=param_set).heading_rmse_rad


__all__ = ["DEFAULT_METHODS", "Evaluation", "METHODS", "METRIC_KEYS", "MethodEvaluation", "evaluate_log",
           "gravity_for", "make_calibrator", "noise_sigma_from_metadata", "noise_sigma_from_readings",
           "resolve_methods"]

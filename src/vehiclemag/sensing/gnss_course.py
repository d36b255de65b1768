"""The GNSS course over ground as a heading reference: its 1-sigma when the log has none.

A receiver's course is the direction of its velocity, so its error is the velocity error
across the track over the speed: ``σ_ψ = atan(σ_v / v)``. With the receiver's speed
accuracy logged (``gnss.speed_sigma_mps``) that is ``σ_v``; otherwise
:data:`DEFAULT_SPEED_SIGMA_MPS`. The default is what the course of a 1 Hz receiver
(differenced positions, whose errors are correlated over seconds) shows against an
integrated navigation-grade gyroscope on the car logs it was checked on: 1.9–3.2° RMS of the
course *change* between consecutive fixes at 5 m/s and more (two fixes per change), i.e.
about 0.25 m/s. Below ``min_speed_mps`` (default 0.5 m/s) the course is undefined (NaN).
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from vehiclemag.sensing.sensor_log import SensorLog, Stream

#: Speed error across the track [m/s] assumed when the log gives no course sigma and no speed accuracy.
DEFAULT_SPEED_SIGMA_MPS = 0.25


def course_sigma_from_speed(speed_mps, speed_sigma_mps=None, *, default_speed_sigma_mps=DEFAULT_SPEED_SIGMA_MPS,
                            min_speed_mps: float = 0.5) -> np.ndarray:
    """Course 1-sigma [rad] (N,) from the speed (N,) [m/s] and, where finite, the receiver's
    speed accuracy (N,) [m/s]; NaN below ``min_speed_mps`` or without a speed."""
    v = np.asarray(speed_mps, float)
    sv = np.full(v.shape, float(default_speed_sigma_mps))
    if speed_sigma_mps is not None:
        s = np.asarray(speed_sigma_mps, float)
        sv = np.where(np.isfinite(s) & (s > 0), s, sv)
    with np.errstate(invalid="ignore"):
        out = np.arctan2(sv, v)
    return np.where(np.isfinite(v) & (v >= min_speed_mps), out, np.nan)


def with_course_sigma(log: SensorLog) -> tuple[SensorLog, str | None]:
    """``log`` with ``gnss.course_sigma_rad`` filled from the speed where the log has a course
    but no sigma (:func:`course_sigma_from_speed`), and a note saying so; unchanged (note None)
    when there is nothing to fill."""
    g = log.gnss
    if g is None or "course_rad" not in g or "speed_mps" not in g:
        return log, None
    course = np.asarray(g["course_rad"], float)
    sig = np.asarray(g["course_sigma_rad"], float) if "course_sigma_rad" in g else np.full(len(course), np.nan)
    fill = np.isfinite(course) & ~np.isfinite(sig)
    if not fill.any():
        return log, None
    ss = g["speed_sigma_mps"] if "speed_sigma_mps" in g else None
    est = course_sigma_from_speed(g["speed_mps"], ss)
    new = np.where(fill, est, sig)
    cols = dict(g.columns, course_sigma_rad=new)
    has_ss = ss is not None and np.isfinite(np.asarray(ss, float)[fill]).any()
    note = (f"course sigma not in the log: estimated at {int(fill.sum())} GNSS samples as atan(sigma_v / speed) "
            f"with sigma_v = " + ("the logged speed accuracy (else " if has_ss else "")
            + f"{DEFAULT_SPEED_SIGMA_MPS:g} m/s" + (")" if has_ss else ""))
    return replace(log, gnss=Stream("gnss", cols, labels=g.labels)), note


__all__ = ["DEFAULT_SPEED_SIGMA_MPS", "course_sigma_from_speed", "with_course_sigma"]

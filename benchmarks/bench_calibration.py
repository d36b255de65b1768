"""Fit time per calibration method on 3,600 and 360,000 samples, printed as JSON.

Targets (issue 5): closed forms <= 10 ms at 3,600 samples; nonlinear <= 200 ms;
online <= 20 µs per sample. Run: ``PYTHONPATH=src python benchmarks/bench_calibration.py``.
Times are the best of ``repeats`` runs (wall clock, shared machine).
"""

from __future__ import annotations

import json
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
from _synthetic import make_drive, symmetric_soft_iron  # noqa: E402
from scipy.spatial.transform import Rotation  # noqa: E402

from vehiclemag.estimation.calibration import (EllipseCalibrator, EllipsoidCalibrator,  # noqa: E402
                                    GnssAidedCalibrator, GyroAidedCalibrator, MagnitudeCalibrator,
                                    OnlineCalibrator, PaperCalibrator)


def _gyro_drive(rng, n, W, c, dt_s=0.1):
    """A smooth drive (turns of 0.2 rad/s and S-bends) with a gyroscope: bias 0.02 rad/s, +1 % scale."""
    from dataclasses import replace

    t = np.arange(n) * dt_s
    heading = 0.2 * t * (np.sin(2 * np.pi * t / 600.0) > 0) + 0.6 * np.sin(0.1 * t)
    heading = np.cumsum(np.gradient(heading, dt_s)) * dt_s
    data, _ = make_drive(rng, heading_rad=heading, W=W, hard_iron_T=c, sigma_T=0.4e-6, dt_s=dt_s)
    w = np.zeros((n, 3))
    w[:, 2] = -1.01 * np.gradient(heading, dt_s) + 0.02 + rng.normal(0.0, 2e-3, n)
    return replace(data, gyro_radps=w)


def _best(fn, repeats):
    best = float("inf")
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def main():
    rng = np.random.default_rng(2024)
    out = {}
    for n in (3600, 360_000):
        W = symmetric_soft_iron(rng, strength=0.2)
        c = np.array([10e-6, -5e-6, 20e-6])
        planar, _ = make_drive(rng, n=n, W=W, hard_iron_T=c, sigma_T=0.4e-6)
        zyx = Rotation.random(n, random_state=1).as_euler("ZYX")
        tumble, _ = make_drive(rng, heading_rad=np.pi / 2 - zyx[:, 0], pitch_rad=-zyx[:, 1],
                               roll_rad=zyx[:, 2], W=W, hard_iron_T=c, sigma_T=0.4e-6)
        cases = [
            ("paper", PaperCalibrator(), planar),
            ("ellipse2d-algebraic", EllipseCalibrator(method="algebraic"), planar),
            ("ellipse2d-ml", EllipseCalibrator(method="ml"), planar),
            ("ellipsoid3d-sym", EllipsoidCalibrator(model="sym"), tumble),
            ("ellipsoid3d-auto", EllipsoidCalibrator(model="auto"), tumble),
            ("magnitude-3d", MagnitudeCalibrator(form="3d"), tumble),
            ("magnitude-planar", MagnitudeCalibrator(form="planar"), planar),
            ("gnss-aided", GnssAidedCalibrator(), planar),
            ("gyro-aided", GyroAidedCalibrator(), _gyro_drive(rng, n, W, c)),
        ]
        repeats = 5 if n <= 10_000 else 1
        res = {}
        for name, cal, data in cases:
            dt = _best(lambda: cal.fit(data), repeats)
            res[name] = {"fit_ms": round(dt * 1e3, 2), "status": cal.result_.status}
        m = n if n <= 10_000 else 36_000  # the online loop is linear in n: time a tenth
        sub = planar.slice(slice(0, m))
        dt = _best(lambda: OnlineCalibrator().fit(sub), 3 if n <= 10_000 else 1)
        res["online-rls"] = {"fit_ms": round(dt * 1e3 * n / m, 2), "us_per_sample": round(dt / m * 1e6, 2),
                             "timed_samples": m}
        out[str(n)] = res
    print(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()

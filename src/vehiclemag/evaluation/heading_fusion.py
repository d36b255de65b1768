"""``heading="gyro"``: every method's magnetometer headings fused with the gyroscope.

The calibration decides the absolute heading; the gyroscope carries it over the seconds in
which the field in a car is disturbed (:mod:`vehiclemag.estimation.heading_filter`). The
filter runs forward through the whole log like a phone would (causal: a test sample never
reaches a training heading), with the magnetometer noise measured as it goes from the
method's own headings. The CRLB of a method stays that of the magnetometer-only heading, so
a fused heading can score below it (a ratio under 1): the gyroscope is information the bound
does not include.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from vehiclemag.estimation.heading_filter import fuse_heading, heading_rate, magnetometer_heading_noise

from .protocol import Setting
from .strategies import Run

HEADING_MODES = ("field", "gyro")


def fused_run(run: Run, s: Setting) -> Run:
    """``run`` with its headings on both parts replaced by the gyro-fused ones."""
    data = s.data
    if s.g_train is not None and s.g_test is not None:
        g = np.concatenate([s.g_train, s.g_test])
    else:  # no accelerometer: the mount's vertical
        g = -np.asarray(s.R_bp, float)[2]
    rate = heading_rate(data.gyro_radps, g)
    n_train = s.train.n
    psi = np.concatenate([run.heading_train_rad, run.heading_test_rad])
    sigma = magnetometer_heading_noise(data.t_s, psi, rate)  # causal, so test never reaches train
    fused = fuse_heading(data.t_s, psi, rate, sigma)
    med = lambda x: float(np.degrees(np.nanmedian(x))) if np.isfinite(x).any() else None  # noqa: E731
    details = dict(run.details, heading="gyro-fused", magnetometer_heading_noise_train_deg=med(sigma[:n_train]),
                   magnetometer_heading_noise_test_deg=med(sigma[n_train:]))
    return replace(run, heading_train_rad=fused[:n_train], heading_test_rad=fused[n_train:], details=details)


__all__ = ["HEADING_MODES", "fused_run"]

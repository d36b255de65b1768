"""``heading="gyro"``: every method's magnetometer headings fused with the gyroscope.

The calibration decides the absolute heading; the gyroscope carries it over the seconds in
which the field in a car is disturbed (:mod:`vehiclemag.estimation.heading_filter`). The
filter runs forward through the whole log like a phone would (causal: a test sample never
reaches a training heading), with the magnetometer noise measured as it goes; the bias of
the gyroscope's rate about the vertical comes from the GNSS course of the training part
(:func:`vehiclemag.estimation.tilt.up_rate_bias`). The CRLB of a method stays that of the magnetometer-only heading, so
a fused heading can score below it (a ratio under 1): the gyroscope is information the bound
does not include.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from vehiclemag.estimation.heading_filter import fuse_heading, heading_rate
from vehiclemag.estimation.tilt import up_rate_bias

from .protocol import Setting
from .strategies import Run

HEADING_MODES = ("field", "gyro")


def fused_run(run: Run, s: Setting) -> Run:
    """``run`` with its headings on both parts replaced by the gyro-fused ones."""
    data = s.data
    if s.g_train is not None and s.g_test is not None:
        g = np.concatenate([s.g_train, s.g_test])
    elif s.train.gravity_dir is not None:  # headings assume level: the vertical at the mean attitude
        g = s.train.gravity_dir.mean(axis=0)
        g = g / np.linalg.norm(g)
    else:  # no accelerometer: the mount's vertical
        g = -np.asarray(s.R_bp, float)[2]
    n_train = s.train.n
    tr = s.train
    g_tr = np.broadcast_to(g, (data.n, 3))[:n_train]
    b_up, _, n_steps = up_rate_bias(tr.t_s, tr.gyro_radps, g_tr, tr.course_rad, tr.speed_mps)
    rate = heading_rate(data.gyro_radps, g) + b_up  # r = -ω_up, with ω_up's bias taken out
    psi = np.concatenate([run.heading_train_rad, run.heading_test_rad])
    fused = fuse_heading(data.t_s, psi, rate, None)
    details = dict(run.details, heading="gyro-fused", heading_rate_bias_deg_s=float(np.degrees(b_up)),
                   heading_rate_bias_steps=int(n_steps))
    return replace(run, heading_train_rad=fused[:n_train], heading_test_rad=fused[n_train:], details=details)


__all__ = ["HEADING_MODES", "fused_run"]

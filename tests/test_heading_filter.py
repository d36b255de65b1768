"""Gyro-fused heading (estimation/heading_filter.py) on synthetic headings with a known truth."""

from __future__ import annotations

import numpy as np

from vehiclemag.estimation.heading_filter import fuse_heading, heading_rate
from vehiclemag.frames import wrap_pi


def _drive(seed=1, n=24_000, rate_hz=40.0, mag_sigma_deg=8.0, corr_s=1.0, gyro_bias_dps=0.0):
    """10 min: straights and 90° turns; the magnetometer heading with correlated noise (AR(1) over
    ``corr_s``) of ``mag_sigma_deg``, the gyroscope rate exact but for a bias."""
    rng = np.random.default_rng(seed)
    t = np.arange(n) / rate_hz
    rate = np.where(np.sin(2 * np.pi * t / 40.0) > 0.8, np.radians(9.0), 0.0)  # turns of ~90°
    psi = np.cumsum(rate) / rate_hz + 0.3
    a = np.exp(-1.0 / (rate_hz * corr_s))
    e = np.zeros(n)
    w = rng.normal(0, np.radians(mag_sigma_deg) * np.sqrt(1 - a * a), n)
    for k in range(1, n):
        e[k] = a * e[k - 1] + w[k]
    return t, psi, psi + e, rate + np.radians(gyro_bias_dps)


def _rms_deg(x):
    return float(np.degrees(np.sqrt(np.mean(wrap_pi(x) ** 2))))


def test_fusion_beats_the_magnetometer_alone():
    """8° of correlated magnetometer noise: the fused heading (noise from the innovations) is
    several times better. Measured: 7.8° -> 0.95°."""
    t, psi, psi_m, r = _drive()
    fused = fuse_heading(t, psi_m, r, None)
    assert _rms_deg(psi_m - psi) > 7.0
    assert _rms_deg(fused - psi) < 2.5


def test_clean_magnetometer_is_followed():
    """With a 0.5° magnetometer the filter stays on it (no lag from the gyroscope's bias of 0.02°/s).
    Measured: 0.13°."""
    t, psi, psi_m, r = _drive(mag_sigma_deg=0.5, gyro_bias_dps=0.02)
    assert _rms_deg(fuse_heading(t, psi_m, r, None) - psi) < 0.5


def test_gap_restarts_from_the_magnetometer():
    t, psi, psi_m, r = _drive(n=8000, mag_sigma_deg=1.0)
    t = t.copy()
    t[4000:] += 30.0  # 30 s without samples: the heading after it is unknown to the gyroscope
    psi_m = psi_m.copy()
    psi_m[4000:] += np.radians(90.0)  # the car turned during the gap
    fused = fuse_heading(t, psi_m, r, np.radians(1.0))
    assert abs(np.degrees(wrap_pi(fused[4000] - psi_m[4000]))) < 1e-6


def test_heading_rate_is_minus_rate_about_up():
    g = np.array([0.0, 0.0, -1.0])  # phone flat, z up: gravity along -z
    w = np.array([[0.0, 0.0, 0.1]])  # turning anticlockwise (left) seen from above
    assert heading_rate(w, g)[0] == -0.1  # the heading (clockwise) decreases

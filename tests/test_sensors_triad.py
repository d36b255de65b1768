"""Shared three-axis helpers (vehiclemag.sensing.sensors._triad) and the inertial drive: values against
the plain numpy / scipy expressions they replace."""

from __future__ import annotations

import numpy as np
import pytest

from tests._drives import circle_drive
from vehiclemag.frames import attitude
from vehiclemag.sensing.sensors import SUITES
from vehiclemag.sensing.sensors._triad import BLOCK_ROWS, Attitude, apply, apply_transpose, cos_sin, output_stage, \
    rows_matmul
from vehiclemag.sensing.sensors.inertial import G0, angular_rate_body, specific_force_body


def test_cos_sin_matches_numpy():
    rng = np.random.default_rng(0)
    x = np.concatenate([rng.uniform(-20, 20, 100_000), rng.uniform(-0.05, 0.05, 10_000),
                        [0.0, np.pi, -np.pi, np.pi / 2, -np.pi / 2, 2 * np.pi, 3 * np.pi, 1e-300]])
    c, s = cos_sin(x)
    assert np.abs(c - np.cos(x)).max() < 5e-16
    assert np.abs(s - np.sin(x)).max() < 5e-16
    assert np.abs(c * c + s * s - 1).max() < 1e-15
    assert cos_sin(0.0) == (1.0, 0.0)


@pytest.mark.parametrize("n", [0, 1, 5, BLOCK_ROWS, BLOCK_ROWS + 1, 3 * BLOCK_ROWS - 7])
def test_rows_matmul_apply_match_einsum(n):
    rng = np.random.default_rng(n)
    v, M = rng.standard_normal((n, 3)), rng.standard_normal((3, 3))
    cur, C = rng.standard_normal((n, 4)), rng.standard_normal((4, 3))
    assert np.allclose(rows_matmul(cur, C), np.einsum("nk,kj->nj", cur, C), rtol=1e-14, atol=1e-14)
    assert np.allclose(apply(M, v), np.einsum("ij,nj->ni", M, v), rtol=1e-14, atol=1e-14)
    assert np.allclose(apply_transpose(M, v), np.einsum("ji,nj->ni", M, v), rtol=1e-14, atol=1e-14)
    per_row = rng.standard_normal((n, 3, 3))
    assert np.allclose(apply(per_row, v), np.einsum("nij,nj->ni", per_row, v))
    assert np.allclose(rows_matmul(v[0] if n else np.zeros(3), M), (v[0] if n else np.zeros(3)) @ M)


def test_attitude_rotations_and_up_vector():
    rng = np.random.default_rng(2)
    h, p, r = rng.uniform(0, 6.3, 400), rng.normal(0, 0.2, 400), rng.normal(0, 0.2, 400)
    R = attitude(h, p, r)
    a = Attitude(h, p, r)
    v = rng.normal(size=(400, 3))
    assert len(a) == 400
    assert np.allclose(a.to_world(v), R.apply(v), atol=1e-14)
    assert np.allclose(a.to_body(v), R.inv().apply(v), atol=1e-14)
    assert np.allclose(a.to_world([1.0, -2.0, 0.5]), R.apply([1.0, -2.0, 0.5]), atol=1e-14)  # one vector, broadcast
    assert np.allclose(a.up_in_body(G0), R.inv().apply([0.0, 0.0, G0]), atol=1e-13)
    rows = a.to_body_rows(v[100:250], slice(100, 250), np.empty((150, 3)))  # one block of samples
    assert np.array_equal(rows, a.to_body(v)[100:250])


def test_output_stage_noise_quantization_saturation():
    rng = np.random.default_rng(3)
    x = rng.uniform(-1.0, 1.0, (20_000, 3))
    x[5] = [0.0, 1.5, 0.0]  # y beyond the rail
    x[7] = [-2.0, 0.0, 0.0]
    x0 = x.copy()
    out, sat = output_stage(x, np.random.default_rng(4), noise_sigma=[0.01, 0.02, 0.0], resolution=0.001,
                            full_scale=[1.2, 1.2, 0.9])
    assert np.array_equal(x, x0)  # the input is not modified
    over = (np.abs(x) >= 1.15).any(axis=1) | (np.abs(x[:, 2]) >= 0.88)
    assert np.array_equal(sat, (np.abs(out) >= [1.2, 1.2, 0.9]).any(axis=1))
    assert sat[5] and sat[7] and out[5, 1] == 1.2 and out[7, 0] == -1.2 and not sat[~over].any()
    q = out / 0.001
    assert np.allclose(q[~sat], np.rint(q[~sat]), atol=1e-9)
    d = (out - x)[~sat]
    assert np.allclose(d.std(axis=0), np.sqrt([0.01**2, 0.02**2, 0]) + [0, 0, 0.001 / np.sqrt(12)], rtol=0.05)
    # the same generator state gives the same readings; no noise and no rail copy the input
    again, _ = output_stage(x, np.random.default_rng(4), noise_sigma=[0.01, 0.02, 0.0], resolution=0.001,
                            full_scale=[1.2, 1.2, 0.9])
    assert np.array_equal(out, again)
    plain, none = output_stage(x, np.random.default_rng(4), noise_sigma=0.0, resolution=0.0, full_scale=None)
    assert np.array_equal(plain, x) and plain is not x and not none.any()


def test_inertial_inputs_with_attitude_and_frame_folded_into_gain():
    traj = circle_drive(n=3000)
    R = Attitude(traj.heading_rad, traj.pitch_rad, traj.roll_rad)
    assert np.array_equal(angular_rate_body(traj, R), angular_rate_body(traj))
    assert np.array_equal(specific_force_body(traj, R), specific_force_body(traj))
    Rm = attitude(traj.heading_rad, traj.pitch_rad, traj.roll_rad)
    f = specific_force_body(traj)
    gravity = Rm.inv().apply([0.0, 0.0, G0])  # plus the longitudinal (x) and lateral (y) accelerations
    assert np.allclose(f - gravity, np.column_stack([traj.accel_long_mps2, traj.accel_lat_mps2, np.zeros(len(traj))]),
                       atol=1e-12)
    # a part measuring body-frame input through a mount rotation == measuring the rotated input
    R_bp = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
    part = SUITES["AK09916"].accelerometer.realize(np.random.default_rng(5))
    t = np.asarray(traj.t_s)
    a = part.measure(f, t, np.random.default_rng(6), 100.0, sensor_from_input=R_bp.T)
    b = part.measure(f @ R_bp, t, np.random.default_rng(6), 100.0)
    assert np.allclose(a[0], b[0], atol=part.spec.resolution * 1.01) and np.array_equal(a[1], b[1])


def test_output_stage_with_the_input_stage_folded_in():
    rng = np.random.default_rng(7)
    n = BLOCK_ROWS + 123
    x, G = rng.standard_normal((n, 3)), np.eye(3) + 0.01 * rng.standard_normal((3, 3))
    bias, drift = rng.standard_normal(3), 1e-3 * rng.standard_normal((n, 3))
    kw = dict(noise_sigma=0.01, resolution=1e-3, full_scale=2.5)
    a = output_stage(x, np.random.default_rng(8), gain=G, offsets=(bias, drift), **kw)
    b = output_stage(x @ G.T + bias + drift, np.random.default_rng(8), **kw)
    assert np.allclose(a[0], b[0], atol=1.01e-3) and np.mean(a[0] == b[0]) > 0.999
    assert np.mean(a[1] == b[1]) > 0.999

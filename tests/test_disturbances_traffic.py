"""The traffic dipole field (vehiclemag.sensing.disturbances.traffic_field_world) against a per-neighbour
loop of the module's formula: r from the mount to the neighbour centre (grid -> ENU by the
meridian convergence), m = Rz(pi/2 - psi) (m_r + K Rz(pi/2 - psi)^T B_earth) times the class
scale, B = mu0 / (4 pi d^3) (3 r_hat (r_hat . m) - m) with d = max(|r|, MIN_DISTANCE_M)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from tests._drives import circle_drive
from vehiclemag.sensing.disturbances import CLASS_SCALE, MIN_DISTANCE_M, TrafficModel, neighbour_scale, \
    traffic_field_world
from vehiclemag.frames import MU0


def _rz(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _reference(model, traj, b_world, offset):
    out = np.zeros((len(traj), 3))
    for i in range(len(traj)):
        a, b = traj.neighbour_offsets[i], traj.neighbour_offsets[i + 1]
        for k in range(a, b):
            d_grid = np.array([traj.neighbour_x_m[k] - traj.x_m[i], traj.neighbour_y_m[k] - traj.y_m[i], 0.0])
            r = _rz(-traj.convergence_rad[i]) @ d_grid + [0.0, 0.0, model.height_m] - offset[i]
            R = _rz(np.pi / 2 - traj.neighbour_heading_rad[k])
            m = R @ (model.remanent_Am2 + model.induced_Am2_per_T @ (R.T @ b_world[i]))
            m *= model.class_scale.get(str(traj.neighbour_class[k]), 1.0)
            rn = np.linalg.norm(r)
            rhat = r / rn
            out[i] += MU0 / (4 * np.pi) * (3 * rhat * (rhat @ m) - m) / max(rn, MIN_DISTANCE_M) ** 3
    return out


def test_traffic_field_matches_per_neighbour_loop():
    rng = np.random.default_rng(0)
    n = 60
    classes = ["passenger", "truck", "bus", "bicycle", "pedestrian", "unknown_class"]
    nb = [[(rng.uniform(-40, 40), rng.uniform(-40, 40), rng.uniform(0, 2 * np.pi), str(rng.choice(classes)))
           for _ in range(rng.integers(0, 4))] for _ in range(n)]
    nb[3] = [(0.5, 0.3, 1.0, "passenger")]  # closer than MIN_DISTANCE_M: clamped
    traj = replace(circle_drive(n=n, neighbours=nb), convergence_rad=rng.uniform(-0.03, 0.03, n))
    model = TrafficModel("m", np.array([30.0, -20.0, 80.0]), rng.normal(0, 2e6, (3, 3)), height_m=0.5)
    b_world = rng.normal(0, 3e-5, (n, 3))
    offset = rng.normal(0, 1.0, (n, 3))
    got = traffic_field_world(model, traj, b_world, offset)
    ref = _reference(model, traj, b_world, offset)
    assert np.abs(ref).max() > 1e-9
    assert np.allclose(got, ref, rtol=1e-12, atol=1e-22)
    # one Earth field (3,) for the whole drive broadcasts like (N, 3)
    assert np.allclose(traffic_field_world(model, traj, b_world[0], offset),
                       _reference(model, traj, np.broadcast_to(b_world[0], (n, 3)), offset), rtol=1e-12, atol=1e-22)
    empty = circle_drive(n=5)
    assert np.array_equal(traffic_field_world(model, empty, b_world[:5], offset[:5]), np.zeros((5, 3)))


def test_neighbour_scale_per_class():
    model = TrafficModel("m", np.zeros(3), np.zeros((3, 3)))
    cls = np.array(["passenger", "truck", "bus", "passenger", "tram", "moped"], dtype=object)
    assert np.array_equal(neighbour_scale(model, cls), [1.0, CLASS_SCALE["truck"], CLASS_SCALE["bus"], 1.0,
                                                        CLASS_SCALE["tram"], CLASS_SCALE["moped"]])
    assert neighbour_scale(model, np.array(["truck"] * 4, dtype=object)) == CLASS_SCALE["truck"]
    assert neighbour_scale(model, np.array([], dtype=object)) == 1.0

"""Online RLS calibration: convergence, tracking a hard-iron step, update() API."""

import numpy as np
from _synthetic import make_drive, symmetric_soft_iron

from vehiclemag.estimation.calibration import EllipseCalibrator, OnlineCalibrator


def _circling(rng, n, c, deg_per_s=18.0, dt=0.1, sigma=0.3e-6):
    W = symmetric_soft_iron(rng, strength=0.15, plane_only=True)
    return make_drive(rng, heading_rad=np.deg2rad(deg_per_s) * np.arange(n) * dt, W=W,
                      hard_iron_T=c, sigma_T=sigma, dt_s=dt)


def test_converges_to_batch_fit():
    rng = np.random.default_rng(50)
    data, truth = _circling(rng, 3000, np.array([10e-6, -5e-6, 0.0]))
    cal = OnlineCalibrator(forgetting=1.0).fit(data)
    r = cal.result_
    assert r.status == "ok", r.reason
    # convergence needs 90 % of the heading bins: ~0.9 turn (18 s, less a bin edge) at least
    assert 16.0 <= cal.t_converged_s_ <= 40.0
    batch = EllipseCalibrator().fit(data).result_
    # RLS without forgetting is the algebraic LSQ conic: within 0.05 µT of the ML fit
    assert np.linalg.norm(r.hard_iron_T - batch.hard_iron_T) < 0.05e-6
    assert np.linalg.norm(r.hard_iron_T - truth.hard_iron_T) < 0.05e-6
    assert cal.trajectory_["hard_iron_T"].shape == (3000, 2)


def test_tracks_hard_iron_step():
    # A current switched on at t = 300 s adds 8 µT on x. With λ = 0.99 (memory 100
    # samples = 10 s, half a turn) the estimate must follow within 60 s; with λ = 1
    # (no forgetting) it cannot, which is what forgetting is for.
    rng = np.random.default_rng(51)
    n = 6000
    c = np.tile([10e-6, -5e-6, 0.0], (n, 1))
    c[3000:, 0] += 8e-6
    data, _ = _circling(rng, n, c)
    traj = OnlineCalibrator(forgetting=0.99).fit(data).trajectory_["hard_iron_T"]
    assert np.linalg.norm(traj[2990] - [10e-6, -5e-6]) < 0.3e-6
    assert np.all(np.linalg.norm(traj[3600:] - [18e-6, -5e-6], axis=1) < 1e-6)
    frozen = OnlineCalibrator(forgetting=1.0).fit(data).trajectory_["hard_iron_T"]
    assert np.linalg.norm(frozen[-1] - [18e-6, -5e-6]) > 2e-6


def test_update_api_matches_fit():
    rng = np.random.default_rng(52)
    data, _ = _circling(rng, 500, np.array([4e-6, 2e-6, 0.0]))
    batch = OnlineCalibrator(plane_axes=(0, 1), scale_T=25e-6).fit(data)
    live = OnlineCalibrator(plane_axes=(0, 1), scale_T=25e-6)
    for b in data.b_T:
        state = live.update(b)
    np.testing.assert_allclose(state.hard_iron_T, batch.trajectory_["hard_iron_T"][-1], rtol=1e-12)
    assert state.n == 500 and state.converged

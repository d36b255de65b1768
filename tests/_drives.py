"""Synthetic trajectories built in code (no SUMO): circles, figure-eights, with neighbours."""

from __future__ import annotations

import numpy as np

from vehiclemag.drive.trajectory import Trajectory


def circle_drive(n=6000, rate_hz=100.0, speed=8.0, radius=30.0, pitch_amp=0.03, roll_amp=0.02,
                 neighbours=None, lon=-122.335, lat=47.608):
    """Driving clockwise (turning right) round a circle; optional neighbours (list per sample of
    (x, y, heading, class)) or None. Pitch and roll vary sinusoidally."""
    t = np.arange(n) / rate_hz
    yaw_rate = speed / radius
    heading = np.mod(yaw_rate * t, 2 * np.pi)
    pitch = pitch_amp * np.sin(0.3 * t)
    roll = roll_amp * np.sin(0.7 * t)
    x = np.cumsum(speed * np.sin(heading)) / rate_hz
    y = np.cumsum(speed * np.cos(heading)) / rate_hz
    if neighbours is None:
        neighbours = [[] for _ in range(n)]
    counts = [len(nb) for nb in neighbours]
    flat = [v for nb in neighbours for v in nb]
    return Trajectory(
        t_s=t, segment=np.zeros(n, int), x_m=x, y_m=y, z_m=np.zeros(n),
        lon_deg=lon + x / 75_000.0, lat_deg=lat + y / 111_132.0, alt_m=np.full(n, 50.0),
        heading_rad=heading, pitch_rad=pitch, roll_rad=roll, speed_mps=np.full(n, speed),
        accel_long_mps2=np.zeros(n), accel_lat_mps2=np.full(n, -speed * yaw_rate),
        yaw_rate_rps=np.full(n, yaw_rate), convergence_rad=np.zeros(n),
        neighbour_offsets=np.concatenate([[0], np.cumsum(counts)]).astype(int),
        neighbour_id=np.array([f"v{i}" for i in range(len(flat))], dtype=object),
        neighbour_class=np.array([f[3] for f in flat], dtype=object),
        neighbour_x_m=np.array([f[0] for f in flat], float), neighbour_y_m=np.array([f[1] for f in flat], float),
        neighbour_heading_rad=np.array([f[2] for f in flat], float), neighbour_length_m=np.full(len(flat), 4.5),
        metadata={"rate_hz": rate_hz, "scenario": "synthetic circle"},
    )

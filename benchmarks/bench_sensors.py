"""Benchmarks of issue 4, printed as one JSON object.

1. Simulation after the trajectory: ``simulate()`` on a 1-hour, 100 Hz SUMO drive of
   calibration_town (hatchback, dashboard mount, AK09916 suite, traffic on, response
   cached): samples per second, all streams (mag, acc, gyro, GNSS, truth) together.
   Median of 3 runs.
2. The whole 1-hour drive at 100 Hz: SUMO, resampling, the (cached) mount response and
   traffic model, simulate and Parquet write: the stages of :class:`vehiclemag.chain.DriveChain`,
   which ``vehiclemag drive`` runs.

The vehicle solve (tens of seconds the first time) is done before timing; the cache is
``$VEHICLEMAG_CACHE`` or ``~/.cache/vehiclemag``.

Run:  PYTHONPATH=src python benchmarks/bench_sensors.py
"""

from __future__ import annotations

import json
import os
import platform
import tempfile
import time
from dataclasses import replace

import numpy as np

from vehiclemag.chain import DriveChain
from vehiclemag.field.response import vehicle_solution

DURATION_S = 3600.0
RATE_HZ = 100.0


def main():
    chain = DriveChain(vehicle="hatchback", mount="dashboard", scenario="calibration_town", sensor="AK09916",
                       duration_s=DURATION_S, rate_hz=RATE_HZ, seed=1)
    t0 = time.perf_counter()
    sol = vehicle_solution(chain.vehicle)  # warm the cache (not timed below)
    resp = chain.response()
    warm_s = time.perf_counter() - t0

    # 2. the whole drive, response cached: the chain's stages one by one, timed
    out = os.path.join(tempfile.mkdtemp(), "drive.parquet")
    t0 = time.perf_counter()
    traj = chain.trajectory()
    t_sumo = time.perf_counter() - t0
    resp2 = chain.response()
    chain = replace(chain, traffic=chain.traffic_model())
    t1 = time.perf_counter()
    log = chain.run(trajectory=traj, response=resp2).log
    t_sim = time.perf_counter() - t1
    t2 = time.perf_counter()
    log.save_parquet(out)
    t_write = time.perf_counter() - t2
    total = time.perf_counter() - t0
    size_mb = os.path.getsize(out) / 1e6

    # 1. simulation after the trajectory
    walls = []
    for _ in range(3):
        t1 = time.perf_counter()
        chain.run(trajectory=traj, response=resp)
        walls.append(time.perf_counter() - t1)
    wall = float(np.median(walls))
    s = log.summary()
    neighbours = int(traj.neighbour_offsets[-1])
    return {
        "machine": {"cpus": os.cpu_count(), "python": platform.python_version()},
        "vehicle_solve_or_cache_s": round(warm_s, 2),
        "simulate_throughput": {"samples": len(traj), "neighbour_rows": neighbours, "wall_s": round(wall, 3),
                                "samples_per_s": round(len(traj) / wall), "streams": list(log.streams()),
                                "note": "mag, acc, gyro and GNSS streams and all truth columns per sample"},
        "one_hour_drive": {"samples": len(traj), "wall_s": round(total, 2), "sumo_and_resample_s": round(t_sumo, 2),
                           "simulate_s": round(t_sim, 2), "parquet_write_s": round(t_write, 2),
                           "parquet_MB": round(size_mb, 1), "distance_km": round(traj.summary()["distance_m"] / 1e3, 2),
                           "mag_saturated": s["mag_saturated_samples"], "gnss_outages": s["gnss_outages"],
                           "hard_iron_body_uT": np.round(log.constants["hard_iron_body_T"] * 1e6, 2).tolist(),
                           "traffic_max_uT": round(float(np.linalg.norm(log.truth["b_traffic_phone_T"], axis=1).max()
                                                         * 1e6), 3)},
        "traffic_vehicle_moment_Am2": round(float(np.linalg.norm(sol.moment_Am2((0, 0, 0)))), 1),
    }


if __name__ == "__main__":
    print(json.dumps(main(), indent=1))

"""Importer benchmark (issue 21), printed as one JSON object.

A 10-minute drive at 40 Hz (simulated in free space: 24,000 magnetometer and 24,000 IMU
samples, 600 GNSS fixes with their velocities) is written as a ROS 1 bag, ROS 2 MCAP and
SQLite bags, a PX4 ULog and an ArduPilot DataFlash log (the writers of
``tests/_robotics_logs.py``), then each is imported with :func:`vehiclemag.io.load_log`:

* ``import_s``: wall time of the import, median of 3 runs (target for the bags: <= 5 s), and
  ``import_cpu_s`` the process CPU time of the same runs (the machine is shared: wall time
  includes waiting for a core, ``load_average`` says how busy it was);
* ``tracemalloc_peak_MiB``: the peak of Python allocations during one more import (traced
  apart from the timed runs, tracing slows the reader), against the file size and the
  in-memory size of the resulting log's arrays;
* ``rss_growth_MiB``: growth of the process's peak resident set over a first, untimed import
  (``resource.getrusage``; it includes importing the reader's modules; 0 when an earlier step
  already reached a higher peak).

Run:  PYTHONPATH=src python benchmarks/bench_importers.py   (writes results_importers.json beside it)
"""

from __future__ import annotations

import json
import os
import platform
import resource
import statistics
import sys
import tempfile
import time
import tracemalloc
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))  # the test-log writers live in tests/

from tests._robotics_logs import frd_drive, real_like, ulog_topics, write_bag, write_dataflash, write_ulog  # noqa: E402
from vehiclemag.io import load_log  # noqa: E402

DURATION_S = 600.0
RATE_HZ = 40.0


def _size(path: Path) -> int:
    return sum(f.stat().st_size for f in path.rglob("*") if f.is_file()) if path.is_dir() else path.stat().st_size


def _log_bytes(log) -> int:
    return sum(a.nbytes for s in log.streams().values() for a in s.columns.values())


def _measure(path: Path) -> dict:
    rss0 = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    load_log(path)  # first import: the RSS growth (and the reader modules' import, once per process)
    rss1 = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    times, cpu = [], []
    for _ in range(3):
        t0, c0 = time.perf_counter(), time.process_time()
        log = load_log(path)
        times.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
    tracemalloc.start()
    log = load_log(path)
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    return {"import_s": round(statistics.median(times), 3), "import_runs_s": [round(t, 3) for t in times],
            "import_cpu_s": round(statistics.median(cpu), 3),
            "file_MiB": round(_size(path) / 2**20, 2), "log_arrays_MiB": round(_log_bytes(log) / 2**20, 2),
            "tracemalloc_peak_MiB": round(peak / 2**20, 2), "rss_growth_MiB": round((rss1 - rss0) / 1024, 1),
            "samples": {n: len(s) for n, s in log.streams().items()}}


def main() -> dict:
    t0 = time.perf_counter()
    ref = real_like(frd_drive(n=int(DURATION_S * RATE_HZ), rate_hz=RATE_HZ, seed=1))
    sim_s = time.perf_counter() - t0
    out = {"benchmark": "importers", "duration_s": DURATION_S, "rate_hz": RATE_HZ, "simulate_s": round(sim_s, 2),
           "python": platform.python_version(), "machine": platform.machine(), "formats": {}}
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        files = {}
        t0 = time.perf_counter()
        files["rosbag_ros1"] = write_bag(ref, tmp / "drive.bag", "ros1")
        files["rosbag_mcap"] = next(write_bag(ref, tmp / "drive_mcap", "mcap").glob("*.mcap"))
        files["rosbag_db3"] = next(write_bag(ref, tmp / "drive_db3", "db3").glob("*.db3"))
        files["ulog"] = write_ulog(tmp / "drive.ulg", ulog_topics(ref), {})
        files["dataflash"] = write_dataflash(ref, tmp / "drive.bin", offsets_mG=(250, -120, 400))
        out["write_all_s"] = round(time.perf_counter() - t0, 2)
        for name, path in files.items():
            out["formats"][name] = _measure(path)
    out["load_average_1_5_15"] = list(os.getloadavg())
    out["cpus"] = os.cpu_count()
    out["bag_target_s"] = 5.0
    out["bags_within_target"] = all(v["import_s"] <= 5.0 for k, v in out["formats"].items() if k.startswith("rosbag"))
    return out


if __name__ == "__main__":
    res = main()
    text = json.dumps(res, indent=2)
    print(text)
    (Path(__file__).parent / "results_importers.json").write_text(text + "\n")

"""Batch throughput: runs per minute of a standard run with 1 and 2 workers, and Dask's overhead.

A standard run: the default hatchback on its dashboard mount, calibration_town, AK09916,
a 10-minute drive at 50 Hz with traffic, every calibrator of ``methods = "all"``. The
vehicle solve is done (and cached) before timing. Each configuration runs the same
``--runs`` seeds into a fresh folder; the time is the whole ``run_batch`` call (worker
start-up included) and, separately, the steady rate between the first and the last
result. The configurations are interleaved ``--repeats`` times and the best repeat of
each is compared; each result also says how many cores other processes kept busy
meanwhile (from /proc/stat less our own CPU time), since the machine may be shared. Prints one JSON object (also written to ``benchmarks/bench_batch.json``).

    PYTHONPATH=src python benchmarks/bench_batch.py [--runs 16]
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import resource
import shutil
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).parent


def spec_text(n: int) -> str:
    return f"""name = "bench_standard"
[grid]
vehicle = ["hatchback"]
mount = ["dashboard"]
route = ["calibration_town"]
sensor = ["AK09916"]
seed = {{first = 1, count = {n}}}
duration_s = [600]
rate_hz = [50]
traffic = [true]
[evaluation]
methods = "all"
metrics = ["heading_rmse_deg", "heading_p95_deg", "heading_max_deg"]
train_fraction = 0.3
"""


def _busy_core_s() -> float:
    """Busy CPU time of the whole machine so far [core-seconds] (/proc/stat)."""
    with open("/proc/stat") as fh:
        f = [int(x) for x in fh.readline().split()[1:]]
    idle = f[3] + f[4]
    return (sum(f[:8]) - idle) / os.sysconf("SC_CLK_TCK")


def _own_cpu_s() -> float:
    """CPU time of this process and its reaped children (the pool or Dask workers) [s]."""
    a, b = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    return a.ru_utime + a.ru_stime + b.ru_utime + b.ru_stime


def timed(spec, executor_factory, tmp: Path, label: str) -> dict:
    from vehiclemag.apps.batch import store
    from vehiclemag.apps.batch.driver import run_batch

    out = tmp / label
    shutil.rmtree(out, ignore_errors=True)
    busy0, own0 = _busy_core_s(), _own_cpu_s()
    epoch0 = time.time()
    t0 = time.perf_counter()
    with executor_factory() as ex:
        t_start = time.perf_counter() - t0
        summary = run_batch(spec, out, ex, progress=False)
    wall = time.perf_counter() - t0
    busy, own = _busy_core_s() - busy0, _own_cpu_s() - own0
    table = store.read_results(out)
    fin = sorted(table.column("finished_at").to_pylist())
    steady = 60.0 * (len(fin) - 1) / (fin[-1] - fin[0]) if len(fin) > 1 and fin[-1] > fin[0] else None
    run_s = table.column("elapsed_s").to_pylist()
    return {"executor": label, "workers": ex.n_workers, "runs": summary.done, "failed": summary.failed,
            "wall_s": round(wall, 2), "executor_start_s": round(t_start, 2),
            "first_result_s": round(fin[0] - epoch0, 2),
            "runs_per_min": round(60.0 * summary.done / wall, 2),
            "steady_runs_per_min": None if steady is None else round(steady, 2),
            "mean_run_s": round(sum(run_s) / len(run_s), 3),
            "mean_run_cpu_s": round(sum(table.column("cpu_s").to_pylist()) / len(run_s), 3),
            "own_cores_used": round(own / wall, 2),
            "other_processes_cores_busy": round(max(0.0, busy - own) / wall, 2)}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=16)
    ap.add_argument("--no-dask", action="store_true")
    ap.add_argument("--repeats", type=int, default=2, help="interleaved repeats of the three configurations")
    args = ap.parse_args(argv)

    from vehiclemag.apps.batch import runs, spec as spec_mod
    from vehiclemag.apps.batch.executors import DaskExecutor, LocalExecutor

    tmp = Path(tempfile.mkdtemp(prefix="bench_batch_"))
    (tmp / "spec.toml").write_text(spec_text(args.runs))
    spec = spec_mod.load(tmp / "spec.toml")
    c = runs.expand(spec)[0]
    t0 = time.perf_counter()
    runs.prepare_vehicle(c.run.vehicle.source, c.run.vehicle.content_hash, (c.run.mount,), True)
    prep_s = time.perf_counter() - t0
    load_before = os.getloadavg()
    configs = [("pool-1", lambda: LocalExecutor(1)), ("pool-2", lambda: LocalExecutor(2))]
    if not args.no_dask:
        configs.append(("dask-local-2", lambda: DaskExecutor(local_workers=2)))
    results = []
    for rep in range(args.repeats):  # interleaved, so that load from others hits all alike
        for label, factory in configs:
            r = timed(spec, factory, tmp, label)
            r["repeat"] = rep
            results.append(r)
            print(json.dumps(r), file=sys.stderr, flush=True)
    load_after = os.getloadavg()
    # per configuration: the best repeat (least disturbed by other processes)
    by = {}
    for r in results:
        if r["executor"] not in by or r["wall_s"] < by[r["executor"]]["wall_s"]:
            by[r["executor"]] = r
    out = {
        "standard_run": "hatchback / dashboard / calibration_town / AK09916, 600 s at 50 Hz, traffic, "
                        "methods=all (7), train_fraction 0.3",
        "prepare_vehicle_s": round(prep_s, 2),
        "results": results,
        "best": by,
        "speedup_1_to_2_workers": round(by["pool-2"]["runs_per_min"] / by["pool-1"]["runs_per_min"], 3),
        "steady_speedup_1_to_2_workers": (round(by["pool-2"]["steady_runs_per_min"]
                                                / by["pool-1"]["steady_runs_per_min"], 3)
                                          if by["pool-1"]["steady_runs_per_min"] else None),
        "machine": {"cpus": os.cpu_count(), "python": platform.python_version(),
                    "loadavg_before": [round(x, 2) for x in load_before],
                    "loadavg_after": [round(x, 2) for x in load_after]},
    }
    if "dask-local-2" in by:
        d, p = by["dask-local-2"], by["pool-2"]
        out["dask_overhead_wall_s"] = round(d["wall_s"] - p["wall_s"], 2)
        out["dask_overhead_pct"] = round(100.0 * (d["wall_s"] / p["wall_s"] - 1.0), 1)
        out["dask_overhead_per_run_s"] = round((d["wall_s"] - p["wall_s"]) / max(1, d["runs"]), 3)
    shutil.rmtree(tmp, ignore_errors=True)
    (HERE / "bench_batch.json").write_text(json.dumps(out, indent=1) + "\n")
    json.dump(out, sys.stdout, indent=1)
    sys.stdout.write("\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())

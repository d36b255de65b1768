"""Runs of a batch: stable ids, and the run function (the drive chain with its evaluation → one row).

A run id is the SHA-256 (first 20 hex digits) of the run's full configuration: every
factor (a vehicle and a route by the hash of their files, not only their names), the
evaluation (methods, train fraction) and the seed. The same spec run twice, on any
machine or executor, gives the same ids; editing a vehicle's mesh gives new ones.
The package version is recorded in each row but is not part of the id (a ``--resume``
after an upgrade keeps the rows already computed).

:func:`execute` never raises for a failing run: it returns ``("failed", record)`` with
the error and traceback, so one bad route never stops a batch. It is what the executors
ship to worker processes, so it takes and returns plain dicts.
"""

from __future__ import annotations

import functools
import hashlib
import json
import os
import socket
import threading
import time
import traceback
from dataclasses import dataclass

from vehiclemag import __version__
from vehiclemag.apps.batch.scores import STATUS, method_scores
from vehiclemag.apps.batch.spec import FACTORS, BatchSpec, RunSpec

#: Result columns that differ between two identical runs (timing, where it ran).
NONDETERMINISTIC_COLUMNS = ("elapsed_s", "cpu_s", "worker", "finished_at")
#: libsumo is process-global: one simulation per process at a time, even on a
#: multi-threaded (Dask) worker. The rest of a run (simulate, evaluate) runs in parallel.
_SUMO_LOCK = threading.Lock()

@dataclass(frozen=True)
class RunConfig:
    """One run as shipped to a worker: the run spec, the evaluation, the id."""

    run_id: str
    run: RunSpec
    methods: tuple[str, ...]
    metrics: tuple[str, ...]
    train_fraction: float

    def identity(self) -> dict:
        return identity(self.run, self.methods, self.train_fraction)

    def config_columns(self) -> dict:
        """The configuration columns of the result row (factor levels as written in the spec)."""
        r = self.run
        return {"run_id": self.run_id, "vehicle": r.vehicle.label, "mount": r.mount, "route": r.route.label,
                "sensor": r.sensor, "seed": r.seed, "duration_s": r.duration_s, "rate_hz": r.rate_hz,
                "traffic": r.traffic, "train_fraction": self.train_fraction,
                "vehicle_hash": r.vehicle.content_hash[:16], "route_hash": r.route.content_hash[:16]}

def identity(run: RunSpec, methods, train_fraction: float) -> dict:
    return {
        "vehicle": run.vehicle.identity(),
        "mount": run.mount, "route": run.route.as_dict(), "sensor": run.sensor, "seed": run.seed,
        "duration_s": run.duration_s, "rate_hz": run.rate_hz, "traffic": run.traffic,
        "methods": list(methods), "train_fraction": train_fraction,
    }

def run_id(run: RunSpec, methods, train_fraction: float) -> str:
    payload = json.dumps(identity(run, methods, train_fraction), sort_keys=True)
    return hashlib.sha256(payload.encode()).hexdigest()[:20]

def expand(spec: BatchSpec) -> list[RunConfig]:
    """Every run of the spec, in spec order, each once."""
    ev = spec.evaluation
    out, seen = [], set()
    for r in spec.runs:
        rid = run_id(r, ev.methods, ev.train_fraction)
        if rid not in seen:
            seen.add(rid)
            out.append(RunConfig(rid, r, ev.methods, ev.metrics, ev.train_fraction))
    return out

def metric_columns(methods, metrics) -> list[str]:
    """``<method>.<metric>`` for every kept metric, then ``<method>.status``."""
    cols = []
    for m in methods:
        cols += [f"{m}.{k}" for k in metrics] + [f"{m}.{STATUS}"]
    return cols

def row_columns(methods, metrics) -> list[str]:
    """All columns of a result row, in order."""
    return (["run_id", *FACTORS, "train_fraction", "vehicle_hash", "route_hash"]
            + metric_columns(methods, metrics)
            + ["samples", "distance_m", "end_reason", "hard_iron_body_uT", "vehiclemag_version",
               *NONDETERMINISTIC_COLUMNS])

# ---------------------------------------------------------------------------- in a worker

@functools.lru_cache(maxsize=8)
def _vehicle(source: str, content_hash: str):
    from vehiclemag.vehicle.description import resolve_vehicle

    return resolve_vehicle(source)

@functools.lru_cache(maxsize=16)
def _response(source: str, content_hash: str, mount: str):
    from vehiclemag.chain import response_at_mount

    return response_at_mount(_vehicle(source, content_hash), mount)

@functools.lru_cache(maxsize=8)
def _traffic(source: str, content_hash: str):
    from vehiclemag.chain import traffic_model_of

    return traffic_model_of(_vehicle(source, content_hash))

def _scenario(route):
    from vehiclemag.drive import scenarios

    if route.scenario is not None:
        return scenarios.get(route.scenario)
    return scenarios.from_files(route.net, route.routes, ego_id=route.ego, anchor=route.anchor,
                                anchor_alt_m=route.anchor_alt_m)

def prepare_vehicle(source: str, content_hash: str, mounts: tuple[str, ...], traffic: bool) -> dict:
    """Solve a vehicle (and its responses at ``mounts``) into the on-disk cache, once per batch.

    Run before the drives so that the workers read the solution from the cache instead of
    each solving it; cache writes are atomic (``os.replace``), so two processes doing this
    at once only waste time, never corrupt an entry.
    """
    t0 = time.perf_counter()
    for m in mounts:
        _response(source, content_hash, m)
    if traffic:
        _traffic(source, content_hash)
    return {"vehicle": source, "seconds": time.perf_counter() - t0}

def simulate_run(cfg: RunConfig):
    """The drive of one run, evaluated (a :class:`vehiclemag.chain.DriveResult`)."""
    from vehiclemag.chain import DriveChain

    r = cfg.run
    traffic = _traffic(r.vehicle.source, r.vehicle.content_hash) if r.traffic else False
    chain = DriveChain(vehicle=_vehicle(r.vehicle.source, r.vehicle.content_hash), mount=r.mount,
                       scenario=_scenario(r.route), sensor=r.sensor, duration_s=r.duration_s, rate_hz=r.rate_hz,
                       seed=r.seed, traffic=traffic)
    with _SUMO_LOCK:
        traj = chain.trajectory()
    return chain.run(trajectory=traj, response=_response(r.vehicle.source, r.vehicle.content_hash, r.mount),
                     evaluate={"methods": list(cfg.methods), "train_fraction": cfg.train_fraction})

def compute_row(cfg: RunConfig) -> dict:
    """The result row of one run (raises on failure)."""
    import numpy as np

    t0, c0 = time.perf_counter(), time.process_time()
    drive = simulate_run(cfg)
    log, traj = drive.log, drive.trajectory
    scores = method_scores(drive.evaluation, cfg.methods)
    row = cfg.config_columns()
    for m in cfg.methods:
        for k in cfg.metrics:
            row[f"{m}.{k}"] = scores[m][k]
        row[f"{m}.{STATUS}"] = str(scores[m][STATUS])
    row.update(samples=int(len(log.mag)), distance_m=float(traj.summary()["distance_m"]),
               end_reason=str(traj.metadata.get("end_reason", "")),
               hard_iron_body_uT=float(np.linalg.norm(log.constants["hard_iron_body_T"]) * 1e6),
               vehiclemag_version=__version__, elapsed_s=time.perf_counter() - t0,
               cpu_s=time.process_time() - c0,
               worker=f"{socket.gethostname()}:{os.getpid()}", finished_at=time.time())
    return row

def execute(cfg: RunConfig) -> tuple[str, dict]:
    """``("ok", row)`` or ``("failed", record)``; never raises for a failing run."""
    t0 = time.perf_counter()
    try:
        return "ok", compute_row(cfg)
    except Exception as err:  # a failing run is data, not a crash of the batch
        rec = cfg.config_columns()
        rec.update(error_type=type(err).__name__, error=str(err), traceback=traceback.format_exc(),
                   elapsed_s=time.perf_counter() - t0, worker=f"{socket.gethostname()}:{os.getpid()}",
                   finished_at=time.time())
        return "failed", rec


"""Run a batch spec: prepare the vehicles, execute the runs, store every outcome, show progress.

1. Expand the spec into runs (:func:`vehiclemag.apps.batch.runs.expand`); with ``resume``
   skip the run ids already in ``DIR/results`` (runs that only failed are tried again).
   One batch at a time writes a folder (:func:`~vehiclemag.apps.batch.store.folder_lock`), and
   ``resume`` takes only the spec the folder was started with (:func:`check_resume`: what
   differs is named), so one folder never mixes two plans.
2. Solve each vehicle once into the on-disk cache, one task per vehicle on the same
   executor (so that workers, local or on a cluster with a shared cache folder, read the
   solution instead of each solving it).
3. Execute the runs; each result row or failure record is appended to the store as it
   arrives. A run that raises is a failure record, never the end of the batch.
"""

from __future__ import annotations

import shutil
import sys
import time
from dataclasses import dataclass
from pathlib import Path

from vehiclemag import __version__
from vehiclemag.apps.batch import runs as runs_mod
from vehiclemag.apps.batch import store as store_mod
from vehiclemag.apps.batch.executors import Executor, WorkerLost
from vehiclemag.apps.batch.spec import BatchSpec
from vehiclemag.errors import InputError


@dataclass
class BatchSummary:
    total: int
    skipped: int
    done: int
    failed: int
    seconds: float
    executor: dict
    out: str

    def as_dict(self) -> dict:
        return {"runs": self.total, "skipped": self.skipped, "done": self.done, "failed": self.failed,
                "seconds": self.seconds,
                "runs_per_min": 60.0 * (self.done + self.failed) / self.seconds if self.seconds > 0 else None,
                **self.executor, "out": self.out}


class Progress:
    """One stderr line: done / failed / remaining, rate and ETA (redrawn on a terminal,
    printed every ``every_s`` seconds otherwise)."""

    def __init__(self, total: int, *, stream=None, every_s: float = 10.0, enabled: bool = True):
        self.total = total
        self.done = 0
        self.failed = 0
        self.stream = stream or sys.stderr
        self.tty = hasattr(self.stream, "isatty") and self.stream.isatty()
        self.every_s = every_s
        self.enabled = enabled
        self.t0 = time.monotonic()
        self._last = -1e9

    def line(self) -> str:
        n = self.done + self.failed
        el = time.monotonic() - self.t0
        rem = self.total - n
        if n:
            eta = el / n * rem
            eta_s = f"{int(eta // 3600)}:{int(eta % 3600 // 60):02d}:{int(eta % 60):02d}"
            rate = f"{60 * n / el:.1f} runs/min" if el > 0 else ""
        else:
            eta_s, rate = "?", ""
        return (f"batch: {self.done} done, {self.failed} failed, {rem} remaining of {self.total}"
                f"  {rate}  ETA {eta_s}")

    def update(self, ok: bool, force: bool = False):
        if ok:
            self.done += 1
        else:
            self.failed += 1
        self.show(force)

    def show(self, force: bool = False):
        if not self.enabled:
            return
        now = time.monotonic()
        if self.tty:
            self.stream.write("\r" + self.line() + "\x1b[K")
            self.stream.flush()
        elif force or now - self._last >= self.every_s or self.done + self.failed == self.total:
            self.stream.write(self.line() + "\n")
            self.stream.flush()
            self._last = now

    def finish(self):
        if self.enabled and self.tty:
            self.stream.write("\n")
            self.stream.flush()


def _check_out_dir(out: Path, resume: bool):
    has = any((out / store_mod.RESULTS).glob("part-*.parquet")) or any(
        (out / store_mod.FAILURES).glob("part-*.parquet"))
    if has and not resume:
        raise InputError(f"--out {out}: already holds batch results; add --resume to continue it, "
                         "or give a new folder")


def plan(spec: BatchSpec, configs) -> dict:
    """What a folder's runs were planned from: the factor levels (as written), the files' content
    hashes and the evaluation; kept in ``batch.json`` to refuse a ``--resume`` of another spec."""
    import json

    factors = {f: [] for f in runs_mod.FACTORS}
    vehicles, routes = {}, {}
    for c in configs:
        cols = c.config_columns()
        for f in runs_mod.FACTORS:
            if cols[f] not in factors[f]:
                factors[f].append(cols[f])
        vehicles[c.run.vehicle.label] = c.run.vehicle.content_hash[:16]
        routes[c.run.route.label] = c.run.route.content_hash[:16]
    ev = spec.evaluation
    p = {"factors": factors, "vehicles": vehicles, "routes": routes, "methods": list(ev.methods),
         "metrics": list(ev.metrics), "train_fraction": ev.train_fraction}
    return json.loads(json.dumps(p))  # as read back from batch.json


def _short(values, n: int = 4) -> str:
    s = ", ".join(map(repr, values[:n]))
    return s + (f" and {len(values) - n} more" if len(values) > n else "")


def _differences(old: dict, new: dict) -> list[str]:
    diffs = []
    for key in ("methods", "metrics", "train_fraction"):
        if key in old and old[key] != new[key]:
            diffs.append(f"evaluation.{key} {old[key]!r} -> {new[key]!r}")
    for f, levels in new["factors"].items():
        was = old.get("factors", {}).get(f)
        if was is None or was == levels:
            continue
        added = [v for v in levels if v not in was]
        removed = [v for v in was if v not in levels]
        parts = ([f"adds {_short(added)}"] if added else []) + ([f"drops {_short(removed)}"] if removed else [])
        diffs.append(f"{f} " + ("; ".join(parts) if parts else "levels reordered"))
    for kind in ("vehicles", "routes"):
        for label, h in new[kind].items():
            was = old.get(kind, {}).get(label)
            if was is not None and was != h:
                diffs.append(f"{kind[:-1]} {label!r}: its files changed (content hash {was} -> {h})")
    return diffs


def check_resume(spec: BatchSpec, out_dir, configs) -> None:
    """Refuse to resume ``out_dir`` with a spec other than the one it was started with."""
    old = store_mod.read_manifest(out_dir)
    if not old or "run_ids" not in old:
        return  # a folder killed before its manifest: nothing to compare with
    new_ids = {c.run_id for c in configs}
    old_ids = set(old["run_ids"])
    new_plan = plan(spec, configs)
    diffs = _differences(old.get("plan") or {"methods": old.get("methods"), "metrics": old.get("metrics")},
                         new_plan)
    if new_ids != old_ids and not diffs:
        diffs = [f"{len(new_ids - old_ids)} of its runs are not in the folder's plan, "
                 f"{len(old_ids - new_ids)} of the folder's are not in this spec"]
    if diffs:
        raise InputError(f"--resume {out_dir}: this spec is not the one the folder was started with: "
                         + "; ".join(diffs) + ". Resume with the folder's own spec (DIR/spec.toml), "
                         "or give a new --out")


def run_batch(spec: BatchSpec, out_dir, executor: Executor, *, resume: bool = False, progress: bool = True,
              flush_rows: int = 64, flush_s: float = 10.0) -> BatchSummary:
    """Execute every run of ``spec`` not yet in ``out_dir`` and store the outcomes there."""
    with store_mod.folder_lock(out_dir):
        return _run_batch(spec, Path(out_dir), executor, resume=resume, progress=progress,
                          flush_rows=flush_rows, flush_s=flush_s)


def _run_batch(spec, out, executor, *, resume, progress, flush_rows, flush_s) -> BatchSummary:
    _check_out_dir(out, resume)
    t0 = time.monotonic()
    configs = runs_mod.expand(spec)
    if resume:
        check_resume(spec, out, configs)
    done_ids = store_mod.completed_ids(out) if resume else set()
    todo = [c for c in configs if c.run_id not in done_ids]
    ev = spec.evaluation
    columns = runs_mod.row_columns(ev.methods, ev.metrics)
    fail_columns = list(columns[: columns.index("vehicle_hash") + 2]) + list(store_mod.FAILURE_COLUMNS)
    store = store_mod.ResultStore(out, columns, fail_columns, flush_rows=flush_rows, flush_s=flush_s)
    if spec.source is not None and Path(spec.source).is_file():
        if not (out / "spec.toml").exists() or Path(spec.source).resolve() != (out / "spec.toml").resolve():
            shutil.copyfile(spec.source, out / "spec.toml")
    manifest = {"name": spec.name, "spec_hash": spec.text_hash, "runs": len(configs),
                "run_ids": [c.run_id for c in configs], "columns": columns, "plan": plan(spec, configs),
                "factors": list(runs_mod.FACTORS), "methods": list(ev.methods), "metrics": list(ev.metrics),
                "vehiclemag_version": __version__, "executor": executor.describe(),
                "started_at": time.time(), "finished_at": None}
    store_mod.write_manifest(out, manifest)

    bar = Progress(len(todo), enabled=progress)
    # 2. one solve per vehicle (and its mounts), shared through the on-disk cache
    prep = {}
    for c in todo:
        key = (c.run.vehicle.source, c.run.vehicle.content_hash)
        mounts, traffic = prep.get(key, ((), False))
        prep[key] = (tuple(dict.fromkeys(mounts + (c.run.mount,))), traffic or c.run.traffic)
    prep_items = [(k[0], k[1], m, t) for k, (m, t) in prep.items()]
    if progress and prep_items:
        print(f"batch: preparing {len(prep_items)} vehicle(s) (a solve not yet in the cache takes minutes)",
              file=sys.stderr, flush=True)
    for _ in executor.map_unordered(_prepare, prep_items):
        pass  # a vehicle that fails to solve fails its runs, each with the error and traceback
    # 3. the runs
    bar.t0 = time.monotonic()
    bar.show(force=True)
    done = failed = 0
    try:
        for i, res in executor.map_unordered(runs_mod.execute, todo):
            if isinstance(res, WorkerLost):
                rec = todo[i].config_columns()
                rec.update(error_type="WorkerLost", error=res.message, traceback="", elapsed_s=None,
                           worker=None, finished_at=time.time())
                res = ("failed", rec)
            status, row = res
            if status == "ok":
                store.add(row)
                done += 1
            else:
                store.add_failure(row)
                failed += 1
            bar.update(status == "ok")
    finally:
        store.flush()
        bar.finish()
    manifest["finished_at"] = time.time()
    store_mod.write_manifest(out, manifest)
    return BatchSummary(total=len(configs), skipped=len(configs) - len(todo), done=done, failed=failed,
                        seconds=time.monotonic() - t0, executor=executor.describe(), out=str(out))


def _prepare(item):
    source, content_hash, mounts, traffic = item
    try:
        return "ok", runs_mod.prepare_vehicle(source, content_hash, mounts, traffic)
    except Exception as err:  # reported by the runs of this vehicle
        return "failed", {"error": f"{type(err).__name__}: {err}"}

"""Running a suite: every case × seed, every calibrator scored like a built-in, judged on the thresholds.

One job is one (case, seed): the log is simulated (or read) once and every calibrator is
evaluated on it by :func:`vehiclemag.evaluation.evaluate_log` — the same split, tilt,
reference, metrics and CRLB ratio as the built-in methods. Jobs run on the batch runner's
process pool (``workers > 1``; field solves come from the on-disk cache, so only the first
job of a vehicle solves it) or in this process (``workers = 1``, which also accepts
calibrator objects that cannot be pickled, e.g. classes defined in a test).
"""

from __future__ import annotations

import math
import time
import traceback
from dataclasses import dataclass

from vehiclemag.apps.check.suite import UPPER_BOUNDS, Case, Suite, load_suite

SCORE_KEYS = ("status", "reason", *UPPER_BOUNDS, "crlb_heading_rmse_deg")


@dataclass(frozen=True)
class Outcome:
    """The verdict of one calibrator on one case and seed."""

    case: str
    seed: int | None
    calibrator: str
    scores: dict
    failures: tuple
    error: str = ""
    elapsed_s: float = 0.0

    @property
    def passed(self) -> bool:
        return not self.failures and not self.error

    @property
    def test_name(self) -> str:
        seed = "" if self.seed is None else f"[seed={self.seed}]"
        return f"{self.case}{seed}::{self.calibrator}"


def judge(case: Case, scores: dict) -> tuple[str, ...]:
    """The thresholds ``scores`` (one method's ``evaluate --json`` entry) break, as readable lines."""
    t = case.thresholds
    status, reason = scores.get("status"), scores.get("reason") or ""
    if t.must_refuse:
        return () if status == "refused" else (f"must refuse, but status is {status!r}",)
    if status == "refused":
        return (f"refused: {reason}",)
    out = []
    if status == "flagged" and not t.allow_flagged:
        out.append(f"flagged ({reason}) and allow_flagged = false")
    for key, limit in t.bounds.items():
        value = scores.get(key)
        if value is None or (isinstance(value, float) and math.isnan(value)):
            out.append(f"{key} is not available (needs {'a simulated log' if 'error' in key else 'a bound'})")
        elif value > limit:
            out.append(f"{key} = {value:.3g} > {limit:g}")
    return tuple(out)


def _simulate(case: Case, seed: int):
    """The case's drive through the one drive chain: without disturbances steady 12 V loads and
    no traffic (their constant fields fold into the hard iron); with them, traffic and the
    default switching loads."""
    from vehiclemag.chain import DriveChain

    chain = DriveChain(vehicle=case.vehicle, mount=case.mount, scenario=case.scenario, sensor=case.sensor,
                       duration_s=case.duration_s, rate_hz=case.rate_hz, seed=seed,
                       currents="default" if case.disturbances else "steady", traffic=case.disturbances)
    return chain.run().log


def _evaluate(case: Case, seed: int | None, calibrators) -> dict:
    from vehiclemag.evaluation import evaluate_log

    kw = {"train_fraction": case.train_fraction, "tilt": case.tilt}
    if case.is_real:
        from vehiclemag.io.detect import load_log

        log = load_log(case.log, format=case.format)
        if case.train_log is not None:
            kw["train_log"] = load_log(case.train_log, format=case.train_format)
    else:
        log = _simulate(case, seed)
    return evaluate_log(log, methods=list(calibrators), **kw).as_dict()["methods"]


def calibrator_label(cal) -> str:
    """The key a calibrator object's scores have in the evaluation (its ``name``)."""
    return getattr(cal, "name", None) or type(cal).__name__


def run_job(job: dict) -> list[dict]:
    """One (case, seed) in a worker: plain dicts in and out (pickled by the process pool)."""
    from vehiclemag.estimation.calibration.user import load_calibrator

    suite = load_suite(job["suite"])
    case = suite.cases[job["case_index"]]
    t0 = time.perf_counter()
    try:
        from vehiclemag.evaluation.evaluate import METHODS

        # built-in names go to the evaluation as names (their result key); others as objects
        cals = [c if isinstance(c, str) and c in METHODS else load_calibrator(c) for c in job["calibrators"]]
        names = [c if isinstance(c, str) else calibrator_label(c) for c in cals]
        results = _evaluate(case, job["seed"], cals)
        rows = [{"calibrator": n, "scores": {k: results.get(n, {}).get(k) for k in SCORE_KEYS}, "error": ""}
                for n in names]
    except Exception as err:  # one failing case is a failing test, not a crashed check
        msg = f"{type(err).__name__}: {err}"
        rows = [{"calibrator": str(c), "scores": {}, "error": msg, "traceback": traceback.format_exc()}
                for c in job["calibrators"]]
    dt = time.perf_counter() - t0
    for r in rows:
        r.update(case_index=job["case_index"], seed=job["seed"], elapsed_s=dt)
    return rows


def jobs(suite: Suite, calibrators) -> list[dict]:
    out = []
    for i, case in enumerate(suite.cases):
        seeds = (None,) if case.is_real else case.seeds
        out += [{"suite": suite.path, "case_index": i, "seed": s, "calibrators": tuple(calibrators)} for s in seeds]
    return out


def run_suite(suite: Suite, calibrators=None, *, workers: int = 1, progress=None) -> list[Outcome]:
    """Every outcome of ``suite`` for ``calibrators`` (default: the suite's own list).

    ``calibrators``: names, ``module:Name`` texts, TOML files or, with ``workers = 1``,
    Calibrator objects or functions. Outcomes come back in suite order.
    """
    cals = tuple(calibrators or suite.calibrators)
    todo = jobs(suite, cals)
    rows: list[list[dict]] = [None] * len(todo)
    if workers <= 1 or len(todo) == 1:
        for i, job in enumerate(todo):
            rows[i] = run_job(job)
            if progress:
                progress(i + 1, len(todo))
    else:
        if not all(isinstance(c, str) for c in cals):
            from vehiclemag.errors import InputError

            raise InputError("check: calibrator objects run with workers = 1; give names or module:Name "
                             "texts to run in parallel")
        from vehiclemag.apps.batch.executors import LocalExecutor, WorkerLost

        with LocalExecutor(workers) as ex:
            for done, (i, result) in enumerate(ex.map_unordered(run_job, todo), 1):
                if isinstance(result, WorkerLost):
                    result = [{"calibrator": str(c), "scores": {}, "error": f"worker lost: {result.message}",
                               "case_index": todo[i]["case_index"], "seed": todo[i]["seed"], "elapsed_s": 0.0}
                              for c in cals]
                rows[i] = result
                if progress:
                    progress(done, len(todo))
    outcomes = []
    for block in rows:
        for r in block:
            case = suite.cases[r["case_index"]]
            failures = () if r["error"] else judge(case, r["scores"])
            outcomes.append(Outcome(case.name, r["seed"], r["calibrator"], r["scores"], failures,
                                    r["error"], r["elapsed_s"]))
    return outcomes

"""A check suite for every built-in calibrator and, through the external-program protocol, for
peer calibrators from PyPI (magyc's ellipsoid / sphere / gyro-aided fits, lsq-ellipse's 2D fit);
prints JSON: per calibrator, cases passed, median / max heading RMSE, refusals, and the run time.

    python benchmarks/bench_check.py [--suite smoke|standard|FILE] [--peers-python PY] [--workers N]
        [--out benchmarks/results_check_SUITE.json] [--junit docs/check/SUITE.xml]

The peers run only with ``--peers-python`` (or ``VEHICLEMAG_PEERS_PYTHON``): an interpreter with
``pip install magyc lsq-ellipse`` (they pin numpy < 2, so not the project's environment). They are
a benchmark, not a dependency.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
PEERS = ("magyc_ellipsoid", "magyc_sphere", "magyc_ls", "lsq_ellipse")
PEER_NEEDS = {"magyc_ls": ["gyro"], "lsq_ellipse": ["gravity"]}


def peer_tomls(python: str, folder: Path) -> list[str]:
    out = []
    for method in PEERS:
        needs = PEER_NEEDS.get(method, [])
        p = folder / f"{method}.toml"
        p.write_text("[calibrator]\n"
                     f'name = "peer:{method}"\n'
                     f'command = ["{python}", "{HERE / "peers" / "peer_calibrator.py"}", "{method}", '
                     '"{input}", "{meta}", "{output}"]\n'
                     f"needs = {json.dumps(needs)}\n"
                     "timeout_s = 120\n")
        out.append(str(p))
    return out


def summary(outcomes, name: str) -> dict:
    mine = [o for o in outcomes if o.calibrator == name]
    rmse = [o.scores.get("heading_rmse_deg") for o in mine if o.scores.get("status") in ("ok", "flagged")]
    rmse = [r for r in rmse if r is not None]
    return {
        "checks": len(mine), "passed": sum(o.passed for o in mine),
        "refused": sum(o.scores.get("status") == "refused" for o in mine),
        "errors": sum(bool(o.error) for o in mine),
        "median_rmse_deg": statistics.median(rmse) if rmse else None,
        "max_rmse_deg": max(rmse) if rmse else None,
        "ok_above_10deg": sum(1 for o in mine if o.scores.get("status") == "ok"
                              and (o.scores.get("heading_rmse_deg") or 0) > 10),
    }


def main(argv=None) -> int:
    from vehiclemag.apps.check import report
    from vehiclemag.apps.check.run import run_suite
    from vehiclemag.apps.check.suite import load_suite, resolve_suite_path
    from vehiclemag.evaluation.evaluate import DEFAULT_METHODS

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--suite", default="smoke")
    ap.add_argument("--peers-python", default=os.environ.get("VEHICLEMAG_PEERS_PYTHON"))
    ap.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--out", default=None)
    ap.add_argument("--junit", default=None)
    args = ap.parse_args(argv)
    suite = load_suite(resolve_suite_path(args.suite))
    with tempfile.TemporaryDirectory() as tmp:
        cals = list(DEFAULT_METHODS)
        if args.peers_python:
            cals += peer_tomls(args.peers_python, Path(tmp))
        t0 = time.perf_counter()
        outcomes = run_suite(suite, cals, workers=args.workers,
                             progress=lambda d, n: print(f"\r{d}/{n}", end="", file=sys.stderr))
        elapsed = time.perf_counter() - t0
        names = list(dict.fromkeys(o.calibrator for o in outcomes))
        doc = {"suite": suite.name, "cases": len(suite.cases), "jobs": len({(o.case, o.seed) for o in outcomes}),
               "workers": args.workers, "elapsed_s": round(elapsed, 1),
               "calibrators": {n: summary(outcomes, n) for n in names}}
        if args.junit:
            Path(args.junit).parent.mkdir(parents=True, exist_ok=True)
            Path(args.junit).write_bytes(report.junit_xml(suite, outcomes))
    text = json.dumps(doc, indent=2)
    print(text)
    out = Path(args.out) if args.out else HERE / f"results_check_{suite.name}.json"
    out.write_text(text + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""How fast b converges under the graded split near the magnets, printed as one JSON object.

The mesh-refinement study (``bench_refinement.py``) checks the change from the default to
one finer level. This script takes the magnet grading (``Discretization.contact_grade``)
two steps down, 0.7 (the default) -> 0.49 -> 0.35 (about 0.7x per step; the floor
``contact_min_edge_m`` kept, as in the study), and reports per mount:

* ``b_uT`` and ``W`` at each grade, unknowns, solve seconds (of the solve itself, also
  when served from the cache);
* ``abs_db_uT``: |b(0.49) - b(0.7)| and |b(0.35) - b(0.49)| [uT];
* ``ratio`` = the second change over the first, and the observed order
  ``log(ratio) / log(0.7)`` (2 for an error falling as grade^2);
* where the ratio is below 0.75, a Richardson estimate of the limit,
  ``b_lim = b(0.35) + (b(0.35) - b(0.49)) ratio / (1 - ratio)``, and the default's distance
  from it, ``default_error_estimate_uT`` (a ratio nearer 1 makes that estimate unreliable:
  ``null``).

Run: python benchmarks/bench_magnet_grading.py [--preset sedan]  (the 0.35 level has about
twice the default's unknowns: 33,000 for the sedan, 4.5 GiB, 4-5 min on 2 cores)
"""

from __future__ import annotations

import argparse
import json
import resource
import time
from dataclasses import replace

import numpy as np

from vehiclemag.field.discretize import Discretization
from vehiclemag.field.response import response_from_solution, vehicle_solution
from vehiclemag.vehicle.description import resolve_vehicle

GRADES = (0.7, 0.49, 0.35)
#: ratios of successive changes above this are too near 1 for an extrapolation
MAX_RATIO = 0.75


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--preset", default="sedan")
    args = ap.parse_args()
    veh = resolve_vehicle(args.preset)
    base = Discretization()
    if base.contact_grade != GRADES[0]:
        raise SystemExit(f"the default contact_grade is {base.contact_grade}, this study assumes {GRADES[0]}")
    mounts = list(veh.mounts)
    pts = np.array([veh.mounts[m].position_body_m for m in mounts])
    out = {"preset": veh.name, "mounts": mounts, "grades": list(GRADES), "levels": {}}
    b, W = [], []
    for g in GRADES:
        disc = base if g == base.contact_grade else replace(base, contact_grade=g)
        t0 = time.perf_counter()
        sol = vehicle_solution(veh, disc, use_cache=True)
        r = response_from_solution(veh, sol, pts)
        b.append(r.hard_iron_T * 1e6)
        W.append(r.soft_iron)
        out["levels"][str(g)] = {
            "unknowns": sol.model.n_dof,
            "seconds": round(time.perf_counter() - t0, 1),
            "solve_seconds": round(sol.solve_seconds, 1),
            "b_uT": {m: np.round(b[-1][i], 4).tolist() for i, m in enumerate(mounts)},
            "abs_b_uT": {m: round(float(np.linalg.norm(b[-1][i])), 4) for i, m in enumerate(mounts)},
            "soft_iron": {m: np.round(W[-1][i], 5).tolist() for i, m in enumerate(mounts)},
        }
    d1 = np.linalg.norm(b[1] - b[0], axis=1)
    d2 = np.linalg.norm(b[2] - b[1], axis=1)
    ratio = d2 / d1
    ok = ratio < MAX_RATIO
    lim = b[2] + (b[2] - b[1]) * np.where(ok, ratio / (1 - np.where(ok, ratio, 0.0)), 0.0)[:, None]
    err = np.linalg.norm(lim - b[0], axis=1)
    out["abs_db_uT"] = {
        "0.7->0.49": {m: round(float(d1[i]), 4) for i, m in enumerate(mounts)},
        "0.49->0.35": {m: round(float(d2[i]), 4) for i, m in enumerate(mounts)},
    }
    out["max_dW"] = {
        "0.7->0.49": {m: round(float(np.abs(W[1][i] - W[0][i]).max()), 5) for i, m in enumerate(mounts)},
        "0.49->0.35": {m: round(float(np.abs(W[2][i] - W[1][i]).max()), 5) for i, m in enumerate(mounts)},
    }
    out["ratio"] = {m: round(float(ratio[i]), 3) for i, m in enumerate(mounts)}
    out["order"] = {m: round(float(np.log(ratio[i]) / np.log(0.7)), 2) for i, m in enumerate(mounts)}
    out["limit_abs_b_uT"] = {m: (round(float(np.linalg.norm(lim[i])), 3) if ok[i] else None)
                             for i, m in enumerate(mounts)}
    out["default_error_estimate_uT"] = {m: (round(float(err[i]), 3) if ok[i] else None)
                                        for i, m in enumerate(mounts)}
    out["default_error_estimate_rel"] = {m: (round(float(err[i] / np.linalg.norm(lim[i])), 3) if ok[i] else None)
                                         for i, m in enumerate(mounts)}
    out["peak_rss_GiB"] = round(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 2**20, 2)
    print(json.dumps(out, indent=1))


if __name__ == "__main__":
    main()

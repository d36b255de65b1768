"""One door skin and its woofer alone, graded ever finer near the magnet: how fast the
woofer-induced field at the mounts converges, printed as one JSON object.

The sheets' response to the loudspeaker magnets is what moves b most under refinement
(``bench_refinement.py``, ``bench_magnet_grading.py``). Solving one door and its woofer
alone (no other part) costs seconds, so the grading can go far below what fits the whole
vehicle: ``contact_grade`` 0.7 (the default) -> 0.49 -> 0.35 -> 0.25 -> 0.18 -> 0.13 (about
0.7x per step), with the floor ``contact_min_edge_m`` lowered to 6 mm (4 mm at the last
step) so that the grade, not the floor, sets the triangles near the magnet. Reports, per
grade: unknowns, solve seconds, the hard-iron field (door + woofer) at the console,
cup holder and windshield [uT], and the change from the previous grade [uT] and relative
to the door's field there.

A second series (``uniform``) turns the magnet grading off and makes the whole door's
triangles uniformly finer instead (longest edge 0.08 -> 0.056 -> 0.04 -> 0.028 m): whether
a slow rate is the grading's or the sheet elements'.

Run: python benchmarks/bench_door_grading.py [--preset sedan] [--door door_front_left
--speaker speaker_front_left]  (~2.5 min on 2 cores; the largest steps have ~20,000-27,000 unknowns)
"""

from __future__ import annotations

import argparse
import json
import time
from dataclasses import replace

import numpy as np

from vehiclemag.field.discretize import Discretization
from vehiclemag.field.solver import induced_field, solve_vehicle
from vehiclemag.vehicle.description import resolve_vehicle

STEPS = ((0.7, 0.006), (0.49, 0.006), (0.35, 0.006), (0.25, 0.006), (0.18, 0.006), (0.13, 0.004))
UNIFORM_EDGES_M = (0.08, 0.056, 0.04, 0.028)
#: a grade no edge reaches (edge <= 1000 x the distance to the magnet): grading off
NO_GRADING = 1e3
MOUNTS = ("console", "cup_holder", "windshield")


def _series(sub, pts, discs, keys) -> list[dict]:
    """Solve ``sub`` at each discretization; b at the points and the change per step."""
    steps, prev = [], None
    for disc in discs:
        t0 = time.perf_counter()
        sol = solve_vehicle(sub, disc)
        b = induced_field(sol, pts)[:, :, sol.columns.index("remanent")] * 1e6
        step = {k: getattr(disc, k) for k in keys}
        step.update(unknowns=sol.model.n_dof, seconds=round(time.perf_counter() - t0, 1),
                    b_uT={m: np.round(b[i], 4).tolist() for i, m in enumerate(MOUNTS)})
        if prev is not None:
            d = np.linalg.norm(b - prev, axis=1)
            step["abs_db_uT"] = {m: round(float(d[i]), 4) for i, m in enumerate(MOUNTS)}
            step["rel_db"] = {m: round(float(d[i] / np.linalg.norm(b[i])), 5) for i, m in enumerate(MOUNTS)}
        steps.append(step)
        prev = b
    return steps


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--preset", default="sedan")
    ap.add_argument("--door", default="door_front_left")
    ap.add_argument("--speaker", default="speaker_front_left")
    args = ap.parse_args()
    veh = resolve_vehicle(args.preset)
    parts = {c.name: c for c in veh.components}
    missing = [n for n in (args.door, args.speaker) if n not in parts]
    if missing:
        raise SystemExit(f"{veh.name}: no component(s) {missing}; it has {sorted(parts)}")
    sub = replace(veh, components=(parts[args.door], parts[args.speaker]), circuits=())
    pts = np.array([veh.mounts[m].position_body_m for m in MOUNTS])
    out = {"preset": veh.name, "parts": [args.door, args.speaker], "mounts": list(MOUNTS)}
    base = Discretization()
    out["steps"] = _series(sub, pts, [replace(base, contact_grade=g, contact_min_edge_m=f) for g, f in STEPS],
                           ("contact_grade", "contact_min_edge_m"))
    out["uniform"] = _series(sub, pts, [replace(base, shell_edge_m=e, contact_grade=NO_GRADING)
                                        for e in UNIFORM_EDGES_M], ("shell_edge_m",))
    print(json.dumps(out, indent=1))


if __name__ == "__main__":
    main()

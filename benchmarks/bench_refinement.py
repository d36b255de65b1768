"""Mesh-refinement study of the magnetostatics (issue 2), printed as one JSON object.

For a preset, solves the vehicle at the default discretization, with the magnets'
couplings to the sheets at the triangles' centroids instead of averaged over them
(``centroid_magnets``, the rule before 0.3.0), and at finer levels, each making one
length of the default finer by about 2/3 (the study's "next finer" levels):

* ``contact``: sheets and permeable solids closer than 5 cm split once (1 -> 4
  triangles, 1 -> 8 cubes; the default before 0.3.0);
* ``fine_shell``: every shell triangle's longest edge 0.30 -> 0.20 m;
* ``fine_mounts``: the grading near the mounts 0.7x finer (grade and its floor);
* ``fine_magnets``: the graded split near magnets 0.7x finer;
* ``fine_solid``: solid pitch / 1.5 (and the pitches of the iron next to magnets and of
  weakly magnetic solids);
* ``fine_near_mounts``: sheets within 0.8 m of any mount split to <= 0.15 m;
* ``fine_weak_solid`` (presets with weakly magnetic solids): those at the ordinary pitch,
  half theirs;
* ``fine_sheets`` (only when named in ``--levels``): the three sheet levels together
  (``fine_shell``, ``fine_mounts`` and ``fine_near_mounts``), finer than each of them:
  whether two sheet elements approach one b.
* ``free_edges`` (only when named in ``--levels``): the triangles with a corner on a
  shell's free edge split once (``Discretization.free_edge_levels``), where a thin
  permeable sheet's boundary layer (``chi t / 2`` wide) holds a panel's charge.

It reports W and b at every named mount for each, and the change from the default to
each finer level: max |dW_ij| (W is dimensionless, ~identity), |db| [uT] and
|db| / |b| per mount. Targets (issue 2): <= 1 % in W and <= 3 % in |b| from the
default to the next finer level.

Where the remanent parts' fields cancel (the console and cup holder, between the door
woofers), |db| / |b| divides the same absolute change by a small |b|. So the study also
prints, at the default discretization, each mount's ``gross_hard_iron_uT`` (the sum of
the remanent parts' free-space field magnitudes, sum_k |B_k|), its ``cancellation``
(sum_k |B_k| / |b|, :mod:`vehiclemag.field.hard_iron_sources`) and, per level,
``db_over_gross`` = |db| / sum_k |B_k|. These explain the relative figures; the targets
stay as the issue states them.

``--sheet-element`` runs the whole study with the flux (default), uniform, ``linear`` or
``linear_galerkin`` sheet element (:mod:`vehiclemag.field.sheet_linear`); the output
records it. Only the uniform element takes magnet averaging, so the others' ``centroid_magnets``
level would repeat the default and is left out.

Run: python benchmarks/bench_refinement.py [--preset hatchback] [--sheet-element uniform]
(2-8 min on 2 cores with the uniform element; the finer levels have 17,000-25,000
unknowns, solved like the default). A preset loads as car 0 (its drawn remanence), so
this is the study of ``results_refinement_car0_<preset>[_<element>].json``.
"""

from __future__ import annotations

import argparse
import json
import time

import numpy as np
from dataclasses import replace

from vehiclemag.field.discretize import Discretization
from vehiclemag.field.elements import SHEET_ELEMENTS
from vehiclemag.field.material_classes import is_weak_solid
from vehiclemag.field.hard_iron_sources import cancellation, remanent_part_fields
from vehiclemag.field.response import response_from_solution, vehicle_solution
from vehiclemag.vehicle.description import resolve_vehicle


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--preset", default="hatchback")
    ap.add_argument("--levels", nargs="+", default=None,
                    help="only these levels (default: all; 'default' is always solved)")
    ap.add_argument("--sheet-element", choices=SHEET_ELEMENTS, default=Discretization.sheet_element,
                    help=f"sheet element of every level (default: {Discretization.sheet_element}, the Discretization default)")
    args = ap.parse_args()
    veh = resolve_vehicle(args.preset)
    base = Discretization(sheet_element=args.sheet_element)
    mounts = list(veh.mounts)
    pts = np.array([veh.mounts[m].position_body_m for m in mounts])
    focus = tuple(float(v) for v in pts.reshape(-1))
    levels = {
        "default": base,
        "centroid_magnets": replace(base, magnet_average_ratio=0.0),
        "contact": replace(base, contact_levels=1),
        "fine_shell": replace(base, shell_edge_m=base.shell_edge_m * 2 / 3),
        "fine_mounts": replace(base, mount_grade=base.mount_grade * 0.7,
                               mount_min_edge_m=base.mount_min_edge_m * 0.7),
        "fine_magnets": replace(base, contact_grade=base.contact_grade * 0.7),
        "fine_solid": replace(base, solid_pitch_m=base.solid_pitch_m / 1.5,
                              magnet_iron_pitch_m=base.magnet_iron_pitch_m / 1.5,
                              weak_solid_pitch_m=base.weak_solid_pitch_m / 1.5),
        "fine_near_mounts": replace(base, focus_points_m=focus, focus_radius_m=0.8, focus_edge_m=0.15),
    }
    fine_sheets = replace(levels["fine_shell"], mount_grade=base.mount_grade * 0.7,
                          mount_min_edge_m=base.mount_min_edge_m * 0.7,
                          focus_points_m=focus, focus_radius_m=0.8, focus_edge_m=0.15)
    if args.levels and "fine_sheets" in args.levels:
        levels["fine_sheets"] = fine_sheets
    if args.levels and "free_edges" in args.levels:
        levels["free_edges"] = replace(base, free_edge_levels=1)
    if args.sheet_element != "uniform":
        del levels["centroid_magnets"]  # magnet averaging is the uniform element's only: same as default
    if any(is_weak_solid(c) for c in veh.magnetic_components):
        # weakly magnetic solids (the EV's cell-can block) at the ordinary pitch, half theirs
        levels["fine_weak_solid"] = replace(base, weak_solid_pitch_m=base.solid_pitch_m)
    if args.levels:
        unknown = set(args.levels) - set(levels)
        if unknown:
            ap.error(f"unknown level(s) {sorted(unknown)}; choose from {sorted(levels)}")
        levels = {k: v for k, v in levels.items() if k == "default" or k in args.levels}
    out = {"preset": veh.name, "sheet_element": args.sheet_element, "mounts": mounts, "levels": {}}
    resp = {}
    for name, disc in levels.items():
        t0 = time.perf_counter()
        sol = vehicle_solution(veh, disc, use_cache=True)
        r = response_from_solution(veh, sol, pts)
        resp[name] = r
        if name == "default":
            default_model = sol.model
        out["levels"][name] = {
            "discretization": disc.as_dict(),
            "elements": sol.model.n_elements,
            "unknowns": sol.model.n_dof,
            "seconds": round(time.perf_counter() - t0, 1),  # wall time of this run (a cache hit is ~0)
            "solve_seconds": round(sol.solve_seconds, 1),  # of the solve itself, when it was computed
            "hard_iron_uT": {m: np.round(r.hard_iron_T[i] * 1e6, 3).tolist() for i, m in enumerate(mounts)},
            "soft_iron": {m: np.round(r.soft_iron[i], 5).tolist() for i, m in enumerate(mounts)},
        }

    parts, part_fields = remanent_part_fields(default_model, pts, base.near_ratio)
    gross = np.linalg.norm(part_fields, axis=1).sum(axis=1)  # (P,) [T]
    cancel = cancellation(part_fields, resp["default"].hard_iron_T)
    out["hard_iron_parts"] = list(parts)
    out["gross_hard_iron_uT"] = {m: round(float(gross[i] * 1e6), 3) for i, m in enumerate(mounts)}
    out["cancellation"] = {m: round(float(cancel[i]), 1) for i, m in enumerate(mounts)}

    def change(a, b):
        dW = np.abs(resp[b].soft_iron - resp[a].soft_iron).max(axis=(1, 2))
        nb = np.linalg.norm(resp[b].hard_iron_T, axis=1)
        abs_db = np.linalg.norm(resp[b].hard_iron_T - resp[a].hard_iron_T, axis=1)
        db = abs_db / np.maximum(nb, 1e-12)
        return {
            "abs_db_uT": {m: round(float(np.linalg.norm(resp[b].hard_iron_T[i] - resp[a].hard_iron_T[i]) * 1e6), 3)
                          for i, m in enumerate(mounts)},
            "max_dW": {m: round(float(dW[i]), 5) for i, m in enumerate(mounts)},
            "rel_db": {m: round(float(db[i]), 4) for i, m in enumerate(mounts)},
            "worst_max_dW": round(float(dW.max()), 5),
            "worst_rel_db": round(float(db.max()), 4),
            "db_over_gross": {m: round(float(abs_db[i] / gross[i]), 5) for i, m in enumerate(mounts)},
            "worst_db_over_gross": round(float((abs_db / gross).max()), 5),
        }

    out["changes"] = {name: change("default", name) for name in levels if name != "default"}
    out["targets"] = {"max_dW": 0.01, "rel_db": 0.03}
    print(json.dumps(out, indent=1))


if __name__ == "__main__":
    main()

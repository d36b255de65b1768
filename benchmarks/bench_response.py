"""Benchmark of the magnetostatics (issue 2 figures), printed as one JSON object.

For each preset: elements, unknowns, solve time (assembly + LU + all excitations),
the time to evaluate the response at all mounts plus a 20x20x10 cabin grid, and the
peak resident memory of the process doing it (each preset in a fresh process).
Then the throughput of evaluating a MountResponse for 10^6 (Earth field, currents)
samples. Targets: <= 60 s and <= 4 GiB per preset; >= 1e7 samples/s.

Run: python benchmarks/bench_response.py [--presets hatchback,sedan,ev] [--thin-rim-levels N]
[--sheet-element NAME] [--plain-cells]
The cache is bypassed (a fresh solve is measured). ``--thin-rim-levels`` measures the opt-in
rim grading of thin solids (``Discretization.thin_rim_levels``; default 0, the default
discretization); ``--sheet-element`` another sheet element (``Discretization.sheet_element``); ``--plain-cells``
the permeable plates on the plain voxel cells instead of their own grids (``Discretization.plate_cells=False``).
Each mount's W (soft iron, 3x3) and b (hard iron of the preset's car, uT) are in the rows, for
comparing discretizations.
"""

from __future__ import annotations

import argparse
import json
import multiprocessing as mp
import resource
import time

import numpy as np


def _one_preset(name: str, thin_rim_levels: int, sheet_element: str, plate_cells: bool, queue) -> None:
    from vehiclemag.field.discretize import Discretization
    from vehiclemag.field.response import cabin_grid, response_from_solution, vehicle_solution
    from vehiclemag.vehicle.description import resolve_vehicle

    t0 = time.perf_counter()
    veh = resolve_vehicle(name)
    t_load = time.perf_counter() - t0
    disc = Discretization(thin_rim_levels=thin_rim_levels, sheet_element=sheet_element, plate_cells=plate_cells)
    t0 = time.perf_counter()
    sol = vehicle_solution(veh, disc, use_cache=False)
    t_solve = time.perf_counter() - t0
    grid, keep = cabin_grid(veh)
    mounts = np.array([m.position_body_m for m in veh.mounts.values()])
    pts = np.vstack([mounts, grid[keep]])
    t0 = time.perf_counter()
    resp = response_from_solution(veh, sol, pts)
    t_resp = time.perf_counter() - t0
    peak_kib = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    queue.put({
        "preset": name,
        "thin_rim_levels": thin_rim_levels,
        "sheet_element": sheet_element,
        "plate_cells": plate_cells,
        "elements": sol.model.n_elements,
        "sheet_triangles": len(sol.model.sheets),
        "solid_cells": len(sol.model.cells),
        "unknowns": sol.model.n_dof,
        "solid_overlaps_removed": sol.model.overlaps.as_dict(),  # a fresh solve: its model has them
        "excitations": len(sol.columns),
        "load_s": round(t_load, 2),
        "solve_s": round(t_solve, 2),
        "points": len(pts),
        "grid_points_outside_parts": int(keep.sum()),
        "response_s": round(t_resp, 2),
        "total_s": round(t_load + t_solve + t_resp, 2),
        "peak_rss_GiB": round(peak_kib / 2**20, 3),
        "hard_iron_at_mounts_uT": {
            m: round(float(np.linalg.norm(resp.hard_iron_T[i])) * 1e6, 2) for i, m in enumerate(veh.mounts)
        },
        "mounts": {
            m: {"W": np.round(resp.soft_iron[i], 6).tolist(), "b_uT": np.round(resp.hard_iron_T[i] * 1e6, 3).tolist()}
            for i, m in enumerate(veh.mounts)
        },
    })


def evaluation_throughput(n: int = 1_000_000) -> dict:
    from vehiclemag.field.discretize import Discretization
    from vehiclemag.field.response import MountResponse

    rng = np.random.default_rng(0)
    K = 4
    resp = MountResponse("synthetic", np.zeros((1, 3)), np.eye(3)[None] + 0.1 * rng.normal(size=(1, 3, 3)),
                         rng.normal(size=(1, 3)) * 1e-5, rng.normal(size=(1, K, 3)) * 1e-7,
                         tuple(f"c{k}" for k in range(K)), 0, Discretization())
    b = rng.normal(size=(n, 3)) * 3e-5
    cur = rng.normal(size=(n, K)) * 10
    best = np.inf
    for _ in range(5):
        t0 = time.perf_counter()
        resp.field_body_T(b, cur)
        best = min(best, time.perf_counter() - t0)
    return {"samples": n, "circuits": K, "seconds": round(best, 4), "samples_per_s": round(n / best)}


def main() -> None:
    from vehiclemag.field.discretize import Discretization
    ap = argparse.ArgumentParser()
    ap.add_argument("--presets", default="hatchback,sedan,ev")
    ap.add_argument("--thin-rim-levels", type=int, default=0, help="Discretization.thin_rim_levels (default 0)")
    ap.add_argument("--sheet-element", default=Discretization.sheet_element,
                    help=f"Discretization.sheet_element (default {Discretization.sheet_element})")
    ap.add_argument("--plain-cells", action="store_true",
                    help="Discretization(plate_cells=False): plates on the plain voxel cells")
    args = ap.parse_args()
    ctx = mp.get_context("spawn")
    rows = []
    for name in args.presets.split(","):
        q = ctx.Queue()
        p = ctx.Process(target=_one_preset, args=(name, args.thin_rim_levels, args.sheet_element, not args.plain_cells, q))
        p.start()
        rows.append(q.get())
        p.join()
    print(json.dumps({"presets": rows, "evaluation": evaluation_throughput(),
                      "targets": {"total_s": 60, "peak_rss_GiB": 4, "samples_per_s": 1e7}}, indent=1))


if __name__ == "__main__":
    main()

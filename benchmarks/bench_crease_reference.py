"""A car-like sheet with creases and free edges: the uniform and the flux sheet element refined to a common limit, printed as JSON.

The presets' sheet elements disagree on b at the mounts by 1-5 µT and neither is converged
there (docs/studies/mesh-refinement.md); what that study lacked is a part with the presets'
features whose answer is known to better than the disagreement. This is one: an open steel
tub 0.8 x 0.6 x 0.3 m (five panels meeting at 90° creases, the four top edges free), 1 mm, mu_r
300, with a remanent polarization of 0.02 T along x (the size of a drawn car's panels, docs/
remanence.md), solved with each element at triangles of 0.2 / 0.1 / 0.05 / 0.025 m (the
presets' default edge is 0.3 m, graded to ~0.1 m near the mounts). At five points where a
phone could be relative to such a panel (inside the tub, over its opening, beside a wall):

* ``b`` [µT], the field of the remanence (the remanent column), and
* ``W - I`` (the induced part of the response to a uniform field, 3 x 3 per point),

each element's values per level, their change per halving, the observed order from the three
finest levels, and a Richardson limit from the two finest with that order (clipped to 0.5-3).
Where the two elements' limits agree, the common value is the reference, and each element's
error at 0.2 and 0.1 m triangles is read against it.

Run: python benchmarks/bench_crease_reference.py (about 5 min on 2 cores) > benchmarks/results_crease_reference.json
"""

from __future__ import annotations

import json
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from tests._vehicles import component, open_tub, vehicle  # noqa: E402
from vehiclemag.field.discretize import Discretization  # noqa: E402
from vehiclemag.field.solver import induced_field, solve_vehicle  # noqa: E402

EXTENT_M = (0.8, 0.6, 0.3)
THICKNESS_M = 0.001
MU_R = 300.0
REMANENCE_T = (0.02, 0.0, 0.0)
#: inside near the floor, inside near a wall's top, over the opening, beside a long wall, beside a short wall
POINTS_M = np.array([[0.1, 0.05, -0.05], [0.25, 0.15, 0.1], [0.0, 0.0, 0.35], [0.0, 0.5, 0.0], [0.6, 0.0, 0.05]])
LEVELS_M = (0.2, 0.1, 0.05, 0.025)
ELEMENTS = ("uniform", "flux")


def tub_vehicle():
    return vehicle([component("tub", open_tub(EXTENT_M), kind="shell", mu_r=MU_R, thickness_m=THICKNESS_M,
                              remanence_T=REMANENCE_T)])


def solve(veh, element: str, h: float) -> dict:
    t0 = time.perf_counter()
    sol = solve_vehicle(veh, Discretization(shell_edge_m=h, sheet_element=element))
    F = induced_field(sol, POINTS_M)  # (P, 3, columns): uniform x, y, z per tesla, remanent
    return {"shell_edge_m": h, "unknowns": sol.model.n_dof, "seconds": round(time.perf_counter() - t0, 1),
            "b_uT": F[:, :, 3] * 1e6, "W_minus_I": F[:, :, :3]}


def order_and_limit(v1, v2, v3):
    """Observed order p from three levels halving the size (v3 finest), and the Richardson limit
    of the two finest with p clipped to 0.5-3 (NaN where the changes do not shrink)."""
    d1, d2 = v2 - v1, v3 - v2
    with np.errstate(divide="ignore", invalid="ignore"):
        p = np.log2(np.abs(d1) / np.abs(d2))
    p_used = np.clip(np.where(np.isfinite(p), p, 1.0), 0.5, 3.0)
    return p, v3 + d2 / (2.0**p_used - 1.0)


def main() -> None:
    veh = tub_vehicle()
    runs = {e: [solve(veh, e, h) for h in LEVELS_M] for e in ELEMENTS}
    out = {"extent_m": EXTENT_M, "thickness_m": THICKNESS_M, "mu_r": MU_R, "remanence_T": REMANENCE_T,
           "points_m": POINTS_M.tolist(), "levels_m": LEVELS_M, "elements": {}}
    limits = {}
    for e, rs in runs.items():
        b = np.array([r["b_uT"] for r in rs])  # (L, P, 3)
        w = np.array([r["W_minus_I"] for r in rs])  # (L, P, 3, 3)
        p_b, lim_b = order_and_limit(*b[-3:])
        p_w, lim_w = order_and_limit(*w[-3:])
        limits[e] = (lim_b, lim_w)
        out["elements"][e] = {
            "unknowns": [r["unknowns"] for r in rs], "seconds": [r["seconds"] for r in rs],
            "b_uT": np.round(b, 4).tolist(),
            "b_change_per_halving_uT": np.round(np.linalg.norm(np.diff(b, axis=0), axis=2), 4).tolist(),
            "W_change_per_halving": np.round(np.abs(np.diff(w, axis=0)).max(axis=(2, 3)), 5).tolist(),
            "b_order": np.round(p_b, 2).tolist(), "b_limit_uT": np.round(lim_b, 4).tolist(),
            "W_limit_minus_I": np.round(lim_w, 5).tolist(),
        }
    (bu, wu), (bf, wf) = limits["uniform"], limits["flux"]
    ref_b, ref_w = (bu + bf) / 2, (wu + wf) / 2
    out["limits_agree"] = {"b_uT_per_point": np.round(np.linalg.norm(bu - bf, axis=1), 4).tolist(),
                           "b_norm_uT_per_point": np.round(np.linalg.norm(ref_b, axis=1), 4).tolist(),
                           "W_per_point": np.round(np.abs(wu - wf).max(axis=(1, 2)), 5).tolist()}
    out["error_against_common_limit"] = {
        e: {f"{h:g}_m": {"b_uT": np.round(np.linalg.norm(np.array(runs[e][k]["b_uT"]) - ref_b, axis=1), 4).tolist(),
                         "b_relative": np.round(np.linalg.norm(np.array(runs[e][k]["b_uT"]) - ref_b, axis=1)
                                                / np.linalg.norm(ref_b, axis=1), 4).tolist(),
                         "W": np.round(np.abs(np.array(runs[e][k]["W_minus_I"]) - ref_w).max(axis=(1, 2)), 5).tolist()}
            for k, h in enumerate(LEVELS_M[:2])}
        for e in ELEMENTS}
    print(json.dumps(out, indent=1))


if __name__ == "__main__":
    main()

"""Check of the sedan's solid-level failure in the mesh-refinement study (README): drop every cube
that overlaps a cube of another solid part (hub / brake disc, engine / gearbox), then compare
the default and the finer solid pitch at the mounts. Prints the changes; a diagnostic, not a fix
(the discretizer does not drop overlaps yet).

Run: PYTHONPATH=src python benchmarks/check_overlapping_solids.py  (~2 min)
"""
import numpy as np
from dataclasses import replace
from scipy.spatial import cKDTree
from vehiclemag.vehicle import resolve_vehicle
from vehiclemag.field.discretize import Discretization, discretize, Cells, Model
from vehiclemag.field.solver import solve_vehicle
from vehiclemag.field.response import response_from_solution
veh = resolve_vehicle("sedan")
mounts = list(veh.mounts); pts = np.array([veh.mounts[k].position_body_m for k in mounts])
def drop_overlaps(m):
    ce = m.cells; keep = np.ones(len(ce), bool); tree = cKDTree(ce.center_m)
    for i, j in tree.query_pairs(0.08):
        if ce.component[i] == ce.component[j] or not (keep[i] and keep[j]): continue
        if np.all(np.abs(ce.center_m[i] - ce.center_m[j]) < (ce.dims_m[i] + ce.dims_m[j]) / 2 - 1e-9):
            keep[max(i, j)] = False  # the later part's cube goes
    c = Cells(ce.center_m[keep], ce.dims_m[keep], ce.axes[keep], ce.chi_body[keep], ce.remanence_body_T[keep], ce.component[keep], ce.component_names)
    return Model(m.sheets, c, m.component_names), int((~keep).sum())
res = {}
for label, disc in (("default", Discretization()), ("fine_solid", replace(Discretization(), solid_pitch_m=0.08/1.5))):
    m, dropped = drop_overlaps(discretize(veh, disc))
    sol = solve_vehicle(veh, disc, model=m); res[label] = response_from_solution(veh, sol, pts)
    print(label, "dropped", dropped, "dof", m.n_dof, flush=True)
a, b = res["default"], res["fine_solid"]
print("max dW per mount", dict(zip(mounts, np.round(np.abs(b.soft_iron - a.soft_iron).max(axis=(1, 2)), 4))))
db = np.linalg.norm(b.hard_iron_T - a.hard_iron_T, axis=1)
print("|db| uT", dict(zip(mounts, np.round(db * 1e6, 3))), "rel", dict(zip(mounts, np.round(db / np.linalg.norm(b.hard_iron_T, axis=1), 4))))

"""The uniform and the linear sheet element on shells with exact solutions, printed as JSON.

* ``diagnosis``: the uniform element's tangential self-field at the centroids of the
  middle of a 1 m tube (R 50 mm, 1.5 mm, mu_r 300) for the exact sheet polarization
  projected onto it, against the exact ``B_in - B0``: rms error relative to its largest
  tangential value, and the part of the field from slanted edges (those the
  circumferential flux crosses) and ring edges, 12 / 24 / 48 triangles around; the same
  error for the linear element with the exact polarization at its vertices, for all its
  charges and for its surface charges alone, and the field of its fold line charges.
* ``tube``: the field at the centre of a 2 m tube (``tests.test_thin_parts.graded_tube``)
  against the sheet limit ``1 / (1 + chi t / 2R)``, mu_r 100 / 300 / 1000, 12 / 24 / 48
  around, for the uniform element (through ``solve_vehicle``) and the linear one
  (:func:`vehiclemag.field.sheet_linear.solve_sheets`) tested at the centroids with the
  mass lumped (``linear``) and by a 9-point rule with the exact mass (``linear_galerkin``),
  with the observed order ``log2(|e_n| / |e_2n|)`` between successive levels.
* ``sphere``: the field at the centre of a spherical shell (R 0.3 m, 1 mm) against
  Jackson's ``9 mu / D``, icospheres 2 / 3 / 4.
* ``plate``: the moment of a 1 m x 1 m x 1.5 mm plate, mu_r 300, in-plane field, at
  triangle edges 0.2 / 0.1 / 0.05 m (no exact reference: the change between levels and
  the observed order from three levels).

* the ``flux`` element (:mod:`vehiclemag.field.sheet_flux`) in each of the three, and for
  the plate also the field 0.15-0.6 m above its centre (``W_xx``).

Run: python benchmarks/bench_sheet_element.py [--quick] [--progress FILE] [--diagnosis-only]
[--elements uniform,linear,linear_galerkin,linear_wall,flux]
(--quick: 12 / 24 around only; --progress: each finished case appended as a JSON line;
--elements: only these; the flux element's own figures are in results_sheet_element_flux.json)
"""

from __future__ import annotations

import argparse
from dataclasses import replace
import json
import sys
import time
from pathlib import Path

import numpy as np
import trimesh

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from tests._vehicles import component, sphere, vehicle  # noqa: E402
from tests.test_magnetostatics import _shell_reference  # noqa: E402
from tests.test_thin_parts import graded_tube, sheet_tube_shielding  # noqa: E402
from vehiclemag.field.discretize import Discretization, discretize  # noqa: E402
from vehiclemag.field.sheet import edge_field  # noqa: E402
from vehiclemag.field.sheet_flux import FluxSheets  # noqa: E402
from vehiclemag.field.sheet_linear import LinearSheets, sheets_field, solve_sheets  # noqa: E402
from vehiclemag.field.solver import induced_field, solve_vehicle  # noqa: E402
from vehiclemag.frames import MU0  # noqa: E402

R, T = 0.05, 0.0015
DISC = Discretization(shell_edge_m=10.0)
#: the linear element's variants: (test rule, mass)
LINEAR = {"linear": (1, "lumped", 1), "linear_galerkin": (9, "consistent", 1), "linear_wall": (9, "consistent", 2)}
ELEMENTS = ("uniform", *LINEAR, "flux")
#: the plate's field points above its centre [m]
PLATE_HEIGHTS_M = (0.15, 0.3, 0.6)


def diagnosis(n: int) -> dict:
    mu = 300.0
    veh = vehicle([component("tube", graded_tube(R, 1.0, n), kind="shell", mu_r=mu, thickness_m=T)])
    sh = discretize(veh, DISC).sheets
    c, nrm = sh.centroid_m, sh.normal
    phi = np.arctan2(c[:, 1], c[:, 0])
    b_in = sheet_tube_shielding(mu, R, T)
    J = -(mu - 1) * b_in * np.sin(phi)[:, None] * np.stack([-np.sin(phi), np.cos(phi), 0 * phi], 1)
    x = np.einsum("fiq,fi->fq", sh.basis, J).reshape(-1)  # its tangential part on each triangle
    lam = sh.charge_map @ x
    edges, _ = sh.edges
    V = sh.vertices_m
    slanted = np.abs(V[edges[:, 0], 2] - V[edges[:, 1], 2]) > 1e-9
    mid = np.abs(c[:, 2]) < 0.1
    f = edge_field(c[mid], V[edges[:, 0]], V[edges[:, 1]])

    def tang(b):
        return b - np.einsum("pi,pi->p", b, nrm[mid])[:, None] * nrm[mid]

    exact = tang(np.broadcast_to([b_in - 1.0, 0.0, 0.0], (int(mid.sum()), 3)))
    scale = np.linalg.norm(exact, axis=1).max()
    b_all = np.einsum("pie,e->pi", f, lam)
    b_sl = np.einsum("pie,e->pi", f[:, :, slanted], lam[slanted])

    def rms(b):
        return float(np.sqrt((b**2).sum(1).mean()) / scale)

    # the linear element, the exact polarization at its vertices: all its charges, and the
    # surface charges alone
    el = LinearSheets(sh)
    Vv = sh.vertices_m[el.vertices]
    pv = np.arctan2(Vv[:, 1], Vv[:, 0])
    Jv = -(mu - 1) * b_in * np.sin(pv)[:, None] * np.stack([-np.sin(pv), np.cos(pv), 0 * pv], 1)
    xl = np.einsum("niq,ni->nq", el.frame, Jv).reshape(-1)
    b_lin = sheets_field(el, xl, c[mid])
    lam_l, sig_l = el.sources(xl[:, None])
    b_sig = np.zeros((int(mid.sum()), 3, 1))
    el.add_field(c[mid], (0 * lam_l, sig_l), b_sig)
    return {"around": n, "self_field_rms_error": rms(tang(b_all) - exact), "slanted_edges_rms": rms(tang(b_sl)),
            "ring_edges_rms": rms(tang(b_all - b_sl)),
            "linear_self_field_rms_error": rms(tang(b_lin) - exact),
            "linear_surface_charges_only_rms_error": rms(tang(b_sig[:, :, 0]) - exact),
            "linear_fold_charges_rms": rms(tang(b_lin - b_sig[:, :, 0]))}


def _orders(errors):
    e = np.abs(np.asarray(errors, float))
    return [float(np.log2(a / b)) for a, b in zip(e[:-1], e[1:])]


def tube(mu: float, levels, elements=ELEMENTS) -> dict:
    ref = sheet_tube_shielding(mu, R, T)
    out = {"mu_r": mu, "around": list(levels), "reference": ref}
    for name in elements:
        errs, dofs, secs = [], [], []
        for n in levels:
            t0 = time.perf_counter()
            veh = vehicle([component("tube", graded_tube(R, 2.0, n), kind="shell", mu_r=mu, thickness_m=T)])
            if name == "uniform":
                sol = solve_vehicle(veh, DISC)
                b = 1 + induced_field(sol, np.zeros((1, 3)))[0, 0, 0]
                dofs.append(sol.model.n_dof)
            elif name == "flux":
                el = FluxSheets(discretize(veh, DISC).sheets)
                b = 1 + el.field(el.solve_uniform((1.0, 0.0, 0.0)), np.zeros((1, 3)))[0, 0]
                dofs.append(el.n_dof)
            else:
                el = LinearSheets(discretize(veh, DISC).sheets, *LINEAR[name])
                x = solve_sheets(el, (1.0, 0.0, 0.0))
                b = 1 + sheets_field(el, x, np.zeros((1, 3)))[0, 0]
                dofs.append(el.n_dof)
            errs.append(float(b / ref - 1))
            secs.append(round(time.perf_counter() - t0, 1))
        out[name] = {"unknowns": dofs, "error": errs, "order": _orders(errs), "seconds": secs}
    return out


def shell_sphere(mu: float, subs=(2, 3, 4), elements=ELEMENTS) -> dict:
    Rs, t = 0.3, 1e-3
    ref, m_ref = _shell_reference(mu, Rs - t / 2, Rs + t / 2)
    out = {"mu_r": mu, "icosphere": list(subs), "sheet_limit": 1.0 / (1.0 + 2 * (mu - 1) * t / (3 * Rs))}
    for name in elements:
        errs, merrs, dofs = [], [], []
        for sub in subs:
            veh = vehicle([component("shell", sphere(Rs, sub), kind="shell", mu_r=mu, thickness_m=t)])
            if name == "uniform":
                sol = solve_vehicle(veh, DISC)
                b = 1 + induced_field(sol, np.zeros((1, 3)))[0, 2, 2]
                m = sol.moment_Am2((0, 0, 1.0))[2]
                dofs.append(sol.model.n_dof)
            elif name == "flux":
                el = FluxSheets(discretize(veh, DISC).sheets)
                y = el.solve_uniform((0.0, 0.0, 1.0))
                b = 1 + el.field(y, np.zeros((1, 3)))[0, 2]
                m = float(el.moment(y)[2] / MU0)
                dofs.append(el.n_dof)
            else:
                sh = discretize(veh, DISC).sheets
                el = LinearSheets(sh, *LINEAR[name])
                x = solve_sheets(el, (0.0, 0.0, 1.0))
                b = 1 + sheets_field(el, x, np.zeros((1, 3)))[0, 2]
                J = el.face_polarization(x[:, None])[:, :, 0]
                m = float((J[:, 2] * sh.volume_m3).sum() / MU0)
                dofs.append(el.n_dof)
            errs.append(float(b / ref - 1))
            merrs.append(float(m / m_ref - 1))
        out[name] = {"unknowns": dofs, "error": errs, "order": _orders(errs), "moment_error": merrs,
                     "error_against_sheet_limit": [float((1 + e) * ref / out["sheet_limit"] - 1) for e in errs]}
    return out


def plate(edges=(0.2, 0.1, 0.05), elements=ELEMENTS) -> dict:
    mu, t = 300.0, 0.0015
    box = trimesh.creation.box(extents=(1.0, 1.0, 1.0))
    top = box.faces[np.isclose(box.vertices[box.faces].mean(axis=1)[:, 2], 0.5)]
    mesh = trimesh.Trimesh(box.vertices, top, process=True)
    mesh.vertices[:, 2] = 0.0
    out = {"edges_m": list(edges), "heights_m": list(PLATE_HEIGHTS_M)}
    above = np.array([[0.0, 0.0, z] for z in PLATE_HEIGHTS_M])
    for name in elements:
        ms, dofs, wxx = [], [], []
        for h in edges:
            veh = vehicle([component("plate", mesh, kind="shell", mu_r=mu, thickness_m=t)])
            disc = Discretization(shell_edge_m=h)
            if name == "uniform":
                sol = solve_vehicle(veh, disc)
                ms.append(float(sol.moment_Am2((1.0, 0, 0))[0]))
                wxx.append(induced_field(sol, above)[:, 0, 0].tolist())
                dofs.append(sol.model.n_dof)
            elif name == "flux":
                el = FluxSheets(discretize(veh, replace(disc, sheet_element="flux")).sheets)
                y = el.solve_uniform((1.0, 0.0, 0.0))
                ms.append(float(el.moment(y)[0] / MU0))
                wxx.append(el.field(y, above)[:, 0].tolist())
                dofs.append(el.n_dof)
            else:
                sh = discretize(veh, disc).sheets
                el = LinearSheets(sh, *LINEAR[name])
                x = solve_sheets(el, (1.0, 0.0, 0.0))
                J = el.face_polarization(x[:, None])[:, :, 0]
                ms.append(float((J[:, 0] * sh.volume_m3).sum() / MU0))
                dofs.append(el.n_dof)
        d = np.diff(ms)
        out[name] = {"unknowns": dofs, "moment_Am2_per_T": ms, **({"W_xx_above": wxx} if wxx else {}),
                     "order": float(np.log2(abs(d[-2] / d[-1]))) if d[-1] != 0 else None}
    return out


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--progress", type=Path, default=None)
    ap.add_argument("--diagnosis-only", action="store_true")
    ap.add_argument("--elements", default=",".join(ELEMENTS))
    args = ap.parse_args()
    elements = tuple(args.elements.split(","))
    bad = set(elements) - set(ELEMENTS)
    if bad:
        ap.error(f"unknown element(s) {sorted(bad)}; choose from {', '.join(ELEMENTS)}")
    levels = (12, 24) if args.quick else (12, 24, 48)
    t0 = time.perf_counter()
    res = {"diagnosis": [], "tube": [], "sphere": []}

    def done(key, value):
        if isinstance(res[key], list):
            res[key].append(value)
        else:
            res[key] = value
        if args.progress is not None:
            with args.progress.open("a") as f:
                f.write(json.dumps({key: value}) + "\n")

    if "uniform" in elements and "linear" in elements:
        for n in levels:
            done("diagnosis", diagnosis(n))
    if args.diagnosis_only:
        print(json.dumps(res["diagnosis"], indent=1))
        return
    res["elements"] = list(elements)
    for mu in (300.0, 1000.0, 100.0):
        done("tube", tube(mu, levels, elements))
    for mu in (300.0, 1000.0):
        done("sphere", shell_sphere(mu, elements=elements))
    res["plate"] = None
    done("plate", plate(edges=(0.2, 0.1, 0.05, 0.025) if elements == ("flux",) else (0.2, 0.1, 0.05),
                        elements=elements))
    res["seconds"] = round(time.perf_counter() - t0, 1)
    print(json.dumps(res, indent=1))


if __name__ == "__main__":
    main()

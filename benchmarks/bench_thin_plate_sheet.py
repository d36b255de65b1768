"""A thin solid plate taken as a flux sheet: its in-plane moment against the solid's, printed as JSON.

The 0.2 x 0.12 x 0.004 m plate of ``tests/test_thin_parts.py`` (mu_r 300 and 1000, field along
its length), whose moment as a solid is bracketed by the cells' two tests at 51.2 +- 0.4 (mu_r
300) and 58.9 +- 0.4 (mu_r 1000) mu0 m / (V B0), as a flux sheet of the same thickness on its
mid-plane (``Discretization(sheet_element="flux")``) at triangle edges 40 / 20 / 10 / 5 mm, with
and without two levels of free-edge grading, with the charge on the plate's edge faces
(``FluxSheets.edge_faces``, the element's default) and without it (the thin-sheet limit):
whether "thin solids converted to sheets" (issue 20) would meet 3 % in-plane. Then flat
spheroids (a = 0.1 m, thickness 2 % and 5 % of the width, mu_r 300), whose exact moment is
chi V H0 / (1 + chi N_a) (Stoner's factors): a disc mesh with rings cosine-graded toward the rim,
each triangle given the spheroid's mean thickness over it (the flux element takes the flux across
an edge as the unknown, so a thickness that varies from triangle to triangle is the divergence of
``J t`` it already charges), against the plate cells' -7.9 / -6.1 % (bench_thin_plates.py).

Run: python benchmarks/bench_thin_plate_sheet.py (about 5 min on 2 cores)
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from tests._vehicles import component, flat_plate, vehicle  # noqa: E402
from vehiclemag.field.discretize import Discretization, discretize  # noqa: E402
from vehiclemag.field.sheet_flux import FluxSheets  # noqa: E402

SOLID_REFERENCE = {300.0: 51.2, 1000.0: 58.9}


def _disc_mesh(radius_m: float, rings: int):
    """A flat disc, z = 0: ``rings`` rings of points at radii a sin(pi k / 2 rings) (finer toward
    the rim), about as far apart along each ring as the rings are on average, Delaunay-joined."""
    import trimesh
    from scipy.spatial import Delaunay

    pts = [np.zeros(2)]
    for k in range(1, rings + 1):
        r = radius_m * np.sin(0.5 * np.pi * k / rings)
        n = max(6, int(np.ceil(4 * rings * r / radius_m)))
        phase = (0.5 * (k % 2)) * 2 * np.pi / n
        ph = phase + np.arange(n) * 2 * np.pi / n
        pts.extend(np.c_[r * np.cos(ph), r * np.sin(ph)])
    pts = np.array(pts)
    return trimesh.Trimesh(np.c_[pts, np.zeros(len(pts))], Delaunay(pts).simplices, process=False)


def spheroid_rows():
    """The flat spheroids as flux sheets of the spheroid's local thickness (module docstring)."""
    from dataclasses import replace

    from tests.test_thin_parts import oblate_factors

    a, mu = 0.1, 300.0
    bary = np.array([[1 / 3, 1 / 3, 1 / 3], [0.6, 0.2, 0.2], [0.2, 0.6, 0.2], [0.2, 0.2, 0.6],
                     [0.8, 0.1, 0.1], [0.1, 0.8, 0.1], [0.1, 0.1, 0.8]])
    rows = []
    for aspect in (0.02, 0.05):
        c = aspect * a
        n_a, _ = oblate_factors(a, c)
        V = 4 / 3 * np.pi * a * a * c
        exact = (mu - 1) * V / (1 + (mu - 1) * n_a)  # mu0 m / B0
        for rings in (8, 16, 32):
            veh = vehicle([component("s", _disc_mesh(a, rings), kind="shell", mu_r=mu, thickness_m=2 * c)])
            sh = discretize(veh, Discretization(shell_edge_m=1.0, sheet_element="flux")).sheets
            p = np.einsum("kv,fvd->fkd", bary, sh.vertices_m[sh.faces])
            t = (2 * c * np.sqrt(np.clip(1 - (p[..., 0] ** 2 + p[..., 1] ** 2) / a ** 2, 0, None))).mean(axis=1)
            el = FluxSheets(replace(sh, thickness_m=np.maximum(t, 1e-6)))
            m = float(el.moment(el.solve_uniform((1.0, 0.0, 0.0)))[0])
            rows.append({"thickness_ratio": aspect, "mu_r": mu, "rings": rings, "triangles": len(sh.faces),
                         "unknowns": el.n_dof, "volume_over_exact": round(float(el.sheets.volume_m3.sum() / V), 4),
                         "in_plane_error": round(m / exact - 1, 4)})
    return rows


def main() -> None:
    mesh = flat_plate(1.0)
    mesh.vertices[:, 0] *= 0.2
    mesh.vertices[:, 1] *= 0.12
    V = 0.2 * 0.12 * 0.004
    rows = []
    for mu, ref in SOLID_REFERENCE.items():
        veh = vehicle([component("plate", mesh, kind="shell", mu_r=mu, thickness_m=0.004)])
        for edge_faces in (False, True):
            for h in (0.04, 0.02, 0.01, 0.005):
                for levels in (0, 2):
                    el = FluxSheets(discretize(veh, Discretization(shell_edge_m=h, sheet_element="flux",
                                                                   free_edge_levels=levels)).sheets,
                                    edge_faces=edge_faces)
                    m = float(el.moment(el.solve_uniform((1.0, 0.0, 0.0)))[0] / V)
                    rows.append({"mu_r": mu, "edge_faces": edge_faces, "edge_m": h, "free_edge_levels": levels,
                                 "unknowns": el.n_dof,
                                 "moment_mu0_per_VB0": round(m, 3), "against_solid": round(m / ref - 1, 4)})
    print(json.dumps({"solid_reference": SOLID_REFERENCE, "rows": rows, "spheroids": spheroid_rows()}, indent=1))


if __name__ == "__main__":
    main()

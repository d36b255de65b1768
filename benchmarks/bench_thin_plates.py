"""Thin steel plates as cells: their moment at the default resolution against a converged reference, printed as JSON.

Issue 20's thin-solid target: the moment of plates 1-10 % as thick as they are wide within
3 % for in-plane and perpendicular fields at the default resolution. A 0.2 x 0.12 m plate,
thickness 1 / 2 / 5 / 10 % of its width, mu_r 300 and 1000, field along its length
(in-plane) and across it (perpendicular).

The reference has no closed form (the polarization of a square-edged plate is not uniform).
It is the cells' averaged (Galerkin) test on a grid built here: 4 layers through the
thickness, the columns cosine-graded toward the rim in both in-plane directions (6.7 mm
mean, the rim columns ~0.2 mm). A Galerkin moment of a symmetric positive-definite operator
is a lower bound that converges from below; on the 2 % plate (mu_r 300) it is 50.53 / 51.04 /
51.01 at 10 / 6.7 / 5 mm and 51.09 with 8 layers at 6.7 mm, and the flux sheet element
(an independent discretization: edge-flux unknowns on the mid-plane, charged edge faces;
``bench_thin_plate_sheet.py``) gives 51.14 at 5 mm triangles: the reference is good to
~0.3 % there. The centre rule on the same fine grids is not a bound and converges slowly
from above (52.55 uniform, 53.05 graded, 5 mm and 4 layers); it is reported beside it.

Rows: each plate at ``Discretization()`` (the default) and with ``plate_cells=True`` (the
plate's own grid, :func:`vehiclemag.field.solid_grid.plate_counts`, graded toward its rim and
averaged), cells and signed errors against the reference; and flat spheroids (exact:
Stoner's factors) with both.

Run: python benchmarks/bench_thin_plates.py (about 10 min on 2 cores)
"""

from __future__ import annotations

import dataclasses
import json
import sys
import time
import warnings
from pathlib import Path

import numpy as np
import trimesh

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from tests._vehicles import component, vehicle  # noqa: E402
from tests.test_thin_parts import _spheroid_moment_errors  # noqa: E402
from vehiclemag.field.discretize import Discretization, discretize  # noqa: E402
from vehiclemag.field.elements import Cells  # noqa: E402
from vehiclemag.field.solver import solve_vehicle  # noqa: E402

MU0 = 4e-7 * np.pi
WIDTH_M = 0.2
#: the plain voxel cells, the default before the plates' own grids (the rows labelled "default")
DEFAULT = Discretization(plate_cells=False)
PLATE = Discretization(plate_cells=True)


def _graded_edges(length, n):
    """n + 1 cell boundaries over [-length/2, length/2], cosine-spaced toward both ends."""
    s = np.linspace(0.0, 1.0, n + 1)
    return length * (0.5 * (1 - np.cos(np.pi * s)) - 0.5)


def reference_cells(extent, mu_r, mean_pitch_m=0.0067, layers=4, averaged=True):
    """Cells of a box ``extent`` (3,) centred at the origin: columns cosine-graded in x and y
    (``mean_pitch_m`` apart on average), ``layers`` uniform layers in z."""
    ex, ey = (_graded_edges(extent[k], int(np.ceil(extent[k] / mean_pitch_m))) for k in (0, 1))
    ez = np.linspace(-extent[2] / 2, extent[2] / 2, layers + 1)
    mids = [(e[1:] + e[:-1]) / 2 for e in (ex, ey, ez)]
    sides = [np.diff(e) for e in (ex, ey, ez)]
    center = np.stack(np.meshgrid(*mids, indexing="ij"), -1).reshape(-1, 3)
    dims = np.stack(np.meshgrid(*sides, indexing="ij"), -1).reshape(-1, 3)
    n = len(center)
    return center, dims, np.full(n, averaged)


def plate_moments(veh, V, disc=Discretization(), cells=None):
    """(in-plane, perpendicular) moment mu0 m / (V B0) and the number of cells."""
    model = None
    if cells is not None:
        base = discretize(veh, DEFAULT)
        center, dims, averaged = cells
        n = len(center)
        chi = base.cells.chi_body[0]
        model = dataclasses.replace(base, cells=Cells(
            center, dims, np.broadcast_to(np.eye(3), (n, 3, 3)).copy(), np.broadcast_to(chi, (n, 3, 3)).copy(),
            np.zeros((n, 3)), np.zeros(n, np.int32), base.cells.component_names, averaged))
    sol = solve_vehicle(veh, disc, model=model)
    mx = sol.moment_Am2(np.array([1.0, 0.0, 0.0]))[0] * MU0 / V
    mz = sol.moment_Am2(np.array([0.0, 0.0, 1.0]))[2] * MU0 / V
    return float(mx), float(mz), len(sol.model.cells)


def main() -> None:
    warnings.simplefilter("ignore")
    rows, spheroids = [], []
    for mu_r in (300.0, 1000.0):
        for frac in (0.01, 0.02, 0.05, 0.10):
            extent = np.array([WIDTH_M, 0.6 * WIDTH_M, frac * WIDTH_M])
            veh = vehicle([component("plate", trimesh.creation.box(extents=extent), mu_r=mu_r)])
            V = float(np.prod(extent))
            t0 = time.perf_counter()
            ref = plate_moments(veh, V, cells=reference_cells(extent, mu_r))
            ref_s = time.perf_counter() - t0
            centre = plate_moments(veh, V, cells=reference_cells(extent, mu_r, averaged=False))
            row = {"mu_r": mu_r, "thickness_ratio": frac,
                   "reference": {"in_plane": round(ref[0], 3), "perpendicular": round(ref[1], 4), "cells": ref[2],
                                 "seconds": round(ref_s, 1)},
                   "centre_rule_on_reference_grid": {"in_plane": round(centre[0], 3),
                                                     "perpendicular": round(centre[1], 4)}}
            for label, disc in (("default", DEFAULT), ("plate_cells", PLATE)):
                mx, mz, n = plate_moments(veh, V, disc)
                row[label] = {"cells": n, "in_plane": round(mx, 3), "perpendicular": round(mz, 4),
                              "in_plane_error": round(mx / ref[0] - 1, 4),
                              "perpendicular_error": round(mz / ref[1] - 1, 4)}
            rows.append(row)
            print(json.dumps(row), file=sys.stderr, flush=True)
        for aspect in (0.02, 0.05, 0.10):
            row = {"mu_r": mu_r, "thickness_ratio": aspect}
            for label, disc in (("default", DEFAULT), ("plate_cells", PLATE)):
                err, n = _spheroid_moment_errors(aspect, mu_r, 0.0, disc)
                row[label] = {"cells": n, "in_plane_error": round(float(err[0]), 4),
                              "perpendicular_error": round(float(err[1]), 4)}
            spheroids.append(row)
            print(json.dumps(row), file=sys.stderr, flush=True)
    print(json.dumps({"plate_extent_m": [WIDTH_M, 0.6 * WIDTH_M], "plates": rows,
                      "spheroids_exact_reference": spheroids}, indent=1))


if __name__ == "__main__":
    main()

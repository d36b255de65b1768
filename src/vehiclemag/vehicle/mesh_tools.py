"""Bringing a CAD mesh to the solver's resolution: what a mesh costs, and a decimated copy.

:func:`mesh_report` says what the loader and the solver will make of a mesh file (triangles,
bodies, closed or not, extent and a unit check, edge lengths, the unknowns it becomes at the
default discretization and the memory and time of that solve); :func:`simplify` scales it
(a mesh in millimetres) and decimates it to a target edge length with quadric-error
decimation (trimesh's ``simplify_quadric_decimation``, the ``fast-simplification`` library),
and reports what changed — faces, area, volume, closedness and the largest distance between
the two surfaces — so that a user knows what the decimation cost in geometry.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import trimesh

from vehiclemag.errors import GeometryError, InputError
from vehiclemag.field.discretize import Discretization
from vehiclemag.field.solve_budget import estimate
from vehiclemag.vehicle.geometry_checks import MAX_PART_EXTENT_M

_EQUILATERAL_AREA = math.sqrt(3.0) / 4.0


def read_mesh(path) -> trimesh.Trimesh:
    """A mesh file as one triangle mesh; errors name the file."""
    path = Path(path)
    if not path.is_file():
        raise InputError(f"{path}: mesh file not found" + (" (a folder)" if path.is_dir() else ""))
    try:
        loaded = trimesh.load(path, force="mesh", process=False)
    except Exception as err:  # trimesh raises many types for bad files
        # an unrecognised binary file sends trimesh looking for a text-encoding detector
        why = "unrecognised content" if isinstance(err, ImportError) else f"{type(err).__name__}: {err}"
        raise GeometryError(f"{path}: not a mesh file trimesh can read (STL, OBJ, PLY, OFF, GLB...): "
                            f"{why}") from None
    if not isinstance(loaded, trimesh.Trimesh) or len(loaded.faces) == 0:
        raise GeometryError(f"{path}: holds no triangles")
    return trimesh.Trimesh(loaded.vertices, loaded.faces, process=False)


def _closed(mesh: trimesh.Trimesh) -> trimesh.Trimesh:
    m = mesh.copy()
    m.merge_vertices()
    return m


def mesh_report(mesh: trimesh.Trimesh, disc: Discretization = Discretization()) -> dict:
    """What the loader and the solver make of ``mesh`` (µT-free: metres, counts, GiB, s)."""
    m = _closed(mesh)
    edges = m.edges_unique_length
    extent = np.ptp(m.vertices, axis=0)
    watertight = bool(m.is_watertight)
    area = float(m.area)
    shell_tris = max(len(m.faces), math.ceil(area / (_EQUILATERAL_AREA * disc.shell_edge_m**2)))
    as_shell = estimate(2 * shell_tris)
    out = {
        "triangles": int(len(m.faces)), "vertices": int(len(m.vertices)),
        "bodies": int(len(m.split(only_watertight=False))), "watertight": watertight,
        "extent_m": [round(float(e), 6) for e in extent], "area_m2": area,
        "volume_m3": float(m.volume) if watertight else None,
        "edge_m": {"min": float(edges.min()), "median": float(np.median(edges)), "max": float(edges.max())},
        "as_shell": {"triangles": int(shell_tris), "unknowns": as_shell.unknowns,
                     "memory_GiB": round(as_shell.memory_gib, 2), "seconds": round(as_shell.seconds, 1)},
        "notes": [],
    }
    if watertight and m.volume > 0:
        cells = max(1, math.ceil(m.volume / disc.solid_pitch_m**3))
        as_solid = estimate(3 * cells)
        out["as_solid"] = {"cells": cells, "unknowns": as_solid.unknowns,
                           "memory_GiB": round(as_solid.memory_gib, 2), "seconds": round(as_solid.seconds, 1)}
    if float(extent.max()) > MAX_PART_EXTENT_M:
        out["notes"].append(f"{extent.max():,.1f} m long: meshes are read in metres; in millimetres? "
                            "use --scale 0.001")
    if float(np.median(edges)) < disc.shell_edge_m / 10:
        out["notes"].append(f"median edge {np.median(edges) * 1e3:.1f} mm is far finer than the solver's "
                            f"{disc.shell_edge_m:g} m: simplify with --target-edge {disc.shell_edge_m:g}")
    if not watertight:
        out["notes"].append("open surface: usable as kind = \"shell\" (a sheet with thickness_m), not as a solid")
    return out


@dataclass(frozen=True)
class Simplified:
    mesh: trimesh.Trimesh
    report: dict


def _surface_distance(a: trimesh.Trimesh, b: trimesh.Trimesh, n: int = 2000) -> float:
    """Largest distance from ``n`` evenly chosen vertices of ``a`` to the surface of ``b`` [m]."""
    idx = np.linspace(0, len(a.vertices) - 1, min(n, len(a.vertices))).astype(int)
    _, d, _ = trimesh.proximity.closest_point(b, a.vertices[idx])
    return float(d.max())


def simplify(mesh: trimesh.Trimesh, target_edge_m: float, scale: float = 1.0) -> Simplified:
    """``mesh`` scaled by ``scale`` and decimated to edges of about ``target_edge_m``."""
    if not (isinstance(target_edge_m, (int, float)) and math.isfinite(target_edge_m) and target_edge_m > 0):
        raise InputError(f"--target-edge {target_edge_m!r}: expected a positive length in metres")
    if not (isinstance(scale, (int, float)) and math.isfinite(scale) and scale > 0):
        raise InputError(f"--scale {scale!r}: expected a positive factor")
    src = _closed(mesh)
    src.apply_scale(scale)
    target_faces = max(8, math.ceil(src.area / (_EQUILATERAL_AREA * target_edge_m**2)))
    out = src if target_faces >= len(src.faces) else src.simplify_quadric_decimation(face_count=target_faces)
    out = _closed(out)
    before_closed, after_closed = bool(src.is_watertight), bool(out.is_watertight)
    report = {
        "scale": scale, "target_edge_m": target_edge_m,
        "triangles": [int(len(mesh.faces)), int(len(out.faces))],
        "area_m2": [float(src.area), float(out.area)],
        "area_change": float(out.area / src.area - 1.0),
        "watertight": [before_closed, after_closed],
        "max_surface_distance_m": max(_surface_distance(out, src), _surface_distance(src, out)),
        "median_edge_m": float(np.median(out.edges_unique_length)),
    }
    if before_closed and after_closed:
        report["volume_m3"] = [float(src.volume), float(out.volume)]
        report["volume_change"] = float(out.volume / src.volume - 1.0)
    if before_closed and not after_closed:
        report["warning"] = "the decimated mesh is no longer closed: it cannot be a solid; use a smaller edge"
    if target_faces >= len(src.faces):
        report["note"] = "already as coarse as the target: only scaled (the solver splits long edges itself)"
    return Simplified(out, report)

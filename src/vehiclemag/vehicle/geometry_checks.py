"""Geometry a vehicle file must not contain, checked when it is loaded (before any solve).

Each of these used to give finite but wrong fields (or NaN) without a word, so each is an
input error that names the parts and says what to do:

* **a part at the wrong scale** (a mesh exported in millimetres is 1000x too large: a car
  4,000 m long, and a solve that asks for hundreds of GiB): a part longer than
  :data:`MAX_PART_EXTENT_M` is refused with the factor that would make it plausible;
* **a sheet through a solid** (a shell's mid-surface passing through a solid part): the
  sheet's collocation points fall inside the solid's cells, where the cell kernel is
  singular (NaN on a cell-centre plane, arbitrary values off it). A sheet may touch a
  solid; it may not cross it;
* **overlapping bodies in one solid** (multi-body CAD exports: two closed surfaces that
  intersect, stored as one "watertight" mesh): the voxelizer counts the overlap once and
  the volume twice. The bodies must be united into one closed surface first.
"""

from __future__ import annotations

import numpy as np
import trimesh

from vehiclemag.errors import GeometryError, InputError

#: The longest part a road vehicle has (an articulated bus is 18-25 m) [m].
MAX_PART_EXTENT_M = 30.0
#: Sheet points within this distance of a solid's surface count as touching it, not crossing [m].
TOUCH_TOLERANCE_M = 1e-4


def check_scale(components, where: str) -> None:
    """Refuse a part longer than :data:`MAX_PART_EXTENT_M` (a mesh in millimetres, say)."""
    for comp in components:
        extent = float(np.ptp(comp.mesh_body.vertices, axis=0).max())
        if extent > MAX_PART_EXTENT_M:
            hint = ""
            for unit, factor in (("millimetres", 1e-3), ("centimetres", 1e-2), ("inches", 0.0254)):
                if extent * factor <= MAX_PART_EXTENT_M and extent * factor >= 0.01:
                    hint = (f"; if the mesh is in {unit}, scale it by {factor:g} "
                            f"(vehiclemag mesh simplify FILE --scale {factor:g} --out FILE_m.stl)")
                    break
            raise InputError(f"{where}: component {comp.name!r} is {extent:,.1f} m long, longer than any "
                             f"vehicle part ({MAX_PART_EXTENT_M:g} m); meshes are read in metres{hint}")


def _sheet_points(mesh: trimesh.Trimesh) -> np.ndarray:
    """Vertices and face centroids: where a crossing sheet puts collocation points."""
    return np.concatenate([mesh.vertices, mesh.triangles_center])


def check_sheets_clear_of_solids(components, where: str) -> None:
    """Refuse a shell whose mid-surface passes through a magnetic solid (touching is allowed)."""
    shells = [c for c in components if c.kind == "shell" and c.material.is_magnetic]
    solids = [c for c in components if c.kind == "solid" and c.material.is_magnetic]
    if not shells or not solids:
        return
    solid_meshes = [(s, s.mesh_body) for s in solids]
    for sh in shells:
        mesh = sh.mesh_body
        pts = _sheet_points(mesh)
        lo, hi = mesh.bounds
        for solid, smesh in solid_meshes:
            slo, shi = smesh.bounds
            if np.any(hi < slo) or np.any(lo > shi):
                continue
            near = np.all((pts >= slo) & (pts <= shi), axis=1)
            if not near.any():
                continue
            cand = pts[near]
            inside = smesh.contains(cand)
            if not inside.any():
                continue
            _, dist, _ = trimesh.proximity.closest_point(smesh, cand[inside])
            deep = dist > TOUCH_TOLERANCE_M
            if deep.any():
                p = cand[inside][deep][0]
                raise GeometryError(
                    f"{where}: shell {sh.name!r} passes through solid {solid.name!r} "
                    f"({int(deep.sum())} of its points inside it, up to {dist.max() * 1e3:.1f} mm deep, "
                    f"first at {np.round(p, 4).tolist()} m body frame); a sheet may touch a solid "
                    "but not cross it: trim the sheet at the solid's surface or move one of them")


def _edges_cross(a: trimesh.Trimesh, b: trimesh.Trimesh) -> bool:
    """Whether an edge of ``b`` passes through a face of ``a`` (strictly between its ends)."""
    v0, v1 = b.vertices[b.edges_unique[:, 0]], b.vertices[b.edges_unique[:, 1]]
    d = v1 - v0
    L = np.linalg.norm(d, axis=1)
    keep = L > 0
    if not keep.any():
        return False
    v0, d, L = v0[keep], d[keep] / L[keep, None], L[keep]
    hits, ray_idx, _ = a.ray.intersects_location(v0, d, multiple_hits=True)
    if len(hits) == 0:
        return False
    s = np.einsum("ij,ij->i", hits - v0[ray_idx], d[ray_idx])
    eps = 1e-9 * max(float(np.ptp(a.vertices, axis=0).max()), 1e-12)
    return bool(np.any((s > eps) & (s < L[ray_idx] - eps)))


def check_solid_bodies(mesh: trimesh.Trimesh, where: str) -> None:
    """Refuse a solid whose closed bodies intersect (one must not lie partly inside another).

    Bodies nested without touching (a hollow part: an outer and an inner surface) are one
    body with a cavity and are fine: the inner surface is then wholly inside the outer.
    """
    bodies = mesh.split(only_watertight=False)
    if len(bodies) < 2:
        return
    for i, a in enumerate(bodies):
        for j, b in enumerate(bodies):
            if j <= i:
                continue
            alo, ahi = a.bounds
            blo, bhi = b.bounds
            if np.any(ahi < blo) or np.any(alo > bhi):
                continue
            b_in_a = a.contains(b.vertices)
            a_in_b = b.contains(a.vertices)
            partial = (0 < b_in_a.sum() < len(b_in_a)) or (0 < a_in_b.sum() < len(a_in_b))
            if partial or _edges_cross(a, b) or _edges_cross(b, a):
                raise GeometryError(
                    f"{where}: the solid holds {len(bodies)} closed bodies and bodies {i} and {j} intersect "
                    "(a multi-body CAD export?): the overlap would be counted once and its volume twice; "
                    "unite the bodies into one closed surface (a boolean union in the CAD tool), or give "
                    "each its own component")

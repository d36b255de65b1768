#!/usr/bin/env python
"""Build the three preset vehicles: meshes (binary STL) and vehicle TOML files.

Run from anywhere::

    /work/venv/bin/python meshes/build_presets.py

It writes ``meshes/<name>.toml`` and ``meshes/<name>/*.stl`` for ``hatchback``,
``sedan`` and ``ev`` (format: ``docs/vehicle-format.md``) and prints a summary
(components, triangles, steel area and mass). The output is deterministic: the
geometry is pure numpy arithmetic and trimesh writes a zero STL header.

Geometry conventions (``vehiclemag.frames``): body frame ISO 8855, x forward,
y left, z up, origin on the ground below the centre of the FRONT axle. The car
therefore spans x = +front_overhang (front bumper) to x = -(wheelbase +
rear_overhang) (rear bumper); the front wheel centres are at x = 0, the rear
ones at x = -wheelbase. All presets are left-hand drive (driver at y = +0.37 m).

Modelling choices (read before changing):

* Shells are the MID-SURFACE of the sheet; one mesh may hold several sheets
  (a door is a closed box: outer skin + inner panel + edges). Glass is absent,
  so the window openings are simply holes between pillars, rails and panels.
* Closed sections (pillars, sills, rails, beams, tubes) are rectangular or
  polygonal tubes of sheet whose ends are left open.
* Neighbouring parts keep gaps of ~1 cm instead of overlapping (spot welds are
  magnetically irrelevant at the 5-15 cm cell size of the solver).
* Shell meshes are the magnetostatic elements, built at the model resolution (see
  the mesh helpers): panels ~0.2 m near-equilateral / right-isoceles triangles
  (structured grids, or a lattice Delaunay mesh of the planar outline), closed
  sections as prisms (3-6 facets, perimeter = the circle's) with segments <= 0.25 m
  (0.4 m for the body's box sections) and <= 5.7 facet widths. No triangle has
  max edge / min altitude > 6. That bound makes thin tubes expensive (triangles per
  metre ~ facets^2 / radius), so tubes below 30 mm radius are triangular prisms and
  the shell count is ~3,100-3,400 per car, not the 2,600 first aimed at.
* Solids are watertight envelopes (engine block, gear cluster, discs, shafts,
  magnets, stator). Where the envelope is not full metal the remanence is the
  metal's value times the fill fraction (so the moment J*V/mu0 stays right);
  the permeability is left at the library value because the induced moment of a
  compact high-mu body is limited by its shape (demagnetization), not by mu_r.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import trimesh
from scipy.spatial.transform import Rotation

HERE = Path(__file__).resolve().parent
MU0 = 1.25663706212e-6
STEEL_DENSITY = 7850.0  # kg/m^3
#: groups whose shells make the "body shell" (body-in-white + closures)
BODY_GROUPS = ("body", "closures")
STEEL_MATERIALS = ("body_steel", "high_strength_steel", "ferritic_stainless", "forged_steel",
                   "cast_iron", "electrical_steel")


# ----------------------------------------------------------------------------- mesh helpers
#
# Shell meshes are the elements of the magnetostatic model (one uniformly polarized
# triangle each; the discretizer can only refine them by midpoint subdivision), so
# they are built at the model resolution: ~PANEL_EDGE_M triangles on panels, 6-facet
# (3-4 for thin tubes) closed sections with short segments, and no slivers
# (max edge / min altitude <= MAX_TRIANGLE_RATIO, checked by the tests).

PANEL_EDGE_M = 0.20  #: target triangle edge on panels
TUBE_SEGMENT_M = 0.25  #: longest segment of round tubes and chassis box sections
SECTION_SEGMENT_M = 0.40  #: longest segment of the body's rectangular closed sections (pillars, sills, rails, beams)
TUBE_ASPECT = 5.7  #: longest tube segment / facet width (max edge / min altitude ~ this + 1/this)
MAX_TRIANGLE_RATIO = 6.0  #: max edge / min altitude of every shell triangle
#: steel shell sheet area [m^2] of the presets before the remesh (slivery meshes, same geometry)
REFERENCE_STEEL_SHELL_AREA = {"hatchback": 28.26, "sedan": 33.46, "ev": 35.41}
SHELL_TRIANGLE_BUDGET = 3600  #: shell triangles per vehicle (2600 was asked for; see build notes)


def _finish(mesh: trimesh.Trimesh) -> trimesh.Trimesh:
    """Merge vertices, drop degenerate/duplicate faces and unused vertices."""
    mesh.merge_vertices()
    keep = mesh.nondegenerate_faces(height=1e-7) & (mesh.area_faces > 1e-10)
    mesh.update_faces(keep)
    mesh.update_faces(mesh.unique_faces())
    mesh.remove_unreferenced_vertices()
    return mesh


def triangle_ratio(vertices, faces) -> np.ndarray:
    """Shape measure of each triangle: longest edge / smallest altitude (equilateral 1.15, right-isoceles 2)."""
    t = np.asarray(vertices, dtype=float)[np.asarray(faces)]
    e = np.linalg.norm(np.roll(t, -1, axis=1) - t, axis=2)
    area2 = np.linalg.norm(np.cross(t[:, 1] - t[:, 0], t[:, 2] - t[:, 0]), axis=1)
    emax = e.max(axis=1)
    return emax * emax / np.maximum(area2, 1e-300)


def ndiv(length, h, slack=0.5):
    """Number of equal pieces of a run of ``length`` at target size ``h``: the nearest count
    (pieces up to 1.33 h) with the default slack 0.5; slack=0 makes h a strict maximum."""
    return max(1, int(math.ceil(length / h - slack - 1e-9)))


def grid_mesh(P, wrap_u=False, wrap_v=False) -> trimesh.Trimesh:
    """Quad grid P (nu, nv, 3) -> triangles; wrap joins the last row/column to the first.

    Each quad is split along its shorter diagonal (the better pair of triangles).
    """
    P = np.asarray(P, dtype=float)
    nu, nv = P.shape[:2]
    idx = np.arange(nu * nv).reshape(nu, nv)
    iu = np.arange(nu if wrap_u else nu - 1)
    iv = np.arange(nv if wrap_v else nv - 1)
    a = idx[np.ix_(iu, iv)].reshape(-1)
    b = idx[np.ix_((iu + 1) % nu, iv)].reshape(-1)
    c = idx[np.ix_((iu + 1) % nu, (iv + 1) % nv)].reshape(-1)
    d = idx[np.ix_(iu, (iv + 1) % nv)].reshape(-1)
    V = P.reshape(-1, 3)
    ac = np.linalg.norm(V[a] - V[c], axis=1)
    bd = np.linalg.norm(V[b] - V[d], axis=1)
    use_ac = ac <= bd + 1e-12
    f1 = np.where(use_ac[:, None], np.stack([a, b, c], -1), np.stack([a, b, d], -1))
    f2 = np.where(use_ac[:, None], np.stack([a, c, d], -1), np.stack([b, c, d], -1))
    return _finish(trimesh.Trimesh(V, np.concatenate([f1, f2]), process=False))


def concat(*meshes) -> trimesh.Trimesh:
    """One mesh; coincident vertices (seams between the sheets of one part) are merged."""
    return _finish(trimesh.util.concatenate([m for m in meshes]))


def mirror_y(mesh: trimesh.Trimesh) -> trimesh.Trimesh:
    v = mesh.vertices.copy()
    v[:, 1] *= -1.0
    return _finish(trimesh.Trimesh(v, mesh.faces[:, ::-1].copy(), process=False))


def _unit(v):
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def resample(profile, step):
    """Insert points so that no segment of the polyline is longer than ``step``."""
    prof = np.asarray(profile, dtype=float)
    out = [prof[0]]
    for a, b in zip(prof[:-1], prof[1:]):
        k = max(1, int(math.ceil(np.linalg.norm(b - a) / step)))
        for j in range(1, k + 1):
            out.append(a + (b - a) * j / k)
    return np.array(out)


def polyline_nodes(points, h, closed=False, slack=0.5):
    """Vertices of a polyline plus equally spaced nodes on each segment (``ndiv`` pieces of ~h)."""
    p = np.asarray(points, dtype=float)
    if closed:
        p = np.vstack([p, p[:1]])
    out = [p[0]]
    for a, b in zip(p[:-1], p[1:]):
        k = ndiv(np.linalg.norm(b - a), h, slack)
        for j in range(1, k + 1):
            out.append(a + (b - a) * j / k)
    out = np.array(out)
    return out[:-1] if closed else out


def simplify_polyline(points, min_len):
    """Drop interior vertices closer than ``min_len`` to the previous kept one (ends kept)."""
    p = np.asarray(points, dtype=float)
    keep = [p[0]]
    for q in p[1:-1]:
        if np.linalg.norm(q - keep[-1]) >= min_len:
            keep.append(q)
    if np.linalg.norm(p[-1] - keep[-1]) < min_len and len(keep) > 1:
        keep.pop()
    keep.append(p[-1])
    return np.array(keep)


def curve_nodes(dense, h, corner_deg=25.0):
    """Resample a densely sampled 2D/3D curve at ~h by arc length, keeping its corners."""
    d = np.asarray(dense, dtype=float)
    d = d[np.r_[True, np.linalg.norm(np.diff(d, axis=0), axis=1) > 1e-9]]
    seg = np.diff(d, axis=0)
    u = _unit(seg)
    turn = np.degrees(np.arccos(np.clip(np.sum(u[1:] * u[:-1], axis=1), -1.0, 1.0)))
    corners = [0] + [i + 1 for i in np.nonzero(turn > corner_deg)[0]] + [len(d) - 1]
    out = [d[0]]
    for i0, i1 in zip(corners[:-1], corners[1:]):
        piece = d[i0:i1 + 1]
        s = np.r_[0.0, np.cumsum(np.linalg.norm(np.diff(piece, axis=0), axis=1))]
        k = ndiv(s[-1], h)
        for j in range(1, k + 1):
            t = s[-1] * j / k
            out.append(np.array([np.interp(t, s, piece[:, c]) for c in range(piece.shape[1])]))
    return np.array(out)


def _cross2(a, b):
    return a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]


def _in_polygon(pts, loop):
    """Even-odd point-in-polygon test, pts (n, 2), loop (m, 2) closed implicitly."""
    x, y = pts[:, 0][:, None], pts[:, 1][:, None]
    x0, y0 = loop[:, 0][None, :], loop[:, 1][None, :]
    x1, y1 = np.roll(loop[:, 0], -1)[None, :], np.roll(loop[:, 1], -1)[None, :]
    cross = ((y0 > y) != (y1 > y)) & (x < x0 + (y - y0) * (x1 - x0) / np.where(y1 == y0, 1e-300, y1 - y0))
    return np.count_nonzero(cross, axis=1) % 2 == 1


def _dist_to_loop(pts, loop):
    a = loop[None, :, :]
    b = np.roll(loop, -1, axis=0)[None, :, :]
    ab = b - a
    t = np.clip(np.sum((pts[:, None, :] - a) * ab, axis=2) / np.maximum(np.sum(ab * ab, axis=2), 1e-300), 0, 1)
    return np.linalg.norm(pts[:, None, :] - (a + t[..., None] * ab), axis=2).min(axis=1)


def mesh_polygon(loop, h, smooth=30):
    """Triangulate a simple planar polygon (boundary nodes ``loop`` (m, 2), ~h apart) at ~h.

    Interior nodes start on an equilateral lattice (kept >= 0.55 h from the boundary),
    are Laplace-smoothed and Delaunay-triangulated; triangles outside the polygon are
    dropped. Every boundary segment must come out as a triangle edge (checked), so the
    mesh covers the polygon exactly. Returns (nodes (n, 2), faces (f, 3)), boundary
    nodes first in loop order.
    """
    from scipy.spatial import Delaunay

    loop = np.asarray(loop, dtype=float)
    area = 0.5 * np.sum(loop[:, 0] * np.roll(loop[:, 1], -1) - np.roll(loop[:, 0], -1) * loop[:, 1])
    lo, hi = loop.min(axis=0), loop.max(axis=0)
    dy = h * math.sqrt(3.0) / 2.0
    ny = max(1, int(round((hi[1] - lo[1]) / dy)))
    dy = (hi[1] - lo[1]) / ny
    lat = []
    for j in range(ny + 1):
        y = lo[1] + j * dy
        off = 0.5 * h if j % 2 else 0.0
        for x in np.arange(lo[0] - h + off, hi[0] + h, h):
            lat.append((x, y))
    lat = np.array(lat)
    lat = lat[_in_polygon(lat, loop)]
    if len(lat):
        lat = lat[_dist_to_loop(lat, loop) >= 0.55 * h]
    nb = len(loop)
    pts = np.vstack([loop, lat]) if len(lat) else loop.copy()

    def triangulate(pts):
        tri = Delaunay(pts, qhull_options="QJ" if False else None).simplices
        cen = pts[tri].mean(axis=1)
        tri = tri[_in_polygon(cen, loop)]
        # consistent counter-clockwise orientation
        a, b, c = pts[tri[:, 0]], pts[tri[:, 1]], pts[tri[:, 2]]
        cw = ((b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0])) < 0
        tri[cw] = tri[cw][:, ::-1]
        return tri

    tri = triangulate(pts)
    for _ in range(smooth if len(pts) > nb else 0):
        nbr_sum = np.zeros_like(pts)
        cnt = np.zeros(len(pts))
        for i, j in ((0, 1), (1, 2), (2, 0), (1, 0), (2, 1), (0, 2)):
            np.add.at(nbr_sum, tri[:, i], pts[tri[:, j]])
            np.add.at(cnt, tri[:, i], 1.0)
        new = nbr_sum[nb:] / np.maximum(cnt[nb:, None], 1.0)
        inside = _in_polygon(new, loop)
        pts[nb:][inside] = new[inside]
        tri = triangulate(pts)
    # the triangulation must cover the polygon exactly (all boundary segments are edges)
    got = 0.5 * np.abs(_cross2(pts[tri[:, 1]] - pts[tri[:, 0]], pts[tri[:, 2]] - pts[tri[:, 0]])).sum()
    assert abs(got - abs(area)) < 1e-9 * max(1.0, abs(area)), (got, area)
    return pts, tri


def planar_panel(loop2d, to3d, h=PANEL_EDGE_M) -> trimesh.Trimesh:
    """Panel from a 2D outline (boundary nodes) and a map (n, 2) -> (n, 3)."""
    pts, tri = mesh_polygon(loop2d, h)
    return _finish(trimesh.Trimesh(to3d(pts), tri, process=False))


def extrude_profile(profile_xz, y_half, crown=0.0, y_offset=0.0, h=PANEL_EDGE_M) -> trimesh.Trimesh:
    """Panel swept across y in [-y_half, y_half] from a (x, z) polyline; crown lowers the edges.

    Structured grid: the profile's corners are grid lines, ~h along the profile; the y
    spacing is ~h but at most 4x the shortest step along the profile (no slivers).
    """
    prof = polyline_nodes(simplify_polyline(profile_xz, 0.03), h)
    du = np.linalg.norm(np.diff(prof, axis=0), axis=1).min()
    ny = ndiv(2 * y_half, min(h, 4.0 * du)) + 1
    ys = np.linspace(-y_half, y_half, ny)
    P = np.empty((len(prof), ny, 3))
    P[..., 0] = prof[:, None, 0]
    P[..., 1] = ys[None, :] + y_offset
    P[..., 2] = prof[:, None, 1] - crown * (ys[None, :] / y_half) ** 2
    return grid_mesh(P)


def side_panel(x0, x1, z_bot, z_top, y_of, h=PANEL_EDGE_M) -> trimesh.Trimesh:
    """Mapped panel in a side plane: x in [x0, x1], z from z_bot(x) to z_top(x) (both smooth); y = y_of(x, z)."""
    xs = np.linspace(x0, x1, ndiv(abs(x1 - x0), h) + 1)
    hmax = max(z_top(x) - z_bot(x) for x in xs)
    nz = ndiv(hmax, h) + 1
    P = np.empty((len(xs), nz, 3))
    for i, x in enumerate(xs):
        zz = np.linspace(z_bot(x), z_top(x), nz)
        P[i, :, 0] = x
        P[i, :, 2] = zz
        P[i, :, 1] = [y_of(x, z) for z in zz]
    return grid_mesh(P)


def outline_between(x0, x1, z_bot, z_top, h=PANEL_EDGE_M, n_dense=1500):
    """Boundary nodes (x, z), counter-clockwise, of {x0 <= x <= x1, z_bot(x) <= z <= z_top(x)}."""
    xs = np.linspace(x0, x1, n_dense)
    bot = np.array([(x, z_bot(x)) for x in xs])
    top = np.array([(x, z_top(x)) for x in xs[::-1]])
    # resample each side separately so that the four corners are nodes
    sides = [bot, np.array([bot[-1], top[0]]), top, np.array([top[-1], bot[0]])]
    loop = []
    for s in sides:
        dense = s if len(s) > 2 else np.linspace(s[0], s[1], 50)
        if np.linalg.norm(dense[-1] - dense[0]) < 1e-9:
            continue
        loop.append(curve_nodes(dense, h)[:-1])
    return np.vstack(loop)


def door_box(x0, x1, z_bot, z_top, y_out, thick, h=PANEL_EDGE_M) -> trimesh.Trimesh:
    """Closed door: outer skin at y_out(z), inner panel thick inboard, joined at the edges.

    Outer and inner panels share one (x, z) triangulation; the edge band joins their
    boundary nodes, so all three sheets share the vertices along the hems.
    """
    loop = outline_between(x0, x1, z_bot, lambda x: z_top, h)
    pts, tri = mesh_polygon(loop, h)
    vo = np.column_stack([pts[:, 0], [y_out(z) for z in pts[:, 1]], pts[:, 1]])
    vi = vo - np.array([0.0, thick, 0.0])
    nb = len(loop)
    outer = trimesh.Trimesh(vo, tri, process=False)
    inner = trimesh.Trimesh(vi, tri[:, ::-1], process=False)
    ring = np.stack([vo[:nb], vi[:nb]], axis=1)
    edge = grid_mesh(ring, wrap_u=True)
    return concat(outer, inner, edge)


def tube_sides(radius):
    """Facets around a round tube: 6, fewer for thin tubes.

    A facet strip of width w cut into segments s has max edge / min altitude ~ s/w, so
    a no-sliver tube costs ~ n^2 / (pi * TUBE_ASPECT * r) triangles per metre: 6 facets
    on the 24-56 mm tubes of the presets would cost 4x the triangles of 3 facets.
    """
    if radius >= 0.05:
        return 6
    if radius >= 0.03:
        return 4
    return 3


def tube(points, section, closed=False, up=(0.0, 0.0, 1.0), sides=None, max_seg=TUBE_SEGMENT_M) -> trimesh.Trimesh:
    """Sheet tube along a polyline (ends open). section: radius, or (w, h) rectangle.

    For a rectangle, ``w`` lies along ``up`` projected normal to the tube axis and
    ``h`` along the binormal. A round tube is a prism of ``sides`` facets
    (``tube_sides``) whose perimeter equals the circle's (same sheet area). Straight
    runs are cut into segments <= max_seg (default TUBE_SEGMENT_M) and <= TUBE_ASPECT facet widths.
    Interior vertices are mitred (the cross-section keeps its size through the bend).
    """
    if isinstance(section, (tuple, list)):
        w, h = section
        offs = [(w / 2, h / 2), (-w / 2, h / 2), (-w / 2, -h / 2), (w / 2, -h / 2)]
        facet = min(w, h)
    else:
        n = sides or tube_sides(section)
        r_eff = section * math.pi / (n * math.sin(math.pi / n))
        ang = 2 * np.pi * (np.arange(n) + 0.5) / n
        offs = [(r_eff * math.cos(a), r_eff * math.sin(a)) for a in ang]
        facet = 2 * math.pi * section / n
    seg_len = min(max_seg, TUBE_ASPECT * facet)
    for _ in range(6):  # mitred bends skew the facets next to them: shorten the segments until clean
        m = _tube_rings(points, offs, seg_len, closed, up)
        if triangle_ratio(m.vertices, m.faces).max() <= 0.97 * MAX_TRIANGLE_RATIO:
            break
        seg_len *= 0.8
    return m


def _tube_rings(points, offs, seg_len, closed, up):
    p = polyline_nodes(points, seg_len, closed=closed, slack=0.0)
    n = len(p)
    seg = _unit(np.diff(np.vstack([p, p[:1]]) if closed else p, axis=0))
    rings = []
    for i in range(n):
        if closed:
            d_in, d_out = seg[i - 1], seg[i]
        else:
            d_in = seg[max(i - 1, 0)]
            d_out = seg[min(i, n - 2)]
        t = _unit(d_in + d_out)
        u = np.asarray(up, dtype=float)
        if abs(np.dot(u, t)) > 0.95:
            u = np.array([1.0, 0.0, 0.0]) if abs(t[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
        nv = _unit(u - np.dot(u, t) * t)
        bv = np.cross(t, nv)
        o = np.array([a * nv + b * bv for a, b in offs])
        cos_half = float(np.clip(np.dot(t, d_out), 1e-3, 1.0))
        kdir = d_out - d_in
        if np.linalg.norm(kdir) > 1e-9:
            k = _unit(kdir - np.dot(kdir, t) * t)
            o = o + np.outer(o @ k, k) * (1.0 / cos_half - 1.0)
        rings.append(p[i] + o)
    return grid_mesh(np.array(rings), wrap_u=closed, wrap_v=True)


def chamfer(points, d, closed=True):
    """Replace each corner of a polyline by two points ``d`` from it (rounded frames)."""
    p = np.asarray(points, dtype=float)
    n = len(p)
    out = []
    for i in range(n):
        if not closed and (i == 0 or i == n - 1):
            out.append(p[i])
            continue
        a, b, c = p[i - 1], p[i], p[(i + 1) % n]
        out.append(b + d * _unit(a - b))
        out.append(b + d * _unit(c - b))
    return np.array(out)


def wheelhouse(xc, zc, r, y_in, y_out, z_min_off, h=PANEL_EDGE_M) -> trimesh.Trimesh:
    """Rear wheelhouse inner: upper half cylinder (radius r about the y axis through (xc, zc), y in
    [y_in, y_out]) + the inner wall in plane y_in (the disc part above z = zc + z_min_off).

    The arch has nodes where the wall's bottom chord meets it and the wall's arc nodes
    are the arch's, so the two sheets share the vertices along the seam.
    """
    ph0 = math.asin(z_min_off / r)
    k = ndiv((math.pi - 2 * ph0) * r, h)
    phi = np.r_[0.0, np.linspace(ph0, math.pi - ph0, k + 1), math.pi]
    ys = np.linspace(y_in, y_out, ndiv(abs(y_out - y_in), h) + 1)
    P = np.empty((len(phi), len(ys), 3))
    P[..., 0] = xc + r * np.cos(phi)[:, None]
    P[..., 1] = ys[None, :]
    P[..., 2] = zc + r * np.sin(phi)[:, None]
    arch = grid_mesh(P)
    # wall outline, counter-clockwise in (x, z): bottom chord left -> right, then the arc back
    x_end = r * math.cos(ph0)
    m = ndiv(2 * x_end, h)
    chord = [(xc - x_end + 2 * x_end * j / m, zc + z_min_off) for j in range(m)]
    arc = [(xc + r * math.cos(a), zc + r * math.sin(a)) for a in phi[1:-2]]
    wall = planar_panel(np.array(chord + arc),
                        lambda q: np.column_stack([q[:, 0], np.full(len(q), y_in), q[:, 1]]), h)
    return concat(arch, wall)


def rim_shell(radius, width, disc_offset, hub_r=0.065, n=8) -> trimesh.Trimesh:
    """Steel wheel in its local frame (axis z, outboard +z): barrel + wheel disc, n facets around.

    The disc's outer ring is a barrel ring (shared vertices at the seam).
    """
    phi = 2 * np.pi * np.arange(n) / n
    zz = np.array([-width / 2, disc_offset, width / 2])
    P = np.empty((n, 3, 3))
    P[..., 0] = radius * np.cos(phi)[:, None]
    P[..., 1] = radius * np.sin(phi)[:, None]
    P[..., 2] = zz[None, :]
    barrel = grid_mesh(P, wrap_u=True)
    rr = np.array([hub_r, radius])
    D = np.empty((n, 2, 3))
    D[..., 0] = np.cos(phi)[:, None] * rr[None, :]
    D[..., 1] = np.sin(phi)[:, None] * rr[None, :]
    D[..., 2] = disc_offset
    return concat(barrel, grid_mesh(D, wrap_u=True))


def oval_can(a, b, length, n=10, h=PANEL_EDGE_M) -> trimesh.Trimesh:
    """Closed elliptic can (semi-axes a along x, b along y), axis z, centred: side + two end caps (fans)."""
    phi = 2 * np.pi * (np.arange(n) + 0.5) / n
    ring = np.column_stack([a * np.cos(phi), b * np.sin(phi)])
    zz = np.linspace(-length / 2, length / 2, ndiv(length, h) + 1)
    P = np.empty((n, len(zz), 3))
    P[..., :2] = ring[:, None, :]
    P[..., 2] = zz[None, :]
    side = grid_mesh(P, wrap_u=True)
    caps = []
    for z, flip in ((zz[0], True), (zz[-1], False)):
        V = np.vstack([np.column_stack([ring, np.full(n, z)]), [(0.0, 0.0, z)]])
        F = np.array([(i, (i + 1) % n, n) for i in range(n)])
        caps.append(trimesh.Trimesh(V, F[:, ::-1] if flip else F, process=False))
    return concat(side, *caps)

def solid_box(extents):
    return _finish(trimesh.creation.box(extents=extents))


def solid_cyl(radius, height, sections=16):
    return _finish(trimesh.creation.cylinder(radius=radius, height=height, sections=sections))


def solid_ring(r_in, r_out, height, sections=24):
    return _finish(trimesh.creation.annulus(r_min=r_in, r_max=r_out, height=height, sections=sections))


def solid_rod(p0, p1, radius, sections=10):
    return _finish(trimesh.creation.cylinder(radius=radius, segment=[p0, p1], sections=sections))


# ----------------------------------------------------------------------------- data objects

AXIS_Y = [0.0, 0.0, -90.0]  # rotation_zyx_deg taking the local +z axis to body +y
AXIS_MINUS_Y = [0.0, 0.0, 90.0]  # local +z -> body -y


@dataclass
class Part:
    name: str
    mesh: trimesh.Trimesh
    kind: str
    material: str
    group: str
    thickness: float | None = None
    position: tuple = (0.0, 0.0, 0.0)
    rotation: tuple | None = None
    remanence: tuple | None = None
    note: str = ""

    def body_mesh(self) -> trimesh.Trimesh:
        m = self.mesh.copy()
        R = Rotation.from_euler("ZYX", self.rotation or (0, 0, 0), degrees=True).as_matrix()
        m.vertices = m.vertices @ R.T + np.asarray(self.position, dtype=float)
        return m


@dataclass
class Circuit:
    name: str
    points: list
    current: float
    kind: str
    closed: bool = True
    note: str = ""


@dataclass
class Car:
    name: str
    description: str
    dims: dict
    header: str
    parts: list = field(default_factory=list)
    circuits: list = field(default_factory=list)
    mounts: dict = field(default_factory=dict)
    cabin: tuple = ((0, 0, 0), (0, 0, 0))
    materials: dict = field(default_factory=dict)

    def add(self, *args, **kw):
        self.parts.append(Part(*args, **kw))

    def add_pair(self, base, mesh_left, kind, material, group, note="", **kw):
        """Left part (y > 0) and its mirror image on the right.

        Parts given in the body frame are mirrored vertex by vertex. Posed parts must be
        rotation-symmetric about their local z axis with local z along body +y
        (``AXIS_Y``): the right one reuses the mesh with local z along body -y.
        """
        self.parts.append(Part(base + "_left", mesh_left, kind, material, group, note=note, **kw))
        pos = kw.pop("position", (0.0, 0.0, 0.0))
        rot = kw.pop("rotation", None)
        if rot is None:
            right = mirror_y(mesh_left)
            assert not any(pos), "posed parts need rotation=AXIS_Y to be mirrored"
        else:
            assert list(rot) == AXIS_Y, "only AXIS_Y posed parts can be mirrored"
            right, rot = mesh_left, AXIS_MINUS_Y
            pos = (pos[0], -pos[1], pos[2])
        self.parts.append(Part(base + "_right", right, kind, material, group, position=pos, rotation=rot,
                               note="mirror of " + base + "_left", **kw))


# ----------------------------------------------------------------------------- preset parameters
# Dimensions in metres. Sources: manufacturer data sheets / press kits as quoted on the
# model pages (overall length, width without mirrors, height, wheelbase, track, tyre
# size). Stations along x that no data sheet gives (windshield base, pillar positions,
# H-points, floor height) are estimated from side-view drawings of the class and
# typical packaging (H-point ~0.25-0.30 m above the floor, couple distance
# 0.75-0.9 m); they are marked "est." in the TOML.

HATCH = dict(
    name="hatchback", style="hatch3", roof="steel", power="petrol",
    description="Compact 3-door petrol hatchback (VW Polo Mk5 6R 3-door class), LHD",
    L=3.970, W=1.682, H=1.453, WB=2.470, tf=1.463, tr=1.456, fo=0.80, R=0.301,
    source="VW Polo Mk5 (6R, 2009-2017) 3-door: length 3970, width 1682, height 1453, "
           "wheelbase 2470, track 1463/1456 mm; tyre 185/60 R15 (radius 0.301 m)",
    z_floor=0.24, z_sill_top=0.36, z_belt=0.95, z_cowl=0.92, z_hood_front=0.72,
    x_hinge=-0.57, x_cowl=-0.42, x_header=-1.20, x_B=-1.80, x_roof_rear=-2.88,
    x_fw=-0.26, x_toe=-0.60, x_heel=-1.92, tunnel=0.18, z_tf=0.44,
    x_hp_f=-1.50, z_hp_f=0.50, x_hp_r=-2.28, z_rcush=0.56,
    backrest=((-2.47, 0.52), (-2.67, 0.97)), z_ccb=0.71,
    hatch_glass_bottom=(-3.05, 0.96), hr_in=0.19,
    engine=dict(ext=(0.27, 0.40, 0.36), c=(0.175, -0.10, 0.48), J=(0.0006, 0.0004, 0.0014),
                note="1.4 L 4-cyl. petrol with grey cast-iron block (e.g. VW EA111 1.4 TSI)"),
    gears=dict(r=0.10, len=0.26, c=(0.02, 0.25, 0.45)),
    disc_f=(0.128, 0.022), rear_brake="drum", rims="steel",
    speaker=dict(mat="ferrite", od=0.080, id=0.030, t=0.013),
    door_thick=0.10,
)

SEDAN = dict(
    name="sedan", style="sedan", roof="steel", power="petrol",
    description="Mid-size 4-door petrol sedan (VW Passat B8 saloon class), LHD",
    L=4.767, W=1.832, H=1.456, WB=2.791, tf=1.584, tr=1.568, fo=0.92, R=0.334,
    source="VW Passat B8 (2014-2023) saloon: length 4767, width 1832, height 1456, "
           "wheelbase 2791, track 1584/1568 mm; tyre 215/55 R17 (radius 0.334 m)",
    z_floor=0.25, z_sill_top=0.37, z_belt=0.98, z_cowl=0.96, z_hood_front=0.72,
    x_hinge=-0.62, x_cowl=-0.50, x_header=-1.32, x_B=-1.68, x_roof_rear=-2.64,
    rear_door=(-1.74, -2.66), deck=(-3.22, 1.03),
    x_fw=-0.30, x_toe=-0.64, x_heel=-2.05, tunnel=0.20, z_tf=0.42,
    x_hp_f=-1.58, z_hp_f=0.52, x_hp_r=-2.42, z_rcush=0.54,
    backrest=((-2.60, 0.52), (-2.82, 0.97)), shelf=(-2.87, -3.18, 1.00),
    z_ccb=0.74, hr_in=0.22,
    engine=dict(ext=(0.30, 0.46, 0.40), c=(0.19, -0.12, 0.50), J=(0.0010, -0.0006, 0.0016),
                note="2.0 L 4-cyl. turbo petrol with grey cast-iron block (VW EA888)"),
    gears=dict(r=0.11, len=0.30, c=(0.02, 0.275, 0.46)),
    disc_f=(0.156, 0.025), rear_brake="disc", disc_r=(0.136, 0.012), rims="aluminium",
    speaker=dict(mat="ferrite", od=0.090, id=0.035, t=0.015),
    door_thick=0.11,
)

EV = dict(
    name="ev", style="sedan", roof="glass", power="ev",
    description="Mid-size battery-electric sedan, rear motor (Tesla Model 3 RWD class), LHD",
    L=4.694, W=1.849, H=1.443, WB=2.875, tf=1.580, tr=1.580, fo=0.84, R=0.335,
    source="Tesla Model 3 (2017-2023): length 4694, width 1849, height 1443, wheelbase 2875, "
           "track 1580/1580 mm; tyre 235/45 R18 (radius 0.335 m)",
    z_floor=0.31, z_sill_top=0.38, z_belt=0.95, z_cowl=0.86, z_hood_front=0.70,
    x_hinge=-0.60, x_cowl=-0.30, x_header=-1.36, x_B=-1.70, x_roof_rear=-2.70,
    rear_door=(-1.76, -2.62), deck=(-3.28, 1.00),
    x_fw=-0.20, x_toe=-0.62, x_heel=-2.10, tunnel=0.0, z_tf=0.47,
    x_hp_f=-1.62, z_hp_f=0.56, x_hp_r=-2.45, z_rcush=0.60,
    backrest=((-2.63, 0.58), (-2.83, 0.96)), shelf=(-2.88, -3.24, 0.98),
    z_ccb=0.72, hr_in=0.22,
    disc_f=(0.160, 0.026), rear_brake="disc", disc_r=(0.167, 0.020), rims="aluminium",
    speaker=dict(mat="ndfeb", od=0.060, id=0.025, t=0.008),
    door_thick=0.11,
)


# ----------------------------------------------------------------------------- builder


def build_car(p: dict) -> Car:
    L, W, H, WB, R = p["L"], p["W"], p["H"], p["WB"], p["R"]
    tf, tr = p["tf"], p["tr"]
    hw = W / 2 - 0.015  # outer skin half width (door skins at mid height)
    hr = hw - p["hr_in"]  # roof rail half width (tumblehome)
    x_front = p["fo"]
    x_rear = -(L - p["fo"])
    x_fs = x_front - 0.06  # steel ends ~6 cm inside the plastic bumper covers
    x_rs = x_rear + 0.06
    zf, zst, zb, zc = p["z_floor"], p["z_sill_top"], p["z_belt"], p["z_cowl"]
    p["x_ccb"] = p["x_hinge"] - 0.03  # cross-car beam bolted between the hinge pillars
    x_cowl, x_header, x_hinge, x_B = p["x_cowl"], p["x_header"], p["x_hinge"], p["x_B"]
    R_arch = R + 0.06  # wheel-arch cut-out radius in the outer panels
    r_wh = R + 0.07  # rear wheelhouse radius
    y_wh_in = tr / 2 - 0.14  # inner wall of the rear wheelhouse
    y_rail = tf / 2 - 0.30  # front longitudinal rails
    y_sub = y_rail - 0.09  # front subframe side members
    petrol = p["power"] == "petrol"
    sedan = p["style"] == "sedan"

    car = Car(
        name=p["name"], description=p["description"],
        dims=dict(length_m=L, width_m=W, height_m=H, wheelbase_m=WB),
        header=p["source"],
    )

    def hood_z(x):
        s = np.clip((x_fs - x) / (x_fs - (x_cowl + 0.06)), 0.0, 1.0)
        return p["z_hood_front"] + (zc - 0.01 - p["z_hood_front"]) * (1 - (1 - s) ** 1.6)

    def arch_bottom(x, x_axle, base, radius=None):
        r = R_arch if radius is None else radius
        dx = x - x_axle
        if abs(dx) < r:
            return max(base, R + math.sqrt(r ** 2 - dx ** 2))
        return base

    # ------------------------------------------------------------------ body: roof
    if p["roof"] == "steel":
        prof = resample([(x_header - 0.02, H - 0.035), (0.5 * (x_header + p["x_roof_rear"]), H - 0.005),
                         (p["x_roof_rear"] + 0.02, H - 0.045)], 0.2)
        car.add("roof", extrude_profile(prof, hr - 0.04, crown=0.035), "shell", "body_steel", "body",
                thickness=0.0007, note="roof panel, 0.7 mm mild steel (typical outer-panel gauge 0.65-0.75 mm)")
    else:
        prof = [(x_header + 0.02, H - 0.05), (x_header - 0.07, H - 0.035), (x_header - 0.16, H - 0.025)]
        car.add("roof_front_header", extrude_profile(prof, hr - 0.04, crown=0.03), "shell",
                "body_steel", "body", thickness=0.0010,
                note="glass roof (Model 3): only the front header is sheet steel; the glass is absent")
        for tag, x in (("b", x_B), ("c", p["x_roof_rear"])):
            car.add(f"roof_bow_{tag}", tube([(x, -(hr - 0.04), H - 0.06), (x, hr - 0.04, H - 0.06)], (0.04, 0.06), max_seg=SECTION_SEGMENT_M),
                    "shell", "high_strength_steel", "body", thickness=0.0012,
                    note="roof cross-bow under the glass roof (closed section)")
    rail = [(x_header, hr, H - 0.06), (0.5 * (x_header + p["x_roof_rear"]), hr + 0.01, H - 0.05),
            (p["x_roof_rear"], hr, H - 0.07)]
    car.add_pair("roof_rail", tube(rail, (0.06, 0.05), up=(0, 1, 0), max_seg=SECTION_SEGMENT_M), "shell", "high_strength_steel", "body",
                 thickness=0.0012, note="roof side rail, closed HSS section 60x50 mm")

    # ------------------------------------------------------------------ pillars and sills
    a_pillar = [(x_hinge, hw - 0.07, zst + 0.02), (x_hinge, hw - 0.07, zc - 0.05),
                (x_cowl - 0.03, hw - 0.09, zc + 0.02), (x_header, hr, H - 0.085)]
    car.add_pair("a_pillar", tube(a_pillar, (0.06, 0.08), up=(0, 1, 0), max_seg=SECTION_SEGMENT_M), "shell", "high_strength_steel", "body",
                 thickness=0.0012, note="hinge pillar + A pillar, press-hardened closed section 60x80 mm")
    b_pillar = [(x_B, hw - 0.07, zst + 0.02), (x_B, hw - 0.075, zb), (x_B, hr + 0.01, H - 0.10)]
    car.add_pair("b_pillar", tube(b_pillar, (0.06, 0.10), up=(0, 1, 0), max_seg=SECTION_SEGMENT_M), "shell", "high_strength_steel", "body",
                 thickness=0.0012, note="B pillar, press-hardened boron steel (22MnB5), closed section 60x100 mm")
    if sedan:
        xd, zd = p["deck"]
        c_pillar = [(xd - 0.02, hw - 0.10, zd + 0.01), (p["x_roof_rear"] + 0.02, hr, H - 0.085)]
        c_sec = (0.05, 0.16)
    else:
        c_pillar = [(p["x_roof_rear"] + 0.18, hw - 0.06, zb + 0.01), (p["x_roof_rear"] + 0.02, hr, H - 0.085)]
        c_sec = (0.05, 0.14)
    car.add_pair("c_pillar", tube(c_pillar, c_sec, up=(0, 1, 0), max_seg=SECTION_SEGMENT_M), "shell", "high_strength_steel", "body",
                 thickness=0.0012, note="C pillar incl. sail panel, closed section")
    x_sill0 = -(R_arch + 0.02)
    x_sill1 = -WB + R_arch + 0.02
    car.add_pair("sill", tube([(x_sill0, hw - 0.07, (0.17 + zst) / 2), (x_sill1, hw - 0.07, (0.17 + zst) / 2)],
                              (0.10, zst - 0.17), up=(0, 1, 0), max_seg=SECTION_SEGMENT_M),
                 "shell", "high_strength_steel", "body", thickness=0.0012,
                 note="side sill (rocker), closed HSS section")

    # ------------------------------------------------------------------ floor pan
    x_toe, x_heel = p["x_toe"], p["x_heel"]
    x_k1 = min(x_heel - 0.15, -WB + 0.50)
    x_k2 = min(x_k1 - 0.15, -WB + 0.30)
    floor_ctrl = [(x_toe, zf), (x_heel, zf), (x_heel - 0.10, zf + 0.13), (x_k1, zf + 0.13),
                  (x_k2, p["z_tf"]), (x_rs + 0.10, p["z_tf"])]
    fx = polyline_nodes(floor_ctrl, PANEL_EDGE_M)
    y_wide, y_narrow = hw - 0.15, y_wh_in - 0.04
    x_n0, x_n1 = -WB + r_wh + 0.15, -WB + r_wh + 0.03

    def floor_half(x):
        if x >= x_n0:
            return y_wide
        if x <= x_n1:
            return y_narrow
        s = (x_n0 - x) / (x_n0 - x_n1)
        return y_wide + (y_narrow - y_wide) * s

    def tunnel_h(x, y):
        if p["tunnel"] <= 0:
            return 0.0
        mx = 1.0 if x >= x_heel else max(0.0, 1.0 - (x_heel - x) / 0.10)
        ay = abs(y)
        sy = 1.0 if ay <= 0.10 else (0.0 if ay >= 0.20 else math.cos(0.5 * math.pi * (ay - 0.10) / 0.10) ** 2)
        return p["tunnel"] * mx * sy

    # grid columns across y: tunnel top and flanks (|y| = 0, 0.10, 0.20), then ~0.2 m out to the
    # floor edge (scaled with the floor half width where it narrows at the rear wheelhouses)
    y_in = 0.20 if p["tunnel"] > 0 else 0.0
    n_out = ndiv(y_wide - y_in, PANEL_EDGE_M)
    P = []
    for x, z in fx:
        hwf = floor_half(x)
        outer = list(y_in + (hwf - y_in) * np.arange(1, n_out + 1) / n_out)
        half = ([0.10, 0.20] if p["tunnel"] > 0 else []) + outer
        ys = [-v for v in half[::-1]] + [0.0] + half
        P.append([(x, y, z + tunnel_h(x, y)) for y in ys])
    car.add("floor_pan", grid_mesh(np.array(P)), "shell", "body_steel", "body", thickness=0.0009,
            note="front floor with transmission tunnel, heel kick, rear floor and boot floor, 0.9 mm"
            if petrol else "flat floor over the HV battery, heel kick, rear floor over the drive unit, 0.9 mm")

    # ------------------------------------------------------------------ firewall, aprons, rails
    fw = resample([(x_toe, zf), (p["x_fw"], zf + 0.28), (p["x_fw"], zc - 0.12), (x_cowl + 0.03, zc - 0.12),
                   (x_cowl, zc - 0.02)], 0.12)
    car.add("firewall", extrude_profile(fw, hw - 0.14), "shell", "body_steel", "body", thickness=0.0009,
            note="bulkhead between engine bay and cabin: toe board, dash panel, plenum (cowl) up to the "
                 "windshield base, 0.9 mm" if petrol else
                 "front bulkhead between frunk and cabin, toe board, plenum up to the windshield base")
    apron = side_panel(p["x_fw"] + 0.02, 0.45, lambda x: 0.50, lambda x: hood_z(x) - 0.06, lambda x, z: tf / 2 - 0.20)
    car.add_pair("front_apron", apron, "shell", "body_steel", "body", thickness=0.0010,
                 note="inner wing / strut tower panel, 1.0 mm")
    rail_pts = [(x_fs - 0.07, y_rail, 0.42), (p["x_fw"] + 0.10, y_rail, 0.41), (p["x_fw"] - 0.05, y_rail, zf - 0.07)]
    if petrol:
        rail_pts.append((x_heel, y_rail, zf - 0.07))
    car.add_pair("front_rail", tube(rail_pts, (0.08, 0.10), up=(0, 1, 0), max_seg=SECTION_SEGMENT_M), "shell", "high_strength_steel", "body",
                 thickness=0.0012, note="front longitudinal (crash) rail, closed section 80x100 mm")
    car.add("front_bumper_beam", tube([(x_fs - 0.03, -(y_rail + 0.12), 0.45), (x_fs - 0.03, y_rail + 0.12, 0.45)],
                                      (0.06, 0.10), up=(1, 0, 0), max_seg=SECTION_SEGMENT_M),
            "shell", "high_strength_steel", "body", thickness=0.0012, note="front crash beam, closed section")
    car.add("rear_bumper_beam", tube([(x_rs + 0.03, -(y_wh_in - 0.02), 0.50), (x_rs + 0.03, y_wh_in - 0.02, 0.50)],
                                     (0.07, 0.10), up=(1, 0, 0), max_seg=SECTION_SEGMENT_M),
            "shell", "high_strength_steel", "body", thickness=0.0012, note="rear crash beam, closed section")
    car.add("rear_end_panel", extrude_profile([(x_rs + 0.08, 0.40), (x_rs + 0.08, 0.49), (x_rs + 0.08, 0.58)],
                                              hw - 0.10),
            "shell", "body_steel", "body", thickness=0.0008, note="rear end (back) panel below the boot opening")

    # ------------------------------------------------------------------ wings and quarter panels
    wing = planar_panel(outline_between(x_hinge - 0.02, x_fs, lambda x: arch_bottom(x, 0.0, 0.50 if x > 0 else zst + 0.01),
                                        lambda x: hood_z(x) - 0.01),
                        lambda q: np.column_stack([q[:, 0], np.full(len(q), hw - 0.02), q[:, 1]]))
    car.add_pair("front_wing", wing, "shell", "body_steel", "body", thickness=0.0007,
                 note="front wing (fender) with wheel-arch cut-out, 0.7 mm")
    xq0 = (p["rear_door"][1] - 0.06) if sedan else (x_B - 0.06)

    def quarter_top(x):
        if sedan:
            xd, zd = p["deck"]
            s = np.clip((xq0 - x) / (xq0 - xd), 0.0, 1.0)
            return zb + (zd - 0.02 - zb) * s
        return zb

    quarter = planar_panel(outline_between(x_rs, xq0, lambda x: arch_bottom(x, -WB, zst + 0.01 if x > -WB else 0.45),
                                           quarter_top),
                           lambda q: np.column_stack([q[:, 0], np.full(len(q), hw - 0.02), q[:, 1]]))
    car.add_pair("rear_quarter", quarter, "shell", "body_steel", "body", thickness=0.0008,
                 note="rear quarter panel (body-side outer) with wheel-arch cut-out, 0.8 mm")
    wh = wheelhouse(-WB, R, r_wh, y_wh_in, hw - 0.04, 0.10)
    car.add_pair("rear_wheelhouse", wh, "shell", "body_steel", "body", thickness=0.0008,
                 note="rear wheelhouse inner (arch + inner wall above the axle), 0.8 mm")

    # ------------------------------------------------------------------ closures
    hood_prof = resample([(x_fs, p["z_hood_front"] - 0.07)] +
                         [(x, hood_z(x)) for x in np.linspace(x_fs - 0.03, x_cowl + 0.06, 7)], 0.25)
    car.add("hood", extrude_profile(hood_prof, hw - 0.06, crown=0.03), "shell", "body_steel", "closures",
            thickness=0.0007, note="bonnet outer skin, 0.7 mm (inner frame folded into the same sheet)")

    def y_skin(z):
        zm = 0.5 * (zst + zb)
        return hw - 0.035 * ((z - zm) / (0.5 * (zb - zst))) ** 2

    dt = p["door_thick"]
    front_door_x = (x_hinge - 0.05, x_B + 0.06)
    doors = [("door_front", front_door_x)]
    if sedan:
        doors.append(("door_rear", (x_B - 0.06, p["rear_door"][1])))
    for name, (x0, x1) in doors:
        m = door_box(min(x0, x1), max(x0, x1), lambda x: arch_bottom(x, -WB, zst + 0.02, R_arch + 0.06), zb,
                     y_skin, dt)
        car.add_pair(name, m, "shell", "body_steel", "closures", thickness=0.0007,
                     note="door as a closed box: outer skin + inner panel (0.7 mm) joined at the hems; "
                          "frameless above the belt line (window frame omitted)")
        beam_z = zst + 0.28
        beam_y = y_skin(beam_z) - dt + 0.075
        x_end = max(x1 + 0.08, -WB + R_arch + 0.14)  # rear doors: stop ahead of the wheel-arch cut-out
        car.add_pair(name + "_impact_beam", tube([(x0 - 0.08, beam_y, beam_z), (x_end, beam_y, beam_z - 0.06)],
                                                 0.016),
                     "shell", "high_strength_steel", "closures", thickness=0.0020,
                     note="side-impact beam inside the door, HSS tube 32 mm, 2 mm wall")
    if sedan:
        xd, zd = p["deck"]
        lid = resample([(xd - 0.02, zd), (x_rs + 0.10, zd - 0.04), (x_rs + 0.01, zd - 0.11), (x_rs, 0.80)], 0.2)
        car.add("trunk_lid", extrude_profile(lid, hw - 0.16, crown=0.02), "shell", "body_steel", "closures",
                thickness=0.0007, note="boot lid, 0.7 mm")
        x0, x1, zs = p["shelf"]
        car.add("parcel_shelf", extrude_profile(resample([(x0, zs), (x1, zs)], 0.15), hw - 0.24), "shell",
                "body_steel", "body", thickness=0.0008,
                note="rear parcel shelf (steel bulkhead between cabin and boot under the rear window)")
    else:
        xg, zg = p["hatch_glass_bottom"]
        xr = p["x_roof_rear"]
        top = [(xr - 0.01, H - 0.045), (xr - 0.03, H - 0.10)]
        low = resample([(xg, zg), (x_rs + 0.005, zg - 0.10), (x_rs, 0.60)], 0.12)
        hatch = concat(extrude_profile(top, hr - 0.04), extrude_profile(low, hw - 0.10))
        car.add("rear_hatch", hatch, "shell", "body_steel", "closures", thickness=0.0007,
                note="tailgate: header above the rear glass + lower panel below it, 0.7 mm")

    # ------------------------------------------------------------------ chassis
    sub_f = chamfer([(0.25, y_sub, 0.24), (-0.30 if not petrol else -0.40, y_sub, 0.24),
                     (-0.30 if not petrol else -0.40, -y_sub, 0.24), (0.25, -y_sub, 0.24)], 0.08)
    car.add("front_subframe", tube(sub_f, (0.08, 0.06), closed=True, up=(0, 0, 1)), "shell", "body_steel",
            "chassis", thickness=0.0025, note="front subframe (cradle), pressed steel box section, 2.5 mm")
    car.add_pair("front_control_arm", tube([(0.0, y_sub + 0.05, 0.24), (0.0, tf / 2 - 0.12, 0.21)], 0.02),
                 "shell", "body_steel", "chassis", thickness=0.0030, note="lower control arm, steel, 3 mm")
    if p["style"] == "hatch3":
        ya = tr / 2 - 0.10
        twist = [(-WB + 0.50, 0.60, 0.24), (-WB + 0.25, 0.61, 0.27), (-WB, ya, R)]
        car.add_pair("rear_trailing_arm", tube(twist, 0.03), "shell", "body_steel", "chassis", thickness=0.0030,
                     note="twist-beam axle trailing arm, 3 mm")
        car.add("rear_twist_beam", tube([(-WB + 0.25, -0.57, 0.28), (-WB + 0.25, 0.57, 0.28)], 0.04),
                "shell", "body_steel", "chassis", thickness=0.0030, note="twist-beam cross member, 3 mm")
    else:
        zr = 0.28 if petrol else 0.20
        sub_r = chamfer([(-WB + 0.42, 0.45, zr), (-WB - 0.30, 0.45, zr), (-WB - 0.30, -0.45, zr),
                         (-WB + 0.42, -0.45, zr)], 0.08)
        car.add("rear_subframe", tube(sub_r, (0.07, 0.06), closed=True), "shell", "body_steel", "chassis",
                thickness=0.0025, note="rear (multi-link) subframe, pressed steel box section, 2.5 mm")
        for tag, dx in (("front", 0.15), ("rear", -0.15)):
            car.add_pair(f"rear_link_{tag}", tube([(-WB + dx, 0.49, zr), (-WB + dx, tr / 2 - 0.12, 0.25)], 0.015),
                         "shell", "body_steel", "chassis", thickness=0.0030, note="rear lateral link, 3 mm")
    for axle, x, track in (("front", 0.0, tf), ("rear", -WB, tr)):
        yh = track / 2
        car.add_pair(f"hub_{axle}", solid_cyl(0.06, 0.08), "solid", "forged_steel", "chassis",
                     position=(x, yh - 0.03, R), rotation=AXIS_Y, note="wheel hub + bearing, forged steel")
        if axle == "front" or p["rear_brake"] == "disc":
            r_o, t = p["disc_f"] if axle == "front" else p["disc_r"]
            car.add_pair(f"brake_disc_{axle}", solid_ring(0.078, r_o, t), "solid", "cast_iron", "chassis",
                         position=(x, yh - 0.07, R), rotation=AXIS_Y,
                         note=f"grey cast-iron brake disc {2 * r_o * 1000:.0f} x {t * 1000:.0f} mm "
                              "(vented discs as a solid envelope)")
        else:
            car.add_pair("brake_drum_rear", solid_ring(0.09, 0.115, 0.045), "solid", "cast_iron", "chassis",
                         position=(x, yh - 0.05, R), rotation=AXIS_Y, note="rear brake drum 203 mm, grey cast iron")
        if p["rims"] == "steel":
            car.add_pair(f"wheel_rim_{axle}", rim_shell(0.19, 0.152, 0.02), "shell", "body_steel", "chassis",
                         thickness=0.0030, position=(x, yh, R), rotation=AXIS_Y,
                         note="6J x 15 pressed-steel wheel (barrel + disc), 3 mm")

    # ------------------------------------------------------------------ powertrain
    if petrol:
        e = p["engine"]
        car.add("engine_block", solid_box(e["ext"]), "solid", "cast_iron", "powertrain", position=e["c"],
                remanence=e["J"],
                note=e["note"] + "; the box envelopes crankcase, cylinders and the steel crankshaft. "
                "Remanence: grey iron keeps a few mT after machining/handling; ~5 mT in the metal x ~0.3 "
                "fill of the envelope gives the per-part value (moment J*V/mu0 = "
                f"{np.linalg.norm(e['J']) * np.prod(e['ext']) / MU0:.0f} A m^2). The aluminium head is omitted.")
        g = p["gears"]
        car.add("gearbox_gears", solid_cyl(g["r"], g["len"]), "solid", "forged_steel", "powertrain",
                position=g["c"], rotation=AXIS_Y, remanence=(0.0, 0.0, 0.0003),
                note="manual/DSG gear cluster, shafts and differential (case-hardened steel) as one solid; the "
                     "aluminium case is non-magnetic and omitted; 0.3 mT residual remanence (fill-scaled)")
        for side, y0, y1 in (("left", g["c"][1] + g["len"] / 2 + 0.01, tf / 2 - 0.10),
                             ("right", g["c"][1] - g["len"] / 2 - 0.01, -(tf / 2 - 0.10))):
            car.add(f"driveshaft_{side}", solid_rod((0.0, y0, 0.30), (0.0, y1, R), 0.015), "solid",
                    "forged_steel", "powertrain", note="front driveshaft, 30 mm forged steel")
        xm = -WB - (0.35 if p["style"] == "hatch3" else 0.55)
        pipe = [(-0.10, -0.12, 0.55), (-0.12, -0.06, 0.30), (-0.28, 0.0, 0.16), (x_toe - 0.02, 0.0, 0.17),
                (x_toe - 0.30, 0.0, 0.30), (x_heel + 0.05, 0.0, 0.30), (x_heel - 0.05, -0.05, 0.28),
                (-WB + 0.45, -0.12, 0.18), (xm + 0.16, -0.15, 0.20)]
        car.materials["ferritic_stainless"] = dict(
            mu_r=100.0, remanence_T=[0.0, 0.0, 0.0], ferromagnetic=True,
            source="Ferritic stainless exhaust steel (AISI 409/439): ferromagnetic, initial relative "
                   "permeability of order 10^2 (lower than mild steel; maximum permeability ~10^3 in "
                   "manufacturers' soft-magnetic stainless data). 100 is an estimate, uncertain by x2.")
        car.add("exhaust_pipe", tube(pipe, 0.025), "shell", "ferritic_stainless", "powertrain",
                thickness=0.0012, note="exhaust down-pipe, tunnel pipe and rear pipe, 50 mm x 1.2 mm")
        car.add("rear_muffler", oval_can(0.15, 0.09, 0.50), "shell", "ferritic_stainless", "powertrain", thickness=0.0010,
                position=(xm, -0.10, 0.26), rotation=AXIS_Y,
                note="transverse rear silencer, closed oval can 300 x 180 x 500 mm, 1.0 mm")
    else:
        build_ev_drive(car, p, hw)

    # ------------------------------------------------------------------ interior
    x_ccb, z_ccb = p["x_ccb"], p["z_ccb"]
    car.add("dash_cross_beam", tube([(x_ccb, -(hw - 0.125), z_ccb), (x_ccb, hw - 0.125, z_ccb)], 0.028),
            "shell", "body_steel", "interior", thickness=0.0018,
            note="cross-car (instrument panel) beam, steel tube 56 mm x 1.8 mm")
    brace_z = zf + (p["tunnel"] + 0.04 if petrol else 0.22)
    car.add_pair("dash_beam_brace", tube([(x_ccb, 0.12, z_ccb - 0.035), (x_ccb - 0.10, 0.12, brace_z)], 0.012),
                 "shell", "body_steel", "interior", thickness=0.0015, note="beam-to-tunnel brace, 24 mm tube")
    col0 = (x_ccb + 0.15, 0.37, z_ccb - 0.14)
    col1 = (x_ccb - 0.38, 0.37, z_ccb + 0.10)
    # segments <= 0.08 m: the column jacket is the steel closest to the steering-column mount,
    # and W there converged only once its segments were <= 0.1 m (0.25 m left W 1 % off;
    # docs/studies/mesh-refinement.md)
    car.add("steering_column", tube([col0, col1], 0.025, max_seg=0.08), "shell", "body_steel", "interior",
            thickness=0.0025, note="steering column jacket tube 50 mm (2.5 mm wall stands in for jacket + shaft)")
    for side, yc in (("left", 0.37), ("right", -0.37)):
        xh, zh = p["x_hp_f"], p["z_hp_f"]
        for k, dy in (("inner", -0.16 if yc > 0 else 0.16), ("outer", 0.18 if yc > 0 else -0.18)):
            car.add(f"seat_rail_{side}_{k}", tube([(xh + 0.32, yc + dy, zf + 0.06), (xh - 0.25, yc + dy, zf + 0.06)],
                                                  (0.04, 0.03)),
                    "shell", "body_steel", "interior", thickness=0.0015, note="front seat slide rail, 1.5 mm")
        cush = chamfer([(xh + 0.25, yc - 0.22, zh - 0.05), (xh + 0.25, yc + 0.22, zh - 0.05),
                        (xh - 0.20, yc + 0.22, zh - 0.05), (xh - 0.20, yc - 0.22, zh - 0.05)], 0.05)
        back = chamfer([(xh - 0.16, yc - 0.22, zh + 0.02), (xh - 0.16, yc + 0.22, zh + 0.02),
                        (xh - 0.40, yc + 0.22, zh + 0.60), (xh - 0.40, yc - 0.22, zh + 0.60)], 0.05)
        car.add(f"front_seat_{side}_frame",
                concat(tube(cush, 0.012, closed=True), tube(back, 0.012, closed=True)),
                "shell", "body_steel", "interior", thickness=0.0015,
                note="front seat cushion and backrest frames, 24 mm tube, 1.5 mm")
    xr, zr = p["x_hp_r"], p["z_rcush"]
    yb = y_wh_in - 0.06
    rc = chamfer([(xr + 0.30, -yb, zr), (xr + 0.30, yb, zr), (xr - 0.15, yb, zr), (xr - 0.15, -yb, zr)], 0.06)
    car.add("rear_seat_cushion_frame", tube(rc, 0.012, closed=True), "shell", "body_steel", "interior",
            thickness=0.0015, note="rear bench cushion frame, 24 mm tube")
    (bx0, bz0), (bx1, bz1) = p["backrest"]
    car.add("rear_backrest_panel", extrude_profile(resample([(bx0, bz0), (bx1, bz1)], 0.12), y_wh_in - 0.05),
            "shell", "body_steel", "interior", thickness=0.0008,
            note="folding rear backrest steel back panel" + ("" if sedan else
                 " (the steel bulkhead between cabin and boot of this hatchback)"))

    # ------------------------------------------------------------------ audio
    sp = p["speaker"]
    J = 0.39 if sp["mat"] == "ferrite" else 1.28
    vol = math.pi / 4 * (sp["od"] ** 2 - sp["id"] ** 2) * sp["t"]
    ring = solid_ring(sp["id"] / 2, sp["od"] / 2, sp["t"], sections=16)
    spk_note = (f"woofer {sp['mat']} ring magnet {sp['od'] * 1000:.0f}/{sp['id'] * 1000:.0f} x "
                f"{sp['t'] * 1000:.0f} mm, polarized along its axis towards the cone (the cabin); "
                f"moment {J * vol / MU0:.1f} A m^2; steel pole plates omitted")
    spk_pos = [("speaker_front_left", (x_hinge - 0.30, zst + 0.17))]
    if sedan:
        spk_pos.append(("speaker_rear_left", (x_B - 0.32, zst + 0.17)))
    for name, (x, z) in spk_pos:
        y = y_skin(z) - dt + 0.04
        car.add(name, ring, "solid", sp["mat"], "audio", position=(x, y, z), rotation=AXIS_MINUS_Y, note=spk_note)
        car.add(name.replace("left", "right"), ring, "solid", sp["mat"], "audio", position=(x, -y, z),
                rotation=AXIS_Y, note=spk_note)
    if not sedan:
        for side, s in (("left", 1), ("right", -1)):
            car.add(f"speaker_rear_{side}", ring, "solid", sp["mat"], "audio", position=(-WB + r_wh + 0.07, s * 0.74,
                                                                                        0.62),
                    rotation=AXIS_MINUS_Y if s > 0 else AXIS_Y,
                    note=spk_note + "; rear side-trim speaker (3-door car)")
    tw = solid_cyl(0.010, 0.005, sections=12)
    for side, s in (("left", 1), ("right", -1)):
        car.add(f"tweeter_dash_{side}", tw, "solid", "ndfeb", "audio", position=(x_cowl - 0.12, s * (hw - 0.22),
                                                                                  zc + 0.02),
                note=f"dashboard-corner tweeter, NdFeB disc 20 x 5 mm polarized up; moment "
                     f"{1.28 * math.pi * 0.01 ** 2 * 0.005 / MU0:.2f} A m^2")

    # ------------------------------------------------------------------ circuits and mounts
    build_circuits(car, p, hw)
    build_mounts(car, p, hw, col0, col1)
    return car


def build_ev_drive(car: Car, p: dict, hw: float):
    WB, R, tr = p["WB"], p["R"], p["tr"]
    # HV battery: enclosure and the cells' steel cans
    x0, x1, yh, z0, z1 = -0.40, -2.35, 0.72, 0.11, 0.28
    xs = np.linspace(x0, x1, ndiv(abs(x1 - x0), PANEL_EDGE_M) + 1)
    ys = np.linspace(-yh, yh, ndiv(2 * yh, PANEL_EDGE_M) + 1)
    zs = np.linspace(z0, z1 - 0.01, ndiv(z1 - 0.01 - z0, PANEL_EDGE_M) + 1)
    # bottom and the four walls on common nodes (shared vertices along the bottom edges and corners)
    tray = grid_mesh(np.array([[(x, y, z0) for y in ys] for x in xs]))
    walls = [grid_mesh(np.array([[(xw, y, z) for z in zs] for y in ys])) for xw in (x0, x1)]
    walls += [grid_mesh(np.array([[(x, yw, z) for z in zs] for x in xs])) for yw in (yh, -yh)]
    tray_mesh = concat(tray, *walls)
    car.add("hv_battery_tray", tray_mesh, "shell", "body_steel", "hv", thickness=0.0015,
            note="HV battery enclosure: steel tray bottom + walls, 1.5 mm. Enclosure materials differ by maker "
                 "(many packs use aluminium extrusions); steel is the magnetically conservative choice - set "
                 "material = \"aluminium\" to remove it.")
    lid = grid_mesh(np.array([[(x, y, z1) for y in ys] for x in xs]))
    car.add("hv_battery_lid", lid, "shell", "body_steel", "hv", thickness=0.0008,
            note="HV battery lid, 0.8 mm steel (or aluminium/composite)")
    # Cells: 2170 cylindrical cells, vertical. Effective permeability of the can array.
    n_cells, d, h, t_can, mu_can = 4416, 0.021, 0.070, 0.00025, 300.0
    cx0, cx1, cy, cz0, cz1 = x0 - 0.05, x1 + 0.05, yh - 0.05, z0 + 0.03, z1 - 0.05
    v_block = (cx0 - cx1) * 2 * cy * (cz1 - cz0)
    v_cells = n_cells * math.pi / 4 * d * d * h
    v_steel = n_cells * (math.pi * d * h + 2 * math.pi / 4 * d * d) * t_can
    fill = v_cells / v_block
    chi_can_ax = (v_steel / n_cells) / (math.pi / 4 * d * d * h) * (mu_can - 1)  # can as a filled cylinder
    N_ax = 0.10  # demagnetizing factor of a cylinder of aspect h/d = 3.3
    mu_ax = 1 + fill * chi_can_ax / (1 + (1 - fill) * N_ax * chi_can_ax)
    q = ((d / 2 - t_can) / (d / 2)) ** 2
    alpha = (mu_can ** 2 - 1) * (1 - q) / ((mu_can + 1) ** 2 - (mu_can - 1) ** 2 * q)
    mu_tr = (1 + fill * alpha) / (1 - fill * alpha)
    car.materials["cell_can_array"] = dict(
        mu_r=[round(mu_tr, 2), round(mu_tr, 2), round(mu_ax, 2)], remanence_T=[0.0, 0.0, 0.0],
        ferromagnetic=True,
        source=(f"Effective medium for {n_cells} vertical 2170 cells (21 x 70 mm, nickel-plated low-carbon steel "
                f"cans 0.25 mm, can mu_r {mu_can:.0f} as body steel) in a {v_block:.3f} m^3 block: cell fill "
                f"{fill:.2f}, steel fraction {v_steel / v_block:.3f} ({v_steel * STEEL_DENSITY:.0f} kg). Axial (z): "
                f"Maxwell-Garnett with the can as a filled cylinder of chi {chi_can_ax:.1f} and depolarization "
                f"{N_ax} -> {mu_ax:.2f}. Transverse (x, y): 2D Maxwell-Garnett with the thin-shell polarizability "
                f"{alpha:.2f} -> {mu_tr:.2f}. Low because the steel is dilute and split into separate cans."))
    car.add("hv_battery_cells", solid_box((cx0 - cx1, 2 * cy, cz1 - cz0)), "solid", "cell_can_array", "hv",
            position=((cx0 + cx1) / 2, 0.0, (cz0 + cz1) / 2),
            note="cell modules as one block with the effective (anisotropic) permeability of the steel cans")
    # Rear drive unit: PMSM stator, rotor core, 8 NdFeB poles, reduction gears, half-shafts.
    # 8 poles, not 6: the solver voxelizes solids on cubic grids, which have the 90-degree
    # symmetry of an 8-pole rotor (every pattern invariant under a quarter turn has no net
    # moment across the axis) but not the 60-degree one of a 6-pole rotor; with 6 poles the
    # stator's induced moment comes out 290 A m^2 at the default pitch and 130 A m^2 at 2/3 of it,
    # where symmetry says ~0, and dominates b at every mount (docs/studies/mesh-refinement.md)
    mc = (-WB + 0.22, -0.05, 0.30)
    stack = 0.135
    car.add("motor_stator", solid_ring(0.081, 0.125, stack, sections=24), "solid", "electrical_steel", "powertrain",
            position=mc, rotation=AXIS_Y,
            note="PMSM stator lamination stack, OD 250 / ID 162 mm, 135 mm (est. for a ~200 kW rear motor); "
                 "copper windings and aluminium housing omitted (non-magnetic)")
    car.add("motor_rotor_core", solid_ring(0.030, 0.068, stack, sections=24), "solid", "electrical_steel",
            "powertrain", position=mc, rotation=AXIS_Y, note="rotor lamination stack")
    mag = solid_box((0.044, stack - 0.005, 0.006))
    m_each = 1.28 * 0.044 * (stack - 0.005) * 0.006 / MU0
    n_poles = 8
    for k in range(n_poles):
        th = 360.0 / n_poles * (k + 0.5)
        r = 0.072
        pos = (mc[0] + r * math.sin(math.radians(th)), mc[1], mc[2] + r * math.cos(math.radians(th)))
        car.add(f"motor_magnet_{k}", mag, "solid", "ndfeb", "powertrain", position=tuple(round(v, 5) for v in pos),
                rotation=(0.0, th, 0.0), remanence=(0.0, 0.0, 1.28 if k % 2 == 0 else -1.28),
                note=f"rotor pole {k}: sintered NdFeB 44 x 130 x 6 mm, radially polarized "
                     f"({'N' if k % 2 == 0 else 'S'} out), {m_each:.1f} A m^2 each; {n_poles} alternating poles cancel "
                     "to first order (surface-magnet stand-in for the interior-PM rotor)")
    car.add("reduction_gears", solid_cyl(0.09, 0.15), "solid", "forged_steel", "powertrain",
            position=(-WB + 0.05, 0.115, 0.30), rotation=AXIS_Y, remanence=(0.0, 0.0, 0.0003),
            note="single-speed reduction gears + differential, case-hardened steel envelope; 0.3 mT residual")
    for side, y0, y1 in (("left", 0.20, tr / 2 - 0.10), ("right", 0.03, -(tr / 2 - 0.10))):
        car.add(f"halfshaft_{side}", solid_rod((-WB, y0, R), (-WB, y1, R), 0.015), "solid", "forged_steel",
                "powertrain", note="rear half-shaft, 30 mm forged steel")


def build_circuits(car: Car, p: dict, hw: float):
    x_ccb, z_ccb, zc = p["x_ccb"], p["z_ccb"], p["z_cowl"]
    x_fw, x_hinge = p["x_fw"], p["x_hinge"]
    x_rear = -(p["L"] - p["fo"])
    if p["power"] == "petrol":
        bp, bn = (-0.05, 0.40, 0.82), (-0.05, 0.50, 0.82)  # 12 V battery terminals, engine bay front left
        car.circuits += [
            Circuit("starter", [bp, (-0.10, 0.30, 0.62), (-0.08, 0.11, 0.42), (0.06, 0.11, 0.40),
                                (0.10, p["tf"] / 2 - 0.30, 0.47), bn], 150.0, "dc_12v",
                    note="cranking: battery + -> starter at the bell housing -> engine block -> ground strap -> "
                         "left rail -> battery -; 150 A nominal (peaks 300 A, seconds only)"),
            Circuit("alternator", [(0.37, -0.05, 0.55), (0.36, 0.20, 0.62), (0.05, 0.40, 0.80), bp, bn,
                                   (0.12, p["tf"] / 2 - 0.30, 0.47), (0.30, 0.12, 0.40)], 40.0, "dc_12v",
                    note="charging: alternator B+ -> battery +, return battery - -> body -> engine strap -> "
                         "alternator case; 40 A while driving"),
            Circuit("dash_12v", [bp, (0.05, 0.45, 0.85), (x_fw + 0.02, 0.55, zc - 0.18),
                                 (x_ccb + 0.05, 0.55, z_ccb + 0.06), (x_ccb + 0.05, 0.0, z_ccb + 0.06),
                                 (x_ccb - 0.10, 0.0, z_ccb + 0.16), (x_hinge - 0.10, hw - 0.15, 0.50),
                                 (x_fw, hw - 0.20, 0.45), (0.10, p["tf"] / 2 - 0.30, 0.47), bn],
                    15.0, "dc_12v",
                    note="battery + -> fuse box on the battery -> through the bulkhead -> along the cross-car beam "
                         "-> infotainment/cluster -> ground stud at the left A-pillar foot -> body return "
                         "(polyline stands in for the spread body current) -> battery -; 15 A"),
            Circuit("rear_loads_12v", [(0.05, 0.45, 0.85), (x_fw + 0.02, 0.60, zc - 0.20),
                                       (x_hinge - 0.06, hw - 0.15, 0.40), (x_rear + 0.40, hw - 0.15, 0.45),
                                       (x_rear + 0.15, 0.55, 0.80), (x_rear + 0.20, 0.0, 0.50),
                                       (-1.0, 0.0, p["z_floor"] - 0.02), (0.10, p["tf"] / 2 - 0.30, 0.47), bn, bp],
                    8.0, "dc_12v",
                    note="fuse box -> loom along the left sill -> rear lamps / fuel pump -> body return along the "
                         "floor -> battery; 8 A"),
        ]
    else:
        WB = p["WB"]
        bp, bn = (0.30, -0.30, 0.62), (0.30, -0.20, 0.62)  # 12 V battery in the frunk, front right
        zc_ = 0.19  # current path height inside the cell block
        hv = [(-2.30, -0.015, 0.26), (-2.30, -0.55, zc_), (-0.50, -0.55, zc_), (-0.50, -0.18, zc_),
              (-2.25, -0.18, zc_), (-2.25, 0.18, zc_), (-0.50, 0.18, zc_), (-0.50, 0.55, zc_),
              (-2.30, 0.55, zc_), (-2.30, 0.015, 0.26), (-2.45, 0.015, 0.30), (-WB + 0.26, 0.015, 0.45),
              (-WB + 0.26, -0.015, 0.45), (-2.45, -0.015, 0.30)]
        car.circuits += [
            Circuit("hv_dc", hv, 60.0, "hv_dc",
                    note="one closed HV loop: pack - terminal -> four longitudinal module strings in series "
                         "(serpentine at y = -0.55, -0.18, +0.18, +0.55 m) -> pack + terminal -> DC link to the "
                         "inverter on the rear drive unit and back, supply and return 30 mm apart; 60 A = ~21 kW "
                         "at 350 V (steady 100-110 km/h). Motor phase currents are AC and omitted."),
            Circuit("dcdc_12v", [(-2.20, 0.05, 0.31), (-2.20, 0.05, 0.34), (-0.60, 0.05, 0.34),
                                 (x_fw + 0.05, 0.05, 0.55), bp, bn, (x_fw + 0.05, -0.05, 0.45),
                                 (-0.60, -0.05, p["z_floor"] - 0.01), (-2.20, -0.05, p["z_floor"] - 0.01)],
                    25.0, "dc_12v",
                    note="DC-DC converter on the pack -> 12 V cable forward along the floor centre -> 12 V battery; "
                         "return through the body floor; 25 A"),
            Circuit("dash_12v", [bp, (0.10, -0.30, 0.70), (x_fw - 0.02, -0.50, zc - 0.15),
                                 (x_ccb + 0.05, -0.50, z_ccb + 0.06), (x_ccb + 0.05, 0.0, z_ccb + 0.06),
                                 (x_ccb - 0.10, 0.0, z_ccb + 0.16), (x_hinge - 0.10, -(hw - 0.15), 0.50),
                                 (x_fw, -(hw - 0.20), 0.45), (0.20, -0.30, 0.50), bn],
                    15.0, "dc_12v",
                    note="12 V battery -> front body controller -> cross-car beam -> centre screen / cluster -> "
                         "ground stud at the right A-pillar foot -> body return -> battery -; 15 A"),
        ]


def build_mounts(car: Car, p: dict, hw: float, col0, col1):
    x_cowl, zc, x_header, H = p["x_cowl"], p["z_cowl"], p["x_header"], p["H"]
    x_ccb, z_ccb, zf = p["x_ccb"], p["z_ccb"], p["z_floor"]
    g0 = np.array([x_cowl, zc])
    g1 = np.array([x_header, H - 0.04])
    d = (g1 - g0) / np.linalg.norm(g1 - g0)
    n_in = np.array([-d[1], d[0]])  # glass normal into the cabin (down/back)
    if n_in[1] > 0:
        n_in = -n_in
    ws = g0 + 0.35 * (g1 - g0) + 0.06 * n_in
    col0, col1 = np.asarray(col0), np.asarray(col1)
    cpt = col0 + 0.80 * (col1 - col0)
    console_z = zf + (0.33 if p["power"] == "petrol" else 0.36)
    r = lambda v: [round(float(a), 3) for a in v]
    car.mounts = {
        "windshield": (r([ws[0], 0.0, ws[1]]), "suction mount on the windshield, centre, low on the glass "
                                               "(phone ~6 cm inboard of the glass)"),
        "dashboard": (r([x_cowl - 0.45, 0.0, zc + 0.06]), "dashboard top, centre, behind the windshield base"),
        "vent_left": (r([x_ccb - 0.20, 0.11, z_ccb + 0.16]), "clip on the left centre-stack air vent"),
        "vent_right": (r([x_ccb - 0.20, -0.11, z_ccb + 0.16]), "clip on the right centre-stack air vent"),
        "console": (r([p["x_hp_f"] + 0.45, 0.0, console_z]), "phone tray in the centre console, ahead of the "
                                                              "gear lever / armrest"),
        "cup_holder": (r([p["x_hp_f"] + 0.20, 0.0, zf + 0.30]), "phone standing in the front cup holder"),
        "steering_column": (r([cpt[0], 0.37 - 0.11, cpt[2] + 0.03]), "holder clamped to the right side of the "
                                                                      "steering column, behind the wheel"),
    }
    car.cabin = (r([p["backrest"][1][0] + 0.05, -(hw - 0.12), zf + 0.03]), r([x_cowl - 0.05, hw - 0.12, H - 0.08]))


# ----------------------------------------------------------------------------- output


def fmt(v):
    if isinstance(v, (list, tuple, np.ndarray)):
        return "[" + ", ".join(fmt(a) for a in v) + "]"
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, float, np.floating)):
        x = round(float(v), 6)
        s = repr(x)
        return s if ("." in s or "e" in s) else s + ".0"
    return '"' + str(v).replace("\\", "\\\\").replace('"', '\\"') + '"'


def comment(text, width=96):
    words, lines, cur = text.split(), [], ""
    for w in words:
        if len(cur) + len(w) + 1 > width - 2:
            lines.append(cur)
            cur = w
        else:
            cur = (cur + " " + w).strip()
    if cur:
        lines.append(cur)
    return "".join(f"# {ln}\n" for ln in lines)


def write_car(car: Car, p: dict) -> dict:
    out_dir = HERE / car.name
    out_dir.mkdir(exist_ok=True)
    for old in out_dir.glob("*.stl"):
        old.unlink()
    s = []
    s.append(f"# Preset vehicle {car.name!r}, generated by meshes/build_presets.py - do not edit by hand.\n")
    s.append(comment("Dimensions: " + car.header + ". Stations along x not in data sheets (pillars, cowl, "
                     "H-points, floor heights) are estimated from side-view drawings of the class (est.)."))
    s.append(comment("Body frame ISO 8855 (x forward, y left, z up, origin on the ground below the centre of "
                     f"the front axle): front bumper at x = {p['fo']:.3f}, rear bumper at "
                     f"x = {-(p['L'] - p['fo']):.3f}, rear axle at x = {-p['WB']:.3f}. Left-hand drive."))
    s.append(comment("Body steel mu_r and thickness: docs/architecture.md (mu_r 200-2000, 0.7-1 mm); closed sections "
                     "(pillars, sills, rails) are 1.2 mm HSS tubes standing for their multi-layer real sections."))
    s.append("\n[vehicle]\n")
    s.append(f"name = {fmt(car.name)}\ndescription = {fmt(car.description)}\n")
    for k, v in car.dims.items():
        s.append(f"{k} = {fmt(v)}\n")
    for mname, m in car.materials.items():
        s.append(f"\n[materials.{mname}]\n")
        for k in ("mu_r", "remanence_T", "ferromagnetic", "source"):
            s.append(f"{k} = {fmt(m[k])}\n")
    tri = 0
    for part in car.parts:
        fname = f"{car.name}/{part.name}.stl"
        part.mesh.export(HERE / fname, file_type="stl")
        tri += len(part.mesh.faces)
        s.append("\n")
        if part.note:
            s.append(comment(part.note))
        s.append("[[components]]\n")
        s.append(f"name = {fmt(part.name)}\nmesh = {fmt(fname)}\nkind = {fmt(part.kind)}\n")
        if part.kind == "shell":
            s.append(f"thickness_m = {fmt(part.thickness)}\n")
        s.append(f"material = {fmt(part.material)}\n")
        if any(abs(v) > 0 for v in part.position):
            s.append(f"position_m = {fmt([round(float(v), 5) for v in part.position])}\n")
        if part.rotation is not None:
            s.append(f"rotation_zyx_deg = {fmt(part.rotation)}\n")
        if part.remanence is not None:
            s.append(f"remanence_T = {fmt(part.remanence)}\n")
        s.append(f"group = {fmt(part.group)}\n")
    for c in car.circuits:
        s.append("\n")
        if c.note:
            s.append(comment(c.note))
        s.append("[[circuits]]\n")
        s.append(f"name = {fmt(c.name)}\n")
        s.append("points_m = [" + ", ".join(fmt([round(float(a), 4) for a in pt]) for pt in c.points) + "]\n")
        s.append(f"closed = {fmt(c.closed)}\ncurrent_A = {fmt(c.current)}\nkind = {fmt(c.kind)}\n")
    s.append("\n# Mounts: phone centre positions, at least 3 cm from every steel/magnet surface "
             "(checked by tests/test_presets_geometry.py).\n")
    for name, (pos, desc) in car.mounts.items():
        s.append(f"\n[mounts.{name}]\nposition_m = {fmt(pos)}\ndescription = {fmt(desc)}\n")
    s.append("\n# Box used for cabin-wide field grids (rear backrest to windshield base, sill to sill, "
             "floor to headliner).\n")
    s.append(f"[cabin]\nmin_m = {fmt(car.cabin[0])}\nmax_m = {fmt(car.cabin[1])}\n")
    (HERE / f"{car.name}.toml").write_text("".join(s))
    return dict(triangles=tri)


def steel_summary(car: Car):
    area = {"body_shell": 0.0, "all_shells": 0.0}
    mass = {"body_shell": 0.0, "all_shells": 0.0, "solids": 0.0}
    for part in car.parts:
        if part.kind == "shell" and part.material in STEEL_MATERIALS:
            a = part.mesh.area
            m = a * part.thickness * STEEL_DENSITY
            area["all_shells"] += a
            mass["all_shells"] += m
            if part.group in BODY_GROUPS:
                area["body_shell"] += a
                mass["body_shell"] += m
        elif part.kind == "solid" and part.material in STEEL_MATERIALS:
            mass["solids"] += part.mesh.volume * STEEL_DENSITY
    return area, mass


#: parts that share an edge or end by design (welded joints), not reported as contacts
JOINTS = {frozenset(("floor_pan", "firewall"))} | {
    frozenset((f"roof_rail_{s}", f"{p}_pillar_{s}")) for s in ("left", "right") for p in "ac"}


def check(car: Car):
    """Build-time sanity checks: watertight solids, clean triangles, rough contact report."""
    problems = []
    bodies = [(pt, pt.body_mesh()) for pt in car.parts]
    for pt, m in bodies:
        if not np.all(np.isfinite(m.vertices)):
            problems.append(f"{pt.name}: non-finite vertices")
        if pt.kind == "solid" and not m.is_watertight:
            problems.append(f"{pt.name}: solid not watertight")
        if np.any(m.area_faces < 1e-10):
            problems.append(f"{pt.name}: degenerate faces")
    # contacts: sample points of each part, distance to every other part whose box is near
    rng = np.random.default_rng(0)
    samples = {}
    for pt, m in bodies:
        n = int(np.clip(m.area / 0.0004, 50, 1500))
        pts, _ = trimesh.sample.sample_surface(m, n, seed=rng.integers(1 << 31))
        samples[pt.name] = np.vstack([pts, m.vertices])
    for i, (pa, ma) in enumerate(bodies):
        for pb, mb in bodies[i + 1:]:
            lo = np.maximum(ma.bounds[0], mb.bounds[0]) - 0.005
            hi = np.minimum(ma.bounds[1], mb.bounds[1]) + 0.005
            if np.any(lo > hi):
                continue
            sa = samples[pa.name]
            sa = sa[np.all((sa >= lo) & (sa <= hi), axis=1)]
            if len(sa) == 0:
                continue
            _, dist, _ = trimesh.proximity.closest_point(mb, sa)
            if dist.min() < 0.0008 and frozenset((pa.name, pb.name)) not in JOINTS:
                problems.append(f"contact {pa.name} ~ {pb.name}: {dist.min() * 1000:.1f} mm")
    return problems


def main():
    summary = []
    for p in (HATCH, SEDAN, EV):
        car = build_car(p)
        info = write_car(car, p)
        area, mass = steel_summary(car)
        probs = check(car)
        summary.append((car, info, area, mass, probs))
    size = sum(f.stat().st_size for f in HERE.rglob("*") if f.is_file())
    for car, info, area, mass, probs in summary:
        print(f"{car.name:10s} {len(car.parts):3d} components, {info['triangles']:6d} triangles, "
              f"{len(car.circuits)} circuits, {len(car.mounts)} mounts")
        print(f"{'':10s} body shell (body+closures): {area['body_shell']:5.1f} m^2 sheet, "
              f"{mass['body_shell']:5.0f} kg; all steel shells {area['all_shells']:5.1f} m^2, "
              f"{mass['all_shells']:5.0f} kg; steel/iron solids {mass['solids']:5.0f} kg (envelopes)")
        by_group = {}
        for pt in car.parts:
            by_group[pt.group] = by_group.get(pt.group, 0) + 1
        n_shell = sum(len(pt.mesh.faces) for pt in car.parts if pt.kind == "shell")
        worst = max(triangle_ratio(pt.mesh.vertices, pt.mesh.faces).max() for pt in car.parts if pt.kind == "shell")
        ref = REFERENCE_STEEL_SHELL_AREA[car.name]
        print(f"{'':10s} shell triangles {n_shell} (budget {SHELL_TRIANGLE_BUDGET}), worst max edge / min altitude "
              f"{worst:.2f}; steel shell area {area['all_shells']:.2f} m^2 (before the remesh {ref:.2f}, "
              f"{100 * (area['all_shells'] / ref - 1):+.1f}%)")
        print(f"{'':10s} groups: " + ", ".join(f"{g} {n}" for g, n in sorted(by_group.items())))
        for pr in probs:
            print(f"{'':10s} WARNING {pr}")
    print(f"meshes/ total size {size / 1e6:.2f} MB")


if __name__ == "__main__":
    main()

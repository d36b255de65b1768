"""Mesh helpers: structured grids, polylines and planar-polygon triangulation at the model resolution.

Shell meshes are the elements of the magnetostatic model (one uniformly polarized
triangle each; the discretizer can only refine them by midpoint subdivision), so
they are built at the model resolution: ~PANEL_EDGE_M triangles on panels, 6-facet
(3-4 for thin tubes) closed sections with short segments, and no slivers
(max edge / min altitude <= MAX_TRIANGLE_RATIO, checked by the tests).
"""

from __future__ import annotations

import math

import numpy as np
import trimesh
from scipy.spatial import Delaunay

PANEL_EDGE_M = 0.20  #: target triangle edge on panels
TUBE_SEGMENT_M = 0.25  #: longest segment of round tubes and chassis box sections
SECTION_SEGMENT_M = 0.40  #: longest segment of the body's rectangular closed sections (pillars, sills, rails, beams)
TUBE_ASPECT = 5.7  #: longest tube segment / facet width (max edge / min altitude ~ this + 1/this)
MAX_TRIANGLE_RATIO = 6.0  #: max edge / min altitude of every shell triangle


def finish(mesh: trimesh.Trimesh) -> trimesh.Trimesh:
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
    return finish(trimesh.Trimesh(V, np.concatenate([f1, f2]), process=False))


def concat(*meshes) -> trimesh.Trimesh:
    """One mesh; coincident vertices (seams between the sheets of one part) are merged."""
    return finish(trimesh.util.concatenate([m for m in meshes]))


def mirror_y(mesh: trimesh.Trimesh) -> trimesh.Trimesh:
    v = mesh.vertices.copy()
    v[:, 1] *= -1.0
    return finish(trimesh.Trimesh(v, mesh.faces[:, ::-1].copy(), process=False))


def unit(v):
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
    u = unit(seg)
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
        tri = Delaunay(pts).simplices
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
    return finish(trimesh.Trimesh(to3d(pts), tri, process=False))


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


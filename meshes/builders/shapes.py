"""Part shapes built from the mesh helpers: door boxes, tubes, wheelhouses, rims, cans and solids."""

from __future__ import annotations

import math

import numpy as np
import trimesh

from .mesh import (MAX_TRIANGLE_RATIO, PANEL_EDGE_M, TUBE_ASPECT, TUBE_SEGMENT_M, finish, unit, concat,
                   grid_mesh, mesh_polygon, ndiv, outline_between, planar_panel, polyline_nodes, triangle_ratio)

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
    seg = unit(np.diff(np.vstack([p, p[:1]]) if closed else p, axis=0))
    rings = []
    for i in range(n):
        if closed:
            d_in, d_out = seg[i - 1], seg[i]
        else:
            d_in = seg[max(i - 1, 0)]
            d_out = seg[min(i, n - 2)]
        t = unit(d_in + d_out)
        u = np.asarray(up, dtype=float)
        if abs(np.dot(u, t)) > 0.95:
            u = np.array([1.0, 0.0, 0.0]) if abs(t[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
        nv = unit(u - np.dot(u, t) * t)
        bv = np.cross(t, nv)
        o = np.array([a * nv + b * bv for a, b in offs])
        cos_half = float(np.clip(np.dot(t, d_out), 1e-3, 1.0))
        kdir = d_out - d_in
        if np.linalg.norm(kdir) > 1e-9:
            k = unit(kdir - np.dot(kdir, t) * t)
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
        out.append(b + d * unit(a - b))
        out.append(b + d * unit(c - b))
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
    return finish(trimesh.creation.box(extents=extents))


def solid_cyl(radius, height, sections=16):
    return finish(trimesh.creation.cylinder(radius=radius, height=height, sections=sections))


def solid_ring(r_in, r_out, height, sections=24):
    return finish(trimesh.creation.annulus(r_min=r_in, r_max=r_out, height=height, sections=sections))


def solid_rod(p0, p1, radius, sections=10):
    return finish(trimesh.creation.cylinder(radius=radius, segment=[p0, p1], sections=sections))


"""Thin magnetic sheets: tangentially polarized triangles and their edge charges.

A steel panel 0.7-1 mm thick with mu_r of hundreds carries its induced
polarization in its plane (the normal part is smaller by about the factor
``chi * t / L``, 1/100 or less, and is neglected). Cut into triangles with a
uniform tangential polarization ``J`` [T] each, the only magnetic charge of a
triangle sits on its three edges: a line charge ``lambda = t J . nu`` [T m]
(``nu`` the edge's outward in-plane normal). Between two triangles of one panel
the charges of the shared edge add, and vanish when the flux passes on
unchanged; at a window opening or a free edge they remain. This is the classic
thin-shell moment method (e.g. O. Chadebec et al., "Recent improvements for
solving inverse magnetostatic problem applied to thin shells", IEEE Trans.
Magn. 38(2), 2002), with point collocation at the triangle centroids.

The field of a straight segment ``A -> B`` with uniform line charge ``lambda`` at
``p`` (``u`` the unit direction, ``rho`` the perpendicular from the line to ``p``,
``s1 = (p - A).u``, ``s2 = (p - B).u``, ``r1 = |p - A|``, ``r2 = |p - B|``) is

    B(p) = lambda / (4 pi) [ rho / |rho|^2 (s1 / r1 - s2 / r2) + u (1 / r2 - 1 / r1) ]

(integrate ``(p - s) / |p - s|^3`` along the segment), with
``s1/r1 - s2/r2 = |rho|^2 (s1^2 - s2^2) / ((s1 r2 + s2 r1) r1 r2)`` used where
``s1 s2 > 0`` (beyond an end of the segment) to avoid cancellation.
"""

from __future__ import annotations

import numba
import numpy as np


def edge_field(points, edge_a, edge_b):
    """Field at points (P, 3) of unit line charge on each edge (E, 3)->(E, 3): (P, 3, E).

    The closed form of the module docstring, arranged for many points against many
    edges: per-edge quantities once, the dot products ``p·u``, ``p·a``,
    ``p·b`` as matrix products, and (P, E) arrays by broadcasting instead of repeated
    copies. Coordinates are taken about the points' mean, so the squared distances
    ``|p|² − 2 p·a + |a|²`` lose ~1e-16 m² at most (against the pairwise evaluation of the same
    formula: 6e-10 relative on the hatchback's collocation points)."""
    pts = np.asarray(points, float)
    o = pts.mean(axis=0)
    p, a, b = pts - o, np.asarray(edge_a, float) - o, np.asarray(edge_b, float) - o
    d = b - a
    L = np.sqrt(np.einsum("ij,ij->i", d, d))
    u = d / L[:, None]
    s1 = p @ u.T - np.einsum("ij,ij->i", a, u)  # (P, E): (p - a)·u
    s2 = s1 - L
    pp = np.einsum("ij,ij->i", p, p)[:, None]
    r1sq = np.maximum(pp - 2.0 * (p @ a.T) + np.einsum("ij,ij->i", a, a), 0.0)
    r2sq = np.maximum(pp - 2.0 * (p @ b.T) + np.einsum("ij,ij->i", b, b), 0.0)
    r1, r2 = np.sqrt(r1sq), np.sqrt(r2sq)
    with np.errstate(divide="ignore", invalid="ignore"):
        coef = np.where(s1 * s2 > 0, L * (s1 + s2) / ((s1 * r2 + s2 * r1) * r1 * r2),
                        (s1 / r1 - s2 / r2) / (r1sq - s1 * s1))
        ucoef = 1.0 / r2 - 1.0 / r1
    k = 1.0 / (4.0 * np.pi)
    coef *= k
    ucoef *= k
    # rx = (p - a) - s1 u: out = rx coef + u ucoef
    w = ucoef - s1 * coef
    out = np.empty((len(p), 3, len(a)))
    for j in range(3):
        out[:, j, :] = (p[:, j : j + 1] - a[:, j]) * coef + w * u[:, j]
    return out


@numba.njit(nogil=True, cache=True, error_model="numpy")
def _dof_field_kernel(points, edge_a, edge_u, edge_len, face_edge, weight, out, col0):  # pragma: no cover - compiled
    k4pi = 1.0 / (4.0 * np.pi)
    n_edges = edge_a.shape[0]
    h = np.empty((n_edges, 3))
    for i in range(points.shape[0]):
        px, py, pz = points[i, 0], points[i, 1], points[i, 2]
        for e in range(n_edges):
            ux, uy, uz, L = edge_u[e, 0], edge_u[e, 1], edge_u[e, 2], edge_len[e]
            dx, dy, dz = px - edge_a[e, 0], py - edge_a[e, 1], pz - edge_a[e, 2]
            s1 = dx * ux + dy * uy + dz * uz
            s2 = s1 - L
            rx, ry, rz = dx - s1 * ux, dy - s1 * uy, dz - s1 * uz  # rho, from the line to p
            rho2 = rx * rx + ry * ry + rz * rz
            r1 = np.sqrt(dx * dx + dy * dy + dz * dz)
            ex, ey, ez = dx - L * ux, dy - L * uy, dz - L * uz  # p - b
            r2 = np.sqrt(ex * ex + ey * ey + ez * ez)
            if s1 * s2 > 0.0:  # beyond an end: the cancellation-free form
                coef = L * (s1 + s2) / ((s1 * r2 + s2 * r1) * r1 * r2)
            else:
                coef = (s1 / r1 - s2 / r2) / rho2
            ucoef = 1.0 / r2 - 1.0 / r1
            h[e, 0] = k4pi * (rx * coef + ux * ucoef)
            h[e, 1] = k4pi * (ry * coef + uy * ucoef)
            h[e, 2] = k4pi * (rz * coef + uz * ucoef)
        for f in range(face_edge.shape[0]):
            e0, e1, e2 = face_edge[f, 0], face_edge[f, 1], face_edge[f, 2]
            for q in range(2):
                w0, w1, w2 = weight[f, 0, q], weight[f, 1, q], weight[f, 2, q]
                c = col0 + 2 * f + q
                for j in range(3):
                    out[i, j, c] = w0 * h[e0, j] + w1 * h[e1, j] + w2 * h[e2, j]


def dof_field_matrix(points, vertices, edges, face_edge, weight, out, col0: int = 0) -> None:
    """``mu0 H`` at points (P, 3) per unit of each sheet unknown, written to
    ``out[:, :, col0 : col0 + 2F]`` (out (P, 3, n) float64, C-ordered).

    The formula of the module docstring compiled (numba), pair by pair, with the edge
    charges of each triangle summed in place (``face_edge``, ``weight`` from
    :attr:`vehiclemag.field.discretize.Sheets.edge_weights`): the same as
    ``charge_map.T`` applied to :func:`edge_field`, which ``tests/test_kernel.py``
    checks it against, without the (P, 3, E) intermediate."""
    pts = np.ascontiguousarray(points, dtype=float)
    a = np.ascontiguousarray(vertices[edges[:, 0]], dtype=float)
    d = vertices[edges[:, 1]] - a
    L = np.sqrt(np.einsum("ij,ij->i", d, d))
    u = np.ascontiguousarray(d / L[:, None])
    if out.dtype != np.float64 or not out.flags.c_contiguous or out.shape[0] != len(pts):
        raise ValueError("out must be a C-ordered float64 (P, 3, n) array")
    _dof_field_kernel(pts, a, u, L, np.ascontiguousarray(face_edge, dtype=np.int64),
                      np.ascontiguousarray(weight, dtype=float), out, int(col0))

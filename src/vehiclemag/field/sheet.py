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

import numpy as np


def segment_field_per_charge(p, a, b):
    """B [T per (T m)] at points p (m, 3) of unit line charge on segments a->b (m, 3)."""
    px, py, pz = p[:, 0], p[:, 1], p[:, 2]
    ax, ay, az = px - a[:, 0], py - a[:, 1], pz - a[:, 2]  # p - a
    bx, by, bz = px - b[:, 0], py - b[:, 1], pz - b[:, 2]  # p - b
    ux, uy, uz = b[:, 0] - a[:, 0], b[:, 1] - a[:, 1], b[:, 2] - a[:, 2]
    inv_len = 1.0 / np.sqrt(ux * ux + uy * uy + uz * uz)
    ux *= inv_len
    uy *= inv_len
    uz *= inv_len
    s1 = ax * ux + ay * uy + az * uz
    s2 = bx * ux + by * uy + bz * uz
    rx, ry, rz = ax - s1 * ux, ay - s1 * uy, az - s1 * uz
    rho2 = rx * rx + ry * ry + rz * rz
    r1 = np.sqrt(ax * ax + ay * ay + az * az)
    r2 = np.sqrt(bx * bx + by * by + bz * bz)
    with np.errstate(divide="ignore", invalid="ignore"):
        coef = np.where(
            s1 * s2 > 0,
            (s1 * s1 - s2 * s2) / ((s1 * r2 + s2 * r1) * r1 * r2),
            (s1 / r1 - s2 / r2) / rho2,
        )
    ucoef = 1.0 / r2 - 1.0 / r1
    out = np.empty((len(p), 3))
    k = 1.0 / (4.0 * np.pi)
    out[:, 0] = (rx * coef + ux * ucoef) * k
    out[:, 1] = (ry * coef + uy * ucoef) * k
    out[:, 2] = (rz * coef + uz * ucoef) * k
    return out


def edge_field(points, edge_a, edge_b):
    """Field at points (P, 3) of unit line charge on each edge (E, 3)->(E, 3): (P, 3, E).

    The same closed form as :func:`segment_field_per_charge`, arranged for many points
    against many edges: per-edge quantities once, the dot products ``p·u``, ``p·a``,
    ``p·b`` as matrix products, and (P, E) arrays by broadcasting instead of repeated
    copies. Coordinates are taken about the points' mean, so the squared distances
    ``|p|² − 2 p·a + |a|²`` lose ~1e-16 m² at most (checked against the pairwise form)."""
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

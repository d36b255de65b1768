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

"""The potential of a uniformly charged planar triangle, in closed form.

``∫_T 1 / |p - s| dS`` over a triangle ``T`` (unit normal ``n``, corners counter-clockwise
about it), at a point ``p`` at height ``d = (p - a).n`` over the plane, whose foot is
``rho = p - d n``. For each edge ``v1 -> v2`` (unit direction ``l``, outward in-plane normal
``u = l x n``): ``s = (v1 - rho).u`` (the signed distance of the foot from the edge line,
positive on the triangle's side), ``l- = (v1 - rho).l``, ``l+ = (v2 - rho).l``,
``R-+ = |p - v1|, |p - v2|``, ``R0^2 = s^2 + d^2``;

    ∫_T 1/R dS = sum_edges  s ln((R+ + l+) / (R- + l-))
                          - |d| [atan(s l+ / (R0^2 + |d| R+)) - atan(s l- / (R0^2 + |d| R-))]

(D. R. Wilton, S. M. Rao, A. W. Glisson, D. H. Schaubert, O. M. Al-Bundak and C. M.
Butler, IEEE Trans. Antennas Propag. 32, 276 (1984), their eq. (4) for a polygon). The
logarithm is taken in the form that subtracts no nearly equal numbers (``(R + l)(R - l) =
R0^2``): :func:`vehiclemag.field.sheet_linear_kernel.segment_log`. The potential is finite and
continuous everywhere, on the triangle too. ``tests/test_sheet_flux.py`` checks it against
Gauss quadrature near, on and far from the triangle.
"""

from __future__ import annotations

import numba
import numpy as np

from vehiclemag.field.sheet_linear_kernel import segment_log

_FASTMATH = {"reassoc", "contract"}


@numba.njit(nogil=True, cache=True, error_model="numpy", fastmath=_FASTMATH, inline="always")
def _edge_term(px, py, pz, v1x, v1y, v1z, v2x, v2y, v2z, nx, ny, nz, ad, rx, ry, rz):  # pragma: no cover
    ex, ey, ez = v2x - v1x, v2y - v1y, v2z - v1z
    L = np.sqrt(ex * ex + ey * ey + ez * ez)
    lx, ly, lz = ex / L, ey / L, ez / L
    ux, uy, uz = ly * nz - lz * ny, lz * nx - lx * nz, lx * ny - ly * nx
    wx, wy, wz = v1x - rx, v1y - ry, v1z - rz
    s = wx * ux + wy * uy + wz * uz
    lm = wx * lx + wy * ly + wz * lz
    lp = lm + L
    dmx, dmy, dmz = px - v1x, py - v1y, pz - v1z
    dpx, dpy, dpz = px - v2x, py - v2y, pz - v2z
    rm = np.sqrt(dmx * dmx + dmy * dmy + dmz * dmz)
    rp = np.sqrt(dpx * dpx + dpy * dpy + dpz * dpz)
    r02 = s * s + ad * ad
    out = 0.0
    if s != 0.0:
        # ln((R+ + l+) / (R- + l-)) is the segment's G with s1 = -l-, s2 = -l+
        out += s * segment_log(-lm, -lp, rm, rp, r02)
        if ad > 0.0:
            out -= ad * (np.arctan(s * lp / (r02 + ad * rp)) - np.arctan(s * lm / (r02 + ad * rm)))
    return out


@numba.njit(nogil=True, cache=True, error_model="numpy", fastmath=_FASTMATH, inline="always")
def _triangle_potential(px, py, pz, tri, nrm, f):  # pragma: no cover - compiled
    ax, ay, az = tri[f, 0, 0], tri[f, 0, 1], tri[f, 0, 2]
    nx, ny, nz = nrm[f, 0], nrm[f, 1], nrm[f, 2]
    d = (px - ax) * nx + (py - ay) * ny + (pz - az) * nz
    rx, ry, rz = px - d * nx, py - d * ny, pz - d * nz
    ad = abs(d)
    total = 0.0
    for k in range(3):
        j = (k + 1) % 3
        total += _edge_term(px, py, pz, tri[f, k, 0], tri[f, k, 1], tri[f, k, 2],
                            tri[f, j, 0], tri[f, j, 1], tri[f, j, 2], nx, ny, nz, ad, rx, ry, rz)
    return total


@numba.njit(nogil=True, cache=True, error_model="numpy", fastmath=_FASTMATH)
def _potential_rows(points, tri, nrm, faces_of, out):  # pragma: no cover - compiled
    for i in range(points.shape[0]):
        px, py, pz = points[i, 0], points[i, 1], points[i, 2]
        for c in range(faces_of.shape[0]):
            out[i, c] = _triangle_potential(px, py, pz, tri, nrm, faces_of[c])


@numba.njit(nogil=True, cache=True, error_model="numpy", fastmath=_FASTMATH, parallel=True)
def _galerkin_potential(points, weights, owner, tri, nrm, first, cen, mom, far2, out):  # pragma: no cover
    # out[owner[i], f] += weights[i] * potential of face f at points[i] for f >= first[owner];
    # one row of out per owner, the points of an owner contiguous. Beyond far2[f] (squared
    # distance from its centroid) the face's multipole expansion to the quadrupole.
    # Owners taken in pairs from both ends (o and n_own - 1 - o): with ``first`` rising (the
    # upper triangle) an owner's work falls along the range, and prange hands each thread one
    # contiguous share of it, so the first thread would get three quarters of the work.
    n_own = out.shape[0]
    starts = np.searchsorted(owner, np.arange(n_own + 1))
    for h in numba.prange(n_own):
        o = h // 2 if h % 2 == 0 else n_own - 1 - h // 2
        for i in range(starts[o], starts[o + 1]):
            px, py, pz = points[i, 0], points[i, 1], points[i, 2]
            w = weights[i]
            for f in range(first[o], tri.shape[0]):
                dx, dy, dz = px - cen[f, 0], py - cen[f, 1], pz - cen[f, 2]
                r2 = dx * dx + dy * dy + dz * dz
                if r2 > far2[f]:
                    r = np.sqrt(r2)
                    q = (mom[f, 0] * dx * dx + mom[f, 1] * dy * dy + mom[f, 2] * dz * dz
                         + 2.0 * (mom[f, 3] * dx * dy + mom[f, 4] * dx * dz + mom[f, 5] * dy * dz))
                    tr = mom[f, 0] + mom[f, 1] + mom[f, 2]
                    out[o, f] += w * (mom[f, 6] / r + (3.0 * q / r2 - tr) / (2.0 * r * r2))
                else:
                    out[o, f] += w * _triangle_potential(px, py, pz, tri, nrm, f)


def triangle_potentials(points, triangles, normals) -> np.ndarray:
    """(P, F): ``∫_T 1/|p - s| dS`` [m] of each triangle (F, 3, 3) (unit normals (F, 3),
    corners counter-clockwise about them) at each point (P, 3)."""
    pts = np.ascontiguousarray(np.atleast_2d(points), dtype=float)
    tri = np.ascontiguousarray(triangles, dtype=float)
    out = np.empty((len(pts), len(tri)))
    _potential_rows(pts, tri, np.ascontiguousarray(normals, dtype=float), np.arange(len(tri)), out)
    return out


def second_moments(triangles) -> np.ndarray:
    """(F, 7): ``∫_T u u^T dS`` about the centroid (xx, yy, zz, xy, xz, yz) and the area: the
    quadrupole of a unit charge on each triangle (the edge-midpoint rule is exact for it)."""
    tri = np.asarray(triangles, dtype=float)
    c = tri.mean(axis=1)
    area = 0.5 * np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1)
    mids = 0.5 * (tri + np.roll(tri, -1, axis=1)) - c[:, None]
    S = np.einsum("fki,fkj->fij", mids, mids) * (area / 3.0)[:, None, None]
    return np.column_stack([S[:, 0, 0], S[:, 1, 1], S[:, 2, 2], S[:, 0, 1], S[:, 0, 2], S[:, 1, 2], area])


#: beyond this many circumradii of a triangle its potential is taken from its quadrupole
#: expansion (relative error ~ (size / distance)^3, below 1e-3 of the entry)
MULTIPOLE_SIZES = 10.0


def galerkin_potentials(points, weights, owner, triangles, normals, n_owner: int, upper: bool = False) -> np.ndarray:
    """(n_owner, F): ``sum_i w_i ∫_T 1/|p_i - s| dS`` over the points of each owner
    (``owner`` sorted ascending), the outer quadrature of a double integral over triangles;
    ``upper``: only the entries ``(o, f)`` with ``f >= o`` (the rest left zero), for a
    symmetric integral whose owners are the triangles themselves. A triangle seen from beyond
    :data:`MULTIPOLE_SIZES` circumradii is taken as its quadrupole expansion."""
    pts = np.ascontiguousarray(points, dtype=float)
    own = np.ascontiguousarray(owner, dtype=np.int64)
    if np.any(np.diff(own) < 0):
        raise ValueError("owner must be sorted ascending")
    out = np.zeros((int(n_owner), len(triangles)))
    first = np.arange(int(n_owner), dtype=np.int64) if upper else np.zeros(int(n_owner), dtype=np.int64)
    tri = np.ascontiguousarray(triangles, dtype=float)
    cen = np.ascontiguousarray(tri.mean(axis=1))
    size2 = np.max(np.sum((tri - cen[:, None]) ** 2, axis=2), axis=1)
    _galerkin_potential(pts, np.ascontiguousarray(weights, dtype=float), own, tri,
                        np.ascontiguousarray(normals, dtype=float), first, cen,
                        np.ascontiguousarray(second_moments(tri)), MULTIPOLE_SIZES**2 * size2, out)
    return out


@numba.njit(nogil=True, cache=True, error_model="numpy", fastmath=_FASTMATH, parallel=True)
def _pair_potential(points, w, area, tri, nrm, out):  # pragma: no cover - compiled
    Q = w.shape[0]
    for p in numba.prange(tri.shape[0]):
        s = 0.0
        for q in range(Q):
            i = p * Q + q
            s += w[q] * _triangle_potential(points[i, 0], points[i, 1], points[i, 2], tri, nrm, p)
        out[p] = area[p] * s


def pair_potentials(points, weights, area, triangles, normals) -> np.ndarray:
    """(n,): ``A_p sum_q w_q ∫_{T_p} 1/|x_pq - s| dS`` for pairs p of Q outer points
    (points (n Q, 3), pair-major; weights (Q,)) against one triangle each (triangles (n, 3, 3))."""
    out = np.empty(len(triangles))
    _pair_potential(np.ascontiguousarray(points, dtype=float), np.ascontiguousarray(weights, dtype=float),
                    np.ascontiguousarray(area, dtype=float),
                    np.ascontiguousarray(triangles, dtype=float), np.ascontiguousarray(normals, dtype=float), out)
    return out


@numba.njit(nogil=True, cache=True, error_model="numpy", fastmath=_FASTMATH, inline="always")
def _charge_kernel(px, py, pz, tri, nrm, f):  # pragma: no cover - compiled
    # K = ∫_T (p - s) / |p - s|^3 dS = n Omega + sum_k nu_k G_k (sheet_linear_kernel's formulas)
    nx, ny, nz = nrm[f, 0], nrm[f, 1], nrm[f, 2]
    ax, ay, az = tri[f, 0, 0] - px, tri[f, 0, 1] - py, tri[f, 0, 2] - pz
    bx, by, bz = tri[f, 1, 0] - px, tri[f, 1, 1] - py, tri[f, 1, 2] - pz
    cx, cy, cz = tri[f, 2, 0] - px, tri[f, 2, 1] - py, tri[f, 2, 2] - pz
    ra = np.sqrt(ax * ax + ay * ay + az * az)
    rb = np.sqrt(bx * bx + by * by + bz * bz)
    rc = np.sqrt(cx * cx + cy * cy + cz * cz)
    trip = ax * (by * cz - bz * cy) + ay * (bz * cx - bx * cz) + az * (bx * cy - by * cx)
    den = ra * rb * rc + (ax * bx + ay * by + az * bz) * rc + (ax * cx + ay * cy + az * cz) * rb \
        + (bx * cx + by * cy + bz * cz) * ra
    omega = -2.0 * np.arctan2(trip, den)
    kx, ky, kz = nx * omega, ny * omega, nz * omega
    for k in range(3):
        j = (k + 1) % 3
        # edge k -> j: d1 = p - v_k, d2 = p - v_j
        d1x, d1y, d1z = px - tri[f, k, 0], py - tri[f, k, 1], pz - tri[f, k, 2]
        ex, ey, ez = tri[f, j, 0] - tri[f, k, 0], tri[f, j, 1] - tri[f, k, 1], tri[f, j, 2] - tri[f, k, 2]
        L = np.sqrt(ex * ex + ey * ey + ez * ez)
        ux, uy, uz = ex / L, ey / L, ez / L
        s1 = d1x * ux + d1y * uy + d1z * uz
        s2 = s1 - L
        r1 = np.sqrt(d1x * d1x + d1y * d1y + d1z * d1z)
        d2x, d2y, d2z = px - tri[f, j, 0], py - tri[f, j, 1], pz - tri[f, j, 2]
        r2 = np.sqrt(d2x * d2x + d2y * d2y + d2z * d2z)
        rx, ry, rz = d1x - s1 * ux, d1y - s1 * uy, d1z - s1 * uz
        rho2 = rx * rx + ry * ry + rz * rz
        g = segment_log(s1, s2, r1, r2, rho2)
        # outward in-plane normal of the edge: u x n
        kx += (uy * nz - uz * ny) * g
        ky += (uz * nx - ux * nz) * g
        kz += (ux * ny - uy * nx) * g
    return kx, ky, kz


@numba.njit(nogil=True, cache=True, error_model="numpy", fastmath=_FASTMATH, parallel=True)
def _charge_field(points, tri, nrm, sig, out):  # pragma: no cover - compiled
    k4pi = 1.0 / (4.0 * np.pi)
    for i in numba.prange(points.shape[0]):
        px, py, pz = points[i, 0], points[i, 1], points[i, 2]
        for f in range(tri.shape[0]):
            kx, ky, kz = _charge_kernel(px, py, pz, tri, nrm, f)
            for c in range(sig.shape[1]):
                s = k4pi * sig[f, c]
                out[i, 0, c] += s * kx
                out[i, 1, c] += s * ky
                out[i, 2, c] += s * kz


@numba.njit(nogil=True, cache=True, error_model="numpy", fastmath=_FASTMATH, parallel=True)
def _charge_kernels(points, tri, nrm, out):  # pragma: no cover - compiled
    k4pi = 1.0 / (4.0 * np.pi)
    for i in numba.prange(points.shape[0]):
        px, py, pz = points[i, 0], points[i, 1], points[i, 2]
        for f in range(tri.shape[0]):
            kx, ky, kz = _charge_kernel(px, py, pz, tri, nrm, f)
            out[i, 0, f] = k4pi * kx
            out[i, 1, f] = k4pi * ky
            out[i, 2, f] = k4pi * kz


def charge_field(points, triangles, normals, sig, out) -> None:
    """Add to ``out`` (P, 3, k) the field ``mu0 H`` [T] at points (P, 3) of the uniform surface
    charges ``sig`` (F, k) [T] of the triangles (F, 3, 3), unit normals (F, 3)."""
    pts = np.ascontiguousarray(np.atleast_2d(points), dtype=float)
    if out.shape[0] != len(pts):
        raise ValueError(f"out has {out.shape[0]} rows for {len(pts)} points")
    _charge_field(pts, np.ascontiguousarray(triangles, dtype=float), np.ascontiguousarray(normals, dtype=float),
                  np.ascontiguousarray(sig, dtype=float), out)


def charge_kernels(points, triangles, normals) -> np.ndarray:
    """(P, 3, F): the field ``mu0 H`` [T] at points of a unit surface charge [T] on each triangle."""
    pts = np.ascontiguousarray(np.atleast_2d(points), dtype=float)
    out = np.empty((len(pts), 3, len(triangles)))
    _charge_kernels(pts, np.ascontiguousarray(triangles, dtype=float), np.ascontiguousarray(normals, dtype=float), out)
    return out

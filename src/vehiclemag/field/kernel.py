"""The point-rule interaction tensor of uniformly polarized rectangular cells.

A cell is a rectangular prism with centre ``c`` [m], side lengths ``a`` [m] along
its own axes (the columns of ``R``, global-from-local) and a uniform polarization
``J`` [T]. Its field at a point ``p`` is ``mu0 * H(p) = -N(p - c) @ J`` with the
3x3 tensor ``N`` of this module (``N`` at the cell's own centre is its
demagnetizing-factor tensor, trace 1). This is the "point" interaction rule of
magpylib-material-response (field of the source cell at the observer's centre).

* Near the cell (``|d| < near_ratio * max(a)``): magpylib's exact closed form of
  the cuboid field, three evaluations (one per polarization axis).
* Farther: the field of a uniformly polarized body is the volume average of the
  point-dipole field over the body, ``N(d) = <f(d - s)>_s`` with the dipole
  tensor ``f_ij = -V/(4 pi) d_i d_j (1/r)``. A Taylor expansion to second order,
  with ``<s_k^2> = a_k^2/12`` in the cell's own axes, gives
  ``N = -V/(4 pi) [d_i d_j (1/r) + sum_k w_k d_i d_j d_k d_k (1/r)] + O((a/r)^4)``,
  ``w_k = a_k^2 / 24``, with the fourth derivative of ``1/r`` in closed form
  (``105 x_i x_j x_k x_l / r^9 - 15 (6 delta-x-x terms) / r^7 + 3 (3 delta-delta
  terms) / r^5``). It vanishes for a cube (``1/r`` is harmonic), as it must. The
  compiled kernels contract that derivative with ``Q = sum_k w_k a_k a_k^T`` (``a_k``
  the cell's axes) in the body frame, so a pair needs no rotation.

``tests/test_kernel.py`` checks the expansion against the exact form at the
switch distance: relative error below 1e-3 at the default ratio 4 (measured
9e-4 for cubes and 10:1:0.01 plates), 2e-4 at 6, falling as (a/r)^4.
"""

from __future__ import annotations

from dataclasses import dataclass

import magpylib as magpy
import numba
import numpy as np

from vehiclemag.frames import MU0

#: Exact closed form inside this many of the source cell's longest side.
NEAR_RATIO = 4.0


def dipole_tensor(d, volume):
    """``N`` of a point dipole of volume ``V`` [m^3] at displacements ``d`` (..., 3) [m]:
    ``N = -V (3 d dᵀ - r² I) / (4π r⁵)``, its six distinct entries computed directly."""
    d = np.asarray(d, dtype=float)
    x, y, z = d[..., 0], d[..., 1], d[..., 2]
    r2 = x * x + y * y + z * z
    c = np.asarray(volume, dtype=float) / (-4.0 * np.pi * r2 * r2 * np.sqrt(r2))
    out = np.empty(d.shape[:-1] + (3, 3))
    c3 = 3.0 * c
    out[..., 0, 0] = c * (3.0 * x * x - r2)
    out[..., 1, 1] = c * (3.0 * y * y - r2)
    out[..., 2, 2] = c * (3.0 * z * z - r2)
    out[..., 0, 1] = out[..., 1, 0] = c3 * x * y
    out[..., 0, 2] = out[..., 2, 0] = c3 * x * z
    out[..., 1, 2] = out[..., 2, 1] = c3 * y * z
    return out


def far_tensor(d, dims, axes):
    """Second-order volume-averaged-dipole expansion of ``N`` (see module docstring).

    d : (m, 3) displacement observer - cell centre, global frame [m]
    dims : (m, 3) cell side lengths [m]
    axes : (m, 3, 3) global-from-local rotation matrices (columns = cell axes)
    """
    x = np.einsum("mji,mj->mi", axes, d)  # local frame
    r2 = np.einsum("mi,mi->m", x, x)[:, None, None]
    xx = x[:, :, None] * x[:, None, :]
    eye = np.eye(3)
    w = dims**2 / 24.0
    s1 = np.einsum("mk,mk->m", w, x * x)[:, None, None]
    w_tot = w.sum(axis=1)[:, None, None]
    wi = w[:, :, None] + w[:, None, :]
    hess = (3.0 * xx - r2 * eye) / r2**2.5
    corr = (
        105.0 * xx * s1 / r2**4.5
        - 15.0 * (eye * s1 + (2.0 * wi + w_tot) * xx) / r2**3.5
        + 3.0 * (w_tot * eye + 2.0 * w[:, :, None] * eye) / r2**2.5
    )
    vol = np.prod(dims, axis=1)[:, None, None]
    n_local = -vol / (4.0 * np.pi) * (hess + corr)
    return np.einsum("mij,mjk,mlk->mil", axes, n_local, axes)


def exact_tensor(d, dims, axes):
    """Exact point-rule ``N`` from magpylib's cuboid closed form (same args as :func:`far_tensor`)."""
    m = len(d)
    out = np.empty((m, 3, 3))
    if m == 0:
        return out
    from scipy.spatial.transform import Rotation

    rot = Rotation.from_matrix(axes)
    zeros = np.zeros((m, 3))
    for k in range(3):
        # unit global polarization e_k [T], given to magpylib in the cell's own frame
        pol_local = np.einsum("mji,j->mi", axes, np.eye(3)[k])
        h = magpy.func.cuboid_field(
            "H", observers=d, dimensions=dims, polarizations=pol_local,
            positions=zeros, orientations=rot,
        )
        out[:, :, k] = -MU0 * np.reshape(h, (m, 3))
    return out


def is_cube(dims) -> np.ndarray:
    """(n,) bool: the cells with side lengths ``dims`` (n, 3) are cubes (to round-off)."""
    dims = np.asarray(dims, dtype=float)
    return np.ptp(dims, axis=1) <= 1e-12 * dims.max(axis=1, initial=0.0)


def interaction_tensor(d, dims, axes, near_ratio: float = NEAR_RATIO):
    """``N`` for pairs: exact near the cell, expansion beyond ``near_ratio * max(dims)``.

    ``near_ratio = inf`` uses the exact form everywhere (for validation).
    """
    d = np.asarray(d, dtype=float)
    r = np.sqrt(np.einsum("mi,mi->m", d, d))
    near = r < near_ratio * dims.max(axis=1)
    out = np.empty((len(d), 3, 3))
    if near.any():
        out[near] = exact_tensor(d[near], dims[near], axes[near])
    far = ~near
    if far.any():
        cube = is_cube(dims)
        # for a cube the second-order correction vanishes identically (1/r is harmonic):
        # the dipole is the expansion, at a third of the cost
        fc, fn = far & cube, far & ~cube
        if fc.any():
            out[fc] = dipole_tensor(d[fc], np.prod(dims[fc], axis=1))
        if fn.any():
            out[fn] = far_tensor(d[fn], dims[fn], axes[fn])
    return out


@numba.njit(nogil=True, cache=True, error_model="numpy", inline="always")
def _minus_far_N(x, y, z, q, volume, m):  # pragma: no cover - compiled
    # -N of the second-order expansion (far_tensor) of a cuboid at displacement (x, y, z),
    # body frame, written to m (3, 3). The correction sum_k w_k d_k d_k d_i d_j (1/r) over
    # the cell's axes a_k (w_k = a_k^2 / 24) is the contraction of the fourth derivative of
    # 1/r with Q = sum_k w_k a_k a_k^T (q = its entries xx, yy, zz, xy, xz, yz): the same
    # terms as far_tensor's local-frame form, with no rotation per pair.
    qx = q[0] * x + q[3] * y + q[4] * z
    qy = q[3] * x + q[1] * y + q[5] * z
    qz = q[4] * x + q[5] * y + q[2] * z
    r2 = x * x + y * y + z * z
    ir2 = 1.0 / r2
    ir5 = ir2 * ir2 / np.sqrt(r2)
    ir7 = ir5 * ir2
    ir9 = ir7 * ir2
    s1 = x * qx + y * qy + z * qz
    tr = q[0] + q[1] + q[2]
    c = volume / (4.0 * np.pi)  # -N = c (hess + corr)
    f_xx = 3.0 * ir5 + 105.0 * s1 * ir9 - 15.0 * tr * ir7  # coefficient of x_i x_j
    f_d = -r2 * ir5 - 15.0 * s1 * ir7 + 3.0 * tr * ir5  # of delta_ij
    g = -30.0 * ir7  # of x_i (Qx)_j + x_j (Qx)_i
    h = 6.0 * ir5  # of Q_ij
    xs = (x, y, z)
    qs = (qx, qy, qz)
    for i in range(3):
        for j in range(i, 3):
            qij = q[i] if i == j else q[i + j + 2]  # (0, 1) -> xy, (0, 2) -> xz, (1, 2) -> yz
            v = f_xx * xs[i] * xs[j] + g * (xs[i] * qs[j] + xs[j] * qs[i]) + h * qij
            if i == j:
                v += f_d
            m[i, j] = m[j, i] = c * v


@numba.njit(nogil=True, cache=True, error_model="numpy")
def _cell_far_kernel(points, cx, cy, cz, volume, q, cuboid, near, out, col0):  # pragma: no cover - compiled
    # far pairs: the dipole for cubes, the second-order expansion for the cuboids (indices ``cuboid``)
    c4pi = 1.0 / (4.0 * np.pi)
    m = np.empty((3, 3))
    is_cuboid = np.zeros(cx.shape[0], dtype=np.bool_)
    for c in cuboid:
        is_cuboid[c] = True
    for i in range(points.shape[0]):
        px, py, pz = points[i, 0], points[i, 1], points[i, 2]
        for c in range(cx.shape[0]):
            if near[i, c] or is_cuboid[c]:
                continue
            x, y, z = px - cx[c], py - cy[c], pz - cz[c]
            r2 = x * x + y * y + z * z
            k = col0 + 3 * c
            # out = -N, N = -V (3 d d^T - r^2 I) / (4 pi r^5)
            g = c4pi * volume[c] / (r2 * r2 * np.sqrt(r2))
            g3 = 3.0 * g
            out[i, 0, k] = g * (3.0 * x * x - r2)
            out[i, 1, k + 1] = g * (3.0 * y * y - r2)
            out[i, 2, k + 2] = g * (3.0 * z * z - r2)
            out[i, 0, k + 1] = out[i, 1, k] = g3 * x * y
            out[i, 0, k + 2] = out[i, 2, k] = g3 * x * z
            out[i, 1, k + 2] = out[i, 2, k + 1] = g3 * y * z
        for c in cuboid:
            if near[i, c]:
                continue
            _minus_far_N(px - cx[c], py - cy[c], pz - cz[c], q[c], volume[c], m)
            k = col0 + 3 * c
            for a in range(3):
                for b in range(3):
                    out[i, a, k + b] = m[a, b]


@numba.njit(nogil=True, cache=True, error_model="numpy", fastmath={"reassoc", "contract"})
def _cell_far_apply_kernel(points, cx, cy, cz, volume, q, cuboid, near, pol_t, out):  # pragma: no cover - compiled
    # pol_t (k, 3, n): polarization patterns, cells contiguous; sums over cells in any
    # order (reassoc, FMA; no approximate arithmetic), so the loops vectorize
    c4pi = 1.0 / (4.0 * np.pi)
    n = cx.shape[0]
    x, y, z = np.empty(n), np.empty(n), np.empty(n)
    r2, g = np.empty(n), np.empty(n)
    m = np.empty((3, 3))
    is_cuboid = np.zeros(n, dtype=np.bool_)
    for c in cuboid:
        is_cuboid[c] = True
    for i in range(points.shape[0]):
        px, py, pz = points[i, 0], points[i, 1], points[i, 2]
        for c in range(n):
            x[c], y[c], z[c] = px - cx[c], py - cy[c], pz - cz[c]
            rr = x[c] * x[c] + y[c] * y[c] + z[c] * z[c]
            r2[c] = rr
            # -N J = V (3 d (d.J) - r^2 J) / (4 pi r^5); near pairs are added elsewhere
            g[c] = 0.0 if (near[i, c] or is_cuboid[c]) else c4pi * volume[c] / (rr * rr * np.sqrt(rr))
        for k in range(pol_t.shape[0]):
            jx, jy, jz = pol_t[k, 0], pol_t[k, 1], pol_t[k, 2]
            sx = sy = sz = 0.0
            for c in range(n):
                dj = 3.0 * (x[c] * jx[c] + y[c] * jy[c] + z[c] * jz[c])
                sx += g[c] * (dj * x[c] - r2[c] * jx[c])
                sy += g[c] * (dj * y[c] - r2[c] * jy[c])
                sz += g[c] * (dj * z[c] - r2[c] * jz[c])
            out[i, 0, k] += sx
            out[i, 1, k] += sy
            out[i, 2, k] += sz
        for c in cuboid:
            if near[i, c]:
                continue
            _minus_far_N(x[c], y[c], z[c], q[c], volume[c], m)
            for k in range(pol_t.shape[0]):
                jx, jy, jz = pol_t[k, 0, c], pol_t[k, 1, c], pol_t[k, 2, c]
                out[i, 0, k] += m[0, 0] * jx + m[0, 1] * jy + m[0, 2] * jz
                out[i, 1, k] += m[1, 0] * jx + m[1, 1] * jy + m[1, 2] * jz
                out[i, 2, k] += m[2, 0] * jx + m[2, 1] * jy + m[2, 2] * jz


@numba.njit(nogil=True, cache=True, error_model="numpy")
def _pair_far_kernel(d, q, volume, owner, far, out):  # pragma: no cover - compiled
    # out[p] = N of displacement p from cell owner[p] (second-order expansion) where far[p]
    m = np.empty((3, 3))
    for p in range(d.shape[0]):
        if not far[p]:
            continue
        c = owner[p]
        _minus_far_N(d[p, 0], d[p, 1], d[p, 2], q[c], volume[c], m)
        for a in range(3):
            for b in range(3):
                out[p, a, b] = -m[a, b]


def _second_moments(dims, axes) -> np.ndarray:
    """(n, 6): entries xx, yy, zz, xy, xz, yz of ``Q = sum_k (a_k^2 / 24) e_k e_k^T`` (a_k the
    cell's sides along its axes e_k) in the body frame."""
    Q = np.matmul(axes * (dims**2 / 24.0)[:, None, :], np.swapaxes(axes, 1, 2))
    return np.ascontiguousarray(np.stack([Q[:, 0, 0], Q[:, 1, 1], Q[:, 2, 2], Q[:, 0, 1], Q[:, 0, 2], Q[:, 1, 2]], axis=1))


def pair_tensor(d, dims, axes, near_ratio: float = NEAR_RATIO):
    """:func:`interaction_tensor` for many pairs, the far ones compiled (the second-order
    expansion in the Q form of the cell kernels, which for a cube is the dipole to
    round-off), to 1e-12 of it (tests/test_kernel.py). ``dims`` (P, 3), ``axes`` (P, 3, 3)
    the cells; ``d`` (P, 3), or (P, Q, 3) for Q displacements from each cell; the result
    (P, 3, 3) or (P, Q, 3, 3)."""
    d = np.asarray(d, dtype=float)
    dims = np.asarray(dims, dtype=float)
    axes = np.asarray(axes, dtype=float)
    P = len(dims)
    if d.shape[0] != P or d.shape[-1] != 3:
        raise ValueError(f"d must be (P, 3) or (P, Q, 3) for P = {P} cells, got {d.shape}")
    flat = np.ascontiguousarray(d.reshape(-1, 3))
    owner = np.repeat(np.arange(P), len(flat) // max(P, 1))
    out = np.empty((len(flat), 3, 3))
    if not len(flat):
        return out.reshape(d.shape[:-1] + (3, 3))
    near = np.sqrt(np.einsum("mi,mi->m", flat, flat)) < near_ratio * dims.max(axis=1)[owner]
    if near.any():
        out[near] = exact_tensor(flat[near], dims[owner[near]], axes[owner[near]])
    _pair_far_kernel(flat, _second_moments(dims, axes), np.prod(dims, axis=1), owner, ~near, out)
    return out.reshape(d.shape[:-1] + (3, 3))


@dataclass(frozen=True)
class NearPairs:
    """The (point, cell) pairs the compiled far-field kernels leave out, and their tensors.

    ``mask`` (P, n) bool: the pair is within ``near_ratio`` cell sizes of the cell
    (magpylib's exact cuboid form, :func:`interaction_tensor`); ``point``, ``cell`` (m,) its pairs in
    row-major order and ``minus_N`` (m, 3, 3) their ``-N``. Computed once for a point
    set (the collocation points of a solve serve the assembly and every residual)."""

    mask: np.ndarray
    point: np.ndarray
    cell: np.ndarray
    minus_N: np.ndarray

    def block(self, sl: slice) -> NearPairs:
        """The pairs of points ``sl`` (a contiguous range), point indices from its start."""
        lo, hi = np.searchsorted(self.point, [sl.start, sl.stop])
        return NearPairs(self.mask[sl], self.point[lo:hi] - sl.start, self.cell[lo:hi], self.minus_N[lo:hi])


def near_pairs(points, centers, dims, axes, near_ratio: float) -> NearPairs:
    """:class:`NearPairs` of points (P, 3) and cells (see :func:`interaction_tensor`)."""
    pts = np.atleast_2d(np.asarray(points, dtype=float))
    centers, dims = np.asarray(centers, dtype=float), np.asarray(dims, dtype=float)
    side = dims.max(axis=1)
    mask = np.empty((len(pts), len(centers)), dtype=bool)
    step = max(1, 2_000_000 // max(len(centers), 1))
    for s in range(0, len(pts), step):
        d = pts[s : s + step, None, :] - centers[None]
        mask[s : s + step] = np.sqrt(np.einsum("pci,pci->pc", d, d)) < near_ratio * side
    ii, cc = np.nonzero(mask)
    N = interaction_tensor(pts[ii] - centers[cc], dims[cc], np.asarray(axes)[cc], near_ratio)
    return NearPairs(mask, ii, cc, -N)


def check_out(out, n_points: int) -> None:
    """The output arrays of the compiled field kernels: C-ordered float64 (P, 3, m)."""
    if out.dtype != np.float64 or not out.flags.c_contiguous or out.ndim != 3 or out.shape[0] != n_points:
        raise ValueError("out must be a C-ordered float64 (P, 3, m) array")


def _columns(points, centers, dims, axes, out):
    """The kernels' arguments: points, centre columns, volumes, the second-moment tensors
    ``Q = sum_k (a_k^2 / 24) e_k e_k^T`` (entries xx, yy, zz, xy, xz, yz; e_k the cell's
    axes) and the indices of the non-cubic cells."""
    pts = np.ascontiguousarray(np.atleast_2d(points), dtype=float)
    check_out(out, len(pts))
    c, d = np.asarray(centers, dtype=float), np.asarray(dims, dtype=float)
    A = np.asarray(axes, dtype=float)
    q = _second_moments(d, A)
    cuboid = np.flatnonzero(~is_cube(d)).astype(np.int64)
    return (pts, *(np.ascontiguousarray(c[:, j]) for j in range(3)), np.prod(d, axis=1), q, cuboid)


def cell_field_matrix(points, centers, dims, axes, near_ratio: float, out, col0: int = 0,
                      near: NearPairs | None = None) -> None:
    """``-N`` of every (point, cell) pair, written to ``out[:, :, col0 : col0 + 3n]``
    (out (P, 3, m) float64, C-ordered; cell ``c`` polarized along body x, y, z in its
    columns ``col0 + 3c + (0, 1, 2)``): what :func:`interaction_tensor` gives, with the
    far pairs (nearly all pairs of a vehicle: the dipole for cubes, the second-order
    expansion for other cuboids) compiled (numba) and the :class:`NearPairs` (given, or
    found here) from their tensors."""
    args = _columns(points, centers, dims, axes, out)
    pts = args[0]
    near = near_pairs(pts, centers, dims, axes, near_ratio) if near is None else near
    _cell_far_kernel(*args, near.mask, out, int(col0))
    for b in range(3):
        out[near.point, :, col0 + 3 * near.cell + b] = near.minus_N[:, :, b]


def cell_field(points, centers, dims, axes, near_ratio: float, polarization_T, out,
               near: NearPairs | None = None) -> None:
    """Add to ``out`` (P, 3, k) the field ``-N J`` at points (P, 3) of the cells polarized
    ``polarization_T`` (n, 3, k) [T, body frame]: k polarization patterns at once, split
    between the compiled far field and the :class:`NearPairs` as :func:`cell_field_matrix`."""
    args = _columns(points, centers, dims, axes, out)
    pts, n = args[0], len(args[1])
    pol = np.asarray(polarization_T, dtype=float)
    if pol.shape != (n, 3, out.shape[2]):
        raise ValueError(f"polarization_T must be (n, 3, k) = ({n}, 3, {out.shape[2]}), got {pol.shape}")
    near = near_pairs(pts, centers, dims, axes, near_ratio) if near is None else near
    _cell_far_apply_kernel(*args, near.mask, np.ascontiguousarray(pol.transpose(2, 1, 0)), out)
    if len(near.point):
        np.add.at(out, near.point, np.einsum("mij,mjk->mik", near.minus_N, pol[near.cell]))

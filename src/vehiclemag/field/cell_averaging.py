"""Cells of thin solids answer the field averaged over them (Galerkin testing).

Equation (1) of :mod:`vehiclemag.field.operator` is collocated: a cell's uniform
polarization answers the field at its centre. A thin solid (a plate, a brake disc) is
one layer of flat cells, and in an in-plane field its moment ``chi V H0 / (1 + chi N)``
is set by the small in-plane demagnetizing factor ``N ~ t / w``: at mu_r 300 a plate
2 % thick has ``chi N ~ 5``, so the moment moves by 0.8 % per 1 % of ``N``. The
in-plane field of a flat cell's side faces (strips of charge as high as the plate is
thick) falls off as ``1 / distance`` across its neighbours, so the field at their
centres is not the field they carry on average; at the rim, where neighbouring cells
differ in thickness and their face charges do not cancel, centre collocation put the
in-plane moment of a 2 %-thick spheroid at +22 % (+11 % at four times the cells:
first order; tests/test_thin_parts.py).

The test consistent with a uniform element is its mean field ``(1/V) ∫ H dV`` (the
Galerkin test of a piecewise-constant basis). For every cell flagged ``Cells.averaged``
(those of thin solids) and every cell within ``REACH`` times the larger cell's longest
side of it (itself included: its own mean is its magnetometric demagnetizing tensor),
the coupling is replaced by the mean over the cell, and the difference to the centre
coupling is kept as a sparse correction of the operator (as
:mod:`vehiclemag.field.magnet_averaging` does for sheets near magnets). Cells with the
same axes (a part's own) get the mean in closed form: the mutual demagnetizing tensor of
two aligned rectangular prisms, the 64-corner sum of Newell's ``f`` and ``g`` (A. J.
Newell, W. Williams, D. J. Dunlop, J. Geophys. Res. 98, 9551 (1993), eqs. 27-32, there
for equal prisms; the corner sum holds for any two, as both integrals factor along the
axes); its self term is Aharoni's factor (tests/test_cell_averaging.py). A midpoint rule
on the cell was tried first: its points resolve the log-singular field near the side
faces only at the cell scale and biased a 2 %-thick spheroid at mu_r 10 by -1 %. Cells
turned against each other (another part's) are averaged by the midpoint rule on a
``POINTS_PER_SIDE`` grid. Farther pairs keep the centre rule: the mean differs from the
centre value by the cell's second moment over the distance squared. Sheets keep the
centre rule as sources.
"""

from __future__ import annotations

import os
from concurrent.futures import ThreadPoolExecutor

import numba
import numpy as np
from scipy import sparse
from scipy.spatial import cKDTree

from vehiclemag.field.kernel import pair_tensor

#: pairs closer than this many of the larger cell's longest side are averaged
REACH = 3.0
#: midpoint-rule points along a turned cell's longest side
POINTS_PER_SIDE = 4


@numba.njit(nogil=True, cache=True, error_model="numpy", inline="always")
def _asinh_ratio(a, b):  # pragma: no cover - compiled
    # asinh(a / b), 0 where b = 0 (where Newell's terms have a vanishing prefactor)
    return np.arcsinh(a / b) if b > 0.0 else 0.0


@numba.njit(nogil=True, cache=True, error_model="numpy", inline="always")
def _atan_ratio(num, den):  # pragma: no cover - compiled
    return np.arctan(num / den) if den != 0.0 else 0.0


@numba.njit(nogil=True, cache=True, error_model="numpy")
def newell_f(x, y, z):  # pragma: no cover - compiled
    """Newell's ``f`` (the diagonal entries' corner function) at one corner offset."""
    x2, y2, z2 = x * x, y * y, z * z
    R = np.sqrt(x2 + y2 + z2)
    return (0.5 * y * (z2 - x2) * _asinh_ratio(y, np.sqrt(x2 + z2))
            + 0.5 * z * (y2 - x2) * _asinh_ratio(z, np.sqrt(x2 + y2))
            - x * y * z * _atan_ratio(y * z, x * R) + (2.0 * x2 - y2 - z2) * R / 6.0)


@numba.njit(nogil=True, cache=True, error_model="numpy")
def newell_g(x, y, z):  # pragma: no cover - compiled
    """Newell's ``g`` (the off-diagonal entries' corner function) at one corner offset."""
    x2, y2, z2 = x * x, y * y, z * z
    R = np.sqrt(x2 + y2 + z2)
    return (x * y * z * _asinh_ratio(z, np.sqrt(x2 + y2))
            + y / 6.0 * (3.0 * z2 - y2) * _asinh_ratio(x, np.sqrt(y2 + z2))
            + x / 6.0 * (3.0 * z2 - x2) * _asinh_ratio(y, np.sqrt(x2 + z2))
            - z * z2 / 6.0 * _atan_ratio(x * y, z * R) - 0.5 * z * y2 * _atan_ratio(x * z, y * R)
            - 0.5 * z * x2 * _atan_ratio(y * z, x * R) - x * y * R / 3.0)


#: sign of the corner (observer end o, source end s), ordered (0,0), (0,1), (1,0), (1,1)
_CORNER_SIGN = np.array([-1.0, 1.0, 1.0, -1.0])


@numba.njit(nogil=True, cache=True, error_model="numpy", parallel=True)
def _mutual_tensors(d, dims_obs, dims_src, sign, out):  # pragma: no cover - compiled
    # the 64-corner sums, a pair per iteration: the numpy form of the same sums held
    # (pairs x 64) temporaries for every term and took 3.2 s for the sedan's 54,900 pairs
    for p in numba.prange(d.shape[0]):
        u = np.empty((3, 4))
        for k in range(3):
            for a in range(2):
                for b in range(2):
                    u[k, 2 * a + b] = d[p, k] + (a - 0.5) * dims_obs[p, k] - (b - 0.5) * dims_src[p, k]
        fx = fy = fz = gxy = gxz = gyz = 0.0
        for i in range(4):
            for j in range(4):
                for k in range(4):
                    sg = sign[i] * sign[j] * sign[k]
                    X, Y, Z = u[0, i], u[1, j], u[2, k]
                    fx += sg * newell_f(X, Y, Z)
                    fy += sg * newell_f(Y, X, Z)
                    fz += sg * newell_f(Z, X, Y)
                    gxy += sg * newell_g(X, Y, Z)
                    gxz += sg * newell_g(X, Z, Y)
                    gyz += sg * newell_g(Y, Z, X)
        scale = -1.0 / (4.0 * np.pi * dims_obs[p, 0] * dims_obs[p, 1] * dims_obs[p, 2])
        out[p, 0, 0], out[p, 1, 1], out[p, 2, 2] = fx * scale, fy * scale, fz * scale
        out[p, 0, 1] = out[p, 1, 0] = gxy * scale
        out[p, 0, 2] = out[p, 2, 0] = gxz * scale
        out[p, 1, 2] = out[p, 2, 1] = gyz * scale


def mutual_tensor(d, dims_obs, dims_src) -> np.ndarray:
    """``N`` (P, 3, 3) of aligned prisms, ``mu0 <H>_obs = -N J_src``: the field of a source
    prism (sides ``dims_src`` (P, 3), unit polarization) averaged over an observer prism
    (sides ``dims_obs``) whose centre is ``d`` (P, 3) from the source's, all in their
    common axes [m]."""
    d, dims_obs, dims_src = (np.ascontiguousarray(v) for v in np.broadcast_arrays(
        *(np.atleast_2d(np.asarray(v, float)) for v in (d, dims_obs, dims_src))))
    out = np.empty((len(d), 3, 3))
    _mutual_tensors(d, dims_obs, dims_src, _CORNER_SIGN, out)
    return out


def midpoint_grid(dims, n: int = POINTS_PER_SIDE) -> np.ndarray:
    """Offsets (Q, 3) from the centre of a cell with sides ``dims`` (3,), in its own axes:
    the centres of a ``n_x x n_y x n_z`` split into equal boxes, ``n_k = ceil(n d_k / max d)``."""
    dims = np.asarray(dims, float)
    counts = np.maximum(1, np.ceil(n * dims / dims.max() - 1e-9).astype(int))
    axes = [((np.arange(c) + 0.5) / c - 0.5) * d for c, d in zip(counts, dims)]
    return np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)


def averaged_tensor(ce, i, j, near_ratio: float, n: int = POINTS_PER_SIDE) -> np.ndarray:
    """``N`` (p, 3, 3), body frame, of cells ``j`` averaged over cells ``i`` (index arrays
    into :class:`~vehiclemag.field.elements.Cells` ``ce``): closed form where the two
    share their axes, the midpoint rule elsewhere."""
    out = np.empty((len(i), 3, 3))
    aligned = np.all(np.abs(ce.axes[i] - ce.axes[j]) < 1e-12, axis=(1, 2))
    a = np.flatnonzero(aligned)
    if len(a):
        R = ce.axes[i[a]]
        d = np.einsum("pji,pj->pi", R, ce.center_m[i[a]] - ce.center_m[j[a]])
        N = mutual_tensor(d, ce.dims_m[i[a]], ce.dims_m[j[a]])
        out[a] = np.einsum("pik,pkl,pjl->pij", R, N, R)
    for k in np.flatnonzero(~aligned):
        offsets = midpoint_grid(ce.dims_m[i[k]], n)
        pts = ce.center_m[i[k]] + offsets @ ce.axes[i[k]].T
        out[k] = pair_tensor((pts - ce.center_m[j[k]])[None], ce.dims_m[j[k]][None], ce.axes[j[k]][None],
                             near_ratio)[0].mean(axis=0)
    return out


def averaged_pairs(ce, reach: float = REACH):
    """(i, j) index arrays: every flagged cell ``i`` with every cell ``j`` (itself included)
    whose centre is closer than ``reach`` times the larger of the two longest sides."""
    rows_i = np.flatnonzero(ce.averaged)
    side = ce.dims_m.max(axis=1)
    hits = cKDTree(ce.center_m).query_ball_point(ce.center_m[rows_i], reach * side.max())
    i = np.repeat(rows_i, [len(h) for h in hits])
    j = np.concatenate([np.asarray(h, dtype=int) for h in hits])
    close = np.linalg.norm(ce.center_m[i] - ce.center_m[j], axis=1) < reach * np.maximum(side[i], side[j])
    return i[close], j[close]


def cell_average_correction(model, near_ratio: float, reach: float = REACH) -> sparse.csr_matrix | None:
    """Sparse (n_dof, n_dof) correction ``ΔA`` of the operator ``A = I - X F`` of equation
    (1): ``chi_i (N_avg - N_centre)`` on the rows of flagged cell ``i`` and the columns of
    the cells ``j`` of :func:`averaged_pairs`. None when no cell is flagged. Memoized on
    the model (it depends on its cells only)."""
    memo = model.correction_memo
    key = ("cell_average", float(near_ratio), float(reach))
    if key not in memo:
        memo[key] = _correction(model, near_ratio, reach)
    return memo[key]


def _correction(model, near_ratio, reach):
    ce = model.cells
    if not ce.averaged.any():
        return None
    i_all, j_all = averaged_pairs(ce, reach)
    F = model.n_sheet_dof // 2  # the cells' unknowns follow the sheets' (either element)
    # the averaged couplings in one call, from this thread (the compiled corner sums run on a
    # thread per core themselves); then the centre couplings they replace, in chunks of at
    # most 20,000 pairs (~100 MB of temporaries) shared evenly by a thread per core
    N_avg = averaged_tensor(ce, i_all, j_all, near_ratio)
    workers = max(1, os.cpu_count() or 1)
    rounds = -(-len(i_all) // (workers * 20_000))
    step = max(1, -(-len(i_all) // (workers * rounds)))

    def chunk(lo):
        i, j = i_all[lo: lo + step], j_all[lo: lo + step]
        N_cen = pair_tensor(ce.center_m[i] - ce.center_m[j], ce.dims_m[j], ce.axes[j], near_ratio)
        delta = np.matmul(ce.chi_body[i], N_avg[lo: lo + step] - N_cen)  # (p, 3, 3)
        rows = np.broadcast_to((2 * F + 3 * i)[:, None, None] + np.arange(3)[None, :, None], delta.shape)
        cols = np.broadcast_to((2 * F + 3 * j)[:, None, None] + np.arange(3)[None, None, :], delta.shape)
        return rows.reshape(-1), cols.reshape(-1), delta.reshape(-1)

    starts = range(0, len(i_all), step)
    with ThreadPoolExecutor(max_workers=max(1, min(len(starts), workers))) as pool:
        parts = list(pool.map(chunk, starts))
    rows, cols, vals = (np.concatenate([p[k] for p in parts]) for k in range(3))
    return sparse.csr_matrix((vals, (rows, cols)), shape=(model.n_dof, model.n_dof))

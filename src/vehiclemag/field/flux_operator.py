"""Equation (1) of :mod:`vehiclemag.field.operator` with the flux sheet element.

The sheets' rows are the Galerkin equations of :mod:`vehiclemag.field.sheet_flux`: their own
block is the element's symmetric matrix, whose coupling is a potential and not a field at
points (testing the charges' field at points is what the flux element avoids), and their
coupling to the cells is the cells' field tested at the element's points. The cells' rows are
the cells' collocation ``I - X F`` at their centres, the sheets' charges among the sources.
So no field of the sheets is ever taken at the sheets' own points, in the assembly or in the
residuals of the refinement.

The blocks that couple the cells and the sheets can be kept in float64 as they are assembled
(:class:`CellBlocks`): the cells' field tested on the sheets, and the sheets' charges' field at
the cells' centres. The refinement's residuals are then two dense products, the sheets' own
matrix-free block and the cells' field at their own centres, instead of the cells' field
evaluated again at every test point in each step (on the EV, 2,540 cells at the sheets'
19,110 test points: most of a refinement step) and the sheets' closed-form triangle fields at
every cell. They hold ``2 n_sheet_dof 3 C`` entries (1.3 GB on the EV), dropped when the solve
ends. The cells' couplings among themselves are not kept: recomputing them is the cheapest of
the four blocks per byte (0.3 s a step on the EV against 0.46 GB), and keeping all of them had
taken the EV to 4.1 GiB.
"""

from __future__ import annotations

import numpy as np

from vehiclemag.field.elements import Model
from vehiclemag.field.kernel import NearPairs, cell_field, cell_field_matrix


def _parts(model: Model, near: NearPairs | None):
    el = model.sheet_basis
    P = len(el.test_points)
    C = len(model.cells)
    if near is None or not C:
        return el, P, None, None
    return el, P, near.block(slice(0, P)), near.block(slice(P, P + C))


class CellBlocks:
    """The couplings between cells and sheets in float64, filled by :func:`assemble` and used by
    :func:`apply`: ``sheet_rows`` (n_sheet_dof, 3 C), the cells' columns of the sheets' rows;
    ``cell_rows`` (3 C, n_sheet_dof), the sheets' columns of the cells' rows. Before the sparse
    corrections, which both paths add on their own."""

    def __init__(self):
        self.sheet_rows = None
        self.cell_rows = None

    @property
    def filled(self) -> bool:
        return self.sheet_rows is not None


def assemble(model: Model, near_ratio: float, near: NearPairs | None, field_matrix, chunks, parallel, in_order,
             dtype, keep: CellBlocks | None = None) -> np.ndarray:
    """The operator (n_dof, n_dof) in ``dtype``; ``field_matrix(points, near)`` the field of
    every unknown at points (m, 3, n_dof) (:func:`vehiclemag.field.operator.field_matrix`);
    ``parallel`` runs blocks that write rows of their own, ``in_order`` blocks whose rows other
    blocks share, committing their sums in order (:func:`~vehiclemag.field.operator.parallel_in_order`);
    ``keep``: a :class:`CellBlocks` to fill with the couplings between cells and sheets in float64."""
    el, P, near_s, near_c = _parts(model, near)
    ns, n, ce = el.n_dof, model.n_dof, model.cells
    C = len(ce)
    A = np.empty((n, n), dtype=dtype)
    el.operator_block(dtype, out=A[:ns, :ns])
    if not C:
        return A
    A[:ns, ns:] = 0
    T = el.operator_test.tocsc()
    pts = el.test_points
    sheet_rows = np.zeros((ns, 3 * C)) if keep is not None else None
    cell_rows = np.empty((3 * C, ns)) if keep is not None else None

    def sheet_product(sl):
        # the cells' field at a block of test points, tested: rows of the unknowns those
        # points test, which the neighbouring blocks share
        Fc = np.zeros((sl.stop - sl.start, 3, 3 * C))
        cell_field_matrix(pts[sl], ce.center_m, ce.dims_m, ce.axes, near_ratio, Fc, 0,
                          None if near_s is None else near_s.block(sl))
        sub = T[:, 3 * sl.start: 3 * sl.stop].tocsr()
        rows = np.flatnonzero(np.diff(sub.indptr))
        return rows, (sub[rows] @ Fc.reshape(-1, 3 * C) if len(rows) else None)

    def commit_sheet_rows(result):
        rows, prod = result
        if not len(rows):
            return
        A[rows, ns:] -= prod.astype(dtype)
        if sheet_rows is not None:
            sheet_rows[rows] -= prod

    in_order(sheet_product, chunks(P, 3 * C), commit_sheet_rows)

    def fill_cell_rows(sl):
        Fm = field_matrix(ce.center_m[sl], None if near_c is None else near_c.block(sl))  # (m, 3, n)
        rows = (-np.matmul(ce.chi_body[sl], Fm)).reshape(-1, n)
        A[ns + 3 * sl.start: ns + 3 * sl.stop] = rows.astype(dtype)
        if cell_rows is not None:
            cell_rows[3 * sl.start: 3 * sl.stop] = rows[:, :ns]

    parallel(fill_cell_rows, chunks(C, n // 3 + 1))
    d = ns + np.arange(3 * C)
    A[d, d] += 1.0
    if keep is not None:
        keep.sheet_rows, keep.cell_rows = sheet_rows, cell_rows
    return A


def apply(model: Model, near_ratio: float, x, near: NearPairs | None, field_of, parallel,
          blocks: CellBlocks | None = None) -> np.ndarray:
    """The operator times x (n_dof, k), float64, without the matrix; ``field_of(points, x,
    near)`` the field of all unknowns at points (:func:`vehiclemag.field.operator.field_of`),
    ``parallel(func, items)`` runs blocks of points on a thread per core;
    ``blocks``: the couplings between cells and sheets kept by :func:`assemble` (the sheets'
    own block and the cells' couplings among themselves stay matrix-free)."""
    el, _, near_s, near_c = _parts(model, near)
    ns, ce = el.n_dof, model.cells
    x = np.asarray(x, dtype=float)
    out = np.empty_like(x)
    out[:ns] = el.apply_block(x[:ns])
    if not len(ce):
        return out
    k = x.shape[1]
    pol = x[ns:].reshape(len(ce), 3, k)
    if blocks is not None and blocks.filled:
        out[:ns] += blocks.sheet_rows @ x[ns:]
        fc = _cells_field(ce, ce.center_m, pol, near_ratio, near_c, parallel)  # the cells' own field only
        sheets_on_cells = blocks.cell_rows @ x[:ns]
    else:
        f = _cells_field(ce, el.test_points, pol, near_ratio, near_s, parallel)
        out[:ns] -= el.operator_test @ f.reshape(-1, k)
        fc = field_of(ce.center_m, x, near_c)  # (C, 3, k), every unknown's field
        sheets_on_cells = 0.0
    out[ns:] = x[ns:] - np.einsum("cij,cjk->cik", ce.chi_body, fc).reshape(-1, k) + sheets_on_cells
    return out


def _cells_field(ce, points, pol, near_ratio: float, near, parallel) -> np.ndarray:
    """(P, 3, k): the cells' field of the polarizations ``pol`` (C, 3, k) at points, in blocks
    of points on a thread per core."""
    P, k = len(points), pol.shape[2]
    f = np.zeros((P, 3, k))

    def fill(sl):
        blk = np.zeros((sl.stop - sl.start, 3, k))
        cell_field(points[sl], ce.center_m, ce.dims_m, ce.axes, near_ratio, pol, blk,
                   None if near is None else near.block(sl))
        f[sl] = blk

    step = max(1, -(-P // 8))
    parallel(fill, [slice(lo, min(P, lo + step)) for lo in range(0, P, step)])
    return f

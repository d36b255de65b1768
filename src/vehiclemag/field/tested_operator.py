"""Equation (1) of :mod:`vehiclemag.field.operator` for unknowns tested over several points.

The uniform sheet element and the cells answer the field at one collocation point each,
so the row block of element ``e`` of ``I - X F`` is ``X_e`` times the field at point ``e``
(the solver's own path). The linear sheet element's unknowns sit on vertices and are
tested over the triangles around them (:mod:`vehiclemag.field.sheet_linear`), so the field
at one point reaches the rows of several unknowns. Here the test is a sparse matrix ``T``
(n_dof, 3 M) over all collocation points (the sheets' test points, then the cells'
centres): the operator is ``M - T F(points)`` and an excitation's right-hand side is
``T b(points)``, ``M`` the identity except for the sheets' exact mass matrix when they
have one (``linear_galerkin``).
"""

from __future__ import annotations

import numpy as np
from scipy import sparse

from vehiclemag.field.elements import Model


def collocation_points(model: Model) -> np.ndarray:
    """(M, 3): the linear sheets' test points, then the cells' centres."""
    pts = [model.sheet_basis.test_points] if len(model.sheets) else []
    return np.concatenate(pts + [model.cells.center_m])


def test_matrix(model: Model) -> sparse.csr_matrix:
    """Sparse (n_dof, 3 M): the unknowns per field at :func:`collocation_points`."""
    blocks = [model.sheet_basis.operator_test] if len(model.sheets) else []
    C = len(model.cells)
    if C:
        rows = 3 * np.arange(C)[:, None, None] + np.arange(3)[:, None]
        cols = 3 * np.arange(C)[:, None, None] + np.arange(3)[None, :]
        rows, cols = np.broadcast_arrays(rows, cols)
        blocks.append(sparse.csr_matrix((model.cells.chi_body.reshape(-1), (rows.reshape(-1), cols.reshape(-1))),
                                        shape=(3 * C, 3 * C)))
    return sparse.block_diag(blocks, format="csr")


def mass_matrix(model: Model) -> sparse.csr_matrix:
    """Sparse (n_dof, n_dof): ``M`` of the operator ``M - T F``."""
    blocks = [model.sheet_basis.operator_mass] if len(model.sheets) else []
    if len(model.cells):
        blocks.append(sparse.identity(3 * len(model.cells), format="csr"))
    return sparse.block_diag(blocks, format="csr")


def assemble(model: Model, pts, field_matrix, chunks, in_order, dtype) -> np.ndarray:
    """``M - T F`` (n_dof, n_dof) in ``dtype``: ``field_matrix(sl)`` gives the (m, 3, n_dof)
    field of every unknown at the points ``pts[sl]`` of each chunk; ``in_order(func, items,
    commit)`` runs the chunks on threads and commits their results in order
    (:func:`vehiclemag.field.operator.parallel_in_order`). A chunk's points reach the rows of
    the unknowns they test, which other chunks share: each chunk's product is added in turn."""
    n = model.n_dof
    T = test_matrix(model).tocsc()
    A = np.zeros((n, n), dtype=dtype)

    def product(sl):
        sub = T[:, 3 * sl.start: 3 * sl.stop].tocsr()
        rows = np.flatnonzero(np.diff(sub.indptr))
        if not len(rows):
            return rows, None
        return rows, sub[rows] @ field_matrix(sl).reshape(-1, n)

    def commit(result):
        rows, prod = result
        if len(rows):
            A[rows] -= prod.astype(dtype)

    in_order(product, chunks(len(pts), n // 3 + 1), commit)
    M = mass_matrix(model).tocoo()
    A[M.row, M.col] += M.data.astype(dtype)
    return A


def apply(model: Model, x, field) -> np.ndarray:
    """``(M - T F) x`` for x (n_dof, k), ``field`` (M, 3, k) the field of x at the points."""
    return mass_matrix(model) @ x - test_matrix(model) @ field.reshape(-1, field.shape[2])


def sheet_polarization_rhs(model: Model, per_face) -> np.ndarray:
    """(n_sheet_dof, k): the linear sheets' right-hand side of a polarization per triangle (F, 3, k)."""
    return model.sheet_basis.tested_polarization(per_face)

"""The operator of the self-consistent polarization of all sheets and cells: assembled, or applied without the matrix.

Unknowns: the tangential polarization of every sheet triangle (2 per triangle, along
its ``basis``) and the polarization of every solid cell (3 per cell), together ``x``.
``F(p)`` maps ``x`` to ``mu0 H`` at points ``p`` (sheet edge charges,
:mod:`vehiclemag.field.sheet`; cuboid cells, :mod:`vehiclemag.field.kernel`). For
linear, non-hysteretic materials every element obeys ``J = J_r + X (B_ext + F x)``
at its own collocation point (sheet: ``X = E^T chi E E^T``, tangential; cell:
``X = chi``), so

    (I - X F) x = J_r + X B_ext                                       (1)

(magpylib-material-response writes the cell part as ``(I - S T) J = J0 + S B_ext``
with ``S = chi``, ``T = -N``). The operator does not depend on the excitation, so it is
kept apart from the right-hand sides (:mod:`vehiclemag.field.excitations`) and from how
it is solved (:mod:`vehiclemag.field.mixed_precision`). Here: the collocation points and
response maps, the field of polarizations at any points (as a matrix or summed by the
compiled kernels), the dense ``I - X F`` assembled on a thread per core, and its product
with ``x`` without the matrix (what the refinement's float64 residuals need).
"""

from __future__ import annotations

import os
from collections import deque
from concurrent.futures import ThreadPoolExecutor

import numpy as np

from vehiclemag.field.cell_averaging import cell_average_correction
from vehiclemag.field.dense_lu import blas_threads
from vehiclemag.field.elements import Model
from vehiclemag.field.kernel import NearPairs, cell_field, cell_field_matrix, near_pairs
from vehiclemag.field.sheet import charge_field, dof_field_matrix
from vehiclemag.field import flux_operator, tested_operator

#: Observer points per assembly chunk x sources: bounds the temporaries to ~150 MB.
_PAIRS_PER_CHUNK = 300_000


def _chunks(n_obs: int, n_src: int):
    step = max(1, _PAIRS_PER_CHUNK // max(n_src, 1))
    for start in range(0, n_obs, step):
        yield slice(start, min(n_obs, start + step))


def field_matrix(points_m, model: Model, near_ratio: float, near: NearPairs | None = None) -> np.ndarray:
    """``mu0 H`` at points (P, 3) per unit of each unknown: (P, 3, n_dof) [T per T].

    Columns: sheet triangles first (2 each, along their basis), then cells (3 each,
    along body x, y, z). ``near``: the points' :class:`NearPairs` with the cells, if
    already known.
    """
    pts = np.atleast_2d(np.asarray(points_m, dtype=float))
    sh, ce = model.sheets, model.cells
    out = np.empty((len(pts), 3, model.n_dof))
    if len(sh) and model.sheet_element != "uniform":
        model.sheet_basis.field_matrix(pts, out, 0)
    elif len(sh):
        face_edge, weight = sh.edge_weights
        dof_field_matrix(pts, sh.vertices_m, sh.edges[0], face_edge, weight, out, 0)
    if len(ce):
        cell_field_matrix(pts, ce.center_m, ce.dims_m, ce.axes, near_ratio, out, model.n_sheet_dof, near)
    return out


def polarization_field(points_m, model: Model, near_ratio: float, x, near: NearPairs | None = None) -> np.ndarray:
    """``mu0 H`` at points (P, 3) of the polarizations ``x`` (n_dof, k), k patterns at
    once: (P, 3, k) [T]. The same as ``field_matrix(points) @ x`` without the (P, 3, n_dof)
    matrix: the sheets' unknowns become edge line charges (``charge_map @ x``), the cells'
    their polarization vectors, and the compiled kernels sum their fields pair by pair."""
    return _sources_field(points_m, model, near_ratio, *_sources(model, x), near)


def _sources(model: Model, x):
    """(sheet charges, cell polarizations (C, 3, k) [T]) of ``x`` (n_dof, k): the edge line
    charges (E, k) [T m] of the uniform element, the (line, surface) charges of the linear one."""
    x = np.asarray(x, dtype=float)
    F = model.n_sheet_dof
    charge = None
    if len(model.sheets):
        charge = (model.sheet_basis.sources(x[:F]) if model.sheet_element != "uniform"
                  else model.sheets.charge_map @ x[:F])
    pol = x[F:].reshape(len(model.cells), 3, -1) if len(model.cells) else None
    return charge, pol, x.shape[1]


def _sources_field(points_m, model: Model, near_ratio: float, charge, pol, k: int, near=None) -> np.ndarray:
    pts = np.atleast_2d(np.asarray(points_m, dtype=float))
    sh, ce = model.sheets, model.cells
    out = np.zeros((len(pts), 3, k))
    if charge is not None and model.sheet_element != "uniform":
        model.sheet_basis.add_field(pts, charge, out)
    elif charge is not None:
        charge_field(pts, sh.vertices_m, sh.edges[0], charge, out)
    if pol is not None:
        cell_field(pts, ce.center_m, ce.dims_m, ce.axes, near_ratio, pol, out, near)
    return out


def collocation(model: Model):
    """Collocation points (M, 3) and their response maps ``X`` as a (n_dof, 3) stack.

    Row block of element ``e`` maps a field at its point to its unknowns. Linear sheets:
    their test points and no rows (:mod:`vehiclemag.field.tested_operator` holds their test).
    """
    sh, ce = model.sheets, model.cells
    if model.sheet_element != "uniform":
        return tested_operator.collocation_points(model), [ce.chi_body] if len(ce) else []
    pts = np.concatenate([sh.centroid_m, ce.center_m])
    rows = []
    if len(sh):
        rows.append(sh.response_map)  # (F, 2, 3)
    if len(ce):
        rows.append(ce.chi_body)
    return pts, rows


def response_rows(model: Model) -> np.ndarray:
    """Block-diagonal response maps as one (n_dof, 3) array, one 3-row per unknown."""
    _, rows = collocation(model)
    return np.concatenate([r.reshape(-1, 3) for r in rows])


def element_of_dof(model: Model) -> np.ndarray:
    F, C = len(model.sheets), len(model.cells)
    return np.concatenate([np.repeat(np.arange(F), 2), F + np.repeat(np.arange(C), 3)])


def collocation_near_pairs(model: Model, near_ratio: float) -> NearPairs | None:
    if not len(model.cells):
        return None
    pts, _ = collocation(model)
    ce = model.cells
    return near_pairs(pts, ce.center_m, ce.dims_m, ce.axes, near_ratio)


def _block(near: NearPairs | None, sl: slice) -> NearPairs | None:
    return None if near is None else near.block(sl)


def assemble_operator(model: Model, near_ratio: float, dtype=np.float64, near: NearPairs | None = None,
                      correction=None, keep: flux_operator.CellBlocks | None = None) -> np.ndarray:
    """The dense operator ``I - X F`` of equation (1), (n_dof, n_dof), C-ordered, in
    ``dtype`` (computed in float64, rounded as each block is stored). ``near``: the
    collocation points' :class:`NearPairs`, if already known; ``correction``: a sparse
    (n_dof, n_dof) term added to it (the magnet couplings averaged over the sheet
    triangles, :mod:`vehiclemag.field.magnet_averaging`); the thin solids' cells' averaged
    couplings (:func:`with_cell_averaging`) are added to it. ``keep``: with the flux sheet
    element, a :class:`~vehiclemag.field.flux_operator.CellBlocks` to fill with its cell
    couplings in float64, for :func:`apply_operator` (ignored otherwise)."""
    correction = with_cell_averaging(model, near_ratio, correction)
    pts, blocks = collocation(model)  # blocks: (F, 2, 3) sheet maps, (C, 3, 3) cell maps
    near = collocation_near_pairs(model, near_ratio) if near is None else near
    if model.sheet_element == "flux":
        A = flux_operator.assemble(model, near_ratio, near,
                                   lambda p, nb: field_matrix(p, model, near_ratio, nb), _chunks, parallel,
                                   parallel_in_order, dtype, keep=keep)
    elif model.sheet_element != "uniform":
        A = tested_operator.assemble(model, pts, lambda sl: field_matrix(pts[sl], model, near_ratio, _block(near, sl)),
                                     _chunks, parallel_in_order, dtype)
    else:
        A = _assemble_uniform(model, near_ratio, pts, blocks, near, dtype)
    if correction is not None:
        c = correction.tocoo()
        A[c.row, c.col] += c.data.astype(dtype)
    return A


def _assemble_uniform(model: Model, near_ratio: float, pts, blocks, near, dtype) -> np.ndarray:
    """``I - X F`` for the uniform sheet element and the cells (rows = element maps times field blocks)."""
    n = model.n_dof
    A = np.empty((n, n), dtype=dtype)
    n_sheets = len(model.sheets)

    def fill(sl):
        Fm = field_matrix(pts[sl], model, near_ratio, _block(near, sl))  # (m, 3, n)
        # rows of each element = its (q, 3) map times its (3, n) field block: one batched
        # matrix product per element kind, straight into the element's rows
        for lo, hi, Xk, q, r_first in (
            (sl.start, min(sl.stop, n_sheets), blocks[0] if n_sheets else None, 2, 0),
            (max(sl.start, n_sheets), sl.stop, blocks[-1] if len(model.cells) else None, 3, 2 * n_sheets),
        ):
            if hi <= lo:
                continue
            e0 = lo - (0 if q == 2 else n_sheets)
            rows = np.matmul(Xk[e0 : e0 + hi - lo], Fm[lo - sl.start : hi - sl.start])  # (k, q, n)
            r0 = r_first + q * e0
            A[r0 : r0 + q * (hi - lo)] = -rows.reshape(-1, n)

    parallel(fill, _chunks(len(pts), n // 3 + 1))
    A[np.arange(n), np.arange(n)] += 1.0
    return A


def with_cell_averaging(model: Model, near_ratio: float, correction=None):
    """``correction`` plus the averaged couplings of the cells flagged ``Cells.averaged``
    (:mod:`vehiclemag.field.cell_averaging`, memoized on the model), or either alone."""
    cells = cell_average_correction(model, near_ratio)
    if cells is None:
        return correction
    return cells if correction is None else correction + cells


def _point_blocks(n_points: int, n_cells: int, blocks: int = 8):
    """At least ``blocks`` ranges of points, each small enough that its (points x cells)
    near-pair mask stays under ~4 MB."""
    step = max(1, min(-(-n_points // blocks), 4_000_000 // max(n_cells, 1)))
    return [slice(s, min(n_points, s + step)) for s in range(0, n_points, step)]


def field_of(points_m, model: Model, near_ratio: float, x, near: NearPairs | None = None) -> np.ndarray:
    """:func:`polarization_field` over blocks of points on a thread per core (the sources,
    edge charges and cell polarizations, computed once for all blocks)."""
    pts = np.atleast_2d(np.asarray(points_m, dtype=float))
    sources = _sources(model, x)
    out = np.empty((len(pts), 3, sources[2]))

    def fill(sl):
        out[sl] = _sources_field(pts[sl], model, near_ratio, *sources, _block(near, sl))

    parallel(fill, _point_blocks(len(pts), len(model.cells)))
    return out


def apply_operator(model: Model, near_ratio: float, x, near: NearPairs | None = None,
                   correction=None, blocks: flux_operator.CellBlocks | None = None) -> np.ndarray:
    """``(I - X F) x`` for x (n_dof, k), float64, without the matrix: the field of the
    polarizations ``x`` at every collocation point through the compiled kernels (what
    the mixed-precision refinement needs in float64, at a quarter of the float32 LU's
    memory instead of the float64 matrix's twice); ``correction`` as in
    :func:`assemble_operator` (with the cells' averaged couplings added to it); ``blocks``: the
    flux element's cell couplings kept by :func:`assemble_operator`."""
    correction = with_cell_averaging(model, near_ratio, correction)
    x = np.asarray(x, dtype=float)
    if model.sheet_element == "flux":
        near = collocation_near_pairs(model, near_ratio) if near is None else near
        out = flux_operator.apply(model, near_ratio, x, near, lambda p, xx, nb: field_of(p, model, near_ratio, xx, nb),
                                  parallel, blocks)
    else:
        pts, _ = collocation(model)
        f = field_of(pts, model, near_ratio, x, near)  # (M, 3, k)
        if model.sheet_element != "uniform":
            out = tested_operator.apply(model, x, f)
        else:
            out = x - np.einsum("ri,rik->rk", response_rows(model), f[element_of_dof(model)])
    if correction is not None:
        out += correction @ x
    return out


def parallel_in_order(func, items, commit) -> None:
    """Run ``func`` over ``items`` on a thread per core (BLAS held to one thread, see
    :func:`parallel`) and hand each result to ``commit`` on this thread in the items' order:
    for blocks that add into rows other blocks share, so the sums run in one order and the
    same inputs give the same bits whichever thread finishes first (under a lock, the float32
    operator's rounding had followed the threads' timing). At most two results per thread
    wait to be committed."""
    items = list(items)
    workers = min(len(items), os.cpu_count() or 1)
    if workers <= 1:
        for it in items:
            commit(func(it))
        return
    with blas_threads(1), ThreadPoolExecutor(max_workers=workers) as pool:
        pending = deque()
        for it in items:
            pending.append(pool.submit(func, it))
            if len(pending) > 2 * workers:
                commit(pending.popleft().result())
        while pending:
            commit(pending.popleft().result())


def parallel(func, items) -> None:
    """Run ``func`` over ``items`` on a thread per core: the work is numpy on large
    arrays, which releases the GIL, and every item writes its own rows. BLAS is held to
    one thread meanwhile: its own threads on top of these oversubscribe the cores (the
    hatchback assembly took 25 s that way, 15 s without)."""
    parallel_in_order(func, items, lambda _result: None)


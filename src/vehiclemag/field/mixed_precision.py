"""Equation (1) solved to float64 accuracy from a float32 LU: mixed-precision iterative refinement.

As LAPACK's ``dsgesv``: the operator (:mod:`vehiclemag.field.operator`) assembled in
float32 and LU-factored in place (:mod:`vehiclemag.field.dense_lu`), then refined with
float64 residuals computed without the matrix, column by column, or for the columns only
ever used in random combinations (the steel parts' unit remanence) on seeded random
combinations of them (probes); a refinement that does not converge falls back to the
float64 operator.
"""

from __future__ import annotations

import numpy as np

from vehiclemag.field.dense_lu import lu_factor_in_place, lu_solve_transposed
from vehiclemag.field.discretize import Discretization
from vehiclemag.field.elements import Model
from vehiclemag.field.flux_operator import CellBlocks
from vehiclemag.field.magnet_averaging import magnet_average_correction
from vehiclemag.field.operator import apply_operator, assemble_operator, collocation_near_pairs


#: relative residual at which the mixed-precision refinement stops (float64 round-off level)
REFINE_TOL = 1e-12
REFINE_MAX_ITER = 10
#: relative residual of a car's remanence right-hand side (a combination of the steel parts'
#: unit remanence columns). The float32 LU alone leaves 2e-6 (hatchback), 1e-5 (sedan) and 1e-4 (EV, its
#: worst column); at the EV's 1e-4 the field of car 0 at its mounts (18-68 uT) differs from
#: the refined one by at most 2.5 nT. 3e-4 bounds that to ~10 nT, far below a phone
#: magnetometer's noise (>= 0.1 uT) and the spread of the remanence draw itself.
REFINE_TOL_PART_REMANENCE = 3e-4
#: random cars whose residual stands for the part columns' (see :func:`solve_operator`)
PART_PROBES = 8


def solve_operator(model: Model, near_ratio: float, rhs: np.ndarray,
                   average_ratio: float = Discretization.magnet_average_ratio, tol=None,
                   probed=None) -> np.ndarray:
    """Solve equation (1), ``(I - X F) x = rhs`` (rhs (n, k)), to float64 accuracy, with
    the sheets' couplings to magnets within ``average_ratio`` triangle sizes averaged over
    the triangles (:mod:`vehiclemag.field.magnet_averaging`; 0: centroid collocation).

    Mixed precision (as LAPACK's ``dsgesv``): the operator assembled in float32 and
    LU-factored in place (half the time and memory traffic of a float64 LU, which
    dominates a vehicle solve), then iterative refinement with float64 residuals,
    ``x += LU32⁻¹ (rhs − A x)``, ``A x`` computed without the matrix
    (:func:`~vehiclemag.field.operator.apply_operator`), until the residual is below
    ``REFINE_TOL`` relative; each step gains ``~cond(A) · 6e-8``. Peak memory is the float32
    matrix, 4 bytes per entry. If the refinement does not converge in ``REFINE_MAX_ITER`` steps (cond(A)
    near 1e7) the float64 operator is assembled and LU-factored instead. ``tol``: the relative
    residual per column (default ``REFINE_TOL``); a column stops being refined once it meets it.

    ``probed`` (bool per column): columns that are only ever used in random combinations (the
    steel parts' unit remanence columns, combined by a car's draw). Their residuals are
    checked on :data:`PART_PROBES` seeded Gaussian combinations (random cars) instead of
    column by column: each residual costs a matrix-free product whose price grows with the
    number of columns, and these are ~3 per steel part (200 of the hatchback's 206). Every
    probe must meet the strictest ``tol`` of the probed columns; if one does not, the probed
    columns are refined column by column like the others."""
    rhs = np.asarray(rhs, float)
    tol = REFINE_TOL if tol is None else tol
    vec = rhs.ndim == 1
    b = rhs[:, None] if vec else rhs
    # A is C-ordered, so A.T is a Fortran-ordered view LAPACK factors in place;
    # A x = b is solved as (A^T)^T x = b (trans=1)
    near = collocation_near_pairs(model, near_ratio)  # once, for the assembly and every residual
    correction = magnet_average_correction(model, near_ratio, average_ratio)
    # the flux element's cell couplings kept in float64 for the residuals (flux_operator.CellBlocks)
    blocks = CellBlocks() if model.sheet_element == "flux" and len(model.cells) else None
    a32 = assemble_operator(model, near_ratio, dtype=np.float32, near=near, correction=correction, keep=blocks)
    lu32 = lu_factor_in_place(a32.T)
    del a32

    def solve32(r):
        return lu_solve_transposed(lu32, r.astype(np.float32)).astype(float)

    x = solve32(b)
    norm_b = np.maximum(np.linalg.norm(b, axis=0), np.finfo(float).tiny)
    tol = np.broadcast_to(np.asarray(tol, float), norm_b.shape)
    probed = np.zeros(b.shape[1], bool) if probed is None else np.asarray(probed, bool)
    active = np.arange(b.shape[1])  # columns still refined: each residual costs a matrix-free product
    if probed.any() and _probes_pass(model, near_ratio, b[:, probed], x[:, probed], tol[probed].min(), near,
                                     correction, blocks):
        active = active[~probed]
        if not len(active):
            return x[:, 0] if vec else x
    for _ in range(REFINE_MAX_ITER):
        r = b[:, active] - apply_operator(model, near_ratio, x[:, active], near, correction, blocks)
        done = np.linalg.norm(r, axis=0) <= tol[active] * norm_b[active]
        if done.all():
            return x[:, 0] if vec else x
        active, r = active[~done], r[:, ~done]
        x[:, active] += solve32(r)
    lu32 = blocks = None  # free them before the float64 operator
    a64 = assemble_operator(model, near_ratio, near=near, correction=correction)
    lu = lu_factor_in_place(a64.T)
    x = lu_solve_transposed(lu, b)
    return x[:, 0] if vec else x


def _probes_pass(model: Model, near_ratio: float, b, x, tol: float, near, correction, blocks=None) -> bool:
    """Whether :data:`PART_PROBES` seeded Gaussian combinations ``w`` of the columns of ``x``
    all have ``|b w - A x w| <= tol |b w|`` (same columns, same probes: same answer)."""
    w = np.random.default_rng(0).standard_normal((b.shape[1], PART_PROBES))
    bw = b @ w
    r = bw - apply_operator(model, near_ratio, x @ w, near, correction, blocks)
    return bool((np.linalg.norm(r, axis=0) <= tol * np.linalg.norm(bw, axis=0)).all())


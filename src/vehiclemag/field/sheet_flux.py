"""The flux sheet element: the sheet's magnetic flux across each edge as the unknown.

Why: a thin permeable sheet carries flux along itself; where it folds (a tube meshed with
flat triangles, a panel's crease) the flux that leaves one triangle through an edge must
enter the next. The uniform and linear elements (:mod:`vehiclemag.field.sheet`,
:mod:`vehiclemag.field.sheet_linear`) carry a polarization vector per triangle or per vertex,
and across a fold its two projections leave line charges on the edge (second order in the
fold angle, amplified by ``chi t / 2R`` where the sheet shields strongly). Here the unknowns
are the fluxes themselves: the sheet magnetization ``Q = t M`` [A] is a sum of
Rao-Wilton-Glisson (lowest-order Raviart-Thomas) functions, one per interior edge,

    f = (l / 2A+) (r - p+)  on the triangle T+,   f = (l / 2A-) (p- - r)  on T-

(``l`` the edge's length, ``p+-`` the corners opposite it), whose flux across the edge is
continuous whatever the fold angle and zero across every other edge. So there are no line
charges at folds: only a uniform surface charge ``rho = -div_s Q`` on each triangle
(``div f = +-l/A``). A free edge has a function of its own, ``T+`` alone, whose flux leaves the
sheet through the edge's face, the rectangle the edge sweeps through the thickness ``t``, as a
uniform charge on it: the real edge face of a plate. Without it (``edge_faces=False``) a free
edge carries no flux, the thin-sheet limit, which leaves that charge out (a 2 %-thick plate's
in-plane moment 5 % low). A junction of k triangles on one edge carries k - 1 functions (each
further triangle paired with the first), so the flux into it sums to zero.

The equation ``M = M_r + chi H`` (``H = H_ext - grad phi``, ``phi`` the potential of the
charges) is tested with the same functions (Galerkin), and integrating ``f . grad phi`` by
parts leaves only the potential:

    sum_n [ ∫ f_m . W f_n / t dS  +  (1/4 pi) ∫∫ div f_m  div f_n / |r - r'| dS dS' ] a_n
        = ∫ f_m . (H_ext + W M_r) dS,

``W = E (E^T chi E)^-1 E^T`` the inverse tangential susceptibility (``E`` the triangle's
in-plane basis). The matrix is symmetric and positive definite (the sheet's energy), and
nothing in it is singular: the inner integral is the closed-form potential of a uniform
triangle (:mod:`vehiclemag.field.sheet_flux_kernel`), continuous everywhere, integrated over
the testing triangle by a degree-2 rule, a degree-5 one on ``n x n`` sub-triangles for the
triangle itself and its near neighbours (:data:`RULES`), and a quadrupole beyond ten triangle
sizes. The functions are those of S. M. Rao, D. R. Wilton and A. W. Glisson (IEEE Trans.
Antennas Propag. 30, 409 (1982)) for surface currents, here for a sheet's magnetization; thin
magnetic sheets of ships' hulls are modelled by integral formulations of the same kind (e.g. Y.
Vuillermet, O. Chadebec, J.-L. Coulomb et al., IEEE Trans. Magn. 44, 1054 (2008), a scalar
potential and a magnetization formulation compared).

Units in the coupled solve (:mod:`vehiclemag.field.flux_operator`): the unknown of edge ``n``
is ``y_n = s_n mu0 a_n`` with ``s_n`` the square root of the matrix's diagonal, so that the
sheets' block has a unit diagonal like the cells' ``I - X F``, and the right-hand side of a
field ``B`` [T] is ``∫ f_m . B dS / s_m``. The meshes must be conforming (an edge two triangles
do not share stops the flux): :func:`vehiclemag.field.sheet_meshing.conforming` makes them so.

What it reaches (``benchmarks/bench_sheet_element.py --elements flux``,
``results_sheet_element_flux.json``; ``tests/test_sheet_flux.py``): a long tube's centre (R 50 mm,
1.5 mm) at 12 / 24 / 48 triangles around within +0.06 / +0.29 / +0.21 % of the sheet limit at
mu_r 300 and -3.0 / -0.08 / +0.18 % at mu_r 1000 (the others: up to -13 % at 24 around); a
spherical shell against its sheet limit at icospheres 2 / 3 / 4, -0.46 / -0.12 / -0.03 % (mu_r
300), -0.79 / -0.20 / -0.05 % (1000), second order; a 2 %-thick plate's in-plane moment within
0.7 % of the solid's at 156 unknowns. On the presets its b moves least under the shell and mount
gradings (2.2-2.4 %) but not under a finer patch near the mounts (8.5 %), and the elements disagree
there by up to 5 uT (docs/studies/mesh-refinement.md).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np
from scipy import sparse
from scipy.spatial import cKDTree

from vehiclemag.field.galerkin_block import galerkin_block
from vehiclemag.field.sheet_flux_kernel import charge_field, charge_kernels, galerkin_potentials, pair_potentials

#: outer rules of the potential's double integral, by how close the pair is: (base rule,
#: sub-triangles per side). The charges of an unknown sum to zero, so its couplings are
#: differences of potentials between neighbouring triangles, and a rule that does not
#: integrate a triangle's second moment exactly leaves an error of the coupling's own order
#: between triangles of different shape: every rule is at least of degree 2.
RULES = {"self": ("d5", 4), "touch": ("d5", 3), "near": ("d5", 1), "far": ("d2", 1)}
#: pairs closer than this many of the larger circumradius are "near"
NEAR_SIZES = 4.0
#: test rule of the right-hand side (base rule, sub-triangles per side): the applied fields
#: vary over a triangle near a magnet or a cell; degree 2 at three points
TEST_RULE = ("d2", 1)
#: base rules on a triangle (barycentric points, weights summing to 1): degree 2, 3 points
#: (Strang and Fix), and degree 5, 7 points (D. A. Dunavant, Int. J. Numer. Methods Eng. 21,
#: 1129 (1985))
_A1, _B1, _A2, _B2 = 0.059715871789770, 0.470142064105115, 0.797426985353087, 0.101286507323456
BASE_RULES = {
    "d2": (np.array([[2 / 3, 1 / 6, 1 / 6], [1 / 6, 2 / 3, 1 / 6], [1 / 6, 1 / 6, 2 / 3]]), np.full(3, 1 / 3)),
    "d5": (np.array([[1 / 3, 1 / 3, 1 / 3], [_A1, _B1, _B1], [_B1, _A1, _B1], [_B1, _B1, _A1],
                     [_A2, _B2, _B2], [_B2, _A2, _B2], [_B2, _B2, _A2]]),
           np.array([0.225] + [0.132394152788506] * 3 + [0.125939180544827] * 3)),
}
#: the three edge midpoints: exact for quadratics on a triangle
_MIDPOINTS = np.array([[0.5, 0.5, 0.0], [0.0, 0.5, 0.5], [0.5, 0.0, 0.5]])
_CENTROID = np.full((1, 3), 1.0 / 3.0)


@dataclass(frozen=True)
class FluxSheets:
    """The flux element on the triangles of a :class:`vehiclemag.field.elements.Sheets`.

    Unknowns: one per pair of triangles sharing an edge (:attr:`dof_face`,
    :attr:`dof_corner`: the two triangles, ``T+`` first, and the corner opposite the edge in
    each), and with ``edge_faces`` (the default) one per free edge, whose flux leaves the sheet
    through the edge's face (``T-`` is -1 and the charge sits on the rectangle the edge sweeps
    through the thickness, :attr:`strips`); scaled as in the module docstring. Without
    ``edge_faces`` a free edge carries no flux: the thin-sheet limit, which leaves out the
    edge faces' charge (a 2 %-thick plate's in-plane moment 5 % low, within 0.1 % with them).
    The interface is the one :mod:`vehiclemag.field.flux_operator` uses."""

    sheets: object
    edge_faces: bool = True

    def __len__(self) -> int:
        return len(self.sheets)

    # -- topology -------------------------------------------------------------------------
    @cached_property
    def _dofs(self) -> tuple[np.ndarray, np.ndarray]:
        sh = self.sheets
        # edge k of a face runs from corner k to k + 1; slot 3 f + k
        directed = np.stack([sh.faces, np.roll(sh.faces, -1, axis=1)], axis=2).reshape(-1, 2)
        key = np.sort(directed, axis=1)
        order = np.lexsort((key[:, 1], key[:, 0]))
        ks = key[order]
        new = np.ones(len(ks), bool)
        new[1:] = np.any(ks[1:] != ks[:-1], axis=1)
        head = order[np.flatnonzero(new)[np.cumsum(new) - 1]]
        mate = order[~new]  # every further triangle of an edge pairs with the edge's first
        lone = np.ones(len(ks), bool)
        lone[:-1] = new[1:]
        lone &= new  # an edge only one triangle has: a free edge
        free = order[lone] if self.edge_faces else order[:0]
        head = np.concatenate([head[~new], free])
        mate = np.concatenate([mate, np.full(len(free), -1)])
        face = np.stack([head // 3, np.where(mate >= 0, mate // 3, -1)], axis=1)
        edge = np.stack([head % 3, np.where(mate >= 0, mate % 3, -1)], axis=1)
        return face, edge

    @cached_property
    def strips(self) -> tuple[np.ndarray, np.ndarray]:
        """(dofs (S,), triangles (2 S, 3, 3)): with ``edge_faces``, the free edges' unknowns
        and the two triangles of each one's edge face, the rectangle the edge sweeps through
        the sheet's thickness (its charge is the flux leaving the sheet there)."""
        dofs = np.flatnonzero(self._dofs[0][:, 1] < 0)
        v = self.sheets.triangles_m
        f, k = self._dofs[0][dofs, 0], self._dofs[1][dofs, 0]
        a, b = v[f, k], v[f, (k + 1) % 3]
        h = 0.5 * self.sheets.thickness_m[f, None] * self.sheets.normal[f]
        lo_a, lo_b, hi_a, hi_b = a - h, b - h, a + h, b + h
        tri = np.stack([np.stack([lo_a, lo_b, hi_b], axis=1), np.stack([lo_a, hi_b, hi_a], axis=1)], axis=1)
        return dofs, tri.reshape(-1, 3, 3)

    @cached_property
    def carriers(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """(triangles (C, 3, 3), unit normals (C, 3), areas (C,), corner ids (C, 3)): the
        triangles that carry charge, the sheets' then the edge faces' (corner ids -1 beyond the
        edge's two vertices, for telling touching pairs)."""
        sh = self.sheets
        dofs, st = self.strips
        tri = np.concatenate([sh.triangles_m, st])
        cr = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
        area = 0.5 * np.linalg.norm(cr, axis=1)
        f, k = self._dofs[0][dofs, 0], self._dofs[1][dofs, 0]
        ends = np.stack([sh.faces[f, k], sh.faces[f, (k + 1) % 3], np.full(len(dofs), -1)], axis=1)
        ids = np.concatenate([sh.faces, np.repeat(ends, 2, axis=0)])
        return tri, cr / (2 * area[:, None]), area, ids

    @property
    def dof_face(self) -> np.ndarray:
        """(n, 2): the triangles ``T+`` and ``T-`` of each unknown."""
        return self._dofs[0]

    @property
    def dof_corner(self) -> np.ndarray:
        """(n, 2): the corner opposite the unknown's edge in ``T+`` and ``T-``."""
        return (self._dofs[1] + 2) % 3

    @property
    def n_dof(self) -> int:
        return len(self._dofs[0])

    @cached_property
    def dof_component(self) -> np.ndarray:
        return self.sheets.component[self.dof_face[:, 0]]

    @cached_property
    def edge_length_m(self) -> np.ndarray:
        v = self.sheets.triangles_m
        f, k = self.dof_face[:, 0], self._dofs[1][:, 0]
        return np.linalg.norm(v[f, (k + 1) % 3] - v[f, k], axis=1)

    @cached_property
    def divergence(self) -> sparse.csr_matrix:
        """Sparse (n, C): ``div_s f_n`` [1/m] on each charge carrier (+l/A on T+, -l/A on
        T-; on a free edge's face, -1/t: the flux l spread over its l t)."""
        A = self.sheets.area_m2
        l = self.edge_length_m
        f = self.dof_face
        n = np.arange(self.n_dof)
        inner = f[:, 1] >= 0
        rows = [n, n[inner]]
        cols = [f[:, 0], f[inner, 1]]
        vals = [l / A[f[:, 0]], -l[inner] / A[f[inner, 1]]]
        dofs, _ = self.strips
        if len(dofs):
            F = len(self)
            t = self.sheets.thickness_m[f[dofs, 0]]
            for j in (0, 1):
                rows.append(dofs)
                cols.append(F + 2 * np.arange(len(dofs)) + j)
                vals.append(-1.0 / t)
        C = len(self.carriers[0])
        return sparse.csr_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
                                 shape=(self.n_dof, C))

    def values(self, bary) -> sparse.csr_matrix:
        """Sparse (3 F Q, n): the unscaled ``f_n`` at the points ``bary`` (Q, 3) of every
        triangle, row ``3 (Q f + q) + i`` for component i."""
        sh = self.sheets
        bary = np.atleast_2d(bary)
        Q = len(bary)
        v = sh.triangles_m
        pts = np.einsum("qc,fci->fqi", bary, v)
        rows, cols, vals = [], [], []
        corner = self.dof_corner
        for side, sign in ((0, 1.0), (1, -1.0)):
            on = np.flatnonzero(self.dof_face[:, side] >= 0)
            f, c = self.dof_face[on, side], corner[on, side]
            val = (sign * self.edge_length_m[on] / (2 * sh.area_m2[f]))[:, None, None] * (pts[f] - v[f, c][:, None, :])
            r = 3 * (Q * f[:, None, None] + np.arange(Q)[None, :, None]) + np.arange(3)[None, None, :]
            rows.append(r.reshape(-1))
            cols.append(np.broadcast_to(on[:, None, None], val.shape).reshape(-1))
            vals.append(val.reshape(-1))
        return sparse.csr_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
                                 shape=(3 * len(self) * Q, self.n_dof))

    @cached_property
    def centroid_values(self) -> sparse.csr_matrix:
        """:meth:`values` at the centroids (the right-hand side of each part's remanence and
        the triangles' mean polarization use it)."""
        return self.values(_CENTROID)

    # -- the matrix -----------------------------------------------------------------------
    @cached_property
    def inverse_susceptibility(self) -> np.ndarray:
        """(F, 3, 3): ``W = E (E^T chi E)^-1 E^T``."""
        sh = self.sheets
        E = sh.basis
        K = np.einsum("fiq,fij,fjr->fqr", E, sh.chi_body, E)
        det = K[:, 0, 0] * K[:, 1, 1] - K[:, 0, 1] * K[:, 1, 0]
        if np.any(~(det > 0)):
            bad = int(np.flatnonzero(~(det > 0))[0])
            raise ValueError(f"sheet triangle {bad}: the flux element needs a positive tangential susceptibility, "
                             f"got {K[bad].tolist()}")
        return np.einsum("fiq,fqr,fjr->fij", E, np.linalg.inv(K), E)

    @cached_property
    def mass_matrix(self) -> sparse.csr_matrix:
        """Sparse (n, n), unscaled: ``∫ f_m . W f_n / t dS`` [m] (edge midpoints, exact)."""
        sh = self.sheets
        V = self.values(_MIDPOINTS)
        w = (sh.area_m2 / (3.0 * sh.thickness_m))[:, None, None, None] * self.inverse_susceptibility[:, None]
        blocks = np.broadcast_to(w, (len(sh), 3, 3, 3)).reshape(-1, 3, 3)
        Wb = sparse.block_diag(list(blocks), format="csr")
        return (V.T @ Wb @ V).tocsr()

    @cached_property
    def potential_matrix(self) -> np.ndarray:
        """(C, C): ``(1/4 pi) ∫_T ∫_T' 1 / |r - r'| dS dS'`` [m^3] of the charge carriers,
        symmetrized; an edge face's own rectangle in closed form."""
        tri, nrm, A, fv = self.carriers
        c = tri.mean(axis=1)
        F = len(tri)
        size = np.sqrt(np.max(np.sum((tri - c[:, None]) ** 2, axis=2), axis=1))
        bary, w = composite_rule(*RULES["far"])
        Q = len(bary)
        pts = np.matmul(bary, tri).reshape(-1, 3)  # (F, Q, 3): a matmul, several times einsum's speed
        out = galerkin_potentials(pts, (A[:, None] * w[None, :]).reshape(-1), np.repeat(np.arange(F), Q), tri, nrm, F,
                                  upper=True)
        step = max(1, 4_000_000 // max(F, 1))
        for lo in range(0, F, step):  # the lower triangle from the upper, a block of rows at a time
            hi = min(F, lo + step)
            out[lo:hi, :lo] = out[:lo, lo:hi].T
            square = out[lo:hi, lo:hi]
            out[lo:hi, lo:hi] = np.triu(square) + np.triu(square, 1).T
        tree = cKDTree(c)
        pairs = tree.query_pairs(NEAR_SIZES * size.max(), output_type="ndarray")
        d = np.linalg.norm(c[pairs[:, 0]] - c[pairs[:, 1]], axis=1)
        pairs = pairs[d < NEAR_SIZES * np.maximum(size[pairs[:, 0]], size[pairs[:, 1]])]
        touch = np.any((fv[pairs[:, 0], :, None] == fv[pairs[:, 1], None, :]) & (fv[pairs[:, 0], :, None] >= 0),
                       axis=(1, 2))  # a corner shared
        for name, p in (("near", pairs[~touch]), ("touch", pairs[touch]), ("self", np.column_stack([np.arange(F)] * 2))):
            if not len(p):
                continue
            bary, w = composite_rule(*RULES[name])
            Q = len(bary)
            step = max(1, 1_000_000 // Q)
            for lo in range(0, len(p), step):
                blk = p[lo: lo + step]
                # both ways round (outer a, inner b and outer b, inner a), averaged: symmetric
                v = 0.0
                for a, b in ((blk[:, 0], blk[:, 1]), (blk[:, 1], blk[:, 0])):
                    pts = np.matmul(bary, tri[a]).reshape(-1, 3)
                    v = v + pair_potentials(pts, w, A[a], tri[b], nrm[b])
                out[blk[:, 0], blk[:, 1]] = out[blk[:, 1], blk[:, 0]] = v / 2
        dofs, _ = self.strips
        if len(dofs):
            # the rectangle l x t with itself: its two triangles carry the same density, so only
            # the block's sum counts; exact
            l = self.edge_length_m[dofs]
            t = self.sheets.thickness_m[self.dof_face[dofs, 0]]
            quarter = _rectangle_self_potential(l, t) / 4.0
            s0 = len(self) + 2 * np.arange(len(dofs))
            for i in (0, 1):
                for j in (0, 1):
                    out[s0 + i, s0 + j] = quarter
        out *= 1.0 / (4.0 * np.pi)
        return out

    @cached_property
    def scale(self) -> np.ndarray:
        """(n,): ``s_n``, the square root of the unscaled matrix's diagonal [m^0.5]."""
        P = self.potential_matrix
        D = self.divergence.tocsr()
        k = np.empty(self.n_dof)
        for n in range(self.n_dof):
            lo, hi = D.indptr[n], D.indptr[n + 1]
            cols, d = D.indices[lo:hi], D.data[lo:hi]
            k[n] = d @ P[np.ix_(cols, cols)] @ d
        return np.sqrt(self.mass_matrix.diagonal() + k)

    def operator_block(self, dtype=np.float64, out: np.ndarray | None = None) -> np.ndarray:
        """(n, n): the scaled matrix ``S^-1 (G + D P D^T) S^-1`` (unit diagonal), in ``dtype``
        or into ``out`` (:func:`vehiclemag.field.galerkin_block.galerkin_block`)."""
        return galerkin_block(self.divergence, self.potential_matrix, self.mass_matrix, self.scale, dtype, out)

    def apply_block(self, y) -> np.ndarray:
        """``S^-1 (G + D P D^T) S^-1 y`` for y (n, k), float64, without the (n, n) matrix."""
        inv = 1.0 / self.scale
        x = np.asarray(y, float) * inv[:, None]
        D = self.divergence
        out = self.mass_matrix @ x + D @ (self.potential_matrix @ (D.T @ x))
        return out * inv[:, None]

    # -- the interface of tested sheet elements ---------------------------------------------
    @cached_property
    def test_points(self) -> np.ndarray:
        """(F Q, 3): where the applied fields are sampled (:data:`TEST_RULE`)."""
        bary, _ = composite_rule(*TEST_RULE)
        return np.einsum("qc,fci->fqi", bary, self.sheets.triangles_m).reshape(-1, 3)

    @cached_property
    def operator_test(self) -> sparse.csr_matrix:
        """Sparse (n, 3 F Q): ``∫ f_m . B dS / s_m`` from a field at :attr:`test_points`."""
        bary, wq = composite_rule(*TEST_RULE)
        Q = len(bary)
        w = (self.sheets.area_m2[:, None, None] * wq[None, :, None] * np.ones(3)).reshape(-1)  # rows (f, q, i)
        return (sparse.diags(1.0 / self.scale) @ (sparse.diags(w) @ self.values(bary)).T).tocsr()

    def tested_polarization(self, per_face) -> np.ndarray:
        """(n, k): the right-hand side ``∫ f_m . W J dS / s_m`` of a polarization [T] per
        triangle (F, 3, k) (a remanence: its tangential part acts)."""
        J = np.asarray(per_face, float)
        WJ = np.einsum("fij,fjk->fik", self.inverse_susceptibility, J) * self.sheets.area_m2[:, None, None]
        V = self.centroid_values  # f at the centroid: exact for the linear f times a constant
        return (V.T @ WJ.reshape(-1, J.shape[2])) / self.scale[:, None]

    def sources(self, y) -> np.ndarray:
        """(C, k): the surface charge ``-div_s (mu0 Q)`` [T] of each charge carrier for unknowns y (n, k)."""
        y = np.asarray(y, float)
        return -(self.divergence.T @ (y / self.scale[:, None]))

    def add_field(self, points, charge, out) -> None:
        """Add to ``out`` (P, 3, k) the field ``mu0 H`` [T] of the surface charges (F, k)."""
        acc = np.zeros(out.shape)
        tri, nrm, _, _ = self.carriers
        charge_field(points, tri, nrm, charge, acc)
        out += acc

    def field_matrix(self, points, out, col0: int = 0) -> None:
        """Write ``mu0 H`` at points (P, 3) per unit of each unknown into ``out[:, :, col0:]``."""
        pts = np.atleast_2d(np.asarray(points, float))
        C = (-(self.divergence.T) @ sparse.diags(1.0 / self.scale)).tocsc()  # (carriers, n)
        tri, nrm, _, _ = self.carriers
        step = max(1, 4_000_000 // max(3 * len(tri), 1))
        for lo in range(0, len(pts), step):
            sl = slice(lo, min(len(pts), lo + step))
            Kf = charge_kernels(pts[sl], tri, nrm)  # (m, 3, carriers)
            m = Kf.shape[0]
            out[sl, :, col0: col0 + self.n_dof] = (C.T @ Kf.reshape(-1, len(tri)).T).T.reshape(m, 3, self.n_dof)

    def face_polarization(self, y) -> np.ndarray:
        """(F, 3, k): the mean polarization ``mu0 Q / t`` [T] of each triangle (its centroid value)."""
        y = np.asarray(y, float)
        k = y.shape[1]
        x = y / self.scale[:, None]
        J = (self.centroid_values @ x).reshape(len(self), 3, k)
        return J / self.sheets.thickness_m[:, None, None]

    # -- alone in a uniform field (comparisons on shells with exact solutions) -----------------
    def solve_uniform(self, b_ext_T) -> np.ndarray:
        """The unknowns (n,) of the sheets alone in the uniform field ``b_ext_T`` (3,) [T]."""
        from scipy import linalg

        b = np.broadcast_to(np.asarray(b_ext_T, float), self.test_points.shape)
        return linalg.solve(self.operator_block(), self.operator_test @ b.reshape(-1), assume_a="pos")

    def moment(self, y) -> np.ndarray:
        """(3,): ``mu0 m = ∫ J dV`` [T m^3] of the unknowns y (n,) (divide by mu0 for A m^2)."""
        J = self.face_polarization(np.asarray(y, float)[:, None])[:, :, 0]
        return (J * self.sheets.volume_m3[:, None]).sum(axis=0)

    def field(self, y, points) -> np.ndarray:
        """(P, 3): ``mu0 H`` [T] at points off the sheets of the unknowns y (n,)."""
        pts = np.atleast_2d(np.asarray(points, float))
        out = np.zeros((len(pts), 3, 1))
        self.add_field(pts, self.sources(np.asarray(y, float)[:, None]), out)
        return out[:, :, 0]


def composite_rule(base: str, n: int) -> tuple[np.ndarray, np.ndarray]:
    """(bary (Q, 3), weights (Q,) summing to 1): :data:`BASE_RULES` ``base`` on each of the n²
    congruent sub-triangles of a triangle."""
    b, w = BASE_RULES[base]
    corners = []
    for i in range(n):
        for j in range(n - i):
            corners.append([(i, j), (i + 1, j), (i, j + 1)])
            if i + j < n - 1:
                corners.append([(i + 1, j), (i + 1, j + 1), (i, j + 1)])
    pts = []
    for tri in corners:
        c = np.array([[x / n, y / n, 1 - (x + y) / n] for x, y in tri])  # (3 corners, 3 bary)
        pts.append(b @ c)
    return np.concatenate(pts), np.tile(w, len(corners)) / len(corners)


def _rectangle_self_potential(a, b) -> np.ndarray:
    """``∫∫ 1 / |r - r'| dS dS'`` over a rectangle a x b with itself [m^3]:
    ``(2/3)(a^3 + b^3 - d^3) + 2 a^2 b ln((b + d)/a) + 2 a b^2 ln((a + d)/b)``, ``d`` its
    diagonal (for a unit square ``4 (ln(1 + sqrt 2) - (sqrt 2 - 1)/3)``)."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    d = np.hypot(a, b)
    return (2.0 / 3.0) * (a**3 + b**3 - d**3) + 2 * a * a * b * np.log((b + d) / a) + 2 * a * b * b * np.log((a + d) / b)

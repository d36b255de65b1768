"""The elements of the discretized vehicle: sheet triangles, rectangular cells, and the Model that holds them.

:func:`vehiclemag.field.discretize.discretize` builds them; every other module of the
magnetostatics reads them: the unknowns they carry (2 per uniform sheet triangle, or per
vertex of the linear sheet element; 3 per cell), their geometry and response maps, and
what a cached solution stores of them (``as_arrays``). All data are in the body frame [m, T].
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np
from scipy import sparse

from vehiclemag.field.cell_overlaps import OverlapReport


#: the sheet elements :class:`~vehiclemag.field.discretize.Discretization` offers; the linear
#: ones' (test rule, mass)
SHEET_ELEMENTS = ("uniform", "linear", "linear_galerkin", "flux")
LINEAR_SHEET_TESTS = {"linear": (1, "lumped"), "linear_galerkin": (9, "consistent")}


@dataclass(frozen=True)
class Cells:
    """Uniformly polarized rectangular cells, body frame.

    center_m (n, 3); dims_m (n, 3) side lengths along the cell axes;
    axes (n, 3, 3) body-from-cell rotation matrices (columns = cell axes);
    chi_body (n, 3, 3) susceptibility tensor in the body frame;
    remanence_body_T (n, 3) remanent polarization; component (n,) index into
    ``component_names``; ``averaged`` (n,) bool: the cell answers the field averaged over
    it instead of the field at its centre (the cells of thin solids,
    :mod:`vehiclemag.field.cell_averaging`; None: none does).
    """

    center_m: np.ndarray
    dims_m: np.ndarray
    axes: np.ndarray
    chi_body: np.ndarray
    remanence_body_T: np.ndarray
    component: np.ndarray
    component_names: tuple[str, ...]
    averaged: np.ndarray | None = None

    def __post_init__(self):
        flags = np.zeros(len(self.center_m), bool) if self.averaged is None else np.asarray(self.averaged, bool)
        if flags.shape != (len(self.center_m),):
            raise ValueError(f"Cells.averaged must be ({len(self.center_m)},), got {flags.shape}")
        object.__setattr__(self, "averaged", flags)

    def __len__(self) -> int:
        return len(self.center_m)

    @property
    def volume_m3(self) -> np.ndarray:
        return np.prod(self.dims_m, axis=1)

    def as_arrays(self) -> dict:
        return {
            "center_m": self.center_m, "dims_m": self.dims_m, "axes": self.axes,
            "chi_body": self.chi_body, "remanence_body_T": self.remanence_body_T,
            "component": self.component, "averaged": self.averaged,
        }


@dataclass(frozen=True)
class Sheets:
    """Triangles of the thin shells, body frame.

    vertices_m (V, 3) and faces (F, 3) the triangulated mid-surfaces (components
    share no vertices); thickness_m (F,); chi_body (F, 3, 3); remanence_body_T
    (F, 3) (its tangential part acts); component (F,) index into the model's
    component names. Derived: centroids, normals, the in-plane ``basis`` (F, 3, 2)
    the two unknowns of a triangle refer to, the unique edges and the sparse map
    from unknowns to edge line charges.
    """

    vertices_m: np.ndarray
    faces: np.ndarray
    thickness_m: np.ndarray
    chi_body: np.ndarray
    remanence_body_T: np.ndarray
    component: np.ndarray

    def __len__(self) -> int:
        return len(self.faces)

    @cached_property
    def triangles_m(self) -> np.ndarray:
        return self.vertices_m[self.faces]

    @cached_property
    def centroid_m(self) -> np.ndarray:
        return self.triangles_m.mean(axis=1)

    @cached_property
    def _cross(self) -> np.ndarray:
        v = self.triangles_m
        return np.cross(v[:, 1] - v[:, 0], v[:, 2] - v[:, 0])

    @cached_property
    def area_m2(self) -> np.ndarray:
        return 0.5 * np.linalg.norm(self._cross, axis=1)

    @cached_property
    def normal(self) -> np.ndarray:
        return self._cross / (2.0 * self.area_m2[:, None])

    @cached_property
    def basis(self) -> np.ndarray:
        v = self.triangles_m
        e1 = v[:, 1] - v[:, 0]
        e1 = e1 / np.linalg.norm(e1, axis=1, keepdims=True)
        return np.stack([e1, np.cross(self.normal, e1)], axis=2)

    @property
    def volume_m3(self) -> np.ndarray:
        return self.area_m2 * self.thickness_m

    @cached_property
    def response_map(self) -> np.ndarray:
        """(F, 2, 3): a triangle's two unknowns per unit field at it, ``E^T chi E E^T``
        (the tangential susceptibility; ``E`` the :attr:`basis`)."""
        E = self.basis
        K = np.einsum("fiq,fij,fjr->fqr", E, self.chi_body, E)
        return np.einsum("fqr,fir->fqi", K, E)

    @cached_property
    def edges(self) -> tuple[np.ndarray, np.ndarray]:
        """(unique edges (E, 2) vertex indices, face_edge (F, 3) edge of face edge k->k+1)."""
        directed = np.stack([self.faces, np.roll(self.faces, -1, axis=1)], axis=2).reshape(-1, 2)
        unique, inverse = np.unique(np.sort(directed, axis=1), axis=0, return_inverse=True)
        return unique, inverse.reshape(-1, 3)

    @cached_property
    def edge_weights(self) -> tuple[np.ndarray, np.ndarray]:
        """(face_edge (F, 3), w (F, 3, 2)): the line charge [T m] a unit of unknown ``q`` of
        face ``f`` puts on its edge ``face_edge[f, k]`` is ``w[f, k, q] = t J_q . nu_k``
        (``nu_k`` the outward in-plane normal of the edge k -> k+1)."""
        _, face_edge = self.edges
        v = self.triangles_m
        d = np.roll(v, -1, axis=1) - v
        d = d / np.linalg.norm(d, axis=2, keepdims=True)
        nu = np.cross(d, self.normal[:, None, :])  # (F, 3, 3)
        w = self.thickness_m[:, None, None] * np.einsum("fki,fiq->fkq", nu, self.basis)
        return face_edge, w

    @cached_property
    def charge_map(self) -> sparse.csr_matrix:
        """Sparse (E, 2F): line charge [T m] on each edge per unit of each unknown
        (:attr:`edge_weights`); the charges of a shared edge add."""
        face_edge, w = self.edge_weights
        F = len(self.faces)
        rows = np.repeat(face_edge.reshape(-1), 2)
        cols = (2 * np.arange(F)[:, None, None] + np.arange(2)[None, None, :]).repeat(3, axis=1)
        return sparse.csr_matrix(
            (w.reshape(-1), (rows, cols.reshape(-1))), shape=(len(self.edges[0]), 2 * F)
        )

    def as_arrays(self) -> dict:
        return {
            "vertices_m": self.vertices_m, "faces": self.faces, "thickness_m": self.thickness_m,
            "chi_body": self.chi_body, "remanence_body_T": self.remanence_body_T,
            "component": self.component,
        }


@dataclass(frozen=True)
class Model:
    """The discretized vehicle: sheet triangles (shells) and rectangular cells (solids);
    ``overlaps``: what removing overlaps between solids' cells changed (None when the
    model was rebuilt from a cache entry); ``sheet_element`` as in
    :class:`~vehiclemag.field.discretize.Discretization`, ``"uniform"`` whatever was asked
    when there are no sheets: without triangles every element is the same operator, and the
    uniform element's code is the one that handles cells alone."""

    sheets: Sheets
    cells: Cells
    component_names: tuple[str, ...]
    overlaps: OverlapReport | None = None
    sheet_element: str = "uniform"

    def __post_init__(self):
        if not len(self.sheets):
            object.__setattr__(self, "sheet_element", "uniform")

    @cached_property
    def sheet_basis(self):
        """The basis of the sheets when it is not one polarization per triangle: a
        :class:`vehiclemag.field.sheet_linear.LinearSheets` (``linear``, ``linear_galerkin``)
        or a :class:`vehiclemag.field.sheet_flux.FluxSheets` (``flux``)."""
        if self.sheet_element == "flux":
            from vehiclemag.field.sheet_flux import FluxSheets

            return FluxSheets(self.sheets)
        from vehiclemag.field.sheet_linear import LinearSheets

        if self.sheet_element not in LINEAR_SHEET_TESTS:
            raise ValueError(f"the model's sheets are {self.sheet_element!r} elements")
        return LinearSheets(self.sheets, *LINEAR_SHEET_TESTS[self.sheet_element])

    @property
    def n_sheet_dof(self) -> int:
        return self.sheet_basis.n_dof if self.sheet_element != "uniform" else 2 * len(self.sheets)

    @property
    def n_dof(self) -> int:
        return self.n_sheet_dof + 3 * len(self.cells)

    @cached_property
    def correction_memo(self) -> dict:
        """Sparse corrections of the operator computed from this model, by kind
        (:func:`vehiclemag.field.cell_averaging.cell_average_correction`)."""
        return {}

    @property
    def n_elements(self) -> int:
        return len(self.sheets) + len(self.cells)


def empty_cells(names):
    z = np.zeros((0, 3))
    return Cells(z, z, np.zeros((0, 3, 3)), np.zeros((0, 3, 3)), z, np.zeros(0, np.int32), names)

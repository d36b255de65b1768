"""The cell-averaged (Galerkin) coupling of rectangular cells (vehiclemag.field.cell_averaging)
against closed forms and brute force, and its place in the operator."""

from dataclasses import replace

import numpy as np
import pytest
import trimesh

from tests._vehicles import component, vehicle
from tests.test_thin_parts import aharoni_factor
from vehiclemag.field.cell_averaging import cell_average_correction, mutual_tensor
from vehiclemag.field.discretize import Discretization, discretize
from vehiclemag.field.kernel import pair_tensor
from vehiclemag.field.operator import apply_operator, assemble_operator


def test_self_term_is_aharonis_factor():
    """A prism averaged over itself: its magnetometric factors (Aharoni 1998), trace 1, 1/3
    for a cube, to 1e-12."""
    np.testing.assert_allclose(mutual_tensor([0, 0, 0], [1, 1, 1], [1, 1, 1])[0], np.eye(3) / 3, atol=1e-12)
    N = mutual_tensor([0, 0, 0], [0.02, 0.03, 0.001], [0.02, 0.03, 0.001])[0]
    a, b, c = 0.01, 0.015, 0.0005
    np.testing.assert_allclose(np.diag(N), [aharoni_factor(b, c, a), aharoni_factor(c, a, b),
                                            aharoni_factor(a, b, c)], rtol=1e-9)
    np.testing.assert_allclose(N - np.diag(np.diag(N)), 0, atol=1e-12)


def test_neighbour_against_brute_force_average():
    """A flat cell's field averaged over a neighbour of another shape, offset in all three
    axes: the closed form against the exact point field averaged on a 40^3 midpoint grid
    (which converges to it as 1/n^2: measured within 0.2 % of the largest entry)."""
    obs, src = np.array([0.02, 0.02, 0.002]), np.array([0.02, 0.013, 0.003])
    d = np.array([0.021, 0.005, 0.0005])
    pts = d + _grid(obs, 40)
    brute = pair_tensor(pts[None], src[None], np.eye(3)[None], np.inf)[0].mean(axis=0)
    exact = mutual_tensor(d, obs, src)[0]
    assert np.abs(exact - brute).max() < 2e-3 * np.abs(exact).max()


def _grid(dims, n):
    g = [((np.arange(n) + 0.5) / n - 0.5) * s for s in dims]
    return np.stack(np.meshgrid(*g, indexing="ij"), axis=-1).reshape(-1, 3)


def test_reciprocity():
    """V_obs N(obs <- src) = V_src N(src <- obs)^T (the Galerkin couplings are symmetric)."""
    obs, src, d = np.array([0.02, 0.01, 0.003]), np.array([0.01, 0.03, 0.002]), np.array([0.013, -0.007, 0.004])
    a = np.prod(obs) * mutual_tensor(d, obs, src)[0]
    b = np.prod(src) * mutual_tensor(-d, src, obs)[0]
    np.testing.assert_allclose(a, b.T, atol=1e-15)


def test_averaged_cells_in_the_operator():
    """With ``average_thin_cells`` a thin plate's cells are flagged, the sparse correction
    is on their rows only, and the matrix-free product equals the assembled operator's."""
    plate = trimesh.creation.box(extents=(0.2, 0.12, 0.004))
    veh = vehicle([component("plate", plate, mu_r=300.0),
                   component("block", trimesh.creation.box(extents=(0.3, 0.3, 0.3)), mu_r=100.0,
                             position=(0.0, 0.0, 0.3))])
    model = discretize(veh, Discretization(average_thin_cells=True))
    ce = model.cells
    assert ce.averaged[ce.component == 0].all() and not ce.averaged[ce.component == 1].any()
    C = cell_average_correction(model, 4.0).tocoo()
    flagged_rows = 3 * np.flatnonzero(ce.averaged)[:, None] + np.arange(3)
    assert np.isin(C.row, flagged_rows).all() and C.nnz > 0
    x = np.random.default_rng(0).normal(size=(model.n_dof, 2))
    np.testing.assert_allclose(apply_operator(model, 4.0, x), assemble_operator(model, 4.0) @ x, rtol=1e-9, atol=1e-9)
    plain = replace(model, cells=replace(ce, averaged=np.zeros(len(ce), bool)))
    assert cell_average_correction(plain, 4.0) is None


@pytest.mark.parametrize("element", ["uniform", "linear", "linear_galerkin"])
def test_averaged_cells_beside_either_sheet_element(element):
    """The cells' averaged couplings sit on the cells' rows after the sheets' unknowns of
    either sheet element, and the assembled operator carries them as the matrix-free product
    does (1e-9)."""
    shell = trimesh.creation.icosphere(subdivisions=1, radius=0.15)
    plate = trimesh.creation.box(extents=(0.2, 0.12, 0.004))
    veh = vehicle([component("shell", shell, kind="shell", mu_r=300.0, thickness_m=0.0015, position=(0.0, 0.0, 0.5)),
                   component("plate", plate, mu_r=300.0)])
    model = discretize(veh, Discretization(average_thin_cells=True, sheet_element=element))
    C = cell_average_correction(model, 4.0).tocoo()
    assert C.nnz > 0 and C.row.min() >= model.n_sheet_dof and C.col.min() >= model.n_sheet_dof
    x = np.random.default_rng(1).normal(size=(model.n_dof, 2))
    np.testing.assert_allclose(apply_operator(model, 4.0, x), assemble_operator(model, 4.0) @ x, rtol=1e-9, atol=1e-9)


def _corner_sums_numpy(d, obs, src):
    """The 64-corner sums of Newell's f and g written as whole-array numpy (pairwise sums)."""
    def asinh_ratio(a, b):
        ok = b > 0
        return np.where(ok, np.arcsinh(a / np.where(ok, b, 1.0)), 0.0)

    def atan_ratio(num, den):
        ok = den != 0
        return np.where(ok, np.arctan(num / np.where(ok, den, 1.0)), 0.0)

    def f(x, y, z):
        x2, y2, z2 = x * x, y * y, z * z
        R = np.sqrt(x2 + y2 + z2)
        return (0.5 * y * (z2 - x2) * asinh_ratio(y, np.sqrt(x2 + z2)) + 0.5 * z * (y2 - x2) * asinh_ratio(z, np.sqrt(x2 + y2))
                - x * y * z * atan_ratio(y * z, x * R) + (2.0 * x2 - y2 - z2) * R / 6.0)

    def g(x, y, z):
        x2, y2, z2 = x * x, y * y, z * z
        R = np.sqrt(x2 + y2 + z2)
        return (x * y * z * asinh_ratio(z, np.sqrt(x2 + y2)) + y / 6.0 * (3.0 * z2 - y2) * asinh_ratio(x, np.sqrt(y2 + z2))
                + x / 6.0 * (3.0 * z2 - x2) * asinh_ratio(y, np.sqrt(x2 + z2)) - z * z2 / 6.0 * atan_ratio(x * y, z * R)
                - 0.5 * z * y2 * atan_ratio(x * z, y * R) - 0.5 * z * x2 * atan_ratio(y * z, x * R) - x * y * R / 3.0)

    half = np.array([-0.5, 0.5])
    u = [((d[:, k, None] + half * obs[:, k, None])[:, :, None] - (half * src[:, k, None])[:, None, :]).reshape(-1, 4)
         for k in range(3)]
    X, Y, Z = np.broadcast_arrays(u[0][:, :, None, None], u[1][:, None, :, None], u[2][:, None, None, :])
    sg = np.array([-1.0, 1.0, 1.0, -1.0])
    sign = sg[:, None, None] * sg[None, :, None] * sg[None, None, :]
    scale = -1.0 / (4.0 * np.pi * np.prod(obs, axis=1))
    cs = lambda fun, a, b, c: (sign * fun(a, b, c)).reshape(len(d), -1).sum(axis=1) * scale  # noqa: E731
    N = np.empty((len(d), 3, 3))
    N[:, 0, 0], N[:, 1, 1], N[:, 2, 2] = cs(f, X, Y, Z), cs(f, Y, X, Z), cs(f, Z, X, Y)
    N[:, 0, 1] = N[:, 1, 0] = cs(g, X, Y, Z)
    N[:, 0, 2] = N[:, 2, 0] = cs(g, X, Z, Y)
    N[:, 1, 2] = N[:, 2, 1] = cs(g, Y, Z, X)
    return N


def test_compiled_corner_sums_equal_the_array_form():
    """The compiled 64-corner sums against the same sums as whole-array numpy, for pairs that
    coincide, share a face (the terms' zero denominators), touch at an edge, overlap in
    projection and lie three sides apart: equal to 1e-9 of each tensor's largest entry (measured
    <= 5e-12: two summation orders of terms that cancel to (side / distance)^3 of their size)."""
    rng = np.random.default_rng(3)
    obs = np.array([[0.02, 0.02, 0.002]] * 5 + [[0.03, 0.01, 0.004]] * 4)
    src = np.array([[0.02, 0.02, 0.002]] * 5 + [[0.01, 0.02, 0.003]] * 4)
    d = np.array([[0, 0, 0], [0.02, 0, 0], [0.02, 0.02, 0], [0.01, 0.005, 0.002], [0.06, 0.0, 0.0],
                  *rng.uniform(-0.05, 0.05, (4, 3))])
    got, ref = mutual_tensor(d, obs, src), _corner_sums_numpy(d, obs, src)
    scale = np.abs(ref).max(axis=(1, 2))
    assert np.all(np.abs(got - ref).max(axis=(1, 2)) <= 1e-9 * scale)

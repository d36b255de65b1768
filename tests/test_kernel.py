"""The field kernels of the magnetostatics, against independent references.

* A uniformly charged straight segment: the closed form (vehiclemag.field.sheet)
  against numerical quadrature of Coulomb's law, ``B = lambda/(4 pi) * int (p - s)/|p - s|^3 ds``.
* The compiled sheet kernel against the vectorized closed form with the sparse
  charge map applied (two implementations of the same formula; they differ by
  round-off only).
* The far-field expansion of a cuboid's interaction tensor against magpylib's exact
  cuboid field at the switch distance (its error falls as (a/r)^4).
* The compiled cell kernel (and :func:`pair_tensor`) against :func:`interaction_tensor` pair by pair, cubes and
  plates, rotated, near and far.
"""

import numpy as np
import pytest
from scipy import integrate
from scipy.spatial.transform import Rotation

import trimesh

from tests._vehicles import component, vehicle
from vehiclemag.field.discretize import Discretization, discretize
from vehiclemag.field.kernel import (cell_field, cell_field_matrix, exact_tensor, far_tensor, interaction_tensor,
                                    pair_tensor)
from vehiclemag.field.sheet import dof_field_matrix, edge_field


def _segment_field_quad(p, a, b):
    d = b - a
    L = np.linalg.norm(d)
    out = []
    for j in range(3):
        def f(s, j=j):
            x = p - (a + s * d / L)
            return x[j] / np.linalg.norm(x) ** 3
        out.append(integrate.quad(f, 0.0, L, epsabs=0, epsrel=1e-12, limit=200)[0] / (4 * np.pi))
    return np.array(out)


def test_segment_charge_field_matches_quadrature():
    rng = np.random.default_rng(1)
    a, b = np.array([0.1, -0.2, 0.05]), np.array([0.4, 0.1, -0.1])
    # points all around, beside the segment, beyond either end and near its line
    pts = np.vstack([
        rng.normal(0.0, 0.5, (20, 3)),
        a + 1.5 * (b - a) + [0.0, 0.0, 1e-3],
        a - 0.5 * (b - a) + [1e-3, 0.0, 0.0],
        0.5 * (a + b) + [0.0, 2e-3, 0.0],
    ])
    H = edge_field(pts, a[None], b[None])[:, :, 0]
    out = np.zeros((len(pts), 3, 2))
    # the compiled kernel, one triangle whose first edge is a->b with weight 1, others 0
    verts = np.vstack([a, b, a + [0.0, 0.0, 0.3]])
    dof_field_matrix(pts, verts, np.array([[0, 1], [1, 2], [0, 2]]), np.array([[0, 1, 2]]),
                     np.array([[[1.0, 0.0], [0.0, 0.0], [0.0, 0.0]]]), out, 0)
    for k, p in enumerate(pts):
        ref = _segment_field_quad(p, a, b)
        tol = 1e-9 * np.linalg.norm(ref)
        assert np.linalg.norm(H[k] - ref) <= tol, (k, H[k], ref)
        assert np.linalg.norm(out[k, :, 0] - ref) <= tol, (k, out[k, :, 0], ref)


@pytest.fixture(scope="module")
def sheet_model():
    sphere = trimesh.creation.icosphere(subdivisions=2, radius=0.3)
    box = trimesh.creation.box(extents=(0.1, 0.08, 0.06))
    veh = vehicle(
        [component("shell", sphere, kind="shell", thickness_m=1e-3, mu_r=500.0),
         component("block", box, position=(0.0, 0.0, 0.7), mu_r=200.0,
                   rotation=Rotation.from_euler("xyz", [0.3, -0.2, 0.5]))],
    )
    return discretize(veh, Discretization(shell_edge_m=0.15, solid_pitch_m=0.03, sheet_element="uniform"))


def test_compiled_sheet_kernel_matches_vectorized_form(sheet_model):
    sh = sheet_model.sheets
    rng = np.random.default_rng(2)
    pts = np.vstack([sh.centroid_m[::7], rng.normal(0.0, 0.6, (30, 3))])
    edges, _ = sh.edges
    H = edge_field(pts, sh.vertices_m[edges[:, 0]], sh.vertices_m[edges[:, 1]])
    P = len(pts)
    ref = (sh.charge_map.T @ H.reshape(3 * P, -1).T).T.reshape(P, 3, -1)
    out = np.full((P, 3, 2 * len(sh) + 4), np.nan)
    face_edge, weight = sh.edge_weights
    dof_field_matrix(pts, sh.vertices_m, edges, face_edge, weight, out, 4)
    assert np.all(np.isnan(out[:, :, :4]))  # columns before col0 untouched
    scale = np.abs(ref).max()
    assert np.abs(out[:, :, 4:] - ref).max() <= 1e-9 * scale


@pytest.mark.parametrize("dims, ratio, tol", [
    ((0.02, 0.02, 0.02), 4.0, 1e-3),
    ((0.10, 0.01, 0.0001), 4.0, 1e-3),  # a 10:1:0.01 plate
    ((0.10, 0.01, 0.0001), 6.0, 2e-4),
])
def test_far_expansion_against_exact_cuboid_at_switch_distance(dims, ratio, tol):
    """Second-order expansion vs magpylib's closed form at ``ratio * max(dims)`` in 200
    directions; the module docstring quotes 9e-4 at 4, 2e-4 at 6."""
    rng = np.random.default_rng(3)
    dirs = rng.normal(size=(200, 3))
    dirs /= np.linalg.norm(dirs, axis=1, keepdims=True)
    d = dirs * ratio * max(dims)
    D = np.broadcast_to(np.asarray(dims), d.shape)
    axes = Rotation.random(200, random_state=4).as_matrix()
    exact = exact_tensor(d, D, axes)
    far = far_tensor(d, D, axes)
    rel = np.linalg.norm(far - exact, axis=(1, 2)) / np.linalg.norm(exact, axis=(1, 2))
    assert rel.max() <= tol


def test_far_expansion_error_falls_as_fourth_power():
    dims = np.array([[0.1, 0.03, 0.01]])
    axes = np.eye(3)[None]
    d_dir = np.array([[0.6, 0.3, 0.74]]) / np.linalg.norm([0.6, 0.3, 0.74])
    errs = []
    for ratio in (4.0, 8.0):
        d = d_dir * ratio * 0.1
        ex = exact_tensor(d, dims, axes)
        errs.append(np.linalg.norm(far_tensor(d, dims, axes) - ex) / np.linalg.norm(ex))
    # (a/r)^4: a factor 16 from doubling r; measured 15.9; allow 12-20 for the next term
    assert 12.0 <= errs[0] / errs[1] <= 20.0


def test_compiled_cell_kernel_matches_interaction_tensor(sheet_model):
    ce = sheet_model.cells
    rng = np.random.default_rng(5)
    # cubes from the model, plus two rotated plates (not cubes: their far pairs take the
    # compiled second-order expansion, their near pairs the exact form)
    centers = np.vstack([ce.center_m, [[0.5, 0.1, 0.2], [-0.4, 0.3, 0.6]]])
    dims = np.vstack([ce.dims_m, [[0.1, 0.02, 0.001], [0.05, 0.05, 0.002]]])
    axes = np.concatenate([ce.axes, Rotation.random(2, random_state=6).as_matrix()])
    pts = np.vstack([ce.center_m[::3], rng.normal([0.0, 0.0, 0.5], 0.3, (40, 3))])
    n = len(centers)
    out = np.full((len(pts), 3, 3 * n + 2), np.nan)
    cell_field_matrix(pts, centers, dims, axes, 4.0, out, 2)
    d = (pts[:, None] - centers[None]).reshape(-1, 3)
    N = interaction_tensor(d, np.repeat(dims[None], len(pts), 0).reshape(-1, 3),
                           np.repeat(axes[None], len(pts), 0).reshape(-1, 3, 3), 4.0)
    ref = -N.reshape(len(pts), n, 3, 3).transpose(0, 2, 1, 3).reshape(len(pts), 3, 3 * n)
    assert np.all(np.isnan(out[:, :, :2]))
    assert np.abs(out[:, :, 2:] - ref).max() <= 1e-12 * np.abs(ref).max()
    plates = slice(2 + 3 * (n - 2), None)  # the plates' columns against their own scale
    assert np.abs(out[:, :, plates] - ref[:, :, 3 * (n - 2):]).max() <= 1e-12 * np.abs(ref[:, :, 3 * (n - 2):]).max()
    # the matrix-free kernel (k polarization patterns at once) agrees with the matrix
    pol = rng.normal(size=(n, 3, 4))
    got = np.zeros((len(pts), 3, 4))
    cell_field(pts, centers, dims, axes, 4.0, pol, got)
    want = np.einsum("pim,mk->pik", ref, pol.reshape(3 * n, 4))
    assert np.abs(got - want).max() <= 1e-12 * np.abs(want).max()
    # the pairwise form (magnet couplings averaged over sheet triangles) agrees pair by pair
    D = np.repeat(dims[None], len(pts), 0).reshape(-1, 3)
    pair = pair_tensor(d, D, np.repeat(axes[None], len(pts), 0).reshape(-1, 3, 3), 4.0)
    scale = np.abs(N).reshape(len(d), -1).max(axis=1)[:, None, None]
    assert np.all(np.abs(pair - N) <= 1e-12 * scale)


def test_matrix_free_field_and_operator_match_the_assembled_matrix(sheet_model):
    """``polarization_field`` (charges and polarizations summed by the compiled kernels)
    against ``field_matrix @ x``, and ``apply_operator`` against the assembled operator,
    for random polarizations: the same sums in another order, 1e-12 relative."""
    from vehiclemag.field.operator import apply_operator, assemble_operator, field_matrix, polarization_field

    rng = np.random.default_rng(7)
    x = rng.normal(size=(sheet_model.n_dof, 3))
    pts = rng.normal([0.0, 0.0, 0.3], 0.5, (25, 3))
    ref = field_matrix(pts, sheet_model, 4.0) @ x
    got = polarization_field(pts, sheet_model, 4.0, x)
    assert np.abs(got - ref).max() <= 1e-12 * np.abs(ref).max()
    A = assemble_operator(sheet_model, 4.0)
    Ax = apply_operator(sheet_model, 4.0, x)
    assert np.abs(Ax - A @ x).max() <= 1e-12 * np.abs(A @ x).max()


def test_mixed_precision_solve_and_its_float64_fallback(sheet_model, monkeypatch):
    """The refined float32 solve meets float64 LAPACK to 1e-10 relative; with no
    refinement steps allowed it falls back to the float64 LU, to the same answer."""
    from vehiclemag.field import mixed_precision
    from vehiclemag.field.operator import assemble_operator

    rng = np.random.default_rng(8)
    rhs = rng.normal(size=(sheet_model.n_dof, 2))
    ref = np.linalg.solve(assemble_operator(sheet_model, 4.0), rhs)
    x = mixed_precision.solve_operator(sheet_model, 4.0, rhs)
    assert np.abs(x - ref).max() <= 1e-10 * np.abs(ref).max()
    monkeypatch.setattr(mixed_precision, "REFINE_MAX_ITER", 0)
    x64 = mixed_precision.solve_operator(sheet_model, 4.0, rhs)
    assert np.abs(x64 - ref).max() <= 1e-10 * np.abs(ref).max()


def test_probed_columns_are_checked_on_random_combinations(sheet_model, monkeypatch):
    """Columns used only in combinations (a car's remanence) are accepted when seeded random
    combinations of them meet the tolerance: their combinations then match float64 LAPACK to
    about cond(A) times the tolerance (1e-6 relative asked of 1e-5 residuals here), and the
    other columns are refined as before. A tolerance the float32 LU cannot meet (1e-13) makes
    the probes fail, and then every column is refined to float64 accuracy."""
    from vehiclemag.field import mixed_precision
    from vehiclemag.field.operator import assemble_operator

    rng = np.random.default_rng(9)
    rhs = rng.normal(size=(sheet_model.n_dof, 6))
    ref = np.linalg.solve(assemble_operator(sheet_model, 4.0), rhs)
    probed = np.array([False, False, True, True, True, True])
    calls = []
    real_apply = mixed_precision.apply_operator
    monkeypatch.setattr(mixed_precision, "apply_operator",
                        lambda *a, **k: calls.append(a[2].shape[1]) or real_apply(*a, **k))
    x = mixed_precision.solve_operator(sheet_model, 4.0, rhs, tol=np.r_[1e-12, 1e-12, [1e-5] * 4], probed=probed)
    assert calls[0] == mixed_precision.PART_PROBES and max(calls[1:]) == 2  # probed columns never refined one by one
    assert np.abs(x[:, :2] - ref[:, :2]).max() <= 1e-10 * np.abs(ref[:, :2]).max()
    w = rng.normal(size=4)
    assert np.abs((x[:, 2:] - ref[:, 2:]) @ w).max() <= 1e-6 * np.abs(ref[:, 2:] @ w).max()
    calls.clear()
    x = mixed_precision.solve_operator(sheet_model, 4.0, rhs, tol=np.r_[1e-12, 1e-12, [1e-13] * 4], probed=probed)
    assert calls[1] == 6  # the probes failed: all six columns refined
    assert np.abs(x - ref).max() <= 1e-10 * np.abs(ref).max()

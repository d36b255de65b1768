"""The flux sheet element (:mod:`vehiclemag.field.sheet_flux`) against exact solutions.

References: the thin-sheet limit of a long tube in a transverse field, ``B_in / B0 = 1 / (1 +
chi t / 2R)``; the permeable spherical shell (Jackson, problem 5.?; Landau-Lifshitz ECM sec. 30)
and its thin-sheet limit ``1 / (1 + 2 chi t / 3R)``; the potential of a uniformly charged
equilateral triangle at its centre by polar integration, ``6 rho ln(2 + sqrt 3)`` (``rho`` the
inradius); Gauss quadrature of Coulomb's law. Measured convergence (benchmarks/bench_sheet_element.py,
results_sheet_element_flux.json): tube (R 50 mm, 1.5 mm, 2 m) at 12 / 24 / 48 around, mu_r 300:
+0.06 / +0.29 / +0.21 %, mu_r 1000: -3.0 / -0.08 / +0.18 % of the sheet limit (the targets 1 % and
3 % at 24 around met with 3,912 unknowns; the 0.2 % left at 24-48 around is the axial grading's:
+0.18 % with rings growing by 1.05 instead of 1.15, +0.14 % with a 0.3 m equilateral core);
spherical shell (R 0.3 m, 1 mm) at icospheres 2 / 3 / 4 against its sheet limit, mu_r 300
-0.46 / -0.12 / -0.029 %, mu_r 1000 -0.79 / -0.20 / -0.051 %: order 2.0.
"""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from tests._vehicles import component, flat_plate, open_tub, sphere, vehicle
from tests.test_magnetostatics import _shell_reference
from tests.test_thin_parts import graded_tube, sheet_tube_shielding
from vehiclemag.field.discretize import Discretization, discretize
from vehiclemag.field.excitations import solve_excitation, total_field
from vehiclemag.field.sheet_flux import FluxSheets, composite_rule
from vehiclemag.field.sheet_flux_kernel import charge_kernels, triangle_potentials
from vehiclemag.field.sheet_linear_kernel import linear_charge_field
from vehiclemag.field.sheet_meshing import conforming
from vehiclemag.field.solver import induced_field, solve_vehicle

TRI = np.array([[[0.0, 0, 0], [1, 0, 0], [0.2, 0.8, 0]]])
NRM = np.array([[0, 0, 1.0]])
OFF_TRIANGLE = [(0.3, 0.3, 0.5), (0.3, 0.3, 0.05), (2, 1, 0.3), (1.5, 0.1, 0.0), (-0.5, -0.5, 0.01), (5, 6, 7)]


def _quadrature(p, tri, f):
    bary, w = composite_rule("d5", 64)
    q = bary @ tri
    area = 0.5 * np.linalg.norm(np.cross(tri[1] - tri[0], tri[2] - tri[0]))
    return area * np.einsum("q,q...->...", w, f(np.asarray(p, float) - q))


@pytest.mark.parametrize("p", OFF_TRIANGLE)
def test_triangle_potential_against_quadrature(p):
    """``∫_T 1/|p - s| dS`` in closed form against a degree-5 rule on 4,096 sub-triangles at
    points above, near, beside (in the plane) and far from the triangle: 1e-7 relative."""
    ref = _quadrature(p, TRI[0], lambda d: 1 / np.linalg.norm(d, axis=1))
    assert triangle_potentials(np.array([p]), TRI, NRM)[0, 0] == pytest.approx(ref, rel=1e-7)


def test_triangle_potential_at_centre_of_equilateral_triangle():
    """On the triangle itself (the integrand singular): at the centre of an equilateral
    triangle, polar integration gives ``6 rho ln(2 + sqrt 3)``; 1e-12."""
    a = 0.7
    tri = np.array([[[0, 0, 0], [a, 0, 0], [a / 2, a * np.sqrt(3) / 2, 0]]])
    rho = a / (2 * np.sqrt(3))
    got = triangle_potentials(tri[0].mean(axis=0)[None], tri, NRM)[0, 0]
    assert got == pytest.approx(6 * rho * np.log(2 + np.sqrt(3)), rel=1e-12)


@pytest.mark.parametrize("p", OFF_TRIANGLE[:3] + OFF_TRIANGLE[4:])
def test_charge_kernel_against_linear_element_kernel_and_quadrature(p):
    """The field of a uniform unit charge: the same as the linear element's kernel (1e-10)
    and as quadrature of ``(p - s) / 4 pi |p - s|^3`` (1e-6 relative to its size)."""
    got = charge_kernels(np.array([p], float), TRI, NRM)[0, :, 0]
    v = TRI[0]
    edges = np.array([[0, 1], [1, 2], [0, 2]])
    face_edge = np.array([[0, 1, 2]])
    d = np.roll(v, -1, axis=0) - v
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    nu = np.cross(d, NRM[0])[None]
    out = np.zeros((1, 3, 1))
    linear_charge_field(np.array([p], float), v, edges, np.array([[0, 1, 2]]), face_edge, NRM, nu,
                        np.zeros((3, 2, 1)), np.ones((1, 1)), out)
    np.testing.assert_allclose(got, out[0, :, 0], rtol=0, atol=1e-10 * np.abs(got).max())
    ref = _quadrature(p, v, lambda dd: dd / (4 * np.pi * np.linalg.norm(dd, axis=1)[:, None] ** 3))
    np.testing.assert_allclose(got, ref, rtol=0, atol=1e-6 * np.abs(ref).max())


def _tube_sheets(n, mu_r):
    veh = vehicle([component("tube", graded_tube(0.05, 2.0, n), kind="shell", mu_r=mu_r, thickness_m=0.0015)])
    return FluxSheets(discretize(veh, Discretization(shell_edge_m=10.0)).sheets)


def test_rwg_functions_carry_their_flux_across_their_edge_only():
    """Each function's divergence integrates to zero over its two triangles (it carries no
    net charge) and its normal component across its own edge is 1 from both sides (flux
    continuity at any fold angle); on a closed mesh every edge has one function."""
    el = FluxSheets(discretize(vehicle([component("s", sphere(0.3, 1), kind="shell", mu_r=100.0, thickness_m=1e-3)]),
                               Discretization(shell_edge_m=10.0)).sheets)
    sh = el.sheets
    assert el.n_dof == len(sh.edges[0])
    net = el.divergence @ sh.area_m2
    np.testing.assert_allclose(net, 0.0, atol=1e-12)
    v = sh.triangles_m
    for side in (0, 1):
        f, c = el.dof_face[:, side], el.dof_corner[:, side]
        mid = 0.5 * (v[f, (c + 1) % 3] + v[f, (c + 2) % 3])  # midpoint of the edge opposite c
        val = (1.0 if side == 0 else -1.0) * (el.edge_length_m / (2 * sh.area_m2[f]))[:, None] * (mid - v[f, c])
        d = v[f, (c + 2) % 3] - v[f, (c + 1) % 3]
        nu = np.cross(d, sh.normal[f])
        nu /= np.linalg.norm(nu, axis=1, keepdims=True)
        out = np.sign(np.einsum("ni,ni->n", mid - v[f, c], nu))[:, None] * nu  # outward of T+/T- at the edge
        flux = np.einsum("ni,ni->n", val, out) * (1.0 if side == 0 else -1.0)
        np.testing.assert_allclose(flux, 1.0, rtol=1e-12)


@pytest.mark.parametrize("mu_r, tol", [(100.0, 0.01), (300.0, 0.01), (1000.0, 0.03)])
def test_tube_centre_at_24_around(mu_r, tol):
    """The field at the centre of a long tube (R 50 mm, 1.5 mm, 2 m) in a transverse field,
    24 triangles around (3,912 unknowns), against the sheet limit ``1 / (1 + chi t / 2R)``:
    within 1 % (mu_r 100, 300) and 3 % (mu_r 1000), the issue's targets; measured +0.29 /
    +0.29 / -0.08 %."""
    el = _tube_sheets(24, mu_r)
    assert el.n_dof <= 15_000
    y = el.solve_uniform((1.0, 0.0, 0.0))
    b = 1.0 + el.field(y, np.zeros((1, 3)))[0, 0]
    assert b / sheet_tube_shielding(mu_r, 0.05, 0.0015) - 1 == pytest.approx(0.0, abs=tol)


def test_tube_error_falls_from_12_to_24_around_at_mu_r_1000():
    """mu_r 1000 (chi t / 2R = 15, where a polarization error is amplified fifteen-fold):
    -3.0 % at 12 around, -0.08 % at 24; required: at least a factor 4 smaller."""
    errs = []
    for n in (12, 24):
        el = _tube_sheets(n, 1000.0)
        b = 1.0 + el.field(el.solve_uniform((1.0, 0.0, 0.0)), np.zeros((1, 3)))[0, 0]
        errs.append(abs(b / sheet_tube_shielding(1000.0, 0.05, 0.0015) - 1))
    assert errs[1] < errs[0] / 4


@pytest.mark.parametrize("mu_r", [300.0, 1000.0])
def test_spherical_shell_against_exact_and_sheet_limit(mu_r):
    """A 1 mm shell of radius 0.3 m (icospheres 2 and 3): the centre field within 1 % of the
    exact thick shell at icosphere 3 (measured -0.45 / -0.61 %), and its error against the
    sheet limit ``1 / (1 + 2 chi t / 3R)`` falling at least 3-fold from icosphere 2 to 3
    (measured 4.0 / 3.9-fold: second order)."""
    R, t = 0.3, 1e-3
    exact, _ = _shell_reference(mu_r, R - t / 2, R + t / 2)
    limit = 1.0 / (1.0 + 2 * (mu_r - 1) * t / (3 * R))
    errs = []
    for sub in (2, 3):
        el = FluxSheets(discretize(vehicle([component("s", sphere(R, sub), kind="shell", mu_r=mu_r, thickness_m=t)]),
                                   Discretization(shell_edge_m=10.0)).sheets)
        b = 1.0 + el.field(el.solve_uniform((0.0, 0.0, 1.0)), np.zeros((1, 3)))[0, 2]
        errs.append(abs(b / limit - 1))
    assert b / exact - 1 == pytest.approx(0.0, abs=0.01)
    assert errs[1] < errs[0] / 3


def test_conforming_closes_hanging_nodes():
    """An icosphere with a third of its faces split 1 -> 4 has hanging nodes (edges only one
    triangle uses); made conforming it has none, the same area and every new face inside
    its parent (the parents' normals)."""
    s = sphere(1.0, 1)
    v, f = trimesh.remesh.subdivide(s.vertices, s.faces, face_index=np.arange(0, len(s.faces), 3))
    und = np.sort(np.stack([f, np.roll(f, -1, axis=1)], axis=2).reshape(-1, 2), axis=1)
    assert (np.unique(und, axis=0, return_counts=True)[1] == 1).any()
    v2, f2, parent = conforming(v, f)
    und = np.sort(np.stack([f2, np.roll(f2, -1, axis=1)], axis=2).reshape(-1, 2), axis=1)
    assert (np.unique(und, axis=0, return_counts=True)[1] == 2).all()
    area = lambda vv, ff: 0.5 * np.linalg.norm(np.cross(vv[ff[:, 1]] - vv[ff[:, 0]], vv[ff[:, 2]] - vv[ff[:, 0]]), axis=1)
    assert area(v2, f2).sum() == pytest.approx(area(v, f).sum(), rel=1e-12)
    n_old = np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]])
    n_new = np.cross(v2[f2[:, 1]] - v2[f2[:, 0]], v2[f2[:, 2]] - v2[f2[:, 0]])
    assert (np.einsum("ni,ni->n", n_new, n_old[parent]) > 0).all()


def _plate_block_magnet():
    plate = flat_plate(0.8)
    return vehicle([
        component("plate", plate, kind="shell", mu_r=300.0, thickness_m=0.0015, remanence_T=(0.01, 0.0, 0.0)),
        component("block", trimesh.creation.box(extents=(0.1, 0.1, 0.05)), mu_r=100.0, position=(0.1, 0.05, 0.08)),
        component("magnet", trimesh.creation.box(extents=(0.03, 0.03, 0.01)), mu_r=1.05, remanence_T=(0, 0, 1.2),
                  position=(-0.15, 0.0, 0.05)),
    ])


def test_coupled_solve_superposition_and_agreement_with_the_uniform_element():
    """A 0.8 m plate (mu_r 300, 1.5 mm, with a remanence) with a steel block and a magnet
    above it, the flux sheets coupled to the cells: the superposed solution (one operator,
    unit excitations) equals a direct solve of the combined excitation (1e-6 of the field),
    and the field at three points agrees with the uniform element's at 25 mm triangles
    within 1.5 % of the applied field (measured flux 0.05 m against uniform 0.025 m:
    <= 0.85 %; the two converge from opposite sides)."""
    veh = _plate_block_magnet()
    pts = np.array([[0.0, 0.0, 0.2], [0.2, -0.1, 0.15], [0.3, 0.3, -0.1]])
    b0 = np.array([2e-5, 0.0, -4e-5])
    sol = solve_vehicle(veh, Discretization(shell_edge_m=0.05, sheet_element="flux"))
    W = induced_field(sol, pts)  # (P, 3, columns): uniform x, y, z, remanent, ...
    superposed = b0 + np.einsum("pij,j->pi", W[:, :, :3], b0) + W[:, :, 3]
    direct = total_field(veh, sol.model, solve_excitation(veh, sol.model, b0), pts, b0)
    np.testing.assert_allclose(superposed, direct, rtol=0, atol=1e-6 * np.abs(direct).max())
    ref = solve_vehicle(veh, Discretization(shell_edge_m=0.025))
    Wr = induced_field(ref, pts)
    np.testing.assert_allclose(W[:, :, :3], Wr[:, :, :3], rtol=0, atol=0.015)


def test_kept_cell_blocks_give_the_matrix_free_residual():
    """The refinement's residual from the couplings between cells and sheets kept in float64 at
    the assembly (``flux_operator.CellBlocks``) equals the matrix-free one and the assembled operator's
    product (the plate, block and magnet above: sheets and cells coupled both ways)."""
    from vehiclemag.field.flux_operator import CellBlocks
    from vehiclemag.field.operator import apply_operator, assemble_operator

    veh = _plate_block_magnet()
    model = discretize(veh, Discretization(shell_edge_m=0.1, sheet_element="flux"))
    x = np.random.default_rng(5).standard_normal((model.n_dof, 3))
    keep = CellBlocks()
    A = assemble_operator(model, 4.0, keep=keep)
    assert keep.filled and keep.sheet_rows.shape == (model.n_sheet_dof, 3 * len(model.cells))
    assert keep.cell_rows.shape == (3 * len(model.cells), model.n_sheet_dof)
    kept, free = apply_operator(model, 4.0, x, blocks=keep), apply_operator(model, 4.0, x)
    np.testing.assert_allclose(kept, free, rtol=0, atol=1e-12 * np.abs(free).max())
    np.testing.assert_allclose(kept, A @ x, rtol=0, atol=1e-11 * np.abs(free).max())


#: the creased tub's remanent field at its five points [µT]: the flux element's Richardson limit
#: from 0.1 / 0.05 / 0.025 m triangles (order 1.6-1.8; benchmarks/bench_crease_reference.py,
#: results_crease_reference.json); the uniform element's limit agrees within 0.06 µT (0.4 % of |b|)
CREASE_LIMIT_B_UT = np.array([[-14.075, -0.024, 1.26], [-12.379, -1.585, 6.3], [-5.72, 0.0, 0.0], [-6.521, 0.0, 0.0],
                              [8.132, 0.0, 3.074]])


def test_creased_tub_both_elements_converge_to_one_limit():
    """An open steel tub (0.8 x 0.6 x 0.3 m, 1 mm, mu_r 300, 0.02 T remanence along x: five panels,
    90° creases, free top edges), b at five points inside, over and beside it. Measured
    (bench_crease_reference.py): the flux element's change per halving of the triangles falls at
    order 1.7-1.9 (0.2 / 0.1 / 0.05 m), its value at 0.05 m is within 0.25 % of its limit
    (CREASE_LIMIT_B_UT), the uniform element's within 0.05-1.3 % (order ~1); at 0.2 m, the presets'
    scale, 0.04-3.0 % (flux) and 0.2-3.9 % (uniform). Asserted: order >= 1.5 at the three
    points with the most field change, the flux element at 0.05 m within 0.5 % of the limit and the
    uniform one within 2 %."""
    veh = vehicle([component("tub", open_tub(), kind="shell", mu_r=300.0, thickness_m=0.001,
                             remanence_T=(0.02, 0.0, 0.0))])
    pts = np.array([[0.1, 0.05, -0.05], [0.25, 0.15, 0.1], [0.0, 0.0, 0.35], [0.0, 0.5, 0.0], [0.6, 0.0, 0.05]])

    def b_uT(element, h):  # the remanent column
        return induced_field(solve_vehicle(veh, Discretization(shell_edge_m=h, sheet_element=element)), pts)[:, :, 3] * 1e6

    flux = np.array([b_uT("flux", h) for h in (0.2, 0.1, 0.05)])
    uniform = b_uT("uniform", 0.05)
    d1, d2 = np.linalg.norm(flux[1] - flux[0], axis=1), np.linalg.norm(flux[2] - flux[1], axis=1)
    assert np.all(np.log2(d1 / d2)[[0, 1, 4]] >= 1.5), np.log2(d1 / d2)
    norm = np.linalg.norm(CREASE_LIMIT_B_UT, axis=1)
    assert np.all(np.linalg.norm(flux[2] - CREASE_LIMIT_B_UT, axis=1) <= 0.005 * norm)
    assert np.all(np.linalg.norm(uniform - CREASE_LIMIT_B_UT, axis=1) <= 0.02 * norm)


def _square(n=4, size=0.8):
    m = flat_plate(size)
    return trimesh.remesh.subdivide_to_size(m.vertices, m.faces, max_edge=size / n)


def test_free_edge_split_grades_the_boundary_and_stays_conforming():
    """A flat square: each level splits the triangles touching the free edge (the boundary's
    edges double, as its triangles halve in size), the interior ones stay, the area is kept
    and every inner edge is shared by two triangles."""
    from vehiclemag.field.sheet_meshing import free_edge_split

    v, f = _square()
    counts = []
    for levels in (0, 1, 2):
        v2, f2, parent = free_edge_split(v, f, levels)
        und = np.sort(np.stack([f2, np.roll(f2, -1, axis=1)], axis=2).reshape(-1, 2), axis=1)
        c = np.unique(und, axis=0, return_counts=True)[1]
        assert set(c.tolist()) <= {1, 2}
        counts.append(int((c == 1).sum()))
        area = 0.5 * np.linalg.norm(np.cross(v2[f2[:, 1]] - v2[f2[:, 0]], v2[f2[:, 2]] - v2[f2[:, 0]]), axis=1)
        assert area.sum() == pytest.approx(0.64, rel=1e-12)
        assert len(parent) == len(f2) and parent.max() < len(f)
    assert counts[1] == 2 * counts[0] and counts[2] == 4 * counts[0]


def test_free_edge_levels_is_checked():
    """``Discretization(free_edge_levels=...)`` takes an integer 0-4 and names itself otherwise."""
    from vehiclemag.errors import InputError

    for bad in (-1, 5, 1.5):
        with pytest.raises(InputError, match="free_edge_levels"):
            Discretization(free_edge_levels=bad)


def test_rectangle_self_potential_closed_form():
    """``∫∫ 1/|r - r'|`` of a rectangle with itself: the unit square's ``4 (ln(1 + sqrt 2) -
    (sqrt 2 - 1) / 3)`` (1e-12), and a 40 x 4 mm edge face against the degree-5 rule on
    its two triangles, 16 x 16 sub-triangles each, with the closed-form inner potential
    (0.1 %: the rule's error at the singular diagonal)."""
    from vehiclemag.field.sheet_flux import _rectangle_self_potential
    from vehiclemag.field.sheet_flux_kernel import pair_potentials

    assert _rectangle_self_potential(1.0, 1.0) == pytest.approx(4 * (np.log(1 + np.sqrt(2)) - (np.sqrt(2) - 1) / 3),
                                                                rel=1e-12)
    a, b = 0.04, 0.004
    c = np.array([[0, 0, 0], [a, 0, 0], [a, b, 0], [0, b, 0]], float)
    tri = np.array([c[[0, 1, 2]], c[[0, 2, 3]]])
    nrm = np.array([[0, 0, 1.0], [0, 0, 1.0]])
    bary, w = composite_rule("d5", 16)
    total = 0.0
    for i in range(2):
        for j in range(2):
            pts = bary @ tri[i]
            total += pair_potentials(pts, w, np.array([a * b / 2]), tri[j][None], nrm[j][None])[0]
    assert total == pytest.approx(_rectangle_self_potential(a, b), rel=1e-3)


@pytest.mark.parametrize("edge_faces, low, high", [(True, -0.015, 0.0), (False, -0.12, -0.04)])
def test_thin_plate_as_a_flux_sheet(edge_faces, low, high):
    """The 0.2 x 0.12 x 0.004 m plate (mu_r 300, field along its length) as a flux sheet of its
    thickness at 40 mm triangles: with the charge on its edge faces the in-plane moment is within
    1.5 % below the solid's 51.2 +- 0.4 mu0 m / V B0 (tests/test_thin_parts.py; measured -0.7 %);
    as the thin-sheet limit (no edge faces) 4-12 % low (measured -10.5 %, -5 % when fine)."""
    mesh = flat_plate(1.0)
    mesh.vertices[:, 0] *= 0.2
    mesh.vertices[:, 1] *= 0.12
    veh = vehicle([component("plate", mesh, kind="shell", mu_r=300.0, thickness_m=0.004)])
    el = FluxSheets(discretize(veh, Discretization(shell_edge_m=0.04, sheet_element="flux")).sheets,
                    edge_faces=edge_faces)
    m = float(el.moment(el.solve_uniform((1.0, 0.0, 0.0)))[0] / (0.2 * 0.12 * 0.004))
    assert low < m / 51.2 - 1 < high


@pytest.mark.parametrize("mesh", ["plate", "sphere"])
def test_compiled_galerkin_block_equals_the_sparse_products(mesh):
    """The compiled block ``S^-1 (G + D P D^T) S^-1`` is the sparse products' block to the last
    bit, in float64 and float32 and written into a view of a larger matrix: a plate with free
    edges (their edge faces give rows of three carriers) and a closed sphere (two)."""
    m = flat_plate(0.3) if mesh == "plate" else sphere(0.2, 1)
    veh = vehicle([component("p", m, kind="shell", mu_r=300.0, thickness_m=0.002)])
    el = FluxSheets(discretize(veh, Discretization(shell_edge_m=0.06, sheet_element="flux")).sheets)
    D, P, G, inv = el.divergence, el.potential_matrix, el.mass_matrix, 1.0 / el.scale
    if mesh == "plate":
        assert (np.diff(D.indptr) == 3).any()
    ref = np.asarray((D @ (D @ P).T).T) + G.toarray()
    ref *= inv[:, None]
    ref *= inv[None, :]
    np.testing.assert_array_equal(el.operator_block(), ref)
    np.testing.assert_array_equal(el.operator_block(np.float32), ref.astype(np.float32))
    n = el.n_dof
    big = np.full((n + 3, n + 5), 7.0, dtype=np.float32)
    el.operator_block(np.float32, out=big[:n, :n])
    np.testing.assert_array_equal(big[:n, :n], ref.astype(np.float32))
    assert (big[n:] == 7.0).all() and (big[:, n:] == 7.0).all()


@pytest.mark.parametrize("element", ["flux", "linear_galerkin"])
def test_assembly_is_the_same_to_the_bit_whichever_thread_finishes_first(element, monkeypatch):
    """The blocks of test points reach rows that their neighbours share; their sums are added
    in the blocks' order, so assembling twice gives the same float32 operator bit for bit
    (added under a lock in the threads' order, the rounding had varied from run to run). Small
    blocks (a few points each) so that many finish out of order."""
    from vehiclemag.field import operator
    from vehiclemag.field.flux_operator import CellBlocks

    monkeypatch.setattr(operator, "_PAIRS_PER_CHUNK", 400)
    model = discretize(_plate_block_magnet(), Discretization(shell_edge_m=0.1, sheet_element=element))
    runs = []
    for _ in range(3):
        keep = CellBlocks()
        A = operator.assemble_operator(model, 4.0, np.float32, keep=keep)
        runs.append((A, keep.sheet_rows))
    for A, rows in runs[1:]:
        np.testing.assert_array_equal(A, runs[0][0])
        if element == "flux":
            np.testing.assert_array_equal(rows, runs[0][1])

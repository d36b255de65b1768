"""Magnetostatics against analytic solutions, with the formula, source and tolerance in each test.

References: J.D. Jackson, Classical Electrodynamics, 3rd ed. (1999): sec. 5.10
(uniformly magnetized sphere), 5.11 (magnetized sphere in an external field: the
permeable sphere in a uniform field), 5.12 (spherical shell of permeable material in a
uniform field: shielding) (also docs/architecture.md, "Analytic references"); Biot-Savart for a long straight wire.
"""

from dataclasses import replace

import numpy as np
import pytest
import trimesh

from tests._vehicles import circuit, component, sphere, vehicle
from vehiclemag.field.discretize import Discretization, discretize
from vehiclemag.field.solver import induced_field, solve_vehicle
from vehiclemag.frames import MU0


def dipole_B(m_Am2, r_m):
    """Point-dipole field B = mu0/(4 pi) (3 r (m.r)/r^5 - m/r^3) [T]."""
    r = np.atleast_2d(r_m)
    rn = np.linalg.norm(r, axis=1, keepdims=True)
    return MU0 / (4 * np.pi) * (3 * r * (r @ m_Am2)[:, None] / rn**5 - m_Am2 / rn**3)


def test_uniformly_magnetized_sphere_is_a_dipole_outside():
    """Jackson 5.10: outside a uniformly polarized sphere the field is exactly a dipole
    with m = J V / mu0. The sphere is voxelized into cubes whose total volume equals the
    sphere's, so the moment is exact; the cube staircase adds higher multipoles that fall
    as (a/r)^4. Tolerance 1 % at r = 3a (measured 0.3-0.6 %)."""
    a = 0.05
    J = np.array([0.0, 0.0, 1.0])
    ball = sphere(a)
    veh = vehicle([component("ball", ball, remanence_T=J)])
    sol = solve_vehicle(veh, Discretization(solid_pitch_m=a / 3))
    m = J * ball.volume / MU0  # the icosphere's volume, 0.2 % below 4/3 pi a^3
    np.testing.assert_allclose(sol.moment_Am2(), m, rtol=1e-9, atol=1e-9)
    pts = 3 * a * np.array([[0, 0, 1], [1, 0, 0], [0.6, 0, 0.8], [0, -0.8, 0.6]])
    B = induced_field(sol, pts)[:, :, 3]
    ref = dipole_B(m, pts)
    assert np.max(np.linalg.norm(B - ref, axis=1) / np.linalg.norm(ref, axis=1)) < 0.01


@pytest.mark.parametrize("mu_r, tol_finest", [(11.0, 0.05), (1001.0, 0.09)])
def test_permeable_sphere_converges_to_analytic(mu_r, tol_finest):
    """Permeable sphere in a uniform B0 (Jackson 5.11; docs/architecture.md): inside
    B = 3 mu_r/(mu_r+2) B0, outside a dipole of moment m = 4 pi a^3 (mu_r-1)/(mu_r+2) H0.

    Point-matched cubes on a staircase sphere converge slowly and not monotonically
    (the cell volume itself oscillates with the pitch: 0.955/1.203/1.044/1.008 of the
    sphere's). Measured moment errors with ``solid_pitch_m`` 50/35/25/18 mm (cubes of
    50/33/25/17 mm tiling the bounding box; 32/136/280/912 cells): chi = 10:
    +0.1/+25/+8.4/+3.8 %; chi = 1000: +5.5/+31/+13/+7.4 %; per unit of cell volume
    4.8/4.1/3.8/3.0 % and 10.5/9.0/8.4/6.6 %, falling with the pitch. The test asks that
    the error *per unit of cell volume* (which removes the staircase volume error) is
    below ``tol_finest`` at 912 cells,
    and that the inside field from the mean polarization, B_in = mu_r/chi <J>, is
    within the same tolerance. (The collocated field in one central cell is far worse,
    11 % at chi = 10 in a cell next to the centre at 912 cells, 14 % on the earlier grid: a
    known weakness of point matching that docs/validation.md states.)"""
    a = 0.1
    B0 = np.array([0.0, 0.0, 1.0])
    V = 4 / 3 * np.pi * a**3
    m_ref = 4 * np.pi * a**3 * (mu_r - 1) / (mu_r + 2) * B0 / MU0
    veh = vehicle([component("ball", sphere(a), mu_r=mu_r)])
    sol = solve_vehicle(veh, Discretization(solid_pitch_m=0.018))
    cells = sol.model.cells
    vol_ratio = cells.volume_m3.sum() / V
    m = sol.moment_Am2(B0)
    assert abs(m[0]) < 1e-9 * abs(m[2]) and abs(m[1]) < 1e-9 * abs(m[2])  # symmetric voxels
    assert abs(m[2] / vol_ratio / m_ref[2] - 1) < tol_finest
    J_mean = m[2] * MU0 / cells.volume_m3.sum()
    B_in = J_mean * mu_r / (mu_r - 1)
    assert abs(B_in / (3 * mu_r / (mu_r + 2)) - 1) < tol_finest
    # outside field on the axis at 3a against the analytic dipole
    p = np.array([[0, 0, 3 * a]])
    Bz = induced_field(sol, p)[0, 2, 2]
    assert abs(Bz / dipole_B(m_ref, p)[0, 2] - 1) < tol_finest + 0.01


def test_solver_matches_magpylib_material_response():
    """The same cubes solved by magpylib-material-response's apply_demag (direct, point
    rule) give the same polarizations: our assembly uses magpylib's exact cuboid field
    (near_ratio = inf here) and a factor-once multi-RHS LU. Tolerance 1e-9 relative."""
    import magpylib as magpy
    from magpylib_material_response.demag import apply_demag

    mu_r = 101.0
    box = trimesh.creation.box(extents=(0.2, 0.1, 0.06))
    veh = vehicle([component("block", box, mu_r=mu_r, position=(0.3, 0, 0))])
    sol = solve_vehicle(veh, Discretization(solid_pitch_m=0.03, near_ratio=1e9))
    cells = sol.model.cells
    b_ext = np.array([0.3, -0.2, 0.9])
    coll = magpy.Collection()
    for c, d in zip(cells.center_m, cells.dims_m):
        cub = magpy.magnet.Cuboid(dimension=d, polarization=(0, 0, 0), position=c)
        cub.susceptibility = mu_r - 1
        cub.H_ext = tuple(b_ext)  # mmr reads H_ext as the applied flux density [T]
        coll.add(cub)
    ref = np.array([s.polarization for s in apply_demag(coll, solver="direct").sources_all])
    mine = (sol.x[:, :3] @ b_ext).reshape(-1, 3)
    np.testing.assert_allclose(mine, ref, rtol=1e-9, atol=1e-12 * np.abs(ref).max())


def _shell_reference(mu_r, a, b):
    """Spherical shell, radii a < b, in uniform B0 (docs/architecture.md; e.g. Jackson problem 5.?
    / Landau-Lifshitz ECM sec. 30): shielding B_in/B0 = 9 mu_r / D with
    D = (2 mu_r + 1)(mu_r + 2) - 2 (a/b)^3 (mu_r - 1)^2, and an outside dipole
    m = 4 pi b^3 H0 (2 mu_r + 1)(mu_r - 1)(1 - (a/b)^3) / D."""
    D = (2 * mu_r + 1) * (mu_r + 2) - 2 * (a / b) ** 3 * (mu_r - 1) ** 2
    return 9 * mu_r / D, 4 * np.pi * b**3 / MU0 * (2 * mu_r + 1) * (mu_r - 1) * (1 - (a / b) ** 3) / D


@pytest.mark.parametrize("mu_r, tol", [(300.0, 0.015), (1000.0, 0.04)])
def test_thin_spherical_shell_shielding(mu_r, tol):
    """A 1 mm steel shell of radius 0.3 m as a thin sheet of the uniform element (edge charges on
    triangles; the flux element's own, second-order, in tests/test_sheet_flux.py).
    Shielding factor and outside moment against the exact shell solution; tolerance 1.5 %
    at mu_r = 300 and 4 % at 1000 on 1,280 triangles (measured -0.9 % and -3.8 %, moments within 0.5 %: the
    polyhedron is smaller than the sphere and the collocation is first order), and the
    error must fall from 320 to 1,280 triangles."""
    R, t = 0.3, 1e-3
    shield_ref, m_ref = _shell_reference(mu_r, R - t / 2, R + t / 2)
    errors = []
    for sub in (2, 3):
        veh = vehicle([component("shell", sphere(R, sub), kind="shell", mu_r=mu_r, thickness_m=t)])
        sol = solve_vehicle(veh, Discretization(shell_edge_m=1.0, sheet_element="uniform"))
        inside = 1 + induced_field(sol, np.array([[0, 0, 0.0], [0.1, 0.05, -0.05]]))[:, 2, 2]
        errors.append(np.max(np.abs(inside / shield_ref - 1)))
        m = sol.moment_Am2((0, 0, 1.0))
    assert errors[1] < errors[0], errors
    assert errors[1] < tol
    assert abs(m[2] / m_ref - 1) < tol


def test_long_straight_wire():
    """Biot-Savart, infinite wire: |B| = mu0 I / (2 pi r), azimuthal. A 400 m wire seen
    from its middle at r = 0.1 m differs from the infinite one by (r/L)^2 ~ 1e-7;
    tolerance 1e-6."""
    from vehiclemag.field.circuits import circuit_field_per_ampere

    wire = circuit("w", [[-200, 0, 0], [200, 0, 0]], current_A=10.0)
    r = 0.1
    pts = np.array([[0, r, 0], [0, 0, r], [3.0, -r, 0]])
    B = circuit_field_per_ampere(wire, pts) * 10.0
    np.testing.assert_allclose(np.linalg.norm(B, axis=1), MU0 * 10.0 / (2 * np.pi * r), rtol=1e-6)
    np.testing.assert_allclose(B[0], [0, 0, MU0 * 10.0 / (2 * np.pi * r)], rtol=1e-6)  # I along +x, point at +y


def test_mesh_magnet_far_field_and_exact_polyhedron():
    """A 40 x 30 x 10 mm NdFeB block mesh (J = 1.28 T along z): far away (1 m) its field
    is the dipole m = J V / mu0 (tolerance 1e-3: the next multipole is (a/r)^2 ~ 1e-3
    smaller); near (8 cm) the cells agree with magpylib's exact TriangularMesh field of
    the same mesh within 1 % (cells are cubes of 5 mm)."""
    import magpylib as magpy

    box = trimesh.creation.box(extents=(0.04, 0.03, 0.01))
    J = np.array([0.0, 0.0, 1.28])
    veh = vehicle([component("magnet", box, remanence_T=J)])
    sol = solve_vehicle(veh, Discretization(solid_pitch_m=0.005))
    m = J * 0.04 * 0.03 * 0.01 / MU0
    far = np.array([[1.0, 0, 0], [0, 0, 1.0], [0.6, 0.0, 0.8]])
    B = induced_field(sol, far)[:, :, 3]
    ref = dipole_B(m, far)
    assert np.max(np.linalg.norm(B - ref, axis=1) / np.linalg.norm(ref, axis=1)) < 1e-3
    near = np.array([[0.08, 0, 0], [0, 0, 0.08], [0.05, 0.03, 0.05]])
    exact = magpy.magnet.TriangularMesh(polarization=J, vertices=box.vertices, faces=box.faces)
    Bx = exact.getB(near)
    Bc = induced_field(sol, near)[:, :, 3]
    assert np.max(np.linalg.norm(Bc - Bx, axis=1) / np.linalg.norm(Bx, axis=1)) < 0.01


def _flat_panel(lx, ly, nx, ny):
    """A flat lx x ly panel in z = 0 cut into 2 nx ny right triangles."""
    x = np.linspace(-lx / 2, lx / 2, nx + 1)
    y = np.linspace(-ly / 2, ly / 2, ny + 1)
    X, Y = np.meshgrid(x, y, indexing="ij")
    v = np.column_stack([X.ravel(), Y.ravel(), np.zeros(X.size)])
    idx = np.arange(len(v)).reshape(nx + 1, ny + 1)
    a, b, c, d = idx[:-1, :-1].ravel(), idx[1:, :-1].ravel(), idx[1:, 1:].ravel(), idx[:-1, 1:].ravel()
    faces = np.concatenate([np.column_stack([a, b, c]), np.column_stack([a, c, d])])
    return trimesh.Trimesh(v, faces, process=False)


def _magnet_by_panel():
    ring = trimesh.creation.annulus(r_min=0.015, r_max=0.04, height=0.013)
    veh = vehicle([
        component("magnet", ring, mu_r=1.1, remanence_T=(0, 0, 0.39), position=(0.1, 0.05, 0.04)),
        component("panel", _flat_panel(1.0, 0.6, 5, 3), kind="shell", mu_r=300.0, thickness_m=0.0007),
    ])
    pts = np.array([[0.7, 0, 0.4], [0, 0.6, 0.5], [-0.5, 0.3, 0.7], [0.3, -0.2, 0.9], [0.1, 0.05, -0.6]])
    return veh, pts


def test_magnet_by_panel_hard_iron_converges_under_grading():
    """The presets' hard-iron offset is dominated by loudspeaker magnets a few cm from
    door skins (docs/studies/mesh-refinement.md). Small stand-in: the woofer's ferrite ring
    (80/30 x 13 mm, J_r = 0.39 T, 17 A m^2) 4 cm above a 1.0 x 0.6 m, 0.7 mm, mu_r = 300
    panel meshed as the presets are (0.2 m cells, 0.28 m hypotenuses); b at five points
    0.6-1 m away. No closed form exists for a finite panel; the reference is the graded
    split at grade 0.25 (3,066 triangles; 0.14 % from grade 0.18 at 6,900 triangles).
    Measured max |b - b_ref| / |b_ref| at grades 1.0 / 0.7 / 0.5 / 0.35 without relaxation
    (201 / 441 / 759 / 1,815 triangles), with the magnet's coupling averaged over each
    triangle (the default, :mod:`vehiclemag.field.magnet_averaging`): 0.93 / 0.43 / 0.22 /
    0.11 %; at the centroids alone: 1.94 / 0.89 / 0.43 / 0.14 % (the error falls about as
    grade^2). The default grading (grade 0.7, relaxed where the magnet's field is below
    0.3 mT, 378 triangles): 1.12 % averaged, 1.97 % at the centroids: the relaxation gives
    back the grading's gain on this large flat panel (the hatchback's front door with its
    neighbours gains 4x, docs/studies/mesh-refinement.md). Asserts: the default within 1.5 %,
    averaging cuts its error by at least a third, and the error falls from grade 1.0 to 0.7 to 0.35 (no
    relaxation) to below 0.25 %. The uniform element (the flux element's, below)."""
    veh, pts = _magnet_by_panel()

    def hard_iron(disc):
        return induced_field(solve_vehicle(veh, disc), pts)[:, :, 3]

    ref = hard_iron(Discretization(sheet_element="uniform", contact_grade=0.25, contact_field_T=0.0, contact_min_edge_m=0.006))

    def err(b):
        return np.max(np.linalg.norm(b - ref, axis=1) / np.linalg.norm(ref, axis=1))

    default = err(hard_iron(Discretization(sheet_element="uniform")))
    centroid = err(hard_iron(Discretization(sheet_element="uniform", magnet_average_ratio=0.0)))
    assert default < 0.015, default
    assert default < centroid * 2 / 3, (default, centroid)
    graded = [err(hard_iron(Discretization(sheet_element="uniform", contact_grade=g, contact_field_T=0.0, contact_min_edge_m=0.0125)))
              for g in (1.0, 0.7, 0.35)]
    assert graded[0] > graded[1] > graded[2], graded
    assert graded[2] < 0.0025, graded



def test_magnet_by_panel_flux_element_converges_under_grading():
    """The same woofer ring by the same panel with the flux sheet element (the default), which
    tests each triangle's functions at its Galerkin points and needs no averaging of the
    magnet's coupling. Against its own reference (grade 0.25, 5,190 unknowns; the two elements'
    references at grade 0.18 agree within 0.24 %), max |b - b_ref| / |b_ref| measured at grades
    1.0 / 0.7 / 0.5 / 0.35 without relaxation (462 / 922 / 1,448 / 3,192 unknowns): 0.49 / 0.29
    / 0.14 / 0.04 % (0.53 / 0.33 / 0.18 / 0.08 % against the grade-0.18 reference, about
    grade^1.7); the default grading 0.48 % (the uniform element 1.12 % against its own).
    Asserts: the default within 0.8 %, the error falling with the grade to below 0.12 % at 0.35."""
    veh, pts = _magnet_by_panel()

    def hard_iron(**kw):
        return induced_field(solve_vehicle(veh, Discretization(sheet_element="flux", **kw)), pts)[:, :, 3]

    ref = hard_iron(contact_grade=0.25, contact_field_T=0.0, contact_min_edge_m=0.006)

    def err(b):
        return np.max(np.linalg.norm(b - ref, axis=1) / np.linalg.norm(ref, axis=1))

    assert err(hard_iron()) < 0.008
    graded = [err(hard_iron(contact_grade=g, contact_field_T=0.0, contact_min_edge_m=0.0125)) for g in (1.0, 0.7, 0.35)]
    assert graded[0] > graded[1] > graded[2], graded
    assert graded[2] < 0.0012, graded

def test_iron_in_a_magnets_field_gets_its_own_finer_grid():
    """A permeable solid in which a permanent magnet's field reaches 10 mT is voxelized whole
    at ``magnet_iron_pitch_m``: split only where it touched a sheet, the EV motor's stator lost
    the symmetry of its rotor poles and got a spurious induced moment, and on the 0.08 m grid
    its cubes held twice its volume. A part farther away keeps the ordinary pitch. The magnet
    (J = 1.2 T, 16 cm^3: m = 15 A m^2) gives 2 mu0 m / (4 pi r^3) = 47 mT at the core's nearest
    cell centres (r = 4 cm) and 3 uT at the far core (1 m)."""
    core = trimesh.creation.box(extents=(0.16, 0.16, 0.08))
    magnet = trimesh.creation.box(extents=(0.04, 0.04, 0.01))
    parts = [
        component("core", core, mu_r=800.0),
        component("magnet", magnet, remanence_T=(0, 0, 1.2), mu_r=1.05, position=(0.0, 0.0, 0.07)),
        component("far_core", core, mu_r=800.0, position=(1.0, 0.0, 0.0)),
    ]
    disc = Discretization(solid_pitch_m=0.04, magnet_iron_pitch_m=0.02, contact_levels=0)
    model = discretize(vehicle(parts), disc)
    names = model.component_names
    count = {n: int((model.cells.component == names.index(n)).sum()) for n in ("core", "far_core")}
    pitch = {n: model.cells.dims_m[model.cells.component == names.index(n)] for n in ("core", "far_core")}
    assert count["far_core"] == 4 * 4 * 2 and np.allclose(pitch["far_core"], 0.04)
    assert count["core"] == 8 * 8 * 4 and np.allclose(pitch["core"], 0.02)
    # above the threshold's reach the core keeps the ordinary grid
    model = discretize(vehicle(parts), replace(disc, magnet_iron_field_T=1.0))
    assert int((model.cells.component == model.component_names.index("core")).sum()) == 4 * 4 * 2
    # a sheet 2 cm under both cores: the contact split refines the far core's cells near it,
    # not the core on its own grid (a partial split would break the symmetry of its grid)
    panel = component("floor", _flat_panel(1.6, 0.4, 8, 2), kind="shell", mu_r=300.0, thickness_m=0.0008,
                      position=(0.3, -0.2, -0.06))
    model = discretize(vehicle(parts + [panel]), replace(disc, contact_levels=1))
    count = {n: int((model.cells.component == model.component_names.index(n)).sum()) for n in ("core", "far_core")}
    assert count["core"] == 8 * 8 * 4
    assert count["far_core"] > 4 * 4 * 2


def test_weakly_magnetic_solid_gets_the_weak_pitch():
    """A solid with mu_r < 10 and no remanence (a battery's cell-can array) is voxelized at
    ``weak_solid_pitch_m``, a permeable one at ``solid_pitch_m``; each grid tiles the part's
    bounding box (0.32 x 0.32 x 0.08 m: 2 x 2 x 1 cells of 0.16 m, 8 x 8 x 2 of 0.04 m)."""
    box = trimesh.creation.box(extents=(0.32, 0.32, 0.08))
    parts = [component("cells", box, mu_r=3.0), component("steel", box, mu_r=300.0, position=(1.0, 0.0, 0.0))]
    model = discretize(vehicle(parts), Discretization(solid_pitch_m=0.04, weak_solid_pitch_m=0.16, min_solid_cells=1,
                                                      contact_levels=0, plate_cells=False))  # the steel box is a plate
    ce, names = model.cells, model.component_names
    weak, steel = ce.component == names.index("cells"), ce.component == names.index("steel")
    assert weak.sum() == 4 and np.allclose(ce.dims_m[weak], [0.16, 0.16, 0.08])
    assert steel.sum() == 8 * 8 * 2 and np.allclose(ce.dims_m[steel], 0.04)

"""Thin parts against exact solutions: a long tube and a confocal oblate shell as sheets,
thin solids (plates, flat spheroids) as cells. Each test states the formula, where it comes
from, the tolerance and what the code measured (errors are signed, model / exact - 1).
The thin solids' tests pin the plain voxel cells (``plate_cells=False``), the default before
the plates' own grids became it: "the default" in their docstrings means those cells; the
plate cells' own tests say ``plate_cells=True``.

References
* Cylindrical shell, radii a < b, permeability mu, in a uniform transverse B0 (2D, by
  separation of variables in cos(phi) harmonics; e.g. Smythe, Static and Dynamic
  Electricity, 3rd ed. (1968), sec. 7.xx; Jackson's sec. 5.12 is the spherical analogue):
  B_in / B0 = 4 mu / ((mu + 1)^2 - (mu - 1)^2 (a/b)^2).
* The same tube as a sheet of tangential polarization J = chi mu0 H_t on the mid-surface
  radius R, wall t: the sheet's charge sigma = -div_s(J t) = (m t / R) cos(phi) makes the
  uniform inside field -m t / (2R), and H_t is continuous across it, so
  m = chi H0 / (1 + chi t / 2R) and B_in / B0 = 1 / (1 + chi t / (2R)), the limit of any
  mid-surface sheet model (it is the thick-wall value to first order in t/R, up to
  (mu - 1)^2 / mu = chi - 1 + 1/mu in place of chi).
* Coated ellipsoid, confocal core (here vacuum) and shell (mu), in a uniform field along
  a principal axis (Bohren & Huffman, Absorption and Scattering of Light by Small
  Particles (1983), sec. 5.4, the electrostatic problem with eps -> mu): with the
  depolarization factors L1, L2 of the inner and outer ellipsoid along the field and
  f = V1 / V2, H_core / H0 = mu / ((mu + (1 - mu)(L1 - f L2))(1 + (mu - 1) L2)
  + f L2 mu (1 - mu)); for a sphere (L1 = L2 = 1/3) it is Jackson's 9 mu / D (5.12,
  checked below).
* Permeable ellipsoid in a uniform field: uniform magnetization, m = chi V H0 / (1 + chi N)
  (Jackson 5.11 for the sphere; Stoner, Phil. Mag. 36, 803 (1945) for the factors of a
  spheroid); oblate spheroid, e^2 = 1 - c^2/a^2: N_c = (1 - sqrt(1 - e^2) asin(e) / e) / e^2,
  N_a = (1 - N_c) / 2.
* Rectangular prism: magnetometric demagnetizing factors in closed form (A. Aharoni,
  J. Appl. Phys. 83, 3432 (1998), eq. 1). They are those of a *uniform* magnetization, so
  m = chi V H0 / (1 + chi N) holds for a permeable prism only to first order in chi; at
  chi = 0.1 the next term is below chi^2 (<N^2> - N^2) ~ 1e-3 of m.
"""

from dataclasses import replace

import numpy as np
import pytest
import trimesh
from scipy.spatial.transform import Rotation

from tests._vehicles import component, sphere, vehicle
from tests.test_magnetostatics import _shell_reference
from vehiclemag.errors import ThinSolidWarning
from vehiclemag.field.discretize import Discretization, discretize
from vehiclemag.field.solver import induced_field, solve_vehicle
from vehiclemag.frames import MU0


def thick_tube_shielding(mu_r, a, b):
    return 4 * mu_r / ((mu_r + 1) ** 2 - (mu_r - 1) ** 2 * (a / b) ** 2)


def sheet_tube_shielding(mu_r, R, t):
    return 1.0 / (1.0 + (mu_r - 1) * t / (2 * R))


def oblate_factors(a, c):
    """(N_a, N_c) of an oblate spheroid, semi-axes a = a > c."""
    e = np.sqrt(1 - (c / a) ** 2)
    n_c = (1 - np.sqrt(1 - e**2) / e * np.arcsin(e)) / e**2
    return (1 - n_c) / 2, n_c


def confocal_shell_core_field(mu_r, a1, c1, lam, axis):
    """H_core / H0 of a confocal oblate shell: inner semi-axes (a1, a1, c1), outer
    (sqrt(a1^2 + lam), ..., sqrt(c1^2 + lam)); ``axis`` 0 (equatorial) or 1 (polar)."""
    a2, c2 = np.sqrt(a1**2 + lam), np.sqrt(c1**2 + lam)
    f = a1**2 * c1 / (a2**2 * c2)
    l1, l2 = oblate_factors(a1, c1)[axis], oblate_factors(a2, c2)[axis]
    mu = mu_r
    return mu / ((mu + (1 - mu) * (l1 - f * l2)) * (1 + (mu - 1) * l2) + f * l2 * mu * (1 - mu))


def aharoni_factor(a, b, c):
    """Magnetometric demagnetizing factor along c of the prism 2a x 2b x 2c (Aharoni 1998)."""
    r = np.sqrt(a * a + b * b + c * c)
    ab, bc, ac = np.sqrt(a * a + b * b), np.sqrt(b * b + c * c), np.sqrt(a * a + c * c)
    s = ((b * b - c * c) / (2 * b * c) * np.log((r - a) / (r + a))
         + (a * a - c * c) / (2 * a * c) * np.log((r - b) / (r + b))
         + b / (2 * c) * np.log((ab + a) / (ab - a)) + a / (2 * c) * np.log((ab + b) / (ab - b))
         + c / (2 * a) * np.log((bc - b) / (bc + b)) + c / (2 * b) * np.log((ac - a) / (ac + a))
         + 2 * np.arctan(a * b / (c * r)) + (a**3 + b**3 - 2 * c**3) / (3 * a * b * c)
         + (a * a + b * b - 2 * c * c) / (3 * a * b * c) * r + c / (a * b) * (ac + bc)
         - (ab**3 + bc**3 + ac**3) / (3 * a * b * c))
    return s / np.pi


def graded_tube(R, L, n, grow=1.15, core=0.1):
    """Open tube, radius R, length L, ``n`` triangles' bases around: rings staggered by half a
    step, equilateral triangles within ``core`` of the middle, ring spacing growing by
    ``grow`` beyond (the middle's field depends on the wall near it)."""
    h = 2 * np.pi * R / n * np.sqrt(3) / 2
    z, dz = [0.0], h
    while z[-1] < L / 2:
        if z[-1] >= core:
            dz *= grow
        z.append(z[-1] + dz)
    z = np.array(z)
    z[-1] = L / 2
    z = np.concatenate([-z[:0:-1], z])
    k = np.arange(len(z))[:, None]
    phi = 2 * np.pi * np.arange(n)[None, :] / n + np.pi / n * (k % 2)
    v = np.stack([R * np.cos(phi), R * np.sin(phi), np.broadcast_to(z[:, None], phi.shape)], axis=-1).reshape(-1, 3)
    i = np.arange(n)
    faces = []
    for ring in range(len(z) - 1):
        a, b = ring * n + i, ring * n + (i + 1) % n
        c, d = a + n, b + n
        faces += ([np.column_stack([a, b, d]), np.column_stack([a, d, c])] if ring % 2 == 0
                  else [np.column_stack([a, b, c]), np.column_stack([b, d, c])])
    return trimesh.Trimesh(v, np.concatenate(faces), process=False)


def test_tube_references_agree_in_the_thin_limit():
    """The thick-wall value tends to the sheet limit as t/R -> 0 (relative difference ~ t/R
    and 1/mu): 0.1873 vs 0.1823 for the steering-column jacket (R 50 mm, 1.5 mm, mu_r 300)."""
    R = 0.05
    for mu in (10.0, 300.0, 1000.0):
        t = 1e-6
        assert abs(thick_tube_shielding(mu, R - t / 2, R + t / 2) / sheet_tube_shielding(mu, R, t) - 1) < 1e-4
    assert abs(thick_tube_shielding(300.0, R - 0.00075, R + 0.00075) - 0.1873) < 5e-5
    assert abs(sheet_tube_shielding(300.0, R, 0.0015) - 0.1823) < 5e-5


@pytest.mark.parametrize("mu_r, tol", [(300.0, 0.05), (1000.0, 0.10)])
def test_long_tube_transverse_shielding(mu_r, tol):
    """Steering-column jacket: R 50 mm, wall 1.5 mm, transverse field, B at the centre of a
    2 m open tube (its ends leak field in over ~sqrt(mu t R) = 0.15-0.27 m; 1 m and 4 m
    long give B_in within 0.3 % of 2 m) against the sheet limit 1/(1 + chi t/2R) (0.1823 at
    mu_r 300, 0.0626 at 1000; thick wall 0.1873 / 0.0644).

    Measured with the uniform element (one collocation point per triangle), equilateral
    near the middle (``graded_tube``), error against the sheet limit at 12 / 24 triangles
    around (1,728 / 5,184 unknowns at 2 m): mu_r 300: +4.2 / -1.5 %; mu_r 1000: +9.0 / -7.5 %.
    On the 1 m tube at 12 / 24 / 48 around (1,344 / 4,224 / 13,440 unknowns), mu_r 300:
    +4.5 / -1.2 / -1.5 %: the error changes sign and then stalls, no convergence order can
    be read off it (the uniform element tested by a 6-point average over each triangle
    instead of at its centroid, a Galerkin-like probe, is worse: +29 % / +104 % at mu_r
    300 / 1000, 12 around),
    and it depends on the triangles' shape (24 around on a 0.6 m tube: +0.55 % with
    equilateral triangles, -3.6 % with 2:1 long ones; -6.6 % with 4:1 ones on a 1.2 m tube). The issue's target
    (1 % at mu_r 300, 3 % at 1000, 24 around) is not met at mu_r 1000 (the linear element,
    tests/test_sheet_linear.py, meets it at mu_r 300, +0.37 %, and not at 1000, -12.9 %). Asserted: the
    12-around tube within ``tol`` (5 % / 10 %) at the centre and 50 mm off it along the axis,
    above the sheet limit there (the 12-gon shields less), and B_in 50 mm off the centre
    within 3 % of the centre's (measured 1.9 % at mu_r 1000)."""
    R, t = 0.05, 0.0015
    veh = vehicle([component("tube", graded_tube(R, 2.0, 12), kind="shell", mu_r=mu_r, thickness_m=t)])
    sol = solve_vehicle(veh, Discretization(shell_edge_m=10.0, sheet_element="uniform"))
    b_in = 1 + induced_field(sol, np.array([[0.0, 0.0, 0.0], [0.0, 0.0, 0.05]]))[:, 0, 0]
    ref = sheet_tube_shielding(mu_r, R, t)
    err = b_in / ref - 1
    assert np.all(np.abs(err) < tol), err
    assert np.all(err > 0), err
    assert abs(b_in[1] / b_in[0] - 1) < 0.03  # nearly uniform along the middle


def test_confocal_reference_is_the_spherical_shell_for_a_sphere():
    """The coated-ellipsoid formula at a nearly spherical shell gives Jackson's 9 mu / D."""
    a1, lam = 0.3, 6e-4
    for mu in (300.0, 1000.0):
        ref, _ = _shell_reference(mu, a1, np.sqrt(a1**2 + lam))
        got = confocal_shell_core_field(mu, a1, a1 * (1 - 1e-6), lam, 0)
        assert abs(got / ref - 1) < 1e-4


def _confocal_shell_model(mu_r, sub):
    """Confocal oblate shell: inner semi-axes 0.3, 0.3, 0.15 m, lam = 6e-4 m^2: its wall is
    lam / (2 p) thick (p the distance from the centre to the tangent plane), 1 mm at the
    equator, 2 mm at the poles; the sheet is its mid-surface with that thickness per
    triangle."""
    a1, c1, lam = 0.3, 0.15, 6e-4
    am, cm = np.sqrt(a1**2 + lam / 2), np.sqrt(c1**2 + lam / 2)
    mesh = sphere(1.0, sub)
    mesh.vertices *= [am, am, cm]
    veh = vehicle([component("shell", mesh, kind="shell", mu_r=mu_r, thickness_m=1e-3)])
    disc = Discretization(shell_edge_m=10.0, sheet_element="uniform")
    model = discretize(veh, disc)
    c = model.sheets.centroid_m
    p = 1 / np.sqrt((c[:, 0] ** 2 + c[:, 1] ** 2) / am**4 + c[:, 2] ** 2 / cm**4)
    model = replace(model, sheets=replace(model.sheets, thickness_m=lam / (2 * p)))
    sol = solve_vehicle(veh, disc, model=model)
    b = 1 + np.diagonal(induced_field(sol, np.array([[0.0, 0.0, 0.0]]))[0, :, :3])
    return b[[0, 2]], [confocal_shell_core_field(mu_r, a1, c1, lam, k) for k in (0, 1)]


@pytest.mark.parametrize("mu_r, tol", [(300.0, 0.02), (1000.0, 0.075)])
def test_confocal_oblate_shell_shielding(mu_r, tol):
    """Field at the centre of a thin confocal oblate shell (2:1, 1-2 mm) for an equatorial and
    a polar field, against the coated-ellipsoid solution. Measured at 320 / 1,280 triangles
    (icosphere 2 / 3), equatorial and polar: mu_r 300: -1.9 / -1.5 % and -0.9 / -1.1 %;
    mu_r 1000: -10.7 / -6.4 % and -3.3 / -3.0 % (order 0.7 for the equatorial field at
    mu_r 1000, about 0.4 at 300, none for the polar field). Asserted at 1,280 triangles:
    both within ``tol`` (2 % at 300, 7.5 % at 1000)."""
    got, ref = _confocal_shell_model(mu_r, 3)
    err = np.asarray(got) / np.asarray(ref) - 1
    assert np.all(np.abs(err) < tol), err


def _spheroid(aspect, tilt_deg=0.0):
    """A flat spheroid, a = 0.1 m, c = aspect a, turned ``tilt_deg`` about x in its own frame:
    (mesh, turn, (N_a, N_c), exact volume)."""
    a, c = 0.1, 0.1 * aspect
    mesh = sphere(1.0, 4)
    mesh.vertices *= [a, a, c]
    turn = Rotation.from_euler("x", tilt_deg, degrees=True)
    mesh.vertices = turn.apply(mesh.vertices)
    return mesh, turn, oblate_factors(a, c), 4 / 3 * np.pi * a * a * c


def _spheroid_moment_errors(aspect, mu_r, tilt_deg, disc=Discretization(plate_cells=False)):
    """Moment of a flat spheroid (see ``_spheroid``) in-plane and along its axis, / the
    exact chi V H0 / (1 + chi N) - 1."""
    mesh, turn, (n_a, n_c), V = _spheroid(aspect, tilt_deg)
    sol = solve_vehicle(vehicle([component("plate", mesh, mu_r=mu_r)]), disc)
    chi = mu_r - 1
    out = []
    for axis, n in ((np.array([1.0, 0.0, 0.0]), n_a), (turn.apply([0.0, 0.0, 1.0]), n_c)):
        out.append(sol.moment_Am2(axis) @ axis / (chi * V / MU0 / (1 + chi * n)) - 1)
    return np.array(out), len(sol.model.cells)


#: (aspect, mu_r): upper bound of the in-plane error at the default resolution (measured +1.3,
#: +21.9, +29.4 % at 2 %; +4.4, +36.6, +42.9 % at 5 %)
SPHEROID_IN_PLANE_BOUND = {(0.02, 10.0): 0.03, (0.02, 300.0): 0.25, (0.02, 1000.0): 0.33,
                           (0.05, 10.0): 0.06, (0.05, 300.0): 0.40, (0.05, 1000.0): 0.46}


@pytest.mark.parametrize("aspect, mu_r", sorted(SPHEROID_IN_PLANE_BOUND))
def test_thin_solid_spheroid_moment(aspect, mu_r):
    """A flat spheroid (thickness 2c = 2 % / 5 % of its width) at the default resolution (88 /
    45 cells, one layer), exact moment chi V H0 / (1 + chi N) (Stoner's factors).

    Measured, in-plane / perpendicular, at mu_r 10, 300, 1000: 2 %: +1.3 / -0.45, +21.9 /
    -0.48, +29.4 / -0.48 %; 5 %: +4.4 / -1.0, +36.6 / -1.1, +42.9 / -1.1 %. The perpendicular
    moment meets the 3 % target; the in-plane one does not at mu_r 300 and 1000 (the issue's
    target), and converges at first order: 2 % at pitch 20 / 13.3 / 10 / 6.7 mm (88 / 216 /
    332 / 732 cells): mu_r 300 +21.9 / +12.9 / +10.6 / +6.7 % (order 1.1 from the first to
    the last), mu_r 1000 +29.4 / +17.2 / +13.7 / +8.6 % (1.1), mu_r 10 +1.3 / +0.7 / +0.5 /
    +0.2 %. Why (``test_staircase_demagnetizing_factor``): the cells' stepped thickness has
    a larger in-plane demagnetizing factor than the spheroid, and centre collocation
    overshoots the other way by more. (Cells kept where their centre is inside, before the
    fill: +21.9 / +55.7 % at mu_r 300, 2 %; turned 30 degrees -39.9 / +229 %.) Asserted: the
    perpendicular within 1.5 %, the in-plane above the exact and below
    ``SPHEROID_IN_PLANE_BOUND``; at 2 % and 6.7 mm below half the default's error; at mu_r
    300 the turned spheroid the same as the aligned one."""
    err, _ = _spheroid_moment_errors(aspect, mu_r, 0.0)
    assert abs(err[1]) < 0.015, err
    assert 0 < err[0] < SPHEROID_IN_PLANE_BOUND[aspect, mu_r], err
    if aspect == 0.02:
        fine, n = _spheroid_moment_errors(aspect, mu_r, 0.0, Discretization(plate_cells=False, solid_pitch_m=0.0067))
        assert n == 732
        assert 0 < fine[0] < 0.5 * err[0], (fine, err)
        assert abs(fine[1]) < 0.01, fine
    if mu_r == 300.0:
        turned, _ = _spheroid_moment_errors(aspect, mu_r, 30.0)
        np.testing.assert_allclose(turned, err, atol=2e-3)


@pytest.mark.parametrize("mu_r", [10.0, 300.0, 1000.0])
def test_thin_solid_spheroid_averaged_cells(mu_r):
    """The same spheroids with ``average_thin_cells`` (the Galerkin test): below the exact
    in-plane moment. Measured in-plane / perpendicular at the default resolution: 2 %: mu_r 10
    -2.5 / +0.5, 300 -9.9 / +0.5, 1000 -10.7 / +0.5 %; 5 %: -2.5 / +0.9, -3.3 / +1.1, -3.1 / +1.1 %.
    2 % at 88 / 216 / 332 / 732 cells, in-plane: mu_r 300 -9.9 / -8.3 / -7.5 / -6.5 %, 1000
    -10.7 / -8.9 / -8.2 / -7.1 % (order ~0.4: the error is the staircase's own, see
    ``test_staircase_demagnetizing_factor``); 5 % at 45 / 216 / 332: mu_r 300 -3.3 / -3.3 /
    -2.7 %. Asserted: in-plane between -12 % and 0 (2 %) and -4 % and 0 (5 %), perpendicular
    within 1.5 %, and the 2 % error smaller at 13.3 mm than at the default."""
    disc = Discretization(plate_cells=False, average_thin_cells=True)
    for aspect, low in ((0.02, -0.12), (0.05, -0.04)):
        err, _ = _spheroid_moment_errors(aspect, mu_r, 0.0, disc)
        assert low < err[0] < 0, (aspect, err)
        assert abs(err[1]) < 0.015, (aspect, err)
        if aspect == 0.02:
            fine, _ = _spheroid_moment_errors(aspect, mu_r, 0.0, replace(disc, solid_pitch_m=0.0133))
            assert err[0] < fine[0] < 0, (fine, err)


def test_staircase_demagnetizing_factor():
    """Diagnosis of the in-plane error: the exact in-plane demagnetizing factor of the cells
    themselves (uniform polarization, the volume average of their field over them: Newell's
    mutual tensors between every pair, :func:`vehiclemag.field.cell_averaging.mutual_tensor`)
    against the spheroid's. The 2 % spheroid's one layer of cells, each as thick as the part
    is on average over it, steps in thickness from column to column; the steps' face charges
    sit on strips lower than the part and at the rim, where the thickness falls as the
    square root of the distance to the edge, nothing spreads them: measured +21.0 / +14.7 /
    +12.1 % in-plane (-0.66 / -0.46 / -0.38 % perpendicular) at 88 / 216 / 332 cells. At mu_r 300 (chi N_a = 4.6)
    that alone lowers the moment by 15 % (uniform polarization); the centre collocation's
    +22 % is this error and a larger one of the opposite sign. Asserted at 88 / 216 cells:
    18-24 % and 12-17 %, perpendicular within 1 %."""
    from vehiclemag.field.cell_averaging import mutual_tensor

    mesh, _, (n_a, n_c), _ = _spheroid(0.02)
    got = []
    for pitch in (0.08, 0.0133):
        ce = discretize(vehicle([component("s", mesh, mu_r=300.0)]), Discretization(plate_cells=False, solid_pitch_m=pitch)).cells
        i, j = (a.reshape(-1) for a in np.meshgrid(np.arange(len(ce)), np.arange(len(ce)), indexing="ij"))
        N = mutual_tensor(ce.center_m[i] - ce.center_m[j], ce.dims_m[i], ce.dims_m[j])
        v = ce.volume_m3
        mean = np.einsum("p,pij->ij", v[i], N) / v.sum()
        got.append((len(ce), mean[0, 0] / n_a - 1, mean[2, 2] / n_c - 1))
    (n0, x0, z0), (n1, x1, z1) = got
    assert (n0, n1) == (88, 216)
    assert 0.18 < x0 < 0.24 and 0.12 < x1 < 0.17, got
    assert abs(z0) < 0.01 and abs(z1) < 0.01, got


def test_thin_plate_moment_bracketed_by_the_two_tests():
    """A 0.2 x 0.12 m steel plate 4 mm thick (2 % of its width), mu_r 300, in-plane field along
    its length: no closed form (its polarization is not uniform), so the two tests are run on
    the same cells at pitch 20 / 10 / 5 mm (60 / 240 / 960 cells, one layer): centre
    collocation 53.97 / 52.05 / 51.42 and averaged (Galerkin) 44.61 / 48.08 / 50.15 (moment
    mu0 m / (V B0)), converging from both sides (first order) to within 2.5 % of each other;
    the midpoint of the last pair, 50.8, puts the default (60 cells) at +6 % and -12 %.
    Perpendicular: 1.055 / 1.069 / 1.083 and 1.080 / 1.083 / 1.087. The sheet model of the
    same plate (mid-surface, 48 / 208 / 832 / 3,392 triangles) gave 58.2 / 53.8 / 51.5 / 50.2.
    Asserted: the centre values falling, the averaged rising, averaged below centre at each
    level, and within 3 % of each other at 960 cells."""
    w, t = 0.2, 0.004
    plate = trimesh.creation.box(extents=(w, 0.6 * w, t))
    veh = vehicle([component("plate", plate, mu_r=300.0)])
    V = w * 0.6 * w * t
    ex = np.array([1.0, 0.0, 0.0])
    got = {}
    for avg in (False, True):
        for pitch in (0.02, 0.01, 0.005):
            sol = solve_vehicle(veh, Discretization(plate_cells=False, solid_pitch_m=pitch, average_thin_cells=avg))
            got[avg, pitch] = sol.moment_Am2(ex)[0] * MU0 / V
    centre = [got[False, p] for p in (0.02, 0.01, 0.005)]
    averaged = [got[True, p] for p in (0.02, 0.01, 0.005)]
    assert centre[0] > centre[1] > centre[2], centre
    assert averaged[0] < averaged[1] < averaged[2], averaged
    assert all(a < c for a, c in zip(averaged, centre))
    assert centre[2] / averaged[2] - 1 < 0.03, (centre, averaged)


@pytest.mark.parametrize("thickness_ratio", [0.01, 0.05, 0.10])
def test_thin_prism_moment_against_aharoni(thickness_ratio):
    """A 0.2 x 0.12 m plate, thickness 1 / 5 / 10 % of its width, chi = 0.1, turned 30
    degrees about y in its own frame, at the default resolution, against Aharoni's factors
    (first order in chi, see the module docstring). Measured: in-plane +0.05 / +0.10 /
    +0.08 %, perpendicular -0.13 / -0.26 / -0.16 %, turned or not (the grid follows the
    principal axes; on the part's own axes the turned plates were +41 / +57 / +4.3 % and
    +55 / +67 / +11 %). Tolerance 0.5 %. (At mu_r 300 the same cells give +72 / +48 / +30 %
    in-plane and -1.4 / -3.0 / -1.3 % perpendicular against the uniform-magnetization
    formula, which no longer holds there: no exact reference, not asserted.)"""
    w = 0.2
    th = thickness_ratio * w
    box = trimesh.creation.box(extents=(w, 0.6 * w, th))
    turn = Rotation.from_euler("y", 30, degrees=True)
    box.vertices = turn.apply(box.vertices)
    chi = 0.1
    sol = solve_vehicle(vehicle([component("plate", box, mu_r=1 + chi)]), Discretization(plate_cells=False))
    V = w * 0.6 * w * th
    a, b, c = w / 2, 0.3 * w, th / 2
    for axis, n in ((turn.apply([1.0, 0, 0]), aharoni_factor(b, c, a)), (turn.apply([0, 0, 1.0]), aharoni_factor(a, b, c))):
        m = sol.moment_Am2(axis) @ axis
        assert abs(m / (chi * V / MU0 / (1 + chi * n)) - 1) < 0.005


def test_aharoni_factors_sum_rules():
    """Aharoni's formula: 1/3 for a cube, the three factors sum to 1, -> 1 for a thin plate."""
    assert abs(aharoni_factor(1, 1, 1) - 1 / 3) < 1e-12
    assert abs(aharoni_factor(1, 2, 3) + aharoni_factor(2, 3, 1) + aharoni_factor(3, 1, 2) - 1) < 1e-12
    assert abs(aharoni_factor(1, 1, 1e-4) - 1) < 1e-3


def test_unresolved_thin_solid_warns():
    """A washer (r 0.1 m, 0.2 mm wide, 4 mm thick) with ``min_solid_cells`` 1: one layer of
    cells whose sub-columns sample its width; two finer grids are tried (the 1 mm-wide
    washer is resolved by them) and the best still holds 94 % of its volume: a
    ThinSolidWarning names it. A plate the grid resolves does not warn."""
    import warnings

    washer = trimesh.creation.annulus(r_min=0.0998, r_max=0.1, height=0.004, sections=128)
    with pytest.warns(ThinSolidWarning, match="washer"):
        discretize(vehicle([component("washer", washer, mu_r=300.0)]), Discretization(plate_cells=False, min_solid_cells=1))
    plate = trimesh.creation.box(extents=(0.2, 0.12, 0.004))
    with warnings.catch_warnings():
        warnings.simplefilter("error", ThinSolidWarning)
        discretize(vehicle([component("plate", plate, mu_r=300.0)]), Discretization(plate_cells=False))


@pytest.mark.parametrize("pitch, tol", [(0.03, 0.015), (0.011, 0.001)])
def test_thin_cells_hold_the_parts_volume(pitch, tol):
    """A brake-disc-like annulus (r 0.03-0.1 m, 20 mm thick: one or two layers) keeps cells
    holding its volume (measured 1.2 % / 0.03 % above at pitch 30 / 11 mm, from the
    sampling across the thickness rays; the cells whose centre is inside held 8.0 % less /
    1.4 % more), with their volume's centroid on the part's (1e-9 m: no random jitter)."""
    from vehiclemag.field.solid_grid import solid_cells

    ring = trimesh.creation.annulus(r_min=0.03, r_max=0.1, height=0.02)
    c, d, _ = solid_cells(component("disc", ring, mu_r=300.0), pitch, 8)
    vol = np.prod(d, axis=1)
    assert abs(vol.sum() / ring.volume - 1) < tol
    np.testing.assert_allclose((c * vol[:, None]).sum(0) / vol.sum(), ring.center_mass, atol=1e-9)


def test_coarse_staircase_refined_not_warned():
    """A solid cylinder (the presets' gearbox: r 0.1 m, 0.26 m long, 16 sides, mu_r 120) on the
    default grid: 3 x 3 x 4 cells whose centres are inside held 131 % of its volume, warned,
    and its moment (radial / axial) was +27 / +8 % of the 20 mm grid's (1,040 cells); one
    finer grid (4 x 4 x 5, 60 cells) holds 98 % and is kept: -7.7 / -7.0 % (the 30 and 40 mm
    grids give -6.9 / -4.3 % and +4.3 / +0.4 %: the staircase's own scatter). Asserted: 60
    cells, no warning, the moments within 10 % of the 20 mm grid's."""
    import warnings

    cyl = trimesh.creation.cylinder(radius=0.1, height=0.26, sections=16)
    veh = vehicle([component("gearbox", cyl, mu_r=120.0)])
    with warnings.catch_warnings():
        warnings.simplefilter("error", ThinSolidWarning)
        sol = solve_vehicle(veh, Discretization(plate_cells=False))
    assert len(sol.model.cells) == 60
    assert abs(sol.model.cells.volume_m3.sum() / cyl.volume - 1) < 0.03
    ref = solve_vehicle(veh, Discretization(plate_cells=False, solid_pitch_m=0.02))
    for axis in np.eye(3)[[0, 2]]:
        assert abs(sol.moment_Am2(axis) @ axis / (ref.moment_Am2(axis) @ axis) - 1) < 0.10


def test_warning_judges_the_grid_the_part_is_solved_on():
    """The EV's rotor core (a 136 mm ring, mu_r 800, under its eight magnets) is voxelized on
    the 80 mm grid first (142 % of its volume there), then on the magnet-iron grid (20 mm, 196
    cells, 91 %; 83 % once the overlaps with its magnets are cut) where it is solved: no
    warning (it warned from the first grid)."""
    import warnings

    from vehiclemag.vehicle.description import resolve_vehicle

    ev = resolve_vehicle("ev")
    parts = [c for c in ev.components if c.name == "motor_rotor_core" or c.name.startswith("motor_magnet_")]
    with warnings.catch_warnings():
        warnings.simplefilter("error", ThinSolidWarning)
        model = discretize(vehicle(parts), Discretization(plate_cells=False))
    core = model.component_names.index("motor_rotor_core")
    sel = model.cells.component == core
    assert np.all(model.cells.dims_m[sel].max(axis=1) <= 0.0201)
    assert 0.75 < model.cells.volume_m3[sel].sum() / parts[0].volume_m3 < 1.0


def _rim_graded(mesh, levels, pitch=0.08, min_cells=8):
    from vehiclemag.field.solid_grid import voxelize

    return voxelize(component("part", mesh, mu_r=300.0), pitch, min_cells, levels)


@pytest.mark.parametrize("levels", [1, 2])
def test_rim_graded_cells_tile_the_part(levels):
    """``thin_rim_levels``: a 0.2 x 0.12 x 0.004 m plate's cells tile it exactly (footprint
    areas sum to the plate's, volume to 1e-12), the rim columns are 2**levels narrower than
    the interior's, and no two cells overlap; an annulus (r 0.03-0.128 m, 22 mm) keeps its
    volume within the fill's sampling (measured +0.79 / +0.79 / +0.03 % at 0 / 1 / 2 levels)
    and gets its finest cells at both rims. A hub-like block (120 x 120 x 80 mm, two layers)
    is not graded."""
    plate = trimesh.creation.box(extents=(0.2, 0.12, 0.004))
    g = _rim_graded(plate, levels)
    plain = _rim_graded(plate, 0)
    assert g.thin and abs(g.resolved - 1) < 1e-12
    sides = g.dims[:, :2]
    assert np.isclose(sides.prod(axis=1).sum(), 0.2 * 0.12)
    coarse = plain.dims[0, :2]
    np.testing.assert_allclose(sides.min(axis=0), coarse / 2**levels)
    np.testing.assert_allclose(sides.max(axis=0), coarse)
    lo, hi = g.center[:, :2] - sides / 2, g.center[:, :2] + sides / 2
    ov = (np.minimum(hi[:, None], hi[None]) - np.maximum(lo[:, None], lo[None])).clip(0).prod(axis=2)
    np.fill_diagonal(ov, 0)
    assert ov.max() < 1e-12
    ring = trimesh.creation.annulus(r_min=0.03, r_max=0.128, height=0.022, sections=64)
    gr = _rim_graded(ring, levels)
    assert abs(gr.resolved - 1) < 0.01
    r = np.hypot(gr.center[:, 0], gr.center[:, 1])
    fine = gr.dims[:, 0] < _rim_graded(ring, 0).dims[0, 0] / 2**levels * 1.01
    assert r[fine].min() < 0.045 and r[fine].max() > 0.11
    hub = trimesh.creation.box(extents=(0.12, 0.12, 0.08))
    np.testing.assert_allclose(_rim_graded(hub, levels).dims, _rim_graded(hub, 0).dims)


def test_rim_grading_only_where_it_matters():
    """The grading is applied to permeable parts (mu_r >= 10) that are not magnets: a
    chi = 0.1 magnet plate keeps its plain cells (they are within 0.3 % of Aharoni's prism,
    ``test_thin_prism_moment_against_aharoni``), a steel plate of the same shape is graded.
    Levels outside 0-6 (or not integers) are refused."""
    plate = trimesh.creation.box(extents=(0.2, 0.12, 0.004))
    disc = Discretization(plate_cells=False, thin_rim_levels=2)
    magnet = discretize(vehicle([component("m", plate, mu_r=1.1, remanence_T=(0.0, 0.0, 1.2))]), disc)
    steel = discretize(vehicle([component("s", plate, mu_r=300.0)]), disc)
    plain = discretize(vehicle([component("s", plate, mu_r=300.0)]), Discretization(plate_cells=False))
    assert len(magnet.cells) == len(plain.cells) == 54 and len(steel.cells) == 300
    from vehiclemag.errors import InputError

    for bad in (-1, 7, 1.5):
        with pytest.raises(InputError, match="thin_rim_levels"):
            Discretization(plate_cells=False, thin_rim_levels=bad)


#: brake-disc-like ring (r 0.03-0.128 m, 22 mm thick, mu_r 150), mu0 m / (V B0): the fine-grid
#: reference, in-plane and perpendicular (see test_thin_disc_rim_graded_moment)
DISC_REFERENCE = (12.33, 1.312)


def test_thin_disc_rim_graded_moment():
    """A brake-disc-like ring (r 0.03-0.128 m, 22 mm thick: 8.6 % of its width, mu_r 150, as the
    presets' discs), moment mu0 m / (V B0) in-plane and perpendicular. No closed form: the
    reference (12.33, 1.312) is from the fine grids: 14.6 mm pitch (two layers), 3 levels,
    3,176 cells: centre 12.384 / 1.309, averaged 12.266 / 1.314; 2 levels, 1,680 cells: 12.480
    / 1.313 and 12.294 / 1.312; 20 mm (one layer), 2 levels, 1,160 cells: 12.585 / 1.311 and
    12.288 / 1.310. The centre values fall toward the averaged ones, which moved by < 0.3 %:
    12.33 +- 0.5 %, 1.312 +- 0.3 %.

    Measured at the default resolution (36 cells on the plain grid) with centre collocation,
    ``thin_rim_levels`` 0 / 1 / 2 / 3 (36 / 84 / 224 / 444 cells): in-plane 15.874 / 13.013 /
    12.287 / 12.191 (+28.7 / +5.5 / -0.35 / -1.1 %), perpendicular 1.171 / 1.238 / 1.291 /
    1.303 (-10.7 / -5.6 / -1.6 / -0.7 %): the in-plane error falls ~5x per level to 2 levels,
    then changes sign; the perpendicular's about halves per level (order ~1 in the rim
    cells' width). With ``average_thin_cells``: 12.819 / 11.764 / 11.672 / 11.754 (+4.0 / -4.6 /
    -5.3 / -4.7 %) and 1.213 / 1.250 / 1.273 / 1.288. Asserted: at 2 levels (centre) both
    within 3 % of the reference; the plain grid's in-plane error above 20 % and the
    perpendicular's below -8 % (what the levels fix)."""
    ring = trimesh.creation.annulus(r_min=0.03, r_max=0.128, height=0.022, sections=64)
    veh = vehicle([component("disc", ring, mu_r=150.0)])
    got = {}
    for levels in (0, 2):
        sol = solve_vehicle(veh, Discretization(plate_cells=False, thin_rim_levels=levels))
        got[levels] = np.array([sol.moment_Am2(a) @ a for a in np.eye(3)[[0, 2]]]) * MU0 / ring.volume
    err = {k: v / np.array(DISC_REFERENCE) - 1 for k, v in got.items()}
    assert np.all(np.abs(err[2]) < 0.03), err
    assert err[0][0] > 0.20 and err[0][1] < -0.08, err


def test_thin_plate_rim_graded_moment():
    """The 0.2 x 0.12 x 0.004 m plate of ``test_thin_plate_moment_bracketed_by_the_two_tests``
    (mu_r 300, in-plane along its length) with ``thin_rim_levels``. Reference: the two tests
    bracket it at 5 mm pitch and 2 levels (2,088 cells): averaged 50.80 (the Galerkin moment of
    a fixed geometry is a lower bound, rising under refinement: 49.08 / 49.83 / 50.36 / 50.80 at
    22.9 / 13.3 / 7.5 / 5 mm, order ~0.5 in the pitch), centre 51.53 (falling: 53.49 / 52.35 /
    51.73 / 51.53): 51.2 +- 0.4.

    Measured at the default resolution (54 cells plain; pitch from ``min_solid_cells``), levels
    0 / 1 / 2 / 3 (54 / 132 / 300 / 648 cells): centre 54.50 / 53.63 / 53.49 / 53.55 (+6.5 /
    +4.8 / +4.5 / +4.6 % of 51.2: the levels do not help the centre rule here, whose error is
    the coarse interior's: +1.7 / +0.4 % at 10 / 5 mm plain, order ~2), averaged 43.83 / 47.47 /
    49.08 / 49.75 (-14.4 / -7.3 / -4.1 / -2.8 %). Perpendicular averaged 1.080 / 1.082 / 1.086 /
    1.089, centre 1.054 / 1.068 / 1.082 / 1.095 (fine grids 1.092-1.107). At mu_r 1000 (fine
    bracket 58.51-59.34): centre 63.09 / 62.06 / 61.93 (+7.1 / +5.4 / +5.1 %), averaged 49.26 /
    54.02 / 56.20 / 57.26 (-16.4 / -8.3 / -4.6 / -2.8 % of 58.9) at 0 / 1 / 2 / 3 levels. At mu_r
    300, 4 levels (1,356 cells): centre 53.59, averaged 49.94 (-2.5 %): the averaged error
    halves per level to 2 levels, then the interior's ~2 % remains. The 3 % target is met by the
    averaged test from 3 levels, not at two. Asserted: the averaged values rising with the levels and below the bracket's top, at
    2 levels within 5 % (averaged) and 6 % (centre)."""
    plate = trimesh.creation.box(extents=(0.2, 0.12, 0.004))
    veh = vehicle([component("plate", plate, mu_r=300.0)])
    V = 0.2 * 0.12 * 0.004
    ex = np.array([1.0, 0.0, 0.0])
    avg = [solve_vehicle(veh, Discretization(plate_cells=False, average_thin_cells=True, thin_rim_levels=k)).moment_Am2(ex)[0] * MU0 / V
           for k in (0, 1, 2)]
    cen = solve_vehicle(veh, Discretization(plate_cells=False, thin_rim_levels=2)).moment_Am2(ex)[0] * MU0 / V
    assert avg[0] < avg[1] < avg[2] < 51.6, avg
    assert abs(avg[2] / 51.2 - 1) < 0.05 and abs(cen / 51.2 - 1) < 0.06, (avg, cen)


def test_thin_spheroid_rim_graded_moment():
    """The flat spheroids of ``test_thin_solid_spheroid_moment`` with ``thin_rim_levels``,
    against the exact chi V H0 / (1 + chi N). Measured (in-plane), centre collocation, at
    mu_r 10 / 300 / 1000: 2 %, 1 / 2 / 3 levels (176 / 356 / 672 cells): +1.0 / +14.3 / +18.0,
    +0.8 / +9.4 / +11.3, +0.8 / +7.7 / +9.0 % (plain, 88 cells: +1.3 / +21.9 / +29.4 %; at mu_r
    300 the error falls by 1.5x per level, order ~0.6 in the rim cells' width, then slower);
    5 % (101 / 217 / 453 cells): +2.6 / +18.7 / +21.1, +1.9 / +12.1 / +13.5, +1.5 / +7.5 /
    +8.1 %; perpendicular -0.4 to -0.9 % throughout. Averaged: 2 % -1.9 / -8.8 / -9.7, -1.7 /
    -8.5 / -9.5, -1.7 / -8.6 / -9.6 %; 5 % -2.4 / -5.4 / -5.6, -2.2 / -5.7 / -6.0, -2.1 / -6.4 /
    -6.7 %. The cells' own in-plane demagnetizing factor (as in
    ``test_staircase_demagnetizing_factor``) is +21.0 / +15.2 / +12.5 / +11.7 % above the
    spheroid's at 0-3 levels (2 %; 5 %: +13.4 / +10.6 / +9.0 / +8.3 %): the tapered thickness
    still steps from column to column inside the rim band, so the averaged test cannot gain and
    the 3 % target is not met. Asserted at 2 levels, mu_r 300: in-plane 0 to +11 % (2 %) and to
    +14 % (5 %), below the plain grid's error, perpendicular within 1 %."""
    for aspect, bound in ((0.02, 0.11), (0.05, 0.14)):
        plain, _ = _spheroid_moment_errors(aspect, 300.0, 0.0)
        err, _ = _spheroid_moment_errors(aspect, 300.0, 0.0, Discretization(plate_cells=False, thin_rim_levels=2))
        assert 0 < err[0] < min(bound, plain[0]), (aspect, err, plain)
        assert abs(err[1]) < 0.01, (aspect, err)


def test_plate_counts_follow_the_thickness():
    """``plate_counts``: a 0.2 x 0.12 m plate at the default pitch (volume / 8 cells, cube
    root) gets columns at most 3 thicknesses and 1/8 of 0.12 m apart and layers at most
    half that pitch thick: 1 % 34 x 20 x 1, 2 % 17 x 10 x 1, 5 % 14 x 8 x 2, 10 % 14 x 8 x 3
    (the docstring's table, by hand from the three limits)."""
    from vehiclemag.field.solid_grid import plate_counts, plate_rim_levels

    expected = {0.01: ((34, 20, 1), 2), 0.02: ((17, 10, 1), 2), 0.05: ((14, 8, 2), 1), 0.10: ((14, 8, 3), 1)}
    for frac, (want, levels) in expected.items():
        ext = np.array([0.2, 0.12, 0.2 * frac])
        pitch = min(0.08, (np.prod(ext) / 8) ** (1 / 3))
        counts = plate_counts(ext, 2, pitch)
        assert tuple(counts) == want, frac
        # rim columns no wider than the plate is thick: 5.9 mm / 4 <= 2 mm, 11.8 mm / 4 <= 4 mm,
        # 14.3 mm / 2 <= 10 mm, and at least one level where the pitch is below the thickness
        assert plate_rim_levels(ext[2], ext / counts, 2) == levels, frac


def test_plate_cells_tile_the_plate_and_are_averaged():
    """``Discretization(plate_cells=True)``: a 5 %-thick steel plate's cells hold its volume
    to 1e-9, lie in two layers, are graded toward the rim (one level: sides 2 times narrower
    there than inside) and answer the averaged field; a chi 0.1 magnet plate of the same
    shape keeps the default cells (the scheme is for permeable parts, which the rim's
    charge governs)."""
    plate = trimesh.creation.box(extents=(0.2, 0.12, 0.01))
    m = discretize(vehicle([component("p", plate, mu_r=300.0)]), Discretization(plate_cells=True)).cells
    assert abs(m.volume_m3.sum() / (0.2 * 0.12 * 0.01) - 1) < 1e-9
    assert np.allclose(np.unique(np.round(m.center_m[:, 2], 6)), [-0.0025, 0.0025])
    assert np.isclose(m.dims_m[:, 0].max() / m.dims_m[:, 0].min(), 2.0)
    assert m.averaged.all()
    magnet = vehicle([component("m", plate, mu_r=1.1, remanence_T=(0.0, 0.0, 1.2))])
    plain = discretize(magnet, Discretization(plate_cells=False)).cells
    opt = discretize(magnet, Discretization(plate_cells=True)).cells
    assert len(opt) == len(plain) and not opt.averaged.any()


#: (thickness / width, mu_r): the reference moment (in-plane, perpendicular) mu0 m / (V B0)
#: of the 0.2 x 0.12 m plate, from benchmarks/bench_thin_plates.py (results_thin_plates.json):
#: the averaged test on 2,160 cells, 4 layers, columns cosine-graded toward the rim (6.7 mm
#: mean); on the 2 % plate 50.53 / 51.04 / 51.01 at 10 / 6.7 / 5 mm, 51.09 with 8 layers, and
#: the flux sheet element 51.14 (an independent discretization): good to ~0.3 %
PLATE_REFERENCE = {(0.02, 300.0): (51.042, 1.0977), (0.10, 300.0): (15.340, 1.3990),
                   (0.05, 1000.0): (27.312, 1.2229)}


@pytest.mark.parametrize("frac, mu_r", sorted(PLATE_REFERENCE))
def test_plate_cells_moment_within_three_percent(frac, mu_r):
    """Issue 20's thin-solid target on square-edged plates: with ``plate_cells`` the moment
    within 3 % of ``PLATE_REFERENCE`` in-plane and perpendicular. Measured (signed, in-plane /
    perpendicular): 2 % mu_r 300 -1.9 / -0.8 % (632 cells), 10 % mu_r 300 -1.1 / -0.7 %
    (696), 5 % mu_r 1000 -2.0 / -0.8 % (464); the default cells +6.8 / -4.0 % (54),
    -6.4 / -8.0 % (24), +0.3 / -7.1 % (28): the test fails on the default for the 2 % plate.
    The averaged test is a lower bound of the moment, so the errors are at most a little
    above 0 (the reference's own ~0.3 %)."""
    w, t = 0.2, 0.2 * frac
    veh = vehicle([component("plate", trimesh.creation.box(extents=(w, 0.6 * w, t)), mu_r=mu_r)])
    V = w * 0.6 * w * t
    ref = PLATE_REFERENCE[frac, mu_r]
    sol = solve_vehicle(veh, Discretization(plate_cells=True))
    got = (sol.moment_Am2(np.array([1.0, 0.0, 0.0]))[0] * MU0 / V, sol.moment_Am2(np.array([0.0, 0.0, 1.0]))[2] * MU0 / V)
    err = np.array(got) / ref - 1
    assert np.all(np.abs(err) < 0.03) and np.all(err < 0.005), err
    if frac == 0.02:
        plain = solve_vehicle(veh, Discretization(plate_cells=False)).moment_Am2(np.array([1.0, 0.0, 0.0]))[0] * MU0 / V
        assert plain / ref[0] - 1 > 0.03, plain


def test_plate_cells_rejects_a_non_boolean():
    with pytest.raises(Exception, match="plate_cells"):
        Discretization(plate_cells="yes")


def test_plate_cells_ring_and_spheroid():
    """``plate_cells`` on the brake-disc-like ring of ``test_thin_disc_rim_graded_moment``
    (reference 12.33 / 1.312 +- 0.5 %) and on the 2 %-thick flat spheroid (exact, Stoner's
    factors), mu_r 150 / 300. Measured: ring -0.4 / -1.9 % on 256 cells (default 36 cells:
    +28.7 / -10.7 %); spheroid -7.9 / +0.1 % on 657 cells (default +21.9 / -0.5 %): its tapered
    rim steps in thickness from column to column, a body with a larger in-plane demagnetizing
    factor, whose moment the averaged test approaches from below (not met: 3 % on plates
    with square edges only). Asserted: ring within 3 % both ways; spheroid perpendicular
    within 1 %, in-plane below the exact and above -10 %."""
    ring = trimesh.creation.annulus(r_min=0.03, r_max=0.128, height=0.022, sections=64)
    sol = solve_vehicle(vehicle([component("disc", ring, mu_r=150.0)]), Discretization(plate_cells=True))
    got = np.array([sol.moment_Am2(a) @ a for a in np.eye(3)[[0, 2]]]) * MU0 / ring.volume
    assert np.all(np.abs(got / np.array(DISC_REFERENCE) - 1) < 0.03), got
    err, _ = _spheroid_moment_errors(0.02, 300.0, 0.0, Discretization(plate_cells=True))
    assert abs(err[1]) < 0.01 and -0.10 < err[0] < 0.0, err

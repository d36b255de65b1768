"""Cells of different solids never overlap (vehiclemag.field.cell_overlaps).

The overlap test is the separating-axis theorem for boxes (Gottschalk, Lin & Manocha,
"OBBTree", SIGGRAPH 1996: two convex boxes are disjoint iff their projections onto one of
15 axes, the 3 + 3 face normals and the 9 edge-pair cross products, are disjoint), checked
here on configurations whose answer follows from elementary geometry.
"""

from __future__ import annotations

import numpy as np
import pytest
import trimesh
from scipy.spatial.transform import Rotation

from tests._vehicles import component, vehicle
from vehiclemag.errors import InputError
from vehiclemag.field.cell_overlaps import box_overlap_depth, overlapping_pairs, resolve_overlaps
from vehiclemag.field.discretize import Discretization, discretize
from vehiclemag.field.solid_grid import solid_cells
from vehiclemag.frames import MU0

EYE = np.eye(3)[None]


def _depth(c2, d2=(1, 1, 1), rot2=None):
    a2 = (rot2 or Rotation.identity()).as_matrix()[None]
    return float(box_overlap_depth(np.zeros((1, 3)), np.ones((1, 3)), EYE, np.array([c2], float),
                                   np.array([d2], float), a2)[0])


def test_box_overlap_depth_against_geometry():
    # aligned unit cubes 0.7 apart along x overlap by 0.3; 1.0 apart they touch
    assert _depth((0.7, 0, 0)) == pytest.approx(0.3, abs=1e-12)
    assert _depth((1.0, 0, 0)) == pytest.approx(0.0, abs=1e-12)
    # a unit cube turned 45 deg about z reaches sqrt(2)/2 along x: 1.2 apart overlap by
    # 0.5 + 0.7071 - 1.2 = 0.0071, 1.21 apart they are disjoint
    rz = Rotation.from_euler("z", 45, degrees=True)
    assert _depth((1.2, 0, 0), rot2=rz) == pytest.approx(0.5 + np.sqrt(0.5) - 1.2, abs=1e-12)
    assert _depth((1.21, 0, 0), rot2=rz) < 0
    # turned 45 deg about z and x: corner regions where only an edge-cross axis separates.
    # Along the diagonal (1, 1, 0) the cube reaches 1/sqrt(2) * (1/2 + 1/2) = 0.7071 and the
    # turned one (its face normal) 0.5: centres 1.25 apart there are disjoint (1.2071 < 1.25)
    rot = Rotation.from_euler("z", 45, degrees=True)
    c = 1.25 * np.array([1, 1, 0]) / np.sqrt(2)
    assert _depth(c, rot2=rot) < 0
    assert _depth(1.15 * np.array([1, 1, 0]) / np.sqrt(2), rot2=rot) > 0


def test_aligned_cells_are_trimmed_at_the_middle_of_their_overlap():
    center = np.array([[0.0, 0.0, 0.0], [0.07, 0.01, 0.0]])
    dims = np.full((2, 3), 0.08)
    axes = np.repeat(np.eye(3)[None], 2, axis=0)
    part = np.array([0, 1])
    vol0 = np.prod(dims, axis=1).sum()

    def inside(k, x):  # each part is its own cell, less 1 mm all round (the parts are disjoint)
        return np.all(np.abs(x - center[k]) < 0.039, axis=1)

    c, d, a, p, rep = resolve_overlaps(center, dims, axes, part, np.zeros(2), inside, ["a", "b"])
    assert len(overlapping_pairs(c, d, a, p)) == 0
    assert rep.trimmed_pairs == 1 and rep.dropped_cells == 0 and rep.shrunk_cells == 0
    # overlap along x is [0.03, 0.04]: cut at 0.035; along y the penetration is 0.07 (larger)
    assert c[0, 0] + d[0, 0] / 2 == pytest.approx(0.035, abs=1e-15)
    assert c[1, 0] - d[1, 0] / 2 == pytest.approx(0.035, abs=1e-15)
    assert np.allclose(d[:, 1:], 0.08) and np.all(d > 0)
    # each cell is shortened by half the 10 mm overlap over its whole face: together they
    # lose 0.01 x 0.08 x 0.08, a little more than the doubly-counted 0.01 x 0.07 x 0.08
    assert np.prod(d, axis=1).sum() == pytest.approx(vol0 - 0.01 * 0.08 * 0.08, rel=1e-12)


def test_turned_cell_of_the_weaker_part_gives_way():
    # a permeable cube and a magnet plate turned 30 deg about z whose inner corner reaches
    # into the cube: the cube pulls in its +x face just enough; the magnet keeps its cell
    rot = Rotation.from_euler("z", 30, degrees=True).as_matrix()
    center = np.array([[0.0, 0.0, 0.0], [0.048, 0.0, 0.0]])
    dims = np.array([[0.08, 0.08, 0.08], [0.004, 0.03, 0.03]])
    axes = np.stack([np.eye(3), rot])
    part = np.array([0, 1])
    reach = np.abs(rot[0, :2]) @ (dims[1, :2] / 2)  # the plate's half extent along x
    assert 0.048 - reach < 0.04  # it does reach into the cube (to x = 0.0353)

    def inside(k, x):  # the parts are the cube less 1 mm, and the plate itself
        if k == 0:
            return np.all(np.abs(x) < 0.039, axis=1)
        return np.all(np.abs((x - center[1]) @ rot) <= dims[1] / 2, axis=1)

    c, d, a, p, rep = resolve_overlaps(center, dims, axes, part, np.array([0.0, 1.2]), inside, ["core", "magnet"])
    assert len(overlapping_pairs(c, d, a, p)) == 0
    assert rep.shrunk_cells == 1 and rep.dropped_cells == 0
    assert np.allclose(c[1], center[1]) and np.allclose(d[1], dims[1])  # the magnet is untouched
    # the cube's +x face moved back to the plate's corner (to 1/256 of the side)
    face = c[0, 0] + d[0, 0] / 2
    assert 0.048 - reach - 0.08 / 256 <= face <= 0.048 - reach + 1e-12
    assert np.allclose(d[0, 1:], 0.08) and c[0, 0] - d[0, 0] / 2 == pytest.approx(-0.04)


def test_intersecting_solids_are_an_input_error_naming_both():
    box = trimesh.creation.box((0.2, 0.2, 0.2))
    veh = vehicle([component("engine_block", box, mu_r=500.0),
                   component("gearbox", box, mu_r=500.0, position=(0.15, 0.0, 0.0))])
    with pytest.raises(InputError, match="'engine_block' and 'gearbox' intersect|'gearbox' and 'engine_block' intersect"):
        discretize(veh)


def test_thin_solid_gets_one_layer_as_thick_as_the_part():
    plate = component("magnet", trimesh.creation.box((0.044, 0.13, 0.006)), mu_r=1.05, remanence_T=(0, 0, 1.28))
    c, d, _a = solid_cells(plate, 0.08, 8)
    assert np.allclose(d[:, 2], 0.006)
    assert np.allclose(np.prod(d, axis=1).sum(), 0.044 * 0.13 * 0.006, rtol=0.3)


def test_hub_in_a_disc_bore_gets_disjoint_mirrored_cells_and_exact_remanent_moment():
    """A hub (r 60 mm) in the 78 mm bore of a disc, 18 mm apart, and its mirror image in
    y = 0: cells of 80 mm reach into each other. After discretization no cells of two parts
    overlap, the mirror pair's cells are the mirror image of the first pair's (the cuts do
    not depend on the order of the cells), and the remanent moment of the disc is its
    J V / mu0 (the fill factor follows the cut cells)."""
    hub = trimesh.creation.cylinder(radius=0.06, height=0.08, sections=24)
    ring = trimesh.creation.annulus(r_min=0.078, r_max=0.16, height=0.026, sections=32)
    ring.apply_translation((0.0, 0.0, -0.04))
    jr = np.array([0.0, 0.0, 0.002])
    axis_y = Rotation.from_euler("x", -90, degrees=True)  # component z along body y
    parts = []
    for side, y in (("left", 0.7), ("right", -0.7)):
        rot = axis_y if side == "left" else Rotation.from_euler("x", 90, degrees=True)
        parts += [component(f"hub_{side}", hub, mu_r=300.0, position=(0, y, 0), rotation=rot),
                  component(f"disc_{side}", ring, mu_r=200.0, remanence_T=(0, 0, 0.002), position=(0, y, 0),
                            rotation=rot)]
    veh = vehicle(parts)
    disc = Discretization(contact_levels=0, plate_cells=False)  # the plain cells, whose 80 mm reach across
    raw = [solid_cells(comp, disc.solid_pitch_m, disc.min_solid_cells) for comp in veh.components]
    raw_part = np.concatenate([np.full(len(r[0]), k) for k, r in enumerate(raw)])
    before = overlapping_pairs(np.concatenate([r[0] for r in raw]), np.concatenate([r[1] for r in raw]),
                               np.concatenate([r[2] for r in raw]), raw_part)
    assert len(before) > 0  # the configuration does overlap before resolution
    m = discretize(veh, disc)
    ce = m.cells
    assert len(overlapping_pairs(ce.center_m, ce.dims_m, ce.axes, ce.component)) == 0
    assert m.overlaps.trimmed_pairs > 0

    def cells(name):
        sel = ce.component == m.component_names.index(name)
        box = np.hstack([ce.center_m[sel], np.abs(np.einsum("nij,nj->ni", ce.axes[sel], ce.dims_m[sel]))])
        return box[np.lexsort(np.round(box, 9).T[::-1])]

    for name in ("hub", "disc"):
        left, right = cells(f"{name}_left"), cells(f"{name}_right")
        right[:, 1] *= -1
        right = right[np.lexsort(np.round(right, 9).T[::-1])]
        assert np.allclose(left, right, atol=1e-12)
    sel = ce.component == m.component_names.index("disc_left")
    moment = (ce.remanence_body_T[sel] * ce.volume_m3[sel, None]).sum(axis=0) / MU0
    assert moment == pytest.approx(axis_y.apply(jr) * ring.volume / MU0, rel=1e-12, abs=1e-12)


def test_shrink_cuts_of_many_turned_pairs_separate_by_the_least_cut():
    """Cubes each overlapped by a plate turned about a random axis (as a rotor's cells by its
    magnets), their cuts found in blocks of pairs: each cut separates its pair, one step (1/256
    of the side) less along the same axis does not, and no other axis separates with a smaller
    cut; blocks of 1 or 128 pairs give the same cuts."""
    from vehiclemag.field.cell_overlaps import _shrink_cuts

    rng = np.random.default_rng(11)
    n = 12
    rots = Rotation.random(n, random_state=rng).as_matrix()
    center = np.vstack([np.c_[np.arange(n) * 0.5, np.zeros((n, 2))],
                        np.c_[np.arange(n) * 0.5 + rng.uniform(0.035, 0.045, n), rng.uniform(-0.01, 0.01, (n, 2))]])
    dims = np.vstack([np.full((n, 3), 0.06), np.tile([0.005, 0.03, 0.03], (n, 1))])
    axes = np.concatenate([np.repeat(np.eye(3)[None], n, axis=0), rots])
    weak, other = np.arange(n), np.arange(n, 2 * n)
    assert (box_overlap_depth(center[weak], dims[weak], axes[weak], center[other], dims[other], axes[other]) > 0).all()
    cuts = _shrink_cuts(center, dims, axes, weak, other)
    assert cuts == _shrink_cuts(center, dims, axes, weak, other, pairs_per_block=1)

    def depth_after(i, j, k, upper, bound):
        lo, hi = -dims[i] / 2, dims[i] / 2
        if upper:
            hi = hi.copy(); hi[k] = bound  # noqa: E702
        else:
            lo = lo.copy(); lo[k] = bound  # noqa: E702
        c = center[i] + axes[i] @ ((lo + hi) / 2)
        return float(box_overlap_depth(c[None], (hi - lo)[None], axes[i][None], center[j][None], dims[j][None],
                                       axes[j][None])[0])

    step = 0.06 / 256
    for j, cut in zip(other, cuts):
        assert cut is not None
        i, k, upper, bound = cut
        assert depth_after(i, j, k, upper, bound) <= 1e-7
        less = bound + step if upper else bound - step
        assert depth_after(i, j, k, upper, less) > 1e-7
        amount = 0.03 - abs(bound)  # how far the face moved in
        for k2 in set(range(3)) - {k}:
            for up2 in (True, False):
                smaller = 0.03 - (amount - step)
                assert depth_after(i, j, k2, up2, smaller if up2 else -smaller) > 1e-7 or amount - step < step

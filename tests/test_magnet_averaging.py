"""The magnets' couplings to sheet triangles averaged over the triangles
(:mod:`vehiclemag.field.magnet_averaging`): the rule itself, and the sparse correction
against a fine quadrature of magpylib's exact cuboid field. The effect on a magnet by a
panel is in tests/test_magnetostatics.py (the flat-panel grading test)."""

from __future__ import annotations

import numpy as np
import trimesh

from tests._vehicles import component, vehicle
from vehiclemag.field.discretize import Discretization, discretize
from vehiclemag.field.kernel import exact_tensor
from vehiclemag.field.magnet_averaging import magnet_average_correction, subtriangle_centroids


def test_subtriangle_centroids_are_the_midpoint_rule():
    """n² points, barycentric (sum 1, inside), equal weights: the mean of a linear function is
    its value at the centroid, exactly; a quadratic's mean (over the reference triangle,
    <b_1²> = 1/6) is reached as 1/n² (the midpoint rule on the subdivision)."""
    for n in (1, 2, 4, 8):
        b = subtriangle_centroids(n)
        assert b.shape == (n * n, 3)
        assert np.allclose(b.sum(axis=1), 1.0) and np.all(b > 0)
        assert np.allclose(b.mean(axis=0), 1 / 3, atol=1e-15)
    err = [abs((subtriangle_centroids(n)[:, 0] ** 2).mean() - 1 / 6) for n in (2, 4, 8)]
    assert err[0] > err[1] > err[2] and err[2] < 1e-3, err
    assert err[1] / err[2] > 3.5  # ~4x per halving: second order


def _magnet_over_triangle(height_m):
    """One 60 mm triangle (mu_r 300, 0.7 mm) at z = 0 and a 20 mm magnet cube height_m above
    its centroid."""
    tri = trimesh.Trimesh([[0.0, 0.0, 0.0], [0.06, 0.0, 0.0], [0.0, 0.06, 0.0]], [[0, 1, 2]], process=False)
    cube = trimesh.creation.box(extents=(0.02, 0.02, 0.02))
    veh = vehicle([
        component("sheet", tri, kind="shell", mu_r=300.0, thickness_m=0.0007),
        component("magnet", cube, mu_r=1.05, remanence_T=(0.0, 0.0, 1.2), position=(0.02, 0.02, height_m)),
    ])
    disc = Discretization(sheet_element="uniform", contact_grade=0.0, mount_grade=0.0, min_solid_cells=1, solid_pitch_m=0.02)
    return discretize(veh, disc)


def test_correction_is_the_triangle_average_of_the_exact_field():
    """The correction ``X (N_avg - N_centroid)`` against the same difference with ``N_avg``
    from 4,096 points (n = 64) of magpylib's exact cuboid field: the 16-point rule gets the
    correction itself within 5 % (measured 1.9 % with the magnet 3 cm above the triangle,
    4.1 % at 6 cm; n = 8 would give 0.5 % / 1.0 %: second order), while the centroid value
    misses the average by 121 % and 32 % of its size (the correction is no nit)."""
    for h in (0.03, 0.06):
        m = _magnet_over_triangle(h)
        assert len(m.sheets) == 1 and len(m.cells) == 1
        C = magnet_average_correction(m, 4.0, ratio=4.0).toarray()
        tri = m.sheets.triangles_m[0]
        ce = m.cells
        pts = subtriangle_centroids(64) @ tri
        d = pts - ce.center_m[0]
        N_ref = exact_tensor(d, np.repeat(ce.dims_m, len(d), 0), np.repeat(ce.axes, len(d), 0)).mean(axis=0)
        N_c = exact_tensor(m.sheets.centroid_m - ce.center_m[0], ce.dims_m, ce.axes)[0]
        X = m.sheets.response_map[0]
        want = X @ (N_ref - N_c)
        got = C[0:2, 2:5]
        assert np.abs(got - want).max() <= 0.05 * np.abs(want).max(), (h, got, want)
        # the centroid rule misses a sizeable part of the averaged coupling
        assert np.abs(N_ref - N_c).max() > 0.3 * np.abs(N_ref).max()
        # nothing on the other blocks (the triangle's own row and column, the magnet's rows)
        C[0:2, 2:5] = 0.0
        assert not C.any()


def test_no_correction_beyond_the_ratio_or_when_off():
    """A magnet farther than ``ratio`` triangle edges (+ its half-diagonal) gets no entry;
    ratio 0 turns the rule off."""
    m = _magnet_over_triangle(0.06)
    assert magnet_average_correction(m, 4.0, ratio=0.0) is None
    C = magnet_average_correction(m, 4.0, ratio=0.5)  # 0.5 x 85 mm + 17 mm < 60 mm
    assert C is None or C.nnz == 0

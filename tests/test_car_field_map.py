"""The solved field around a drawn car (vehiclemag.sensing.car_field_map) against the solution it
comes from and the dipole of the car's moment; the street's cars with it."""

from __future__ import annotations

import numpy as np
import pytest

from vehiclemag.field.discretize import Discretization
from vehiclemag.field.operator import field_of
from vehiclemag.field.response import vehicle_solution
from vehiclemag.sensing.car_field_map import CarFieldMap
from vehiclemag.sensing.street_cars import dipole_field_T
from vehiclemag.vehicle.description import resolve_vehicle

SEEDS = (10_000, 10_001)


@pytest.fixture(scope="module")
def hatch():
    vt = resolve_vehicle("hatchback", instance=None)
    sol = vehicle_solution(vt, Discretization())
    cars = [sol.for_instance(vt.with_instance(s).instance) for s in SEEDS]
    fmap = CarFieldMap.of(vt, sol, cars, half_size_m=10.0, step_m=0.5, heights_m=(0.6, 1.0, 1.4))
    return vt, sol, fmap


def _direct(vt, sol, car, pts):
    x = sol.for_instance(vt.with_instance(SEEDS[car]).instance).x[:, 3]
    return field_of(pts, sol.model, sol.discretization.near_ratio, x[:, None])[:, :, 0]


def _line(fmap, y, z=1.0, n=33):
    c = fmap.centre_x_m
    return np.column_stack([np.linspace(c - 8.0, c + 8.0, n), np.full(n, y), np.full(n, z)])


def test_the_map_is_the_solution_at_its_nodes_and_close_between_them(hatch):
    """At the grid's nodes the map is the solved field of the drawn car (interpolation is exact
    there); half-way between nodes 2.7 m beside the car, within 3 % of the field's largest value
    on the line (measured 0.9 %)."""
    vt, sol, fmap = hatch
    nodes = np.column_stack([fmap.axes_m[0][5:40:7], np.full(5, fmap.axes_m[1][-6]), np.full(5, 1.0)])
    np.testing.assert_allclose(fmap.remanent_field(np.ones(5, int), nodes), _direct(vt, sol, 1, nodes),
                               rtol=1e-9, atol=1e-15)
    mid = _line(fmap, 2.75, z=1.2) + np.array([0.25, 0.0, 0.0])
    got, want = fmap.remanent_field(np.zeros(len(mid), int), mid), _direct(vt, sol, 0, mid)
    assert np.abs(got - want).max() < 0.03 * np.linalg.norm(want, axis=1).max()


def test_far_from_the_car_the_map_is_its_dipole_near_it_not(hatch):
    """9.5 m beside the car the induced field is the dipole of its induced moment within 5 % (measured
    3.1 % with the flux sheet element, 1 % with the uniform one: the frames agree, and the rest is
    the car's higher multipoles, which for either element fall as 1/r, 3.7-3.8 / 1.7 / 0.6 % of the
    field at 9.5 / 30 / 100 m from its middle). The remanent field there is the dipole's within 35 % (measured 25 % at
    the centre, 7 nT of 30 nT; 0.76-1.21x along the car: the drawn remanence's centre is not the
    car's, nearer its rear), and 2.7 m beside the car (the kerbside cars' distance) it is 0.45-2.5x
    the dipole's along the car: the dipole at the centre is what a near pass does not see."""
    vt, sol, fmap = hatch
    m0 = sol.moment_Am2((0.0, 0.0, 0.0))
    K = np.column_stack([sol.moment_Am2(e) - m0 for e in np.eye(3)])
    b = np.array([19e-6, 5e-6, -45e-6])
    centre = np.array([fmap.centre_x_m, 0.0, 0.5])  # where the street's dipoles sit
    far = np.array([[fmap.centre_x_m + dx, 9.5, 1.0] for dx in (-6.0, 0.0, 6.0)])
    b_ind = fmap.induced_field(far, np.tile(b, (3, 1)))
    np.testing.assert_allclose(b_ind, dipole_field_T(far - centre, np.tile(K @ b, (3, 1)), 1.0), rtol=0,
                               atol=0.05 * np.linalg.norm(b_ind, axis=1).max())
    m = sol.for_instance(vt.with_instance(SEEDS[0]).instance).moment_Am2((0.0, 0.0, 0.0))
    b_map = fmap.remanent_field(np.zeros(1, int), far[1:2])
    b_dip = dipole_field_T(far[1:2] - centre, m[None], 1.0)
    assert np.linalg.norm(b_map - b_dip) < 0.35 * np.linalg.norm(b_dip)
    near = _line(fmap, 2.7)
    ratio = (np.linalg.norm(fmap.remanent_field(np.zeros(len(near), int), near), axis=1)
             / np.linalg.norm(dipole_field_T(near - centre, np.tile(m, (len(near), 1)), 1.0), axis=1))
    assert ratio.min() < 0.8 and ratio.max() > 1.5, ratio


def test_the_map_is_used_only_outside_the_car_and_inside_its_grid(hatch):
    _, _, fmap = hatch
    c = fmap.centre_x_m
    pts = np.array([[c, 0.0, 1.0], [c, 10.5, 1.0], [c, 3.0, 1.0], [c, 3.0, 2.0]])
    np.testing.assert_array_equal(fmap.usable(pts), [False, False, True, False])


def test_parked_cars_use_the_map_where_it_holds(hatch):
    """The same parked cars (two drawn hatchback cars, right kerb, 2.7 m) with and without the
    solved near field: the same order of field at the ego's mount (measured 1.37x the dipoles' RMS
    on this drive: the drawn remanence sits off the cars' centres), not the same field."""
    from dataclasses import replace

    from tests.test_street_cars import _straight
    from vehiclemag.sensing.street_cars import CarMoments, ParkedCars

    vt, sol, fmap = hatch
    with_map = CarMoments.of(vt, sol, n_cars=2, first_seed=SEEDS[0], field_map=False)
    with_map = replace(with_map, field_map=fmap)
    traj = _straight(n=800)
    b_world = np.array([5e-6, 19e-6, -45e-6])
    offset = np.tile([0.0, 0.0, 1.0], (len(traj), 1))
    pc = ParkedCars(with_map, seed=3, mean_free_m=30.0, mean_parked_m=60.0, left_lateral_m=None)
    b_map = pc.field_world(traj, b_world, offset)
    b_dip = replace(pc, moments=replace(with_map, field_map=None)).field_world(traj, b_world, offset)
    rms = [np.sqrt(np.mean(np.sum(b**2, axis=1))) for b in (b_map, b_dip)]
    assert rms[1] > 1e-7 and 0.5 < rms[0] / rms[1] < 2.0, rms
    assert np.abs(b_map - b_dip).max() > 0.1 * np.abs(b_dip).max()

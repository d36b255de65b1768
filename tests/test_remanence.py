"""Remanence of the steel: one type, many cars; a car is the type's solve plus a combination of columns."""

import textwrap

import numpy as np
import pytest
import trimesh
from scipy.spatial.transform import Rotation

from _vehicles import component, mount, vehicle
from vehiclemag.errors import InputError
from vehiclemag.field.discretize import Discretization
from vehiclemag.field.response import mount_response, vehicle_solution
from vehiclemag.vehicle.description import load_vehicle, resolve_vehicle
from vehiclemag.vehicle.materials import Material
from vehiclemag.vehicle.remanence import Instance, RemanenceModel, carrier_names, draw

DISC = Discretization(shell_edge_m=0.1, solid_pitch_m=0.05, mount_grade=0.0)


def _car(model=RemanenceModel(sigma_T=0.01, car_log_sigma=0.3)):
    panel = trimesh.creation.box(extents=(0.6, 0.4, 0.3))
    parts = [
        component("panel", panel, kind="shell", mu_r=300.0, thickness_m=0.001, position=(0.0, 0.0, 0.5),
                  rotation=Rotation.from_euler("z", 20, degrees=True)),
        component("block", trimesh.creation.box(extents=(0.2, 0.15, 0.1)), mu_r=150.0,
                  position=(0.6, 0.1, 0.0), rotation=Rotation.from_euler("x", 30, degrees=True)),
        component("magnet", trimesh.creation.box(extents=(0.03, 0.03, 0.01)), mu_r=1.05,
                  remanence_T=(0, 0, 1.2), position=(-0.5, 0.0, 0.0)),
    ]
    from dataclasses import replace

    return replace(vehicle(parts, mounts={"m": mount("m", (0.1, 0.35, 0.2))}), remanence_model=model)


def test_same_seed_same_car_and_seeds_differ():
    names = ("a", "b", "c")
    model = RemanenceModel(sigma_T=0.01, car_log_sigma=0.5)
    assert np.array_equal(draw(names, model, 7), draw(names, model, 7))
    assert not np.allclose(draw(names, model, 7), draw(names, model, 8))
    # the key names the seed and the distribution
    comps = _car().components
    keys = {Instance.of(comps, model, s).key for s in (1, 2)} | {Instance.of(comps, RemanenceModel(0.02), 1).key}
    assert len(keys) == 3


def test_carriers_are_the_steel_parts_without_remanence_of_their_own():
    assert carrier_names(_car().components) == ("panel", "block")


def test_a_car_is_the_type_plus_its_parts_columns():
    """The car drawn from seed 3 answers exactly as the same vehicle whose parts carry that
    remanence in their materials, solved directly (its own ``remanent`` right-hand side). The
    draw stays below the 0.05 T from which a part counts as a magnet, so that both vehicles are
    discretized alike."""
    car = _car().with_instance(3)
    b_car = mount_response(car, [car.mount("m").position_body_m], DISC, use_cache=False).hard_iron_T[0]
    comps = []
    for c in car.components:
        if c.name in car.instance.parts:
            j_body = car.instance.remanence_T[car.instance.parts.index(c.name)]
            j_comp = c.R_body_from_component.inv().apply(j_body)
            m = c.material
            c = type(c)(**{**c.__dict__, "material": Material(m.name, m.mu_r, j_comp, m.ferromagnetic)})
        comps.append(c)
    from dataclasses import replace

    explicit = replace(car, components=tuple(comps), instance=None, content_hash=car.content_hash + "-explicit")
    b_direct = mount_response(explicit, [car.mount("m").position_body_m], DISC, use_cache=False).hard_iron_T[0]
    b_type = mount_response(car.with_instance(None), [car.mount("m").position_body_m], DISC,
                            use_cache=False).hard_iron_T[0]
    assert np.linalg.norm(b_car - b_type) > 1e-6  # the draw matters (> 1 uT) ...
    np.testing.assert_allclose(b_car, b_direct, rtol=1e-6, atol=1e-12)  # ... and is superposed exactly


def test_cars_share_the_solution_but_not_the_response_cache():
    car = _car()
    sol = vehicle_solution(car.with_instance(1), DISC)
    assert sol.remanence_parts == ("panel", "block")
    p = [car.mount("m").position_body_m]
    b1 = mount_response(car.with_instance(1), p, DISC).hard_iron_T[0]
    b2 = mount_response(car.with_instance(2), p, DISC).hard_iron_T[0]
    assert not np.allclose(b1, b2)
    np.testing.assert_array_equal(mount_response(car.with_instance(1), p, DISC).hard_iron_T[0], b1)


def test_presets_are_car_zero_by_default_and_the_type_on_request():
    assert resolve_vehicle("hatchback").instance.seed == 0
    assert resolve_vehicle("hatchback", instance=None).instance is None
    assert resolve_vehicle("hatchback", instance=12).instance.seed == 12


def _toml(tmp_path, remanence: str):
    trimesh.creation.box(extents=(0.2, 0.2, 0.2)).export(tmp_path / "box.stl")
    path = tmp_path / "car.toml"
    path.write_text(textwrap.dedent('''
        [vehicle]
        name = "car"

        [[components]]
        name = "block"
        mesh = "box.stl"
        kind = "solid"
        material = "cast_iron"
        ''') + textwrap.dedent(remanence))
    return path


def test_remanence_table(tmp_path):
    veh = load_vehicle(_toml(tmp_path, "[remanence]\nsigma_T = 0.02\ncar_log_sigma = 0.1\ninstance = 5\n"))
    assert veh.instance.seed == 5 and veh.remanence_model.sigma_T == 0.02
    assert veh.instance.parts == ("block",)
    assert load_vehicle(_toml(tmp_path, "")).instance is None  # a user's file: the type unless told


@pytest.mark.parametrize("table, message", [
    ("[remanence]\nsigma = 0.01\n", r"car.toml: unknown key\(s\) 'sigma' in \[remanence\]"),
    ("[remanence]\nsigma_T = -0.01\n", r"car.toml: \[remanence\].sigma_T must be a number >= 0"),
    ("[remanence]\ninstance = -1\n", r"car.toml: \[remanence\].instance must be an integer >= 0"),
    ("[remanence]\ninstance = 1.5\n", r"car.toml: \[remanence\].instance must be an integer >= 0"),
])
def test_bad_remanence_table(tmp_path, table, message):
    with pytest.raises(InputError, match=message):
        load_vehicle(_toml(tmp_path, table))


def test_bad_seed():
    with pytest.raises(InputError, match="vehicle seed must be an integer >= 0"):
        _car().with_instance(-2)

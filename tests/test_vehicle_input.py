"""Bad vehicle input gives a clear error naming the file, the component and the field."""

import textwrap

import numpy as np
import pytest
import trimesh

from vehiclemag.errors import GeometryError, InputError
from vehiclemag.vehicle.description import load_vehicle, resolve_vehicle


def write_vehicle(tmp_path, components: str, extra: str = "", meshes=None):
    meshes = meshes if meshes is not None else {
        "box.stl": trimesh.creation.box(extents=(0.2, 0.2, 0.2)),
        "plate.stl": trimesh.Trimesh([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], [[0, 1, 2], [0, 2, 3]]),
    }
    for name, mesh in meshes.items():
        mesh.export(tmp_path / name)
    path = tmp_path / "car.toml"
    path.write_text(textwrap.dedent('''
        [vehicle]
        name = "car"
        ''') + textwrap.dedent(components) + textwrap.dedent(extra))
    return path


GOOD = '''
[[components]]
name = "block"
mesh = "box.stl"
kind = "solid"
material = "cast_iron"
position_m = [0.5, 0, 0.3]

[[components]]
name = "roof"
mesh = "plate.stl"
kind = "shell"
thickness_m = 0.0008
material = "body_steel"
position_m = [-1.5, -0.5, 1.4]
'''


def test_good_vehicle_loads(tmp_path):
    veh = load_vehicle(write_vehicle(tmp_path, GOOD, '[mounts.dash]\nposition_m = [0, 0, 1.0]\n'))
    assert [c.name for c in veh.components] == ["block", "roof"]
    assert veh.mount("dash").position_body_m.tolist() == [0, 0, 1.0]
    assert veh.steel_mass_kg() == pytest.approx((0.008 + 0.0008) * 7850)


@pytest.mark.parametrize(
    "edit, message",
    [
        (lambda s: s.replace('kind = "solid"', 'kind = "solid"\ncolour = "red"'), r"car.toml: unknown key\(s\) 'colour' in components\[0\]"),
        (lambda s: s.replace("box.stl", "missing.stl"), r"component 'block'.*missing.stl not found"),
        (lambda s: s.replace("thickness_m = 0.0008", "thickness_m = 0.0"), r"component 'roof': thickness_m must be > 0"),
        (lambda s: s.replace('thickness_m = 0.0008\n', ''), r"component 'roof': a shell needs thickness_m"),
        (lambda s: s.replace('material = "cast_iron"', 'material = { mu_r = 0.5, ferromagnetic = true }'),
         r"component 'block'.*declared ferromagnetic but mu_r = \[0.5, 0.5, 0.5\] < 1"),
        (lambda s: s.replace('material = "cast_iron"', 'material = "cast_iron"\nremanence_T = [0, 0, 1.7]'),
         r"component 'block'.*remanence_T.*exceeds 1.6 T"),
        (lambda s: s.replace('material = "cast_iron"', 'material = "unobtainium"'), r"unknown material 'unobtainium'"),
        (lambda s: s.replace('kind = "solid"', 'kind = "liquid"'), r"kind must be one of"),
        (lambda s: s.replace('position_m = [0.5, 0, 0.3]', 'position_m = [0.5, 0]'), r"components\[0\]|position_m must be a list of 3"),
    ],
)
def test_bad_vehicle_fields(tmp_path, edit, message):
    with pytest.raises(InputError, match=message):
        load_vehicle(write_vehicle(tmp_path, edit(GOOD)))


def test_unknown_top_level_key(tmp_path):
    with pytest.raises(InputError, match=r"unknown key\(s\) 'wheels' in the top level"):
        load_vehicle(write_vehicle(tmp_path, GOOD, "[wheels]\ncount = 4\n"))


def test_solid_not_watertight(tmp_path):
    open_box = trimesh.creation.box(extents=(0.2, 0.2, 0.2))
    open_box = trimesh.Trimesh(open_box.vertices, open_box.faces[:-2])
    meshes = {"box.stl": open_box, "plate.stl": trimesh.creation.box()}
    with pytest.raises(GeometryError, match=r"component 'block'.*watertight"):
        load_vehicle(write_vehicle(tmp_path, GOOD, meshes=meshes))


def test_nan_and_degenerate_vertices(tmp_path):
    plate = trimesh.Trimesh([[0, 0, 0], [1, 0, 0], [1, 1, 0], [np.nan, 1, 0]], [[0, 1, 2], [0, 2, 3]], process=False)
    path = tmp_path / "nan.obj"
    path.write_text("v 0 0 0\nv 1 0 0\nv 1 1 0\nv nan 1 0\nf 1 2 3\nf 1 3 4\n")
    comps = GOOD.replace("plate.stl", "nan.obj")
    with pytest.raises(GeometryError, match=r"component 'roof'.*not finite|component 'roof'.*cannot read"):
        load_vehicle(write_vehicle(tmp_path, comps))
    (tmp_path / "flat.obj").write_text("v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 4\n")
    with pytest.raises(GeometryError, match=r"component 'roof'.*degenerate"):
        load_vehicle(write_vehicle(tmp_path, GOOD.replace("plate.stl", "flat.obj")))
    del plate


def test_unknown_preset_and_missing_file(tmp_path):
    with pytest.raises(InputError, match="unknown vehicle 'spaceship'"):
        resolve_vehicle("spaceship")
    with pytest.raises(InputError, match="not found"):
        load_vehicle(tmp_path / "nope.toml")


def test_presets_load():
    for name in ("hatchback", "sedan", "ev"):
        veh = resolve_vehicle(name)
        assert {"windshield", "dashboard", "vent_left", "vent_right", "console", "cup_holder",
                "steering_column"} <= set(veh.mounts)

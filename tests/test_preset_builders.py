"""The preset builders (meshes/builders/) and their dimension files (meshes/dimensions/*.toml).

The committed presets (meshes/<name>.toml and meshes/<name>/*.stl) must be exactly what
the builders make from the committed dimension files, byte for byte; a dimension edited
in the TOML must reach the geometry; a mistyped dimensions file must be refused with the
file and the key named.
"""

from __future__ import annotations

import importlib.util
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

MESHES = Path(__file__).resolve().parents[1] / "meshes"
PRESETS = ("hatchback", "sedan", "ev")


@pytest.fixture(scope="module")
def builders():
    """meshes/builders imported under a private name (it is a folder of scripts, not an installed package)."""
    name = "_vehiclemag_preset_builders"
    if name not in sys.modules:
        spec = importlib.util.spec_from_file_location(name, MESHES / "builders" / "__init__.py",
                                                      submodule_search_locations=[str(MESHES / "builders")])
        module = importlib.util.module_from_spec(spec)
        sys.modules[name] = module
        spec.loader.exec_module(module)
    return sys.modules[name]


def _build(builders, dims_path: Path, out: Path):
    output = importlib.import_module(builders.__name__ + ".output")
    dims = builders.load_dimensions(dims_path)
    car = builders.build_car(dims)
    output.write_car(car, dims, out)
    return car


@pytest.mark.parametrize("preset", PRESETS)
def test_builders_reproduce_the_committed_preset_byte_for_byte(builders, preset, tmp_path):
    _build(builders, MESHES / "dimensions" / f"{preset}.toml", tmp_path)
    made = sorted(p.relative_to(tmp_path).as_posix() for p in tmp_path.rglob("*") if p.is_file())
    committed = sorted([f"{preset}.toml"] + [f"{preset}/{p.name}" for p in (MESHES / preset).glob("*.stl")])
    assert made == committed
    differ = [f for f in made if (tmp_path / f).read_bytes() != (MESHES / f).read_bytes()]
    assert differ == [], f"rebuilt files differ from the committed ones: {differ[:5]}"


def _edited(tmp_path: Path, preset: str, old: str, new: str, name: str | None = None) -> Path:
    text = (MESHES / "dimensions" / f"{preset}.toml").read_text()
    assert text.count(old) == 1, old
    path = tmp_path / f"{name or preset}.toml"
    path.write_text(text.replace(old, new))
    return path


def test_editing_the_wheelbase_moves_the_rear_axle_and_everything_on_it(builders, tmp_path):
    path = _edited(tmp_path, "hatchback", "wheelbase_m = 2.470", "wheelbase_m = 2.600")
    built = _build(builders, path, tmp_path / "out")
    car = tomllib.loads((tmp_path / "out" / "hatchback.toml").read_text())
    ref = tomllib.loads((MESHES / "hatchback.toml").read_text())
    assert car["vehicle"]["wheelbase_m"] == 2.6
    pos = {c["name"]: c.get("position_m") for c in car["components"]}
    ref_pos = {c["name"]: c.get("position_m") for c in ref["components"]}
    for part in ("hub_rear_left", "brake_drum_rear_left", "wheel_rim_rear_right"):
        assert pos[part][0] == pytest.approx(-2.6) and ref_pos[part][0] == pytest.approx(-2.47)
        assert pos[part][1:] == ref_pos[part][1:]
    for part in ("hub_front_left", "engine_block"):
        assert pos[part] == ref_pos[part]
    # body-frame meshes follow too: the rear wheelhouse arch is centred on the rear axle
    (wheelhouse,) = [p for p in built.parts if p.name == "rear_wheelhouse_left"]
    assert wheelhouse.mesh.bounds[:, 0].mean() == pytest.approx(-2.6, abs=1e-9)


def test_a_sheet_thickness_edit_reaches_the_component_and_its_note(builders, tmp_path):
    path = _edited(tmp_path, "hatchback", "door_m = 0.0007", "door_m = 0.00075")
    _build(builders, path, tmp_path / "out")
    text = (tmp_path / "out" / "hatchback.toml").read_text()
    doors = [c for c in tomllib.loads(text)["components"] if c["name"] in ("door_front_left", "door_front_right")]
    assert [c["thickness_m"] for c in doors] == [0.00075, 0.00075]
    assert "inner panel (0.75 mm)" in text and "inner panel (0.7 mm)" in (MESHES / "hatchback.toml").read_text()


@pytest.mark.parametrize("old, new, message", [
    ("wheelbase_m = 2.470", "wheel_base_m = 2.470", "unknown key [size] wheel_base_m"),
    ("wheelbase_m = 2.470\n", "", "[size] wheelbase_m is missing"),
    ("wheelbase_m = 2.470", 'wheelbase_m = "2.47"', "[size] wheelbase_m: expected a finite number"),
    ('rear = "drum"', 'rear = "drums"', "[brakes] rear = 'drums': expected one of 'drum', 'disc'"),
    ('rear = "drum"', 'rear = "disc"', "[brakes] rear_disc_radius_m is required with [brakes] rear = 'disc'"),
    ("hatch_glass_base_xz_m = [-3.05, 0.96]", "hatch_glass_base_xz_m = [-3.05]",
     "[closures] hatch_glass_base_xz_m: expected an array of 2"),
    ("door_thickness_m = 0.10", "door_thickness_m = 0.10\ndeck_xz_m = [-3.0, 1.0]",
     "[closures] deck_xz_m is only allowed with [vehicle] style = 'sedan' (here 'hatch3')"),
    ("door_m = 0.0007", "door_m = 0.0", "[sheet_thickness] door_m: must be > 0, got 0.0"),
    ("magnet_thickness_m = 0.013", "magnet_thickness_m = -0.013", "[loudspeakers] magnet_thickness_m: must be > 0"),
    ("extents_m = [0.27, 0.40, 0.36]", "extents_m = [0.27, 0, 0.36]", "[engine] extents_m[1]: must be > 0, got 0"),
    ("rear_hatch_m = 0.0007\n", "", "[sheet_thickness] rear_hatch_m is required with [vehicle] style = 'hatch3'"),
    ('name = "hatchback"', 'name = "polo"', "[vehicle] name = 'polo' must be the file's name 'hatchback'"),
])
def test_a_mistyped_dimensions_file_is_refused_naming_file_and_key(builders, tmp_path, old, new, message):
    path = _edited(tmp_path, "hatchback", old, new)
    with pytest.raises(builders.DimensionsError) as err:
        builders.load_dimensions(path)
    assert str(err.value).startswith(f"{path}: ")
    assert message in str(err.value)


def test_the_script_reports_a_bad_file_without_a_traceback(tmp_path):
    path = _edited(tmp_path, "ev", "cell_count = 4416", "cell_count = 4416.5")
    run = subprocess.run([sys.executable, str(MESHES / "build_presets.py"), str(path), "--out", str(tmp_path / "out")],
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 2
    assert "Traceback" not in run.stderr
    assert f"{path}: [hv_battery] cell_count: expected a whole number, got 4416.5" in run.stderr
    assert not (tmp_path / "out").exists()

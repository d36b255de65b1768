"""`vehiclemag mesh check / simplify`: a CAD mesh brought to the solver's resolution, with what changed."""

from __future__ import annotations

import json

import numpy as np
import pytest
import trimesh

from vehiclemag.apps import cli
from vehiclemag.vehicle.mesh_tools import mesh_report, simplify


def test_report_flags_millimetres_and_costs_a_solve():
    rep = mesh_report(trimesh.creation.icosphere(4, radius=500.0))  # a 1 m sphere in mm
    assert any("in millimetres" in n for n in rep["notes"])
    assert rep["as_shell"]["memory_GiB"] > 1e4  # what the loader would now refuse
    ok = mesh_report(trimesh.creation.icosphere(3, radius=0.5))
    assert ok["notes"] == [] and ok["watertight"] and ok["volume_m3"] == pytest.approx(4 / 3 * np.pi * 0.125, rel=0.02)


def test_simplify_scales_decimates_and_measures_the_change():
    """A sphere of radius 0.5 m in mm, to 0.1 m edges: area and volume within 1 % of the sphere,
    surfaces within a centimetre of each other (the chord sag of 0.1 m edges is ~2.5 mm)."""
    fine = trimesh.creation.icosphere(6, radius=500.0)
    res = simplify(fine, 0.1, scale=1e-3)
    r = res.report
    assert r["triangles"][0] == len(fine.faces) and r["triangles"][1] < len(fine.faces) / 50
    assert r["watertight"] == [True, True]
    assert abs(r["volume_change"]) < 0.01 and abs(r["area_change"]) < 0.01
    assert res.mesh.volume == pytest.approx(4 / 3 * np.pi * 0.125, rel=0.01)
    assert 0 < r["max_surface_distance_m"] < 0.02
    assert 0.05 < r["median_edge_m"] < 0.2


def test_cli_mesh_commands(tmp_path, capsys):
    src = tmp_path / "part.stl"
    trimesh.creation.icosphere(5, radius=300.0).export(src)
    out = tmp_path / "part_m.stl"
    assert cli.main(["mesh", "simplify", str(src), "--scale", "0.001", "--target-edge", "0.1",
                     "--out", str(out), "--json"]) == 0
    rep = json.loads(capsys.readouterr().out)
    assert rep["triangles"][1] == len(trimesh.load(out).faces)
    assert cli.main(["mesh", "check", str(out), "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["notes"] == []
    junk = tmp_path / "junk.stl"
    junk.write_bytes(bytes(range(256)) * 8)
    assert cli.main(["mesh", "check", str(junk)]) == 2
    err = capsys.readouterr().err
    assert "not a mesh file" in err and "charset" not in err
    assert cli.main(["mesh", "simplify", str(src), "--target-edge", "0.1", "--out", str(src)]) == 2
    assert "is the input file" in capsys.readouterr().err
    assert cli.main(["mesh", "simplify", str(src), "--target-edge", "0.1", "--out", str(tmp_path)]) == 2

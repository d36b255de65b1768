"""Geometry that used to give silently wrong fields is refused at load, naming the parts
(a sheet through a solid, overlapping bodies in one solid, a mesh in millimetres), and a
solve too large for the machine is refused before the operator is allocated."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import trimesh

from _vehicles import component
from vehiclemag.errors import GeometryError, InputError
from vehiclemag.field.solve_budget import MAX_GIB_ENV, check_budget, estimate
from vehiclemag.vehicle.description import load_vehicle

SOLID = """
[[components]]
name = "block"
kind = "solid"
mesh = "block.stl"
material = "cast_iron"
"""
SHELL = """
[[components]]
name = "sheet"
kind = "shell"
mesh = "sheet.stl"
thickness_m = 0.001
material = "body_steel"
position_m = [0.0, 0.0, {z}]
"""


def _write(tmp_path: Path, body: str, meshes: dict) -> Path:
    for name, mesh in meshes.items():
        mesh.export(tmp_path / name)
    p = tmp_path / "v.toml"
    p.write_text('[vehicle]\nname = "t"\n' + body)
    return p


def _sheet(size=0.4, n=6):
    xs = np.linspace(-size / 2, size / 2, n)
    x, y = np.meshgrid(xs, xs)
    v = np.column_stack([x.ravel(), y.ravel(), np.zeros(x.size)])
    f = []
    for i in range(n - 1):
        for j in range(n - 1):
            a = i * n + j
            f += [[a, a + 1, a + n], [a + 1, a + n + 1, a + n]]
    return trimesh.Trimesh(v, np.array(f), process=False)


@pytest.mark.parametrize("z", [0.0, 0.013, -0.04])
def test_a_sheet_through_a_solid_is_refused(tmp_path, z):
    """On the block's cell-centre plane (z = 0) the solve gave NaN; off it, finite wrong numbers."""
    p = _write(tmp_path, SOLID + SHELL.format(z=z), {"block.stl": trimesh.creation.box((0.1, 0.1, 0.1)),
                                                     "sheet.stl": _sheet()})
    with pytest.raises(GeometryError, match="shell 'sheet' passes through solid 'block'"):
        load_vehicle(p)


def test_a_sheet_touching_or_clear_of_a_solid_is_accepted(tmp_path):
    for z in (0.05, 0.0505, 0.2):  # on the top face, just above it, far above
        p = _write(tmp_path, SOLID + SHELL.format(z=z), {"block.stl": trimesh.creation.box((0.1, 0.1, 0.1)),
                                                         "sheet.stl": _sheet()})
        assert len(load_vehicle(p).components) == 2


def test_overlapping_bodies_in_one_solid_are_refused(tmp_path):
    """Two intersecting boxes exported as one STL: the voxelizer dropped the overlap and scaled
    the remanence by the double-counted volume (b off by a factor ~2)."""
    a = trimesh.creation.box((0.2, 0.1, 0.1))
    b = trimesh.creation.box((0.2, 0.1, 0.1))
    b.apply_translation([0.1, 0.03, 0.02])
    p = _write(tmp_path, SOLID, {"block.stl": trimesh.util.concatenate([a, b])})
    with pytest.raises(GeometryError, match="bodies 0 and 1 intersect"):
        load_vehicle(p)
    bar_x, bar_y = trimesh.creation.box((0.4, 0.05, 0.05)), trimesh.creation.box((0.05, 0.4, 0.06))
    p = _write(tmp_path, SOLID, {"block.stl": trimesh.util.concatenate([bar_x, bar_y])})  # a cross
    with pytest.raises(GeometryError, match="bodies 0 and 1 intersect"):  # no vertex of one inside the other
        load_vehicle(p)
    apart = b.copy()
    apart.apply_translation([0.2, 0.0, 0.0])  # two separate bodies are fine
    hollow_inner = trimesh.creation.box((0.1, 0.05, 0.05))
    hollow_inner.invert()  # a cavity: wholly inside, inward normals
    for ok in (trimesh.util.concatenate([a, apart]), trimesh.util.concatenate([a, hollow_inner])):
        p = _write(tmp_path, SOLID, {"block.stl": ok})
        assert load_vehicle(p).components[0].name == "block"


def test_a_mesh_in_millimetres_is_refused_with_the_factor(tmp_path):
    box = trimesh.creation.box((4000.0, 1800.0, 1500.0))  # a car exported in mm
    p = _write(tmp_path, SOLID, {"block.stl": box})
    with pytest.raises(InputError, match=r"4,000\.0 m long.*in millimetres, scale it by 0\.001"):
        load_vehicle(p)


def test_a_solve_past_the_memory_limit_is_refused_before_assembly(monkeypatch):
    """400,000 triangles would have ended in 'Unable to allocate 591 GiB'."""

    class Big:
        sheets = range(200_000)
        cells = range(1_000)
        n_dof = 2 * 200_000 + 3 * 1_000

    est = estimate(Big.n_dof)
    assert est.memory_gib == pytest.approx(4 * Big.n_dof**2 / 2**30 + 0.35, rel=1e-9)
    with pytest.raises(InputError, match=r"403,000 unknowns, a dense operator of 605.4 GiB.*mesh simplify"):
        check_budget(Big, "cad")
    monkeypatch.setenv(MAX_GIB_ENV, "0.5")

    class Small(Big):
        sheets = range(6_000)
        cells = range(0)
        n_dof = 12_000

    with pytest.raises(InputError, match="more than the 0.5 GiB allowed"):
        check_budget(Small, "hatchback-sized")
    monkeypatch.setenv(MAX_GIB_ENV, "lots")
    with pytest.raises(InputError, match="expected a number of GiB"):
        check_budget(Small, "x")


def test_the_flux_elements_kept_cell_couplings_count_in_the_budget(monkeypatch):
    """The flux element keeps the couplings between cells and sheets in float64 for the
    refinement: 2 n_sheet_dof 3 C entries, counted before the solve (0.77 GB for 10,805 sheet
    unknowns and 1,476 cells); the other elements keep none."""
    from vehiclemag.field.solve_budget import kept_bytes

    class Flux:
        sheet_element = "flux"
        sheets = range(6_370)
        cells = range(1_476)
        n_sheet_dof = 10_805
        n_dof = 10_805 + 3 * 1_476

    assert kept_bytes(Flux) == 8.0 * 2 * 10_805 * 3 * 1_476
    assert estimate(Flux.n_dof, kept_bytes(Flux)).memory_bytes - estimate(Flux.n_dof).memory_bytes == kept_bytes(Flux)

    class Uniform(Flux):
        sheet_element = "uniform"

    assert kept_bytes(Uniform) == 0.0
    monkeypatch.setenv(MAX_GIB_ENV, "1.5")  # the operator alone (0.86 + 0.35 GiB) fits, with the couplings not
    check_budget(Uniform, "uniform")
    with pytest.raises(InputError, match=r"with 0\.7 GiB of cell couplings kept for the refinement"):
        check_budget(Flux, "ev")

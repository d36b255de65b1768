#!/usr/bin/env python
"""Build the preset vehicles: meshes (binary STL) and vehicle TOML files.

Run from anywhere::

    python meshes/build_presets.py                 # every meshes/dimensions/*.toml
    python meshes/build_presets.py sedan           # one preset
    python meshes/build_presets.py my_car.toml --out /tmp/cars

For each preset it reads the named dimensions ``meshes/dimensions/<name>.toml``, runs
the subsystem builders (``meshes/builders/``), writes ``<out>/<name>.toml`` and
``<out>/<name>/*.stl`` (format: ``docs/vehicle-format.md``; ``out`` is ``meshes/`` by
default) and prints a summary (components, triangles, steel area and mass). The output
is deterministic: the geometry is pure numpy arithmetic and trimesh writes a zero STL
header. How to edit a preset: ``meshes/README.md``.

Geometry conventions (``vehiclemag.frames``): body frame ISO 8855, x forward,
y left, z up, origin on the ground below the centre of the FRONT axle. The car
therefore spans x = +front_overhang (front bumper) to x = -(wheelbase +
rear_overhang) (rear bumper); the front wheel centres are at x = 0, the rear
ones at x = -wheelbase. All presets are left-hand drive (driver at y = +0.37 m).

Modelling choices (read before changing):

* Shells are the MID-SURFACE of the sheet; one mesh may hold several sheets
  (a door is a closed box: outer skin + inner panel + edges). Glass is absent,
  so the window openings are simply holes between pillars, rails and panels.
* Closed sections (pillars, sills, rails, beams, tubes) are rectangular or
  polygonal tubes of sheet whose ends are left open.
* Neighbouring parts keep gaps of ~1 cm instead of overlapping (spot welds are
  magnetically irrelevant at the 5-15 cm cell size of the solver).
* Shell meshes are the magnetostatic elements, built at the model resolution (see
  builders/mesh.py): panels ~0.2 m near-equilateral / right-isoceles triangles
  (structured grids, or a lattice Delaunay mesh of the planar outline), closed
  sections as prisms (3-6 facets, perimeter = the circle's) with segments <= 0.25 m
  (0.4 m for the body's box sections) and <= 5.7 facet widths. No triangle has
  max edge / min altitude > 6. That bound makes thin tubes expensive (triangles per
  metre ~ facets^2 / radius), so tubes below 30 mm radius are triangular prisms and
  the shell count is ~3,100-3,400 per car, not the 2,600 first aimed at.
* Solids are watertight envelopes (engine block, gear cluster, discs, shafts,
  magnets, stator). Where the envelope is not full metal the remanence is the
  metal's value times the fill fraction (so the moment J*V/mu0 stays right);
  the permeability is left at the library value because the induced moment of a
  compact high-mu body is limited by its shape (demagnetization), not by mu_r.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from builders import DimensionsError, build_car, load_dimensions  # noqa: E402
from builders.checks import check, summary  # noqa: E402
from builders.output import write_car  # noqa: E402

DIMENSIONS = HERE / "dimensions"


def _dimensions_path(preset: str) -> Path:
    """A preset name (meshes/dimensions/<name>.toml) or a path to a dimensions file."""
    if preset.endswith(".toml"):
        return Path(preset)
    path = DIMENSIONS / f"{preset}.toml"
    if not path.is_file():
        known = ", ".join(sorted(p.stem for p in DIMENSIONS.glob("*.toml")))
        raise DimensionsError(f"no preset {preset!r}: {path} does not exist (presets: {known})")
    return path


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description="Build preset vehicles (TOML + STL) from meshes/dimensions/*.toml.")
    ap.add_argument("presets", nargs="*", help="preset names or dimensions TOML paths (default: every preset)")
    ap.add_argument("--out", type=Path, default=HERE, help="output folder (default: meshes/, in place)")
    ap.add_argument("--no-check", action="store_true", help="skip the contact and mesh checks (faster)")
    args = ap.parse_args(argv)
    try:
        paths = ([_dimensions_path(p) for p in args.presets] if args.presets
                 else sorted(DIMENSIONS.glob("*.toml")))
        dims = [load_dimensions(p) for p in paths]
    except DimensionsError as e:
        print(f"build_presets: error: {e}", file=sys.stderr)
        return 2
    for d in dims:
        car = build_car(d)
        info = write_car(car, d, args.out)
        print("\n".join(summary(car, info["triangles"], [] if args.no_check else check(car))), flush=True)
    size = sum(f.stat().st_size for f in args.out.rglob("*") if f.is_file())
    print(f"{args.out} total size {size / 1e6:.2f} MB")
    return 0


if __name__ == "__main__":
    sys.exit(main())

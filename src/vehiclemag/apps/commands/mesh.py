"""``vehiclemag mesh check FILE`` and ``vehiclemag mesh simplify FILE --target-edge E --out OUT``."""

from __future__ import annotations

from pathlib import Path

from vehiclemag.apps.commands._output import add_json_flag, check_output_file, print_json
from vehiclemag.errors import InputError


def _positive(text: str) -> float:
    import argparse
    import math

    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a positive number, got {text!r}") from None
    if not (math.isfinite(v) and v > 0):
        raise argparse.ArgumentTypeError(f"expected a positive number, got {text!r}")
    return v


def register(sub) -> None:
    p = sub.add_parser("mesh", help="check a mesh file against the solver, or decimate it to the solver's resolution")
    msub = p.add_subparsers(dest="mesh_command", metavar="ACTION", required=True)
    c = msub.add_parser("check", help="triangles, bodies, closed, extent and units, edge lengths, solve cost")
    c.add_argument("file", metavar="FILE")
    add_json_flag(c)
    c.set_defaults(func=run_check)
    s = msub.add_parser("simplify", help="scale and decimate a mesh; report what changed")
    s.add_argument("file", metavar="FILE")
    s.add_argument("--target-edge", metavar="M", type=_positive, required=True,
                   help="edge length to decimate to [m] (the presets' shells: 0.1)")
    s.add_argument("--scale", metavar="F", type=_positive, default=1.0,
                   help="scale factor applied first (0.001 for a mesh in millimetres)")
    s.add_argument("--out", metavar="OUT", required=True, help="the decimated mesh (STL, OBJ, PLY...)")
    add_json_flag(s)
    s.set_defaults(func=run_simplify)


def _print(d: dict, indent: str = "") -> None:
    for k, v in d.items():
        if isinstance(v, dict):
            print(f"{indent}{k}:")
            _print(v, indent + "  ")
        elif isinstance(v, list) and v and isinstance(v[0], str):
            for line in v:
                print(f"{indent}note: {line}")
        else:
            print(f"{indent}{k}: {v}")


def run_check(args) -> int:
    from vehiclemag.vehicle.mesh_tools import mesh_report, read_mesh

    rep = {"file": str(args.file), **mesh_report(read_mesh(args.file))}
    print_json(rep) if args.json else _print(rep)
    return 0


def run_simplify(args) -> int:
    from vehiclemag.vehicle.mesh_tools import read_mesh, simplify

    src, out = Path(args.file), Path(args.out)
    if out.resolve() == src.resolve():
        raise InputError(f"--out {out}: is the input file; write the decimated mesh elsewhere")
    if not out.suffix:
        raise InputError(f"--out {out}: needs a file extension (.stl, .obj, .ply) to choose the format")
    check_output_file(out, "--out")
    result = simplify(read_mesh(src), args.target_edge, args.scale)
    try:
        result.mesh.export(out)
    except Exception as err:
        raise InputError(f"--out {out}: cannot write this format: {err}") from None
    rep = {"file": str(src), "out": str(out), **result.report}
    print_json(rep) if args.json else _print(rep)
    return 0

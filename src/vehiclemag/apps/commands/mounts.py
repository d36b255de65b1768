"""``vehiclemag mounts``: the mount presets a vehicle supports (point + phone orientation)."""

from __future__ import annotations

from vehiclemag.apps.commands._output import add_json_flag, print_json
from vehiclemag.drive.defaults import DEFAULT_MOUNT, DEFAULT_VEHICLE


def register(sub) -> None:
    p = sub.add_parser("mounts", help="list the phone mount presets of a vehicle (point and orientation)",
                       description="Mount presets: a vehicle mount point plus the phone's orientation "
                                   "R_body_from_phone (Android phone axes in the ISO 8855 body frame). "
                                   "Any POINT:ORIENTATION or POINT:z,y,x [deg] is accepted by `drive`.")
    p.add_argument("--vehicle", metavar="V", default=DEFAULT_VEHICLE,
                   help=f"preset name or TOML file (default {DEFAULT_VEHICLE})")
    add_json_flag(p)
    p.set_defaults(func=run)


def run(args) -> int:
    from vehiclemag.vehicle.mount import ORIENTATIONS, mounts_for
    from vehiclemag.vehicle.description import resolve_vehicle

    veh = resolve_vehicle(args.vehicle)
    rows = mounts_for(veh)
    if args.json:
        print_json({"vehicle": veh.name, "default": DEFAULT_MOUNT, "mounts": rows,
                    "orientations": list(ORIENTATIONS)})
        return 0
    print(f"mounts of {veh.name} (default {DEFAULT_MOUNT}); position in the body frame [m]")
    for r in rows:
        pos = ", ".join(f"{v:+.3f}" for v in r["position_body_m"])
        print(f"  {r['name']:<16} {r['point']:<16} [{pos}]  {r['orientation']:<24} {r['description']}")
    print(f"orientations: {', '.join(ORIENTATIONS)}, portrait_tilted_back_<deg>, or z,y,x angles [deg]")
    return 0

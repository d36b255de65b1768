"""``vehiclemag field``: the vehicle's affine field map at a mount point or any point."""

from __future__ import annotations

import numpy as np

from vehiclemag.apps.commands import _args
from vehiclemag.apps.commands._output import add_json_flag, print_json
from vehiclemag.sensing.earth_field import DEFAULT_SITE, default_earth_field
from vehiclemag.field.discretize import Discretization
from vehiclemag.field.hard_iron_sources import cancellation, remanent_part_fields
from vehiclemag.field.response import check_points_outside, response_from_solution, vehicle_solution
from vehiclemag.frames import T_PER_UT, attitude
from vehiclemag.vehicle.description import DEFAULT_VEHICLE, PRESET_DEFAULT, resolve_vehicle, vehicle_seed

DEFAULT_MOUNT = "dashboard"


def register(sub) -> None:
    p = sub.add_parser(
        "field",
        help="soft iron W, hard iron b and circuit fields c_k at a mount or point",
        description=(
            "Print the affine map B_body = W B_earth_body + b + sum_k c_k I_k at a point of the "
            "vehicle (body frame, ISO 8855), with the local Earth field (IGRF-14 at the default "
            "site) and the distorted field for the given heading with the circuits at their "
            "nominal currents. It also lists the free-space field of each remanent part at the "
            "point (nothing induced) and how much their sum cancels: sum_k |B_k| / |b|, large "
            "where b is the small difference of larger fields (a console between two door "
            "woofers), which is where b is most sensitive to the model."
        ),
    )
    p.add_argument("--vehicle", default=DEFAULT_VEHICLE, help="preset name or vehicle TOML path")
    p.add_argument("--vehicle-seed", metavar="K", type=vehicle_seed, default=PRESET_DEFAULT,
                   help="car K of the vehicle type: the remanence drawn for its steel (docs/remanence.md), or "
                        "'type' for none; default car 0 of a preset, else the file's [remanence].instance or the type")
    where = p.add_mutually_exclusive_group()
    where.add_argument("--mount", help=f"named mount point (default {DEFAULT_MOUNT})")
    where.add_argument("--point", nargs=3, type=_args.finite, metavar=("X", "Y", "Z"), help="point [m], body frame")
    p.add_argument("--heading-deg", type=_args.finite, default=0.0, help="vehicle true heading [deg] (default 0)")
    add_json_flag(p)
    p.set_defaults(func=run)


def run(args) -> int:
    veh = resolve_vehicle(args.vehicle, args.vehicle_seed)
    if args.point is not None:
        point = np.array(args.point, dtype=float)
        mount = None
    else:
        mount = args.mount or DEFAULT_MOUNT
        point = veh.mount(mount).position_body_m
    disc = Discretization()
    check_points_outside(veh, point[None])  # before any solve
    sol = vehicle_solution(veh, disc)  # the solved model, cached: the map and the parts' cells
    resp = response_from_solution(veh, sol, point[None])
    part_names, part_fields = remanent_part_fields(sol.model, point[None], disc.near_ratio)
    cancel = float(cancellation(part_fields, resp.hard_iron_T)[0]) if part_names else float("nan")
    earth = default_earth_field()
    b_earth_body = attitude(np.radians(args.heading_deg)).inv().apply(np.array(earth.b_world_T))
    currents = veh.nominal_currents_A()
    b_field = resp.field_body_T(b_earth_body, currents if len(currents) else None)
    out = {
        "vehicle": veh.name,
        "vehicle_seed": None if veh.instance is None else veh.instance.seed,
        "mount": mount,
        "point_m": point.tolist(),
        "soft_iron": resp.soft_iron[0].tolist(),
        "hard_iron_uT": (resp.hard_iron_T[0] / T_PER_UT).tolist(),
        "circuits_uT_per_A": {
            n: (resp.circuits_T_per_A[0, k] / T_PER_UT).tolist() for k, n in enumerate(resp.circuit_names)
        },
        "nominal_currents_A": dict(zip(resp.circuit_names, currents.tolist())),
        "cells": resp.n_elements,
        "remanent_parts_uT": {n: (part_fields[0, :, k] / T_PER_UT).tolist() for k, n in enumerate(part_names)},
        "hard_iron_cancellation": cancel if np.isfinite(cancel) else None,  # None: no parts, or b exactly 0
        "heading_deg": args.heading_deg,
        "site": {k: str(v) for k, v in DEFAULT_SITE.items()},
        "earth_field_body_uT": (b_earth_body / T_PER_UT).tolist(),
        "field_body_uT": (b_field / T_PER_UT).tolist(),
    }
    if args.json:
        print_json(out)
        return 0
    where = f"mount {mount!r}" if mount else "point"
    print(f"{veh.name}, {where} at {np.round(point, 3).tolist()} m (body frame), {resp.n_elements} elements")
    print("soft iron W:")
    for row in resp.soft_iron[0]:
        print("   " + " ".join(f"{v:+.4f}" for v in row))
    print("hard iron b [uT]:      " + " ".join(f"{v:+8.2f}" for v in out["hard_iron_uT"]))
    if part_names:
        mags = np.linalg.norm(part_fields[0], axis=0) / T_PER_UT
        top = np.argsort(-mags)[:3]
        print(f"  remanent parts' own fields sum to {mags.sum():.2f} uT in magnitude "
              f"(cancellation x{cancel:.1f}); largest: "
              + ", ".join(f"{part_names[k]} {mags[k]:.2f} uT" for k in top))
    for n, c in out["circuits_uT_per_A"].items():
        print(f"circuit {n:<14} [uT/A]: " + " ".join(f"{v:+8.4f}" for v in c)
              + f"   (nominal {out['nominal_currents_A'][n]:g} A)")
    print("Earth field [uT]:      " + " ".join(f"{v:+8.2f}" for v in out["earth_field_body_uT"])
          + f"   (IGRF-14, heading {args.heading_deg:g} deg)")
    print("distorted field [uT]:  " + " ".join(f"{v:+8.2f}" for v in out["field_body_uT"]))
    return 0

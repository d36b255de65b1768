"""``vehiclemag vehicles``: the shipped vehicle presets and their magnetic size."""

from __future__ import annotations

import numpy as np

from vehiclemag.apps.commands._output import add_json_flag, print_json
from vehiclemag.sensing.earth_field import DEFAULT_SITE, default_earth_field
from vehiclemag.field.discretize import Discretization
from vehiclemag.field.response import vehicle_solution
from vehiclemag.frames import attitude
from vehiclemag.vehicle.description import preset_names, resolve_vehicle


def register(sub) -> None:
    p = sub.add_parser(
        "vehicles",
        help="list the vehicle presets (components, steel mass, magnetic moment)",
        description=(
            "List the shipped vehicle presets with their component count, steel mass and "
            "total magnetic moment (remanent plus induced) in the local Earth field, heading "
            "north on level ground, at the default site (IGRF-14). The first call solves each "
            "preset (tens of seconds); results are cached on disk."
        ),
    )
    add_json_flag(p)
    p.set_defaults(func=run)


def summary(name: str) -> dict:
    veh = resolve_vehicle(name)
    sol = vehicle_solution(veh, Discretization())
    earth = default_earth_field()
    b_body = attitude(0.0).inv().apply(np.array(earth.b_world_T))
    m_total = sol.moment_Am2(b_body)
    m_rem = sol.moment_Am2((0.0, 0.0, 0.0))
    return {
        "name": veh.name,
        "description": veh.description,
        "components": len(veh.components),
        "magnetic_components": len(veh.magnetic_components),
        "circuits": len(veh.circuits),
        "mounts": sorted(veh.mounts),
        "steel_mass_kg": round(veh.steel_mass_kg(), 1),
        "elements": sol.model.n_elements,
        "moment_body_Am2": np.round(m_total, 2).tolist(),
        "moment_Am2": round(float(np.linalg.norm(m_total)), 2),
        "remanent_moment_Am2": round(float(np.linalg.norm(m_rem)), 2),
    }


def run(args) -> int:
    rows = [summary(n) for n in preset_names()]
    if args.json:
        print_json({"site": {k: str(v) for k, v in DEFAULT_SITE.items()}, "vehicles": rows})
        return 0
    print(f"{'vehicle':<11}{'parts':>6}{'steel kg':>10}{'elements':>10}{'|m| A m^2':>11}{'remanent':>10}  description")
    for r in rows:
        print(
            f"{r['name']:<11}{r['components']:>6}{r['steel_mass_kg']:>10.0f}{r['elements']:>10}"
            f"{r['moment_Am2']:>11.0f}{r['remanent_moment_Am2']:>10.0f}  {r['description']}"
        )
    return 0

"""``vehiclemag routes``: list the shipped SUMO scenarios."""

from __future__ import annotations

from vehiclemag.drive import scenarios
from vehiclemag.apps.commands._output import add_json_flag, print_json


def register(subparsers) -> None:
    p = subparsers.add_parser("routes", help="list the shipped SUMO scenarios (routes/)")
    add_json_flag(p)
    p.set_defaults(func=run)


def run(args) -> int:
    rows = []
    for sc in scenarios.catalogue():
        geo = sc.georef()
        rows.append({
            "name": sc.name,
            "description": sc.description,
            "net": str(sc.net_file),
            "routes": [str(r) for r in sc.route_files],
            "ego": sc.ego_id,
            "duration_s": sc.duration_s,
            "georeference": "anchor" if geo.anchored else "projection",
            "projection": geo.proj_string,
            "anchor_lon_deg": sc.anchor_lon_deg,
            "anchor_lat_deg": sc.anchor_lat_deg,
            "attribution": sc.attribution,
        })
    if args.json:
        print_json({"scenarios": rows})
    else:
        for r in rows:
            geo = (f"anchor {r['anchor_lon_deg']:.4f}, {r['anchor_lat_deg']:.4f}" if r["georeference"] == "anchor"
                   else r["projection"].split(" +ellps")[0])
            print(f"{r['name']:<18} {r['duration_s']:6.0f} s  {geo:<28} {r['description']}")
    return 0

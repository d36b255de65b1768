"""Build the shipped SUMO scenarios in this folder (the built files are committed).

Run from a checkout:  ``python routes/build_scenarios.py [NAME ...]``

Everything comes from the eclipse-sumo package (netgenerate, netconvert,
duarouter, randomTrips.py, sumolib and the OSM-derived networks it ships under
``tools/game``); nothing is downloaded. Each scenario folder gets
``NAME.net.xml``, ``NAME.bg.rou.xml`` (background traffic, randomTrips with a
seed), ``NAME.ego.rou.xml`` (the ego vehicle ``ego`` and its route) and
``scenario.toml``. Seeds are fixed below, so a rebuild with the same SUMO
version reproduces the files.

Scenarios
    grid_town         netgenerate grid, 7x7 junctions, 120 m blocks, traffic lights.
    spider_town       netgenerate spider (radial) net, 8 arms, 5 rings.
    calibration_town  plain-XML town: a one-way loop (r = 30 m) the ego circles 3
                      times, then ~8 min of town driving on a 5x5 grid.
    rural_road        plain-XML curvy two-way road, 6 km, hills (pitch), 90 km/h.
    narrow_town       grid_town's streets (its net, not copied) driven as a 30 km/h town with the
                      real car logs' accelerations, anchored in Boston.
    braunschweig      real city streets (OpenStreetMap, via SUMO's bs3d demo), UTM 32N.
    berlin_a10        real motorway junction (OpenStreetMap, via SUMO's A10KW demo), UTM 33N.
"""

from __future__ import annotations

import math
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent / "src"))

from vehiclemag.drive.demand import (  # noqa: E402
    EGO_VTYPE_ID,
    random_ego_route,
    random_trips,
    sumo_binary,
    sumo_home,
    write_ego_routes,
)


def run(cmd):
    print("+", " ".join(str(c) for c in cmd), flush=True)
    subprocess.run([str(c) for c in cmd], check=True)


def write_scenario_toml(folder: Path, name: str, description: str, *, anchor=None, duration_s=600.0,
                        attribution=None, net=None):
    lines = [
        f'name = "{name}"',
        f'description = "{description}"',
        f'net = "{net or name + ".net.xml"}"',
        f'routes = ["{name}.bg.rou.xml", "{name}.ego.rou.xml"]',
        'ego = "ego"',
        f"duration_s = {duration_s:.1f}",
    ]
    if anchor is not None:
        lines.append("# The net has no projection: this is the lon/lat [deg] of its origin (x = y = 0).")
        lines.append(f"anchor_lon_deg = {anchor[0]:.6f}")
        lines.append(f"anchor_lat_deg = {anchor[1]:.6f}")
        lines.append(f"anchor_alt_m = {anchor[2]:.1f}")
    if attribution:
        lines.append(f'attribution = "{attribution}"')
    (folder / "scenario.toml").write_text("\n".join(lines) + "\n")


def demand(folder: Path, name: str, *, seed: int, period_s: float, ego_length_m: float,
           start_edge=None, ego_edges=None, min_distance_m=300.0, comment=""):
    net = folder / f"{name}.net.xml"
    random_trips(net, folder / f"{name}.bg.rou.xml", seed=seed, end_s=3600.0, period_s=period_s,
                 min_distance_m=min_distance_m)
    if ego_edges is None:
        ego_edges = random_ego_route(net, seed=seed + 1, min_length_m=ego_length_m, start_edge=start_edge)
    write_ego_routes(folder / f"{name}.ego.rou.xml", ego_edges, comment=comment or f"seed {seed + 1}")


# --------------------------------------------------------------------------- generated towns
def build_grid_town():
    name, folder = "grid_town", HERE / "grid_town"
    folder.mkdir(exist_ok=True)
    run([sumo_binary("netgenerate"), "--grid", "--grid.number", 7, "--grid.length", 120,
         "--default.lanenumber", 1, "--default.speed", 13.89, "--default-junction-type", "traffic_light",
         "--no-turnarounds.except-deadend", "true", "--seed", 11, "-o", folder / f"{name}.net.xml"])
    demand(folder, name, seed=11, period_s=4.0, ego_length_m=6000.0)
    write_scenario_toml(folder, name, "Generated 7x7 grid town, 120 m blocks, 50 km/h, traffic lights",
                        anchor=(11.575, 48.137, 520.0))  # Munich


def build_spider_town():
    name, folder = "spider_town", HERE / "spider_town"
    folder.mkdir(exist_ok=True)
    run([sumo_binary("netgenerate"), "--spider", "--spider.arm-number", 8, "--spider.circle-number", 5,
         "--spider.space-radius", 110, "--default.lanenumber", 1, "--default.speed", 13.89,
         "--no-turnarounds.except-deadend", "true", "--seed", 12, "-o", folder / f"{name}.net.xml"])
    demand(folder, name, seed=12, period_s=4.0, ego_length_m=8000.0)
    write_scenario_toml(folder, name, "Generated radial (spider) town, 8 arms, 5 rings of 110 m",
                        anchor=(8.4037, 49.0134, 115.0))  # Karlsruhe, a radial city


def _arc_shape(cx, cy, r, a0, a1, n=8):
    """Counter-clockwise arc points from angle a0 to a1 [rad, maths convention]."""
    a = np.linspace(a0, a1, n + 1)
    return " ".join(f"{cx + r * math.cos(t):.2f},{cy + r * math.sin(t):.2f}" for t in a)


def build_calibration_town():
    """A 5x5 town grid (150 m blocks) with a one-way loop of r = 30 m west of it.

    The ego enters the loop, circles it 3 times (full heading coverage, ~70 s),
    leaves and drives through the town (~8 min): the project's demo drive.
    """
    name, folder = "calibration_town", HERE / "calibration_town"
    folder.mkdir(exist_ok=True)
    n, block = 5, 150.0
    cx, cy, r = -180.0, 300.0, 30.0
    nodes, edges = [], []
    for i in range(n):
        for j in range(n):
            tl = 0 < i < n - 1 and 0 < j < n - 1
            nodes.append(f'<node id="g{i}_{j}" x="{i * block:.1f}" y="{j * block:.1f}" '
                         f'type="{"traffic_light" if tl else "priority"}"/>')
    for i in range(n):
        for j in range(n):
            for di, dj in ((1, 0), (0, 1)):
                a, b = f"g{i}_{j}", f"g{i + di}_{j + dj}"
                if i + di < n and j + dj < n:
                    for u, v in ((a, b), (b, a)):
                        edges.append(f'<edge id="{u}to{v}" from="{u}" to="{v}" numLanes="1" speed="13.89" '
                                     'priority="2"/>')
    k = 8
    for m in range(k):
        a = 2 * math.pi * m / k
        nodes.append(f'<node id="loop{m}" x="{cx + r * math.cos(a):.2f}" y="{cy + r * math.sin(a):.2f}" '
                     'type="priority"/>')
    for m in range(k):
        a0, a1 = 2 * math.pi * m / k, 2 * math.pi * (m + 1) / k
        edges.append(f'<edge id="loop_{m}" from="loop{m}" to="loop{(m + 1) % k}" numLanes="1" speed="8.33" '
                     f'priority="3" shape="{_arc_shape(cx, cy, r, a0, a1)}"/>')
    edges.append('<edge id="loop_in" from="g0_2" to="loop0" numLanes="1" speed="8.33" priority="2"/>')
    edges.append('<edge id="loop_out" from="loop0" to="g0_2" numLanes="1" speed="8.33" priority="2"/>')
    with tempfile.TemporaryDirectory() as tmp:
        nod, edg = Path(tmp) / "x.nod.xml", Path(tmp) / "x.edg.xml"
        nod.write_text("<nodes>\n" + "\n".join(nodes) + "\n</nodes>\n")
        edg.write_text("<edges>\n" + "\n".join(edges) + "\n</edges>\n")
        run([sumo_binary("netconvert"), "-n", nod, "-e", edg, "--no-turnarounds.except-deadend", "true",
             "-o", folder / f"{name}.net.xml"])
    laps = [f"loop_{m}" for m in range(k)] * 3
    town = random_ego_route(folder / f"{name}.net.xml", seed=14, min_length_m=4200.0, start_edge="loop_out")
    ego_edges = ["g1_2tog0_2", "loop_in"] + laps + town
    demand(folder, name, seed=13, period_s=6.0, ego_length_m=0.0, ego_edges=ego_edges,
           comment="ego: enter the loop, 3 laps, then town route seed 14")
    write_scenario_toml(
        folder, name,
        "Calibration drive: 3 laps of a 30 m loop (full heading coverage), then ~8 min through a 5x5 town",
        anchor=(-122.335, 47.608, 50.0), duration_s=600.0)  # Seattle (declination ~15 deg E)


def build_rural_road():
    """A 6 km curvy two-way road: curvature a sum of sinusoids, |kappa| <= 1/300 m, rolling hills."""
    name, folder = "rural_road", HERE / "rural_road"
    folder.mkdir(exist_ok=True)
    ds, length = 10.0, 6000.0
    s = np.arange(0.0, length + ds, ds)
    kappa = (1 / 300.0) * (0.6 * np.sin(2 * np.pi * s / 1500.0) + 0.4 * np.sin(2 * np.pi * s / 650.0 + 1.0))
    heading = 0.6 + np.concatenate([[0.0], np.cumsum(0.5 * (kappa[1:] + kappa[:-1]) * ds)])  # clockwise
    x = np.concatenate([[0.0], np.cumsum(np.sin(heading[:-1] + 0.5 * np.diff(heading)) * ds)])
    y = np.concatenate([[0.0], np.cumsum(np.cos(heading[:-1] + 0.5 * np.diff(heading)) * ds)])
    z = 200.0 + 25.0 * np.sin(2 * np.pi * s / 2000.0) + 8.0 * np.sin(2 * np.pi * s / 700.0)  # grade < 12 %
    node_idx = np.arange(0, len(s), 100)  # a node each km
    nodes = [f'<node id="r{m}" x="{x[i]:.2f}" y="{y[i]:.2f}" z="{z[i]:.2f}" type="priority"/>'
             for m, i in enumerate(node_idx)]
    edges = []
    for m in range(len(node_idx) - 1):
        i0, i1 = node_idx[m], node_idx[m + 1]
        fwd = " ".join(f"{x[i]:.2f},{y[i]:.2f},{z[i]:.2f}" for i in range(i0, i1 + 1))
        bwd = " ".join(f"{x[i]:.2f},{y[i]:.2f},{z[i]:.2f}" for i in range(i1, i0 - 1, -1))
        edges.append(f'<edge id="r{m}f" from="r{m}" to="r{m + 1}" numLanes="1" speed="25" shape="{fwd}"/>')
        edges.append(f'<edge id="r{m}b" from="r{m + 1}" to="r{m}" numLanes="1" speed="25" shape="{bwd}"/>')
    nseg = len(node_idx) - 1
    # a one-way turning loop (r = 25 m, 30 km/h) beyond each end, instead of a U-turn on the spot
    loops = {}
    for tag, i, out_heading in (("A", 0, heading[0] + np.pi), ("B", len(s) - 1, heading[-1])):
        r_loop, end_node = 25.0, f"r{0 if tag == 'A' else nseg}"
        cx, cy = x[i] + r_loop * np.sin(out_heading), y[i] + r_loop * np.cos(out_heading)
        a_attach = math.atan2(y[i] - cy, x[i] - cx)  # maths angle of the attach point on the circle
        ids = [end_node] + [f"loop{tag}{q}" for q in range(1, 4)]
        for q in range(1, 4):
            a = a_attach + q * np.pi / 2
            nodes.append(f'<node id="loop{tag}{q}" x="{cx + r_loop * math.cos(a):.2f}" '
                         f'y="{cy + r_loop * math.sin(a):.2f}" z="{z[i]:.2f}" type="priority"/>')
        names = []
        for q in range(4):
            a0 = a_attach + q * np.pi / 2
            names.append(f"loop{tag}_{q}")
            edges.append(f'<edge id="loop{tag}_{q}" from="{ids[q]}" to="{ids[(q + 1) % 4]}" numLanes="1" '
                         f'speed="8.33" shape="{_arc_shape(cx, cy, r_loop, a0, a0 + np.pi / 2)}"/>')
        loops[tag] = names
    with tempfile.TemporaryDirectory() as tmp:
        nod, edg = Path(tmp) / "x.nod.xml", Path(tmp) / "x.edg.xml"
        nod.write_text("<nodes>\n" + "\n".join(nodes) + "\n</nodes>\n")
        edg.write_text("<edges>\n" + "\n".join(edges) + "\n</edges>\n")
        run([sumo_binary("netconvert"), "-n", nod, "-e", edg, "--geometry.remove", "false",
             "--no-turnarounds", "true", "-o", folder / f"{name}.net.xml"])
    lap = [f"r{m}f" for m in range(nseg)] + loops["B"] + [f"r{m}b" for m in reversed(range(nseg))] + loops["A"]
    demand(folder, name, seed=15, period_s=30.0, ego_length_m=0.0, ego_edges=lap * 2, min_distance_m=1000.0,
           comment="ego: end to end (turning loops at both ends), twice")
    write_scenario_toml(folder, name, "Curvy two-way rural road, 6 km, R >= 300 m, rolling hills, 90 km/h, "
                        "turning loops at both ends", anchor=(-3.60, 56.80, 0.0), duration_s=600.0)


#: The town drivers of ``narrow_town``: a desired speed of at most 30 km/h (8.33 m/s, the limit of
#: narrow town streets; SUMO's per-driver speed factor spreads it by 10 %), accelerating at up to
#: 1.5 m/s^2 and braking at 2.0 m/s^2: the 90th percentile of the acceleration and the largest
#: deceleration between the 1 Hz fixes of the two real dashboard drives (1.5 / 1.3 and 1.9 / 2.1
#: m/s^2). The ego and the background traffic drive alike.
TOWN_DRIVER = 'vClass="passenger" accel="1.5" decel="2.0" sigma="0.5" desiredMaxSpeed="8.33"'


#: Mean time between the departures of ``narrow_town``'s background trips [s]: a busy town, the
#: demand at which the grid carries its largest flow. Measured with libsumo on the built files
#: (vehicles in the net at 600-1500 s, flow = their summed speed per lane length; town drivers):
#: 4.0 / 1.0 / 0.8 / 0.7 / 0.6 / 0.5 s give 43 / 174 / 217 / 245 / 279 / 214 veh/h per lane at
#: 2.6 / 12 / 16 / 20 / 29 / 51 veh/km per lane (0.5 s is past the peak: queues spill back). The
#: earlier 4.0 s is a quiet local street (the HCM's planning volume of a local street, ~1,000
#: veh/day, is ~50 veh/h per lane at the peak hour); a two-lane town street carries several
#: hundred (up to ~900 at its LOS D/E planning capacity of 18,300 veh/day). At 0.6 s the ego meets
#: 8.4 vehicles a minute within 5 m (4.0 s: 0.5) and stands 41 % of its 600 s.
NARROW_TOWN_PERIOD_S = 0.6


def build_narrow_town(period_s: float | None = None):
    """grid_town's 7x7 streets (120 m blocks, a traffic light at every junction), its own net file,
    driven by :data:`TOWN_DRIVER` s: stops at the lights and in their queues, 5-8 m/s between them;
    ``period_s``: another demand than :data:`NARROW_TOWN_PERIOD_S` (to measure one)."""
    name, folder = "narrow_town", HERE / "narrow_town"
    folder.mkdir(exist_ok=True)
    net = HERE / "grid_town" / "grid_town.net.xml"
    bg = folder / f"{name}.bg.rou.xml"
    random_trips(net, bg, seed=11, period_s=NARROW_TOWN_PERIOD_S if period_s is None else period_s)
    text = bg.read_text()
    plain = '<vType id="bg_passenger" vClass="passenger"/>'
    if plain not in text:
        raise RuntimeError(f"{bg}: randomTrips wrote no plain {plain}; the town drivers cannot be set")
    bg.write_text(text.replace(plain, f'<vType id="bg_passenger" {TOWN_DRIVER}/>'))
    ego_edges = random_ego_route(net, seed=19, min_length_m=8000.0)
    write_ego_routes(folder / f"{name}.ego.rou.xml", ego_edges, comment="seed 19, town drivers",
                     vtype_xml=f'<vType id="{EGO_VTYPE_ID}" length="4.5" width="1.8" minGap="2.5" '
                               f'{TOWN_DRIVER} maxSpeed="50"/>')
    write_scenario_toml(folder, name, "grid_town's streets as a 30 km/h town: traffic lights at every junction, "
                        "queues, town drivers' accelerations", anchor=(-71.0892, 42.3398, 10.0),  # Boston
                        duration_s=900.0, net="../grid_town/grid_town.net.xml")


# --------------------------------------------------------------------------- real networks (OSM)
OSM_ATTRIBUTION = (
    "Road network (c) OpenStreetMap contributors, available under the Open Database Licence (ODbL) 1.0, "
    "https://www.openstreetmap.org/copyright. Taken from the Eclipse SUMO distribution (eclipse-sumo "
    "package, tools/game/{src}; Eclipse SUMO is EPL-2.0) and rebuilt with netconvert "
    "(passenger roads only, connections recomputed) by routes/build_scenarios.py. This derived network is likewise ODbL.\n"
)


#: Lateral acceleration [m/s²] the speed limit of a curved edge is set for (SUMO does
#: not slow down for curves on normal edges, only at junctions).
CURVE_LAT_ACCEL_MPS2 = 3.5


def _min_radius_m(points, span_m=6.0):
    """Smallest radius of circles through polyline points about ``span_m`` apart [m]."""
    pts = np.asarray(points, dtype=float)[:, :2]
    if len(pts) < 3:
        return np.inf
    seg = np.hypot(*np.diff(pts, axis=0).T)
    s = np.concatenate([[0.0], np.cumsum(seg)])
    if s[-1] < 2 * span_m:
        return np.inf
    q = np.arange(0.0, s[-1] + 1e-9, 1.0)
    x, y = np.interp(q, s, pts[:, 0]), np.interp(q, s, pts[:, 1])
    k = int(span_m)
    a = np.stack([x[:-2 * k], y[:-2 * k]]), np.stack([x[k:-k], y[k:-k]]), np.stack([x[2 * k:], y[2 * k:]])
    ab, bc, ca = (np.hypot(*(a[i] - a[(i + 1) % 3])) for i in range(3))
    cross = np.abs((a[1][0] - a[0][0]) * (a[2][1] - a[0][1]) - (a[1][1] - a[0][1]) * (a[2][0] - a[0][0]))
    with np.errstate(divide="ignore", invalid="ignore"):
        r = ab * bc * ca / (2 * cross)
    return float(np.nanmin(r)) if np.isfinite(r).any() else np.inf


def _limit_curve_speeds(edg_file: Path, nod_file: Path):
    """Cap each edge's speed at sqrt(a_lat * R_min) of its own geometry (in the plain edge file)."""
    from xml.etree import ElementTree as ET

    nodes = {n.get("id"): (float(n.get("x")), float(n.get("y"))) for n in ET.parse(nod_file).getroot()
             if n.tag == "node"}
    tree = ET.parse(edg_file)
    changed = 0
    for e in tree.getroot():
        if e.tag != "edge" or e.get("shape") is None or e.get("speed") is None:
            continue
        pts = [tuple(map(float, p.split(",")[:2])) for p in e.get("shape").split()]
        pts = [nodes.get(e.get("from"), pts[0])] + pts + [nodes.get(e.get("to"), pts[-1])]
        v_max = max(5.0, math.sqrt(CURVE_LAT_ACCEL_MPS2 * _min_radius_m(pts)))
        if v_max < float(e.get("speed")):
            e.set("speed", f"{v_max:.2f}")
            changed += 1
    tree.write(edg_file)
    print(f"  curve speed limits set on {changed} edges")


def _build_osm(name, src, description, *, seed, ego_length_m, period_s, duration_s=600.0):
    folder = HERE / name
    folder.mkdir(exist_ok=True)
    # Nodes and edge geometry from the shipped OSM-derived net; connections and traffic
    # lights recomputed (the loaded ones include U-turns at every junction and, once
    # non-car edges are dropped, signal programs that never turn green).
    with tempfile.TemporaryDirectory() as tmp:
        plain = Path(tmp) / "plain"
        run([sumo_binary("netconvert"), "-s", sumo_home() / "tools" / "game" / src,
             "--plain-output-prefix", plain])
        _limit_curve_speeds(Path(f"{plain}.edg.xml"), Path(f"{plain}.nod.xml"))
        run([sumo_binary("netconvert"), "-n", f"{plain}.nod.xml", "-e", f"{plain}.edg.xml",
             "--keep-edges.by-vclass", "passenger", "--remove-edges.isolated", "true",
             "--keep-edges.components", "1", "--no-turnarounds.except-deadend", "true",
             "--tls.guess-signals", "true", "--ignore-errors.edge-type", "true",
             "-o", folder / f"{name}.net.xml"])
    (folder / "ATTRIBUTION").write_text(OSM_ATTRIBUTION.format(src=src))
    demand(folder, name, seed=seed, period_s=period_s, ego_length_m=ego_length_m)
    write_scenario_toml(folder, name, description, duration_s=duration_s,
                        attribution="(c) OpenStreetMap contributors, ODbL 1.0 (see ATTRIBUTION)")


def build_braunschweig():
    _build_osm("braunschweig", "bs3d/bs.net.xml",
               "Real city streets of Braunschweig, Germany (OpenStreetMap), UTM zone 32N",
               seed=16, ego_length_m=6000.0, period_s=8.0)


def build_berlin_a10():
    _build_osm("berlin_a10", "A10KW/osm.net.xml",
               "Real motorway junction on the Berlin ring A10 near Koenigs Wusterhausen (OpenStreetMap), "
               "UTM zone 33N", seed=17, ego_length_m=5000.0, period_s=10.0, duration_s=300.0)


BUILDERS = {
    "grid_town": build_grid_town,
    "spider_town": build_spider_town,
    "calibration_town": build_calibration_town,
    "rural_road": build_rural_road,
    "narrow_town": build_narrow_town,
    "braunschweig": build_braunschweig,
    "berlin_a10": build_berlin_a10,
}

if __name__ == "__main__":
    for key in sys.argv[1:] or BUILDERS:
        BUILDERS[key]()

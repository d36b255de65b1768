"""The scenario catalogue: SUMO network + demand + georeference, from ``routes/NAME/scenario.toml``.

A ``scenario.toml`` holds::

    name = "calibration_town"
    description = "..."
    net = "calibration_town.net.xml"              # relative to the scenario folder
    routes = ["x.bg.rou.xml", "x.ego.rou.xml"]     # one or more SUMO route files
    ego = "ego"                                   # id of the ego vehicle in the route files
    duration_s = 600.0                            # suggested drive length [s]
    anchor_lon_deg = -122.335                     # only for nets without projection:
    anchor_lat_deg = 47.608                       #   lon/lat [deg] of the net origin
    anchor_alt_m = 50.0                           #   and its altitude [m] (optional, default 0)

:func:`from_files` builds the same object for a user's own network/route
files. Files are checked for existence here; their XML is checked where it is
read (:mod:`vehiclemag.drive.georef`, :mod:`vehiclemag.drive.sumo`).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from vehiclemag import config_check as cc
from vehiclemag.errors import InputError
from vehiclemag.drive.georef import NetGeoref
from vehiclemag.resources import routes_dir


@dataclass(frozen=True)
class Scenario:
    """A drivable SUMO scenario.

    Attributes
    ----------
    name, description : str
    net_file : Path
    route_files : tuple of Path (may be empty: the ego then gets random trips)
    ego_id : str or None
        Ego vehicle id in the route files; None means "add an ego with a random route".
    duration_s : float
        Suggested drive length [s].
    anchor_lon_deg, anchor_lat_deg, anchor_alt_m : float or None
        Geographic anchor of the net origin, for nets without projection.
    attribution : str
    """

    name: str
    description: str
    net_file: Path
    route_files: tuple[Path, ...]
    ego_id: str | None
    duration_s: float
    anchor_lon_deg: float | None = None
    anchor_lat_deg: float | None = None
    anchor_alt_m: float = 0.0
    attribution: str = ""

    def georef(self) -> NetGeoref:
        """The network's georeference (its projection, or the anchor)."""
        return NetGeoref.from_net(self.net_file, self.anchor_lon_deg, self.anchor_lat_deg, self.anchor_alt_m)

    @property
    def has_projection(self) -> bool:
        return not self.georef().anchored


def _require(table: dict, key: str, typ, source: Path):
    if key not in table:
        raise InputError(f"{source}: missing field {key!r}")
    value = table[key]
    if not isinstance(value, typ) or isinstance(value, bool):
        raise InputError(f"{source}: field {key!r} = {value!r}, expected {getattr(typ, '__name__', typ)}")
    return value


def _number(table: dict, key: str, source: Path, default=None):
    if key not in table:
        return default
    return cc.number(table[key], f"{source}: field {key!r}")


def load(path) -> Scenario:
    """Read one ``scenario.toml`` (or a scenario folder holding one)."""
    path = Path(path)
    if path.is_dir():
        path = path / "scenario.toml"
    if not path.is_file():
        raise InputError(f"scenario file {path}: not found")
    table = cc.read_toml(path, f"scenario file {path}")
    folder = path.parent
    name = _require(table, "name", str, path)
    net = folder / _require(table, "net", str, path)
    routes = table.get("routes", [])
    if isinstance(routes, str):
        routes = [routes]
    if not isinstance(routes, list) or not all(isinstance(r, str) for r in routes):
        raise InputError(f"{path}: field 'routes' = {routes!r}, expected a list of file names")
    route_files = tuple(folder / r for r in routes)
    for f, field in [(net, "net")] + [(r, "routes") for r in route_files]:
        if not f.is_file():
            raise InputError(f"{path}: field {field!r} names {f.name!r}, which does not exist in {folder}")
    lon = _number(table, "anchor_lon_deg", path)
    lat = _number(table, "anchor_lat_deg", path)
    if (lon is None) != (lat is None):
        raise InputError(f"{path}: give both anchor_lon_deg and anchor_lat_deg, or neither")
    ego = table.get("ego")
    if ego is not None and not isinstance(ego, str):
        raise InputError(f"{path}: field 'ego' = {ego!r}, expected a vehicle id (string)")
    return Scenario(
        name=name,
        description=str(table.get("description", "")),
        net_file=net,
        route_files=route_files,
        ego_id=ego,
        duration_s=_number(table, "duration_s", path, 600.0),
        anchor_lon_deg=lon,
        anchor_lat_deg=lat,
        anchor_alt_m=_number(table, "anchor_alt_m", path, 0.0),
        attribution=str(table.get("attribution", "")),
    )


def names() -> list[str]:
    """Names of the shipped scenarios (folders of ``routes/`` with a scenario.toml), sorted."""
    return sorted(p.parent.name for p in routes_dir().glob("*/scenario.toml"))


def get(name: str) -> Scenario:
    """A shipped scenario by name."""
    folder = routes_dir() / name
    if not (folder / "scenario.toml").is_file():
        raise InputError(f"scenario {name!r}: not found; shipped scenarios are {', '.join(names())}")
    return load(folder)


def catalogue() -> list[Scenario]:
    """All shipped scenarios."""
    return [get(n) for n in names()]


def from_files(net_file, route_files=(), *, ego_id: str | None = None, anchor=None,
               anchor_alt_m: float = 0.0, duration_s: float = 600.0) -> Scenario:
    """A scenario from a user's own SUMO network (and optional route files).

    ``anchor`` is ``(lon_deg, lat_deg)`` of the net origin, required if the net
    has no projection. Without route files (or without ``ego_id`` found in
    them) the ego is added by :mod:`vehiclemag.drive.sumo` with a seeded random route.
    """
    net = Path(net_file)
    if not net.is_file():
        raise InputError(f"network file {net}: not found (expected a SUMO .net.xml)")
    routes = tuple(Path(r) for r in route_files)
    for r in routes:
        if not r.is_file():
            raise InputError(f"route file {r}: not found (expected a SUMO .rou.xml)")
    lon, lat = (None, None) if anchor is None else (float(anchor[0]), float(anchor[1]))
    return Scenario(name=net.name, description=f"user network {net}", net_file=net, route_files=routes,
                    ego_id=ego_id, duration_s=float(duration_s), anchor_lon_deg=lon, anchor_lat_deg=lat,
                    anchor_alt_m=float(anchor_alt_m))

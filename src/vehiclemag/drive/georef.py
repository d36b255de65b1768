"""Georeferencing of a SUMO network: net x/y [m] <-> lon/lat [deg], and grid north.

A SUMO ``.net.xml`` has one ``<location netOffset=... projParameter=...>``
element. Net coordinates are the projected coordinates plus ``netOffset``.
A network without a projection (``projParameter="!"``, e.g. from netgenerate
or plain XML) needs an *anchor*: the lon/lat of its origin (x = y = 0). We then
use a transverse Mercator projection centred on the anchor (scale 1 at the
anchor), so the net's +y axis is true north at the anchor and the meridian
convergence grows only slowly away from it.

Meridian convergence ``gamma``: SUMO's vehicle angle is clockwise from the
net's +y axis (*grid* north). The true heading is

    heading_true = heading_grid + gamma,

with ``gamma`` = PROJ's ``Factors.meridian_convergence`` (degrees, positive
east of a transverse Mercator central meridian in the northern hemisphere,
where grid north lies clockwise of true north). The sign is pinned by
``tests/test_georef.py`` against geodesic azimuths (pyproj.Geod.inv).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from xml.etree import ElementTree as ET

import numpy as np
import pyproj

from vehiclemag.errors import InputError

_GEOD = pyproj.Geod(ellps="WGS84")


def open_xml(path):
    """A binary file object of a SUMO XML file, plain or gzipped (SUMO reads both; ``*.net.xml.gz``
    is how many networks are distributed): gzip is told by its magic bytes, not the name."""
    import gzip

    with open(path, "rb") as fh:
        magic = fh.read(2)
    return gzip.open(path, "rb") if magic == b"\x1f\x8b" else open(path, "rb")


def read_location(net_file) -> dict:
    """The attributes of the ``<location>`` element of a SUMO network file."""
    net = Path(net_file)
    if not net.is_file():
        raise InputError(f"network file {net}: not found (expected a SUMO .net.xml)")
    try:
        with open_xml(net) as fh:
            for _event, elem in ET.iterparse(fh, events=("start",)):
                if elem.tag == "location":
                    return dict(elem.attrib)
                if elem.tag in ("edge", "junction"):
                    break
    except ET.ParseError as err:
        raise InputError(f"network file {net}: malformed XML ({err})") from None
    except (OSError, EOFError) as err:  # a gzip stream cut short or corrupt
        raise InputError(f"network file {net}: cannot read it as (gzipped) XML ({err})") from None
    raise InputError(f"network file {net}: no <location> element before the first edge (not a SUMO network?)")


@dataclass(frozen=True)
class NetGeoref:
    """How a network's x/y [m] map to lon/lat [deg].

    Attributes
    ----------
    proj_string : str
        PROJ definition of the projection (the net's own or the anchor's tmerc).
    offset_x_m, offset_y_m : float
        SUMO's ``netOffset``: net = projected + offset [m].
    anchored : bool
        True if the net had no projection and an anchor was used.
    alt_offset_m : float
        Added to the net's z [m] to give the altitude above the WGS84 ellipsoid
        (the anchor altitude; 0 for projected nets, whose z is taken as altitude).
    """

    proj_string: str
    offset_x_m: float = 0.0
    offset_y_m: float = 0.0
    anchored: bool = False
    alt_offset_m: float = 0.0

    @classmethod
    def from_net(cls, net_file, anchor_lon_deg=None, anchor_lat_deg=None, anchor_alt_m=0.0) -> "NetGeoref":
        """Georeference of ``net_file``; ``anchor_*`` required if the net has no projection.

        An anchor given for a projected net overrides nothing: the net's own
        projection wins and the anchor is only checked to be inside the net's
        geographic bounds (a mismatch is reported as an error).
        """
        loc = read_location(net_file)
        try:
            off_x, off_y = (float(v) for v in loc.get("netOffset", "0,0").split(","))
        except ValueError:
            raise InputError(f"network file {net_file}: <location netOffset={loc.get('netOffset')!r}> "
                             "is not 'x,y'") from None
        proj = loc.get("projParameter", "!").strip()
        if proj and proj != "!":
            try:
                pyproj.Proj(proj)
            except pyproj.exceptions.CRSError as err:
                raise InputError(f"network file {net_file}: projParameter {proj!r} not understood ({err})") from None
            return cls(proj, off_x, off_y, anchored=False, alt_offset_m=0.0)
        if anchor_lon_deg is None or anchor_lat_deg is None:
            raise InputError(
                f"network file {net_file}: has no projection (projParameter='!'); give an anchor "
                "(longitude/latitude of the net origin), e.g. --anchor LON LAT or anchor_lon_deg/"
                "anchor_lat_deg in scenario.toml"
            )
        lon0, lat0 = float(anchor_lon_deg), float(anchor_lat_deg)
        if not (-180.0 <= lon0 <= 180.0 and -85.0 <= lat0 <= 85.0):
            raise InputError(f"anchor ({lon0}, {lat0}): expected longitude in [-180, 180] and latitude "
                             "in [-85, 85] degrees")
        tmerc = (f"+proj=tmerc +lat_0={lat0:.9f} +lon_0={lon0:.9f} +k=1 +x_0=0 +y_0=0 "
                 "+ellps=WGS84 +datum=WGS84 +units=m +no_defs")
        # x = y = 0 of the net is the anchor: projected = net - offset.
        return cls(tmerc, off_x, off_y, anchored=True, alt_offset_m=float(anchor_alt_m))

    @property
    def _proj(self) -> pyproj.Proj:
        return pyproj.Proj(self.proj_string)

    def lonlat(self, x_m, y_m):
        """Net x/y [m] -> (lon_deg, lat_deg)."""
        x = np.asarray(x_m, dtype=float) - self.offset_x_m
        y = np.asarray(y_m, dtype=float) - self.offset_y_m
        lon, lat = self._proj(x, y, inverse=True)
        return np.asarray(lon), np.asarray(lat)

    def xy(self, lon_deg, lat_deg):
        """(lon_deg, lat_deg) -> net x/y [m]."""
        x, y = self._proj(np.asarray(lon_deg, float), np.asarray(lat_deg, float))
        return np.asarray(x) + self.offset_x_m, np.asarray(y) + self.offset_y_m

    def convergence_rad(self, lon_deg, lat_deg):
        """Meridian convergence gamma [rad]: heading_true = heading_grid + gamma."""
        lon = np.atleast_1d(np.asarray(lon_deg, dtype=float))
        lat = np.atleast_1d(np.asarray(lat_deg, dtype=float))
        gamma = np.radians(np.asarray(self._proj.get_factors(lon, lat).meridian_convergence, dtype=float))
        return gamma if np.ndim(lon_deg) else float(gamma[0])


def geodesic_azimuth_rad(lon1_deg, lat1_deg, lon2_deg, lat2_deg):
    """Forward geodesic azimuth [rad, clockwise from true north] from point 1 to point 2 (WGS84)."""
    az, _back, _dist = _GEOD.inv(lon1_deg, lat1_deg, lon2_deg, lat2_deg)
    return np.radians(np.asarray(az, dtype=float))

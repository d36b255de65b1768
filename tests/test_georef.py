"""Grid north vs true north: the sign of the meridian convergence, against geodesic azimuths.

Reference: pyproj.Geod(ellps="WGS84").inv (Karney's geodesic algorithms), the
azimuth of the geodesic from a point to the point 100 m grid-north of it.
For transverse Mercator east of the central meridian (northern hemisphere),
grid north lies clockwise of true north, so the grid-north direction has a
positive true azimuth equal to the convergence. Tolerance 1e-4 deg (100 m
chord vs tangent direction; the convergence is ~1.2 deg here, so a sign error
fails by 2.4 deg).
"""

import numpy as np
import pytest

from vehiclemag.errors import InputError
from vehiclemag.drive.georef import NetGeoref, geodesic_azimuth_rad
from vehiclemag.drive import scenarios


@pytest.mark.parametrize("name,expect_sign", [("braunschweig", +1), ("berlin_a10", -1)])
def test_convergence_sign_against_geodesic_azimuth(name, expect_sign):
    geo = scenarios.get(name).georef()
    assert not geo.anchored
    x0, y0 = 500.0, 500.0
    lon0, lat0 = geo.lonlat(x0, y0)
    lon1, lat1 = geo.lonlat(x0, y0 + 100.0)  # 100 m grid north
    az = geodesic_azimuth_rad(lon0, lat0, lon1, lat1)
    gamma = geo.convergence_rad(lon0, lat0)
    assert np.sign(gamma) == expect_sign  # Braunschweig east of 9E (UTM 32), A10 west of 15E (UTM 33)
    assert abs(np.degrees(gamma)) > 1.0
    assert np.degrees(az) == pytest.approx(np.degrees(gamma), abs=1e-4)


def test_anchor_is_net_origin_and_grid_is_true_north_there(tmp_path, straight_net):
    geo = NetGeoref.from_net(straight_net, 11.5, 48.1, 500.0)
    lon, lat = geo.lonlat(0.0, 0.0)
    assert lon == pytest.approx(11.5, abs=1e-9) and lat == pytest.approx(48.1, abs=1e-9)
    assert geo.convergence_rad(11.5, 48.1) == pytest.approx(0.0, abs=1e-12)
    x, y = geo.xy(*geo.lonlat(700.0, -300.0))
    assert (x, y) == (pytest.approx(700.0, abs=1e-6), pytest.approx(-300.0, abs=1e-6))
    assert geo.alt_offset_m == 500.0


def test_net_without_projection_needs_anchor(straight_net):
    with pytest.raises(InputError, match="no projection"):
        NetGeoref.from_net(straight_net)


def test_missing_and_malformed_net(tmp_path):
    with pytest.raises(InputError, match="not found"):
        NetGeoref.from_net(tmp_path / "nope.net.xml", 1, 2)
    bad = tmp_path / "bad.net.xml"
    bad.write_text("<net><location netOffset='0,0' projParameter='!'")
    with pytest.raises(InputError, match="bad.net.xml"):
        NetGeoref.from_net(bad, 1, 2)

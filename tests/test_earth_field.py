"""IGRF-14 (ppigrf) against published geomagnetic reference values.

Reference: NOAA NCEI / BGS, "WMM2025 Final Test Values" (the test-value table
distributed with the World Magnetic Model 2025 release and its technical
report; file WMM2025_FINAL_TEST_VALUES.txt in NOAA's `wmm` Python package,
github.com/CIRES-Geomagnetism/wmm). Columns used: decimal year, height above
the WGS84 ellipsoid [km], geodetic lat/lon [deg], D, I [deg], X, Y, Z, F [nT].

IGRF-14 and WMM2025 are different models fitted to the same satellite data;
they agree at mid latitudes to a few tens of nT. Tolerance: 50 nT per
component and in F, 0.05 deg in declination and inclination. (Measured:
|diff| <= 17 nT and <= 0.04 deg at the four places below.)
"""

import datetime as dt

import numpy as np
import pytest

from vehiclemag.sensing.earth_field import EarthField, decimal_year, igrf
from vehiclemag.errors import InputError

# year, h_km, lat, lon, D, I, X, Y, Z, F  (rows of WMM2025_FINAL_TEST_VALUES.txt)
WMM2025 = [
    (2025.5, 44, 33, -118, 11.10, 57.89, 23236, 4558, 37728, 44543),   # near Los Angeles
    (2027.5, 60, 27, 65, 1.85, 42.83, 33062, 1069, 30667, 45108),      # Arabian Sea
    (2029.0, 57, 34, -13, -1.89, 45.74, 28242, -933, 28997, 40489),    # off Morocco
    (2025.0, 65, 43, 93, 0.50, 64.10, 24300, 211, 50038, 55627),       # western China
]


@pytest.mark.parametrize("year,h_km,lat,lon,D,I,X,Y,Z,F", WMM2025)
def test_igrf14_matches_published_wmm2025_values(year, h_km, lat, lon, D, I, X, Y, Z, F):
    f = igrf(lon, lat, h_km * 1000.0, year)
    east, north, up = f.b_world_T / 1e-9
    assert north == pytest.approx(X, abs=50)
    assert east == pytest.approx(Y, abs=50)
    assert -up == pytest.approx(Z, abs=50)  # Z is down
    assert f.total_T / 1e-9 == pytest.approx(F, abs=50)
    assert np.degrees(f.declination_rad) == pytest.approx(D, abs=0.05)
    assert np.degrees(f.inclination_rad) == pytest.approx(I, abs=0.05)
    assert f.model == "IGRF-14"


def test_vectorised_matches_scalar_and_dates_agree():
    lon, lat, alt = np.array([-118.0, 65.0]), np.array([33.0, 27.0]), np.array([44e3, 60e3])
    many = igrf(lon, lat, alt, dt.date(2026, 7, 2))
    assert many.b_world_T.shape == (2, 3)
    one = igrf(65.0, 27.0, 60e3, decimal_year(dt.date(2026, 7, 2)))
    np.testing.assert_allclose(many.b_world_T[1], one.b_world_T, rtol=0, atol=1e-15)
    assert decimal_year(dt.datetime(2026, 7, 2, 12)) == pytest.approx(2026 + (182.5 / 365), abs=1e-9)


def test_constant_field_from_declination_inclination():
    f = EarthField.constant(total_T=48e-6, declination_rad=np.radians(15.0), inclination_rad=np.radians(68.0))
    h = 48e-6 * np.cos(np.radians(68.0))
    # ENU: east = H sin D, north = H cos D, up = -F sin I (field dips down in the north)
    np.testing.assert_allclose(f.b_world_T, [h * np.sin(np.radians(15)), h * np.cos(np.radians(15)),
                                             -48e-6 * np.sin(np.radians(68))], atol=1e-15)
    assert f.declination_rad == pytest.approx(np.radians(15.0))
    assert f.inclination_rad == pytest.approx(np.radians(68.0))
    assert f.total_T == pytest.approx(48e-6)
    assert f.model == "constant"


@pytest.mark.parametrize("kwargs", [{"total_T": -1e-6}, {"total_T": 1.0}, {"inclination_rad": 2.0}])
def test_constant_field_rejects_nonsense(kwargs):
    with pytest.raises(InputError):
        EarthField.constant(**kwargs)


def test_dates_outside_igrf14_rejected():
    with pytest.raises(InputError, match="IGRF-14"):
        igrf(10.0, 50.0, 0.0, 2031.0)
    with pytest.raises(InputError, match="latitude"):
        igrf(10.0, 95.0, 0.0, 2025.0)


@pytest.mark.parametrize("when", [dt.datetime(2026, 6, 1), dt.datetime(1903, 2, 3, 4), dt.datetime(2025, 1, 1),
                                  dt.datetime(2029, 12, 28, 8, 24)])
def test_igrf_with_coefficients_read_once_equals_ppigrf(when):
    # igrf() evaluates ppigrf's model with its coefficient file parsed once; it must give
    # ppigrf.igrf's numbers (between epochs, on an epoch, near the end of validity)
    import ppigrf

    from vehiclemag.sensing.earth_field import _igrf_enu_nT

    rng = np.random.default_rng(0)
    lon, lat, h_km = rng.uniform(-180, 180, 300), rng.uniform(-89.9, 89.9, 300), rng.uniform(0, 10, 300)
    ref = ppigrf.igrf(lon, lat, h_km, when)
    got = _igrf_enu_nT(lon, lat, h_km, when)
    for r, g in zip(ref, got):
        assert np.allclose(np.ravel(g), np.ravel(r), rtol=0, atol=1e-9)  # nT; measured ~1e-11

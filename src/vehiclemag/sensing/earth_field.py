"""The geomagnetic main field at a place and date, in the world frame (ENU) [T].

Model: IGRF-14 (International Geomagnetic Reference Field, 14th generation,
IAGA 2024, https://doi.org/10.5281/zenodo.14012302) evaluated by ``ppigrf``
(its default coefficient file ``IGRF14.shc``, degree 13, valid 1900.0-2030.0).
Why IGRF-14 via ppigrf rather than WMM2025: IGRF covers historic dates back to
1900 (useful for replaying old logs), it is the model the design notes name,
ppigrf is pure numpy (vectorised over places) and ships its coefficients, so
nothing is fetched at run time. At a given place IGRF-14 and WMM2025 differ by
tens of nT (both fit the same satellite data), far below the crustal anomalies
neither model contains (hundreds of nT) and the in-vehicle disturbances this
project simulates (µT).

ppigrf returns geodetic east/north/up components; we keep ENU. A field given by
declination/inclination (:meth:`EarthField.constant`) is built in
North-East-Down and converted with :func:`vehiclemag.frames.ned_to_enu`, here
only.
"""

from __future__ import annotations

import datetime as _dt
import functools
from dataclasses import dataclass

import numpy as np

from vehiclemag.errors import InputError
from vehiclemag.frames import ned_to_enu

#: Validity of the IGRF-14 coefficients shipped with ppigrf [decimal years].
IGRF14_VALID_YEARS = (1900.0, 2030.0)
_NT = 1e-9


@dataclass(frozen=True)
class EarthField:
    """The Earth's main field at one place (or at each of N places).

    Attributes
    ----------
    b_world_T : ndarray, shape (3,) or (N, 3)
        Field vector in the world frame (ENU: east, north, up) [T].
    declination_rad : float or ndarray (N,)
        Angle from true north to the horizontal field, positive east [rad].
    inclination_rad : float or ndarray (N,)
        Dip below the horizontal, positive down (northern hemisphere) [rad].
    total_T : float or ndarray (N,)
        Total intensity |B| [T].
    horizontal_T : float or ndarray (N,)
        Horizontal intensity [T].
    model : str
        ``"IGRF-14"`` or ``"constant"``.
    """

    b_world_T: np.ndarray
    declination_rad: float | np.ndarray
    inclination_rad: float | np.ndarray
    total_T: float | np.ndarray
    horizontal_T: float | np.ndarray
    model: str

    @classmethod
    def from_enu(cls, b_world_T, model: str) -> "EarthField":
        b = np.asarray(b_world_T, dtype=float)
        east, north, up = b[..., 0], b[..., 1], b[..., 2]
        horizontal = np.hypot(east, north)
        total = np.sqrt(horizontal**2 + up**2)
        decl = np.arctan2(east, north)
        incl = np.arctan2(-up, horizontal)
        if b.ndim == 1:
            decl, incl, total, horizontal = float(decl), float(incl), float(total), float(horizontal)
        b.setflags(write=False)
        return cls(b, decl, incl, total, horizontal, model)

    @classmethod
    def constant(cls, total_T: float = 50e-6, declination_rad: float = 0.0,
                 inclination_rad: float = np.radians(60.0)) -> "EarthField":
        """A field set by hand: intensity [T], declination and inclination [rad]."""
        if not np.isfinite(total_T) or total_T <= 0 or total_T > 1e-3:
            raise InputError(f"EarthField.constant: total_T={total_T!r}, expected a field in (0, 1e-3] T")
        if abs(inclination_rad) > np.pi / 2:
            raise InputError(f"EarthField.constant: inclination_rad={inclination_rad!r}, expected |I| <= pi/2")
        h = total_T * np.cos(inclination_rad)
        b_ned = np.array([h * np.cos(declination_rad), h * np.sin(declination_rad),
                          total_T * np.sin(inclination_rad)])
        return cls.from_enu(ned_to_enu(b_ned), "constant")


def decimal_year(date) -> float:
    """``datetime.date``/``datetime`` or a decimal year -> decimal year."""
    if isinstance(date, (int, float, np.floating, np.integer)) and not isinstance(date, bool):
        return float(date)
    if isinstance(date, _dt.datetime):
        start = _dt.datetime(date.year, 1, 1, tzinfo=date.tzinfo)
    elif isinstance(date, _dt.date):
        date = _dt.datetime(date.year, date.month, date.day)
        start = _dt.datetime(date.year, 1, 1)
    else:
        raise InputError(f"date {date!r}: expected a datetime.date, datetime or decimal year")
    end = start.replace(year=start.year + 1)
    return start.year + (date - start).total_seconds() / (end - start).total_seconds()


def igrf(lon_deg, lat_deg, alt_m, date) -> EarthField:
    """IGRF-14 main field at geodetic lon/lat [deg], altitude above the WGS84 ellipsoid [m].

    ``lon_deg``, ``lat_deg`` and ``alt_m`` broadcast (scalars give one field,
    arrays of N give N); ``date`` is a ``datetime.date``/``datetime`` or a
    decimal year within 1900-2030.
    """
    year = decimal_year(date)
    lo, hi = IGRF14_VALID_YEARS
    if not lo <= year <= hi:
        raise InputError(f"date {date!r} (decimal year {year:.3f}): outside IGRF-14 validity {lo}-{hi}")
    lon, lat, alt = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (lon_deg, lat_deg, alt_m)))
    if np.any(~np.isfinite(lat)) or np.any(np.abs(lat) > 90):
        raise InputError(f"latitude {lat_deg!r}: expected degrees in [-90, 90]")
    if np.any(~np.isfinite(lon)):
        raise InputError(f"longitude {lon_deg!r}: expected finite degrees")
    # ppigrf takes a datetime; hand it the exact decimal year as one.
    be, bn, bu = _igrf_enu_nT(lon.ravel(), lat.ravel(), alt.ravel() / 1000.0, _year_to_datetime(year))
    b = np.stack([np.ravel(be), np.ravel(bn), np.ravel(bu)], axis=-1) * _NT
    if lon.ndim == 0:
        b = b[0]
    else:
        b = b.reshape(lon.shape + (3,))
    return EarthField.from_enu(b, "IGRF-14")


@functools.cache
def _igrf_tables() -> tuple:
    """ppigrf's IGRF-14 coefficient file, parsed once per process (``ppigrf.igrf`` re-reads and
    re-interpolates it with pandas on every call, ~35 ms): (epochs [s since the first],
    (n, m) keys, g and h (epochs, keys), first epoch)."""
    from ppigrf import ppigrf as pp

    g, h = pp.read_shc(pp.shc_fn)
    t0 = g.index[0].to_pydatetime()
    epochs = np.array([(d.to_pydatetime() - t0).total_seconds() for d in g.index])
    return epochs, list(g.columns), g.to_numpy(float), h[g.columns].to_numpy(float), t0


def _igrf_enu_nT(lon_deg, lat_deg, h_km, when: _dt.datetime) -> tuple:
    """IGRF-14 east, north, up [nT] at geodetic places (N,) on one date: ``ppigrf.igrf``'s
    computation (its geodetic conversions and Legendre functions, the coefficients linear in
    time between the model epochs like its pandas 'time' interpolation), with the
    coefficient file read once. Equal to ``ppigrf.igrf`` to ~1e-12 (tested)."""
    from ppigrf import ppigrf as pp

    epochs, keys, g_tab, h_tab, t0 = _igrf_tables()
    at = (when - t0).total_seconds()
    gh = np.array([np.interp(at, epochs, col) for col in np.hstack([g_tab, h_tab]).T])
    theta, r, _, _ = pp.geod2geoc(lat_deg, h_km, h_km, h_km)
    theta, r, phi = (np.asarray(x, float).reshape(-1, 1) for x in (theta, r, lon_deg))
    n, m = np.array(keys).T.reshape(2, 1, -1)
    P, dP = pp.get_legendre(theta, keys)
    cos_m, sin_m = np.cos(np.radians(phi) * m), np.sin(np.radians(phi) * m)
    nn, mm = np.tile(n, 2), np.tile(m, 2)
    ratio = pp.RE / r
    b_r = ((ratio ** (nn + 2) * (nn + 1)) * np.hstack((P * cos_m, P * sin_m))) @ gh
    b_theta = -(ratio ** (nn + 1) * np.hstack((dP * cos_m, dP * sin_m)) * ratio) @ gh
    b_phi = -(ratio ** (nn + 1) * mm * np.hstack((-P * sin_m, P * cos_m)) * ratio
              / np.sin(np.radians(theta))) @ gh
    _, _, b_n, b_u = pp.geoc2geod(theta.ravel(), r.ravel(), b_theta, b_r)
    return b_phi, b_n, b_u


def _year_to_datetime(year: float) -> _dt.datetime:
    y = int(np.floor(year))
    start, end = _dt.datetime(y, 1, 1), _dt.datetime(y + 1, 1, 1)
    return start + (end - start) * (year - y)


#: The project's default site: the anchor of the default scenario ``calibration_town``
#: (lon, lat [deg], altitude [m]) on a fixed date, so default outputs are reproducible.
DEFAULT_SITE = {"lon_deg": -122.335, "lat_deg": 47.608, "alt_m": 50.0, "date": _dt.date(2026, 6, 1)}


def default_earth_field() -> EarthField:
    """IGRF-14 at :data:`DEFAULT_SITE`."""
    s = DEFAULT_SITE
    return igrf(s["lon_deg"], s["lat_deg"], s["alt_m"], s["date"])

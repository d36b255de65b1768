"""Cars in the street as the population of cars they are: parked along the kerbs, and passing.

:class:`ParkedCars` are cars the SUMO drive does not hold; :class:`PassingCars` gives each
SUMO neighbour the remanence of a drawn car (the traffic model of
:mod:`vehiclemag.sensing.disturbances` carries the type's, 2.6 A m^2 for the hatchback,
where drawn cars carry a few hundred). Both are external fields at the ego's mount for
``SimulationOptions.extra_fields``.

Why: on the real car logs the field at the dashboard moves while the car moves and not
while it stands (``evaluation/heading_change.py``; band 0.05-2 Hz, per axis, on the
gautham-ramkumar drive of the car-dashboard-imu logs: 0.7-1.3 uT standing, 2.2-3.3 uT at
5 m/s or more; on MakiseYuki 0.2-0.3 against 1.2-1.8 uT), most at 5-8 m/s and in the band
below 2 Hz; the heading change between fixes disagrees with the gyroscope by 8.7 and 12.9 deg
RMS, the tilt the gyroscopes see explains none of it. A street lined with parked cars does
that: a car's moment is a few hundred A m^2 and the next one passes the dashboard every
``spacing_m / v`` (about 1 s at 6 m/s), at 2-3 m.

The model: along the ego's path (arc length ``s`` from its net coordinates), parking
slots every ``spacing_m`` on average (each gap uniform within ``spacing_m +- spacing_spread_m``)
on the right kerb at ``lateral_m`` from the path and on the left
kerb at ``left_lateral_m`` (None: none), each occupied with probability ``occupancy``,
in stretches of street with kerbside parking (an alternating process along ``s`` with
exponential lengths ``mean_parked_m`` / ``mean_free_m``); none where the path bends more
than ``max_curvature_per_m`` (junctions). A parked car is a point dipole ``height_m`` above
the road, parallel to the kerb facing the traffic of its side, with the moment of a car of
the population (:class:`CarMoments`: remanent moments of drawn cars of a type, plus the
type's induced moment in the local Earth field). Its field at the mount is an external
field for the ego (distorted by the ego's soft iron like the Earth's and the traffic's).

Figures (assumptions, the sources they rest on):

* ``spacing_m = 6.1``: a parallel parking stall is 20-22 ft (6.1-6.7 m) long (NACTO,
  *Urban Street Design Guide*, "Parking lanes"; city stall standards); ``occupancy = 0.8``
  (est.: residential streets in a dense city at day time); ``spacing_spread_m = 1.5``
  (est.: where stalls are not marked, cars of 3.6-5.2 m park with gaps of 0.5-3 m; a
  regular grid would also pass the dashboard in step with the 1 Hz fixes at 6 m/s);
* ``lateral_m = 2.7``: half a travel lane (10-11 ft, 3.0-3.3 m) plus half a parking lane
  (7-9 ft, 2.1-2.7 m) from the ego's centreline to the parked cars' (NACTO, "Lane width",
  "Parking lanes"); ``left_lateral_m = 6.0``: the other kerb, one more travel lane away;
* ``mean_parked_m = 150``, ``mean_free_m = 100``: est. (a town route alternates between
  streets with and without kerbside parking, blocks of ~100-200 m);
* the moments: the remanent moments of the population of cars of
  :mod:`vehiclemag.vehicle.remanence` (calibrated to the hard iron of 25 real cars; median
  398 A m^2 for hatchback cars, ``docs/remanence.md``), the induced moment of the type's solve.
  The dipole is a far-field model: at 2-3 m from a 4 m car it is only indicative, and
  distances are clamped at ``min_distance_m``.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

from vehiclemag.errors import InputError
from vehiclemag.frames import MU0
from vehiclemag.sensing.sensors.gnss import _on_off


@dataclass(frozen=True)
class CarMoments:
    """Moments of a population of cars of one type, body frame: ``remanent_Am2`` (P, 3), one
    row per drawn car [A m^2]; ``induced_Am2_per_T`` (3, 3) the type's response to an applied
    field [A m^2 / T]; ``seeds`` the vehicle seeds drawn; ``field_map``: their solved field
    around them (:class:`~vehiclemag.sensing.car_field_map.CarFieldMap`), which the street's
    cars use in place of the dipole where it holds the point (None: dipoles only)."""

    vehicle_name: str
    remanent_Am2: np.ndarray
    induced_Am2_per_T: np.ndarray
    seeds: tuple
    field_map: object = None

    @classmethod
    def of(cls, vehicle_type, solution, n_cars: int = 64, first_seed: int = 10_000,
           field_map: bool = True) -> "CarMoments":
        """Cars ``first_seed .. first_seed + n_cars - 1`` of ``vehicle_type`` from its one
        :class:`~vehiclemag.field.solver.VehicleSolution` (no solve per car); ``field_map``:
        also their solved near field (one field evaluation on a grid around the car)."""
        if n_cars < 1:
            raise InputError(f"CarMoments: n_cars must be >= 1, got {n_cars!r}")
        seeds = tuple(range(int(first_seed), int(first_seed) + int(n_cars)))
        cars = [solution.for_instance(vehicle_type.with_instance(s).instance) for s in seeds]
        rem = np.array([car.moment_Am2((0.0, 0.0, 0.0)) for car in cars], float)
        m0 = np.asarray(solution.moment_Am2((0.0, 0.0, 0.0)), float)
        K = np.column_stack([np.asarray(solution.moment_Am2(e), float) - m0 for e in np.eye(3)])
        fmap = None
        if field_map:
            from vehiclemag.sensing.car_field_map import CarFieldMap

            fmap = CarFieldMap.of(vehicle_type, solution, cars)
        return cls(vehicle_type.name, rem, K, seeds, fmap)

    def as_dict(self) -> dict:
        mag = np.linalg.norm(self.remanent_Am2, axis=1)
        return {"vehicle": self.vehicle_name, "n_cars": len(self.seeds), "first_seed": self.seeds[0],
                "remanent_median_Am2": float(np.median(mag)),
                "induced_Am2_per_T": np.asarray(self.induced_Am2_per_T).tolist()}


def dipole_field_T(r_m: np.ndarray, m_Am2: np.ndarray, min_distance_m: float) -> np.ndarray:
    """Field (M, 3) [T] at offsets ``r_m`` (M, 3) from point dipoles ``m_Am2`` (M, 3), the
    distance clamped at ``min_distance_m``: ``mu0/(4 pi d^3) (3 r_hat (r_hat . m) - m)``."""
    d = np.linalg.norm(r_m, axis=1)
    r_hat = r_m / np.maximum(d, 1e-12)[:, None]
    proj = np.einsum("ij,ij->i", r_hat, m_Am2)
    return MU0 / (4 * np.pi) / np.maximum(d, min_distance_m)[:, None] ** 3 * (3 * r_hat * proj[:, None] - m_Am2)


@dataclass(frozen=True)
class ParkedCars:
    """The kerbside parked cars of the module docstring, with their population and seed."""

    moments: CarMoments
    seed: int = 0
    spacing_m: float = 6.1
    spacing_spread_m: float = 1.5
    occupancy: float = 0.8
    lateral_m: float = 2.7
    left_lateral_m: float | None = 6.0
    height_m: float = 0.5
    mean_parked_m: float = 150.0
    mean_free_m: float = 100.0
    max_curvature_per_m: float = 1.0 / 50.0
    reach_m: float = 40.0
    min_distance_m: float = 1.5

    def __post_init__(self):
        for f in ("spacing_m", "lateral_m", "reach_m", "min_distance_m", "mean_parked_m", "max_curvature_per_m"):
            v = getattr(self, f)
            if not (np.isfinite(v) and v > 0):
                raise InputError(f"ParkedCars: {f} must be > 0, got {v!r}")
        if not (np.isfinite(self.spacing_spread_m) and 0 <= self.spacing_spread_m < self.spacing_m):
            raise InputError(f"ParkedCars: spacing_spread_m must be in [0, spacing_m), got {self.spacing_spread_m!r}")
        if not 0.0 <= self.occupancy <= 1.0:
            raise InputError(f"ParkedCars: occupancy must be in [0, 1], got {self.occupancy!r}")
        if not (np.isfinite(self.mean_free_m) and self.mean_free_m >= 0):
            raise InputError(f"ParkedCars: mean_free_m must be >= 0, got {self.mean_free_m!r}")
        if self.left_lateral_m is not None and not (np.isfinite(self.left_lateral_m) and self.left_lateral_m > 0):
            raise InputError(f"ParkedCars: left_lateral_m must be > 0 or None, got {self.left_lateral_m!r}")

    def as_dict(self) -> dict:
        d = {k: v for k, v in asdict(self).items() if k != "moments"}
        return {"source": "parked_cars", **d, "moments": self.moments.as_dict()}

    def slots(self, traj) -> dict:
        """The parked cars along ``traj``: ``s_m`` (K,) their arc length on the ego's path,
        ``x_m, y_m`` (K,) net coordinates, ``heading_rad`` (K,) true heading, ``car`` (K,)
        their row in the population."""
        rng = np.random.default_rng([int(self.seed), 0xBA2C])
        x, y = np.asarray(traj.x_m, float), np.asarray(traj.y_m, float)
        s = _arc_length_m(traj)
        psi_grid = np.unwrap(np.asarray(traj.heading_rad, float) - np.asarray(traj.convergence_rad, float))
        gamma = np.asarray(traj.convergence_rad, float)
        keep = np.concatenate([[True], np.diff(s) > 0])  # s must increase for the interpolation
        s_u, x_u, y_u, p_u, g_u = s[keep], x[keep], y[keep], psi_grid[keep], gamma[keep]
        sides = [(self.lateral_m, 0.0)] + ([] if self.left_lateral_m is None else [(-self.left_lateral_m, np.pi)])
        out = {k: [] for k in ("s_m", "x_m", "y_m", "heading_rad", "car")}
        if s_u[-1] <= 0:
            return {k: np.zeros(0) for k in out}
        for lateral, turn in sides:
            n_k = int(s_u[-1] / (self.spacing_m - self.spacing_spread_m)) + 1
            gaps = self.spacing_m + rng.uniform(-self.spacing_spread_m, self.spacing_spread_m, n_k)
            s_k = rng.uniform(0, self.spacing_m) + np.concatenate([[0.0], np.cumsum(gaps[:-1])])
            s_k = s_k[s_k < s_u[-1]]
            parked = _on_off(rng, s_k, self.mean_free_m, self.mean_parked_m) if self.mean_free_m > 0 else \
                np.ones(len(s_k), bool)  # the 'off' phases of the process (mean mean_parked_m) hold cars
            occupied = rng.random(len(s_k)) < self.occupancy
            car = rng.integers(len(self.moments.seeds), size=len(s_k))
            h = np.interp(s_k, s_u, p_u)
            bend = np.abs(np.interp(s_k + 5.0, s_u, p_u) - np.interp(s_k - 5.0, s_u, p_u)) / 10.0
            sel = parked & occupied & (bend <= self.max_curvature_per_m)
            h, s_sel = h[sel], s_k[sel]
            out["s_m"].append(s_sel)
            # right of the path: (cos, -sin) of the grid heading; the left kerb: minus that
            out["x_m"].append(np.interp(s_sel, s_u, x_u) + lateral * np.cos(h))
            out["y_m"].append(np.interp(s_sel, s_u, y_u) - lateral * np.sin(h))
            out["heading_rad"].append(np.mod(h + np.interp(s_sel, s_u, g_u) + turn, 2 * np.pi))
            out["car"].append(car[sel])
        res = {k: np.concatenate(v) for k, v in out.items()}
        order = np.argsort(res["s_m"], kind="stable")
        return {k: v[order] for k, v in res.items()}

    def field_world(self, traj, b_earth_world_T, mount_world_offset_m) -> np.ndarray:
        """Field of the parked cars at the ego's mount (N, 3) [T], world ENU.

        b_earth_world_T : (N, 3) or (3,) the Earth field near the ego (taken for the parked cars).
        mount_world_offset_m : (N, 3) the mount relative to the ego's body origin, ENU [m]."""
        n = len(traj)
        out = np.zeros((n, 3))
        sl = self.slots(traj)
        if len(sl["s_m"]) == 0:
            return out
        row, k = _pairs_within_reach(sl["s_m"], _arc_length_m(traj), self.reach_m)
        if len(row) == 0:
            return out
        r = _offsets_enu(traj, row, sl["x_m"][k], sl["y_m"][k], self.height_m, mount_world_offset_m)
        b_e = np.broadcast_to(np.asarray(b_earth_world_T, float), (n, 3))[row]
        psi = sl["heading_rad"][k]
        car = sl["car"][k]
        b_e_body = _to_level_body(b_e, psi)
        m_body = self.moments.remanent_Am2[car] + b_e_body @ np.asarray(self.moments.induced_Am2_per_T).T
        b = dipole_field_T(r, _to_enu(m_body, psi), self.min_distance_m)
        _solved_near_field(b, self.moments.field_map, r, psi, self.height_m, True,
                           lambda fmap, ok, p: fmap.remanent_field(car[ok], p) + fmap.induced_field(p, b_e_body[ok]))
        return _sum_per_sample(row, b, n)


@dataclass(frozen=True)
class PassingCars:
    """The SUMO neighbours with the remanence of drawn cars: neighbour ``id`` gets car
    ``moments.remanent_Am2[j]`` (``j`` drawn once per id from ``seed``), scaled by its class
    like the traffic model (:data:`vehiclemag.sensing.disturbances.CLASS_SCALE`). The field is
    the drawn remanence *minus* the type's (``type_remanent_Am2``), which the traffic model
    already carries with the induced moment: use both together."""

    moments: CarMoments
    type_remanent_Am2: np.ndarray
    seed: int = 0
    height_m: float = 0.5
    min_distance_m: float = 2.0

    def as_dict(self) -> dict:
        return {"source": "passing_cars", "seed": int(self.seed), "height_m": self.height_m,
                "min_distance_m": self.min_distance_m,
                "type_remanent_Am2": np.asarray(self.type_remanent_Am2, float).tolist(),
                "moments": self.moments.as_dict()}

    def field_world(self, traj, b_earth_world_T, mount_world_offset_m) -> np.ndarray:
        """Field (N, 3) [T], world ENU, of the neighbours' extra remanence at the ego's mount."""
        from vehiclemag.sensing.disturbances import CLASS_SCALE

        n = len(traj)
        counts = np.diff(np.asarray(traj.neighbour_offsets))
        if counts.sum() == 0:
            return np.zeros((n, 3))
        row = np.repeat(np.arange(n), counts)
        ids, inverse = np.unique(np.asarray(traj.neighbour_id, dtype=str), return_inverse=True)
        car = np.random.default_rng([int(self.seed), 0x9A55]).integers(len(self.moments.seeds), size=len(ids))
        scale = np.array([CLASS_SCALE.get(str(c), 1.0) for c in traj.neighbour_class], float)
        m_body = (self.moments.remanent_Am2[car[inverse]] - np.asarray(self.type_remanent_Am2, float)) * scale[:, None]
        psi = np.asarray(traj.neighbour_heading_rad, float)
        r = _offsets_enu(traj, row, np.asarray(traj.neighbour_x_m, float), np.asarray(traj.neighbour_y_m, float),
                         self.height_m, mount_world_offset_m)
        b = dipole_field_T(r, _to_enu(m_body, psi), self.min_distance_m)
        # the solved field is the drawn cars' of the type's own class (scale 1)
        _solved_near_field(b, self.moments.field_map, r, psi, self.height_m, scale == 1.0,
                           lambda fmap, ok, p: fmap.remanent_field(car[inverse][ok], p, extra_only=True))
        return _sum_per_sample(row, b, n)


def _pairs_within_reach(s_objects_m, s_m, reach_m: float) -> tuple[np.ndarray, np.ndarray]:
    """(row, k): every pair of a sample ``row`` (its distance along the path ``s_m`` (N,)) and an
    object ``k`` whose distance ``s_objects_m`` (sorted) is within ``reach_m`` of it [m]."""
    lo = np.searchsorted(s_objects_m, s_m - reach_m)
    counts = np.searchsorted(s_objects_m, s_m + reach_m) - lo
    row = np.repeat(np.arange(len(s_m)), counts)
    k = lo[row] + np.arange(len(row)) - np.repeat(np.cumsum(counts) - counts, counts)
    return row, k


def _arc_length_m(traj) -> np.ndarray:
    """(N,) distance along the ego's path from its net coordinates [m]."""
    x, y = np.asarray(traj.x_m, float), np.asarray(traj.y_m, float)
    return np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(x), np.diff(y)))])


def _offsets_enu(traj, row, x_m, y_m, height_m: float, mount_world_offset_m) -> np.ndarray:
    """(M, 3) [m], ENU: points at net coordinates ``x_m, y_m`` (M,), ``height_m`` above the road,
    relative to the ego's mount at samples ``row`` (M,). Net grid to ENU: rotate by -gamma about
    up (a grid azimuth a is the true azimuth a + gamma)."""
    n = len(traj)
    gam = np.asarray(traj.convergence_rad, float)[row]
    off = np.broadcast_to(np.asarray(mount_world_offset_m, float), (n, 3))[row]
    dxg, dyg = x_m - np.asarray(traj.x_m, float)[row], y_m - np.asarray(traj.y_m, float)[row]
    c, si = np.cos(gam), np.sin(gam)
    return np.stack([c * dxg + si * dyg - off[:, 0], c * dyg - si * dxg - off[:, 1], height_m - off[:, 2]], axis=1)


def _solved_near_field(b, fmap, r, psi, height_m: float, eligible, body_field) -> None:
    """Replace in ``b`` (M, 3) [T, ENU], the dipoles' field at the mount, the pairs whose mount
    the car field map ``fmap`` holds (and ``eligible``, bool or (M,)) by the map's field:
    ``body_field(fmap, ok, p)`` in the cars' body frame at those mounts ``p``. No map: nothing."""
    if fmap is None:
        return
    p = _mount_in_car(r, psi, height_m, fmap.centre_x_m)
    ok = fmap.usable(p) & eligible
    if ok.any():
        b[ok] = _to_enu(body_field(fmap, ok, p[ok]), psi[ok])


def _mount_in_car(r_enu, psi, height_m: float, centre_x_m: float) -> np.ndarray:
    """(M, 3) [m]: the ego's mount in the level body frame of the cars whose dipoles sit at
    ``r_enu`` (M, 3) from it, ``height_m`` above the road at their centre (body x ``centre_x_m``),
    headings ``psi`` (M,)."""
    p = _to_level_body(-np.asarray(r_enu, float) + np.array([0.0, 0.0, height_m]), psi)
    p[:, 0] += centre_x_m
    return p


def _axes_enu(psi):
    """Body x (forward) and y (left) of a level car of true heading ``psi`` in ENU."""
    fx, fy = np.sin(psi), np.cos(psi)
    return (fx, fy), (-fy, fx)


def _to_level_body(v_enu, psi) -> np.ndarray:
    (fx, fy), (lx, ly) = _axes_enu(psi)
    return np.stack([v_enu[:, 0] * fx + v_enu[:, 1] * fy, v_enu[:, 0] * lx + v_enu[:, 1] * ly, v_enu[:, 2]], axis=1)


def _to_enu(v_body, psi) -> np.ndarray:
    (fx, fy), (lx, ly) = _axes_enu(psi)
    return np.stack([v_body[:, 0] * fx + v_body[:, 1] * lx, v_body[:, 0] * fy + v_body[:, 1] * ly, v_body[:, 2]],
                    axis=1)


def _sum_per_sample(row, b, n: int) -> np.ndarray:
    out = np.zeros((n, 3))
    for j in range(3):
        out[:, j] = np.bincount(row, weights=b[:, j], minlength=n)
    return out

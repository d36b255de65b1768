"""The field of a drawn car around it, from its solved magnetostatics, for the cars in the street.

Parked and passing cars (:mod:`vehiclemag.sensing.street_cars`) are point dipoles: right for a
car seen from beyond a few of its lengths, not at the 2-3 m at which a kerbside car or one in
the next lane passes a dashboard (along a line 2.7 m beside a hatchback its solved field is 0.7x
the dipole's RMS; docs/remanence.md). The type's one solution holds every car of the type
(:meth:`~vehiclemag.field.solver.VehicleSolution.for_instance`), and its field at any point, so
the map here is that field on a grid around the car, in its level body frame: per drawn car the
field of its remanence (the type's plus the drawn parts'), and for the type the field induced per
tesla of applied field along body x, y, z. Between grid points it is interpolated (trilinear);
outside the grid, and where a point falls within ``margin_m`` of the car's own box (the steel
itself, which no other car's mount reaches), the caller keeps the dipole.

The grid: ``half_size_m`` (10 m) about the car's centre in x and y at ``step_m`` (0.3 m), and
``heights_m`` above the road (0.6-1.5 m: the mounts' heights, 0.9-1.1 m in the presets, and a
margin for pitch and the road's crossfall). At 10 m the dipole is within a few per cent of the
solved field of a 4-5 m car; the grid's 18,000 points take 4-8 s per type (one field evaluation
of the type's and its drawn cars' columns).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from vehiclemag.errors import InputError


@dataclass(frozen=True)
class CarFieldMap:
    """Fields [T] on a regular grid in the car's level body frame (x forward, y left, z up from
    the road): ``remanent_T`` (C, nx, ny, nz, 3) per drawn car, ``type_remanent_T`` (nx, ny, nz, 3)
    the type's own, ``induced_T_per_T`` (nx, ny, nz, 3, 3) per tesla applied along body x, y, z;
    ``axes_m`` the grid's coordinates, ``centre_x_m`` the body x of the car's centre (where SUMO and
    the dipoles place it), ``box_lo_m``/``box_hi_m`` the car's body box."""

    axes_m: tuple
    remanent_T: np.ndarray
    type_remanent_T: np.ndarray
    induced_T_per_T: np.ndarray
    centre_x_m: float
    box_lo_m: np.ndarray
    box_hi_m: np.ndarray
    margin_m: float = 0.3

    @classmethod
    def of(cls, vehicle_type, solution, cars, *, half_size_m: float = 10.0, step_m: float = 0.3,
           heights_m=(0.6, 0.9, 1.2, 1.5), margin_m: float = 0.3) -> "CarFieldMap":
        """The map of ``vehicle_type``'s drawn cars ``cars`` (their solutions,
        :meth:`~vehiclemag.field.solver.VehicleSolution.for_instance` of the type's ``solution``),
        one field evaluation."""
        from vehiclemag.field.operator import field_of

        if not (half_size_m > 0 and step_m > 0 and len(heights_m) >= 2):
            raise InputError(f"CarFieldMap: half_size_m and step_m must be > 0 and heights_m hold two or more "
                             f"heights, got {half_size_m!r}, {step_m!r}, {heights_m!r}")
        bounds = np.array([c.mesh_body.bounds for c in vehicle_type.components])  # (parts, 2, 3)
        lo, hi = bounds[:, 0].min(axis=0), bounds[:, 1].max(axis=0)
        centre_x = float((lo[0] + hi[0]) / 2)
        n = int(np.floor(half_size_m / step_m))
        off = np.arange(-n, n + 1) * step_m
        axes = (centre_x + off, off.copy(), np.asarray(heights_m, float))
        pts = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)
        base = solution.x[:, :4]  # uniform x, y, z (per tesla), the type's remanence
        x = np.column_stack([base] + [car.x[:, 3] for car in cars])
        f = field_of(pts, solution.model, solution.discretization.near_ratio, x)  # (G, 3, 4 + C)
        shape = tuple(len(a) for a in axes)
        f = f.reshape(shape + (3, x.shape[1]))
        induced = f[..., :3]
        return cls(axes, np.moveaxis(f[..., 4:], -1, 0).copy(), f[..., 3].copy(), induced.copy(), centre_x,
                   lo, hi, margin_m)

    def usable(self, p_body_m: np.ndarray) -> np.ndarray:
        """(M,) bool: points (M, 3) [m, body frame] inside the grid and outside the car's box
        grown by ``margin_m``."""
        p = np.asarray(p_body_m, float)
        inside = np.all([(p[:, k] >= a[0]) & (p[:, k] <= a[-1]) for k, a in enumerate(self.axes_m)], axis=0)
        in_box = np.all((p >= self.box_lo_m - self.margin_m) & (p <= self.box_hi_m + self.margin_m), axis=1)
        return inside & ~in_box

    def _weights(self, p):
        idx, frac = [], []
        for k, a in enumerate(self.axes_m):
            i = np.clip(np.searchsorted(a, p[:, k], side="right") - 1, 0, len(a) - 2)
            idx.append(i)
            frac.append(np.clip((p[:, k] - a[i]) / (a[i + 1] - a[i]), 0.0, 1.0))
        return idx, frac

    def _interp(self, grid, p, lead=None):
        """Trilinear interpolation of ``grid`` (lead..., nx, ny, nz, ...) at points p (M, 3);
        ``lead`` (M,) picks a leading index per point."""
        (i, j, k), (u, v, w) = self._weights(p)
        out = 0.0
        for di, wi in ((0, 1 - u), (1, u)):
            for dj, wj in ((0, 1 - v), (1, v)):
                for dk, wk in ((0, 1 - w), (1, w)):
                    val = grid[i + di, j + dj, k + dk] if lead is None else grid[lead, i + di, j + dj, k + dk]
                    wt = (wi * wj * wk).reshape((-1,) + (1,) * (val.ndim - 1))
                    out = out + wt * val
        return out

    def remanent_field(self, car, p_body_m, *, extra_only: bool = False) -> np.ndarray:
        """(M, 3) [T, body frame]: the field of the remanence of drawn cars ``car`` (M,) at
        points (M, 3); ``extra_only``: less the type's own (what the traffic model's dipoles
        do not carry)."""
        p = np.asarray(p_body_m, float)
        b = self._interp(self.remanent_T, p, np.asarray(car, int))
        return b - self._interp(self.type_remanent_T, p) if extra_only else b

    def induced_field(self, p_body_m, b_applied_body_T) -> np.ndarray:
        """(M, 3) [T, body frame]: the field induced by applied fields (M, 3) [T, body frame]."""
        K = self._interp(self.induced_T_per_T, np.asarray(p_body_m, float))  # (M, 3, 3)
        return np.einsum("mij,mj->mi", K, np.asarray(b_applied_body_T, float))

"""Stations every subsystem shares, derived once from a preset's dimensions.

The offsets here are modelling choices common to all presets (gaps, arch clearances,
the steel's setback behind the plastic bumpers); the preset-specific numbers come from
``Dimensions``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .dimensions import Dimensions


@dataclass(frozen=True)
class Layout:
    dims: Dimensions
    hw: float  #: outer skin half width (door skins at mid height)
    hr: float  #: roof rail half width (tumblehome)
    x_rear: float  #: rear bumper
    x_fs: float  #: front end of the steel, ~6 cm inside the plastic bumper cover
    x_rs: float  #: rear end of the steel
    x_ccb: float  #: cross-car beam, bolted between the hinge pillars
    r_arch: float  #: wheel-arch cut-out radius in the outer panels
    r_wh: float  #: rear wheelhouse radius
    y_wh_in: float  #: inner wall of the rear wheelhouse
    y_rail: float  #: front longitudinal rails
    y_sub: float  #: front subframe side members
    col0: tuple  #: steering column, lower end
    col1: tuple  #: steering column, upper end (behind the wheel)

    @property
    def petrol(self) -> bool:
        return self.dims.vehicle.power == "petrol"

    @property
    def sedan(self) -> bool:
        return self.dims.vehicle.style == "sedan"

    def hood_z(self, x):
        """Bonnet height at station x, from the front edge up to the windshield base."""
        b = self.dims.body
        s = np.clip((self.x_fs - x) / (self.x_fs - (b.cowl_x_m + 0.06)), 0.0, 1.0)
        return b.hood_front_z_m + (b.cowl_z_m - 0.01 - b.hood_front_z_m) * (1 - (1 - s) ** 1.6)

    def arch_bottom(self, x, x_axle, base, radius=None):
        """Lower edge of a side panel at station x: ``base``, raised over the wheel arch of the axle at x_axle."""
        r = self.r_arch if radius is None else radius
        dx = x - x_axle
        if abs(dx) < r:
            return max(base, self.dims.size.tyre_radius_m + math.sqrt(r ** 2 - dx ** 2))
        return base

    def y_skin(self, z):
        """Door outer skin half width at height z (curved between sill and belt line)."""
        zst, zb = self.dims.body.sill_top_z_m, self.dims.body.belt_line_z_m
        zm = 0.5 * (zst + zb)
        return self.hw - 0.035 * ((z - zm) / (0.5 * (zb - zst))) ** 2


def layout(dims: Dimensions) -> Layout:
    s, b = dims.size, dims.body
    hw = s.width_m / 2 - 0.015
    x_rear = -(s.length_m - s.front_overhang_m)
    y_rail = s.track_front_m / 2 - 0.30
    x_ccb = b.hinge_pillar_x_m - 0.03
    z_ccb = dims.interior.cross_car_beam_z_m
    return Layout(
        dims=dims, hw=hw, hr=hw - b.tumblehome_m, x_rear=x_rear,
        x_fs=s.front_overhang_m - 0.06, x_rs=x_rear + 0.06, x_ccb=x_ccb,
        r_arch=s.tyre_radius_m + 0.06, r_wh=s.tyre_radius_m + 0.07,
        y_wh_in=s.track_rear_m / 2 - 0.14, y_rail=y_rail, y_sub=y_rail - 0.09,
        col0=(x_ccb + 0.15, 0.37, z_ccb - 0.14), col1=(x_ccb - 0.38, 0.37, z_ccb + 0.10),
    )

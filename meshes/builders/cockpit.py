"""Cockpit steel: the cross-car (instrument panel) beam with its braces, and the steering column."""

from __future__ import annotations

from .layout import Layout
from .model import Car, mm
from .shapes import tube


def cross_car_beam(car: Car, lay: Layout):
    x_ccb, z_ccb, hw = lay.x_ccb, lay.dims.interior.cross_car_beam_z_m, lay.hw
    sheet = lay.dims.sheet_thickness
    car.add("dash_cross_beam", tube([(x_ccb, -(hw - 0.125), z_ccb), (x_ccb, hw - 0.125, z_ccb)], 0.028),
            "shell", "body_steel", "interior", thickness=sheet.dash_cross_beam_m,
            note=f"cross-car (instrument panel) beam, steel tube 56 mm x {mm(sheet.dash_cross_beam_m, 1)} mm")
    zf, tunnel = lay.dims.body.floor_z_m, lay.dims.body.tunnel_height_m
    brace_z = zf + (tunnel + 0.04 if lay.petrol else 0.22)
    car.add_pair("dash_beam_brace", tube([(x_ccb, 0.12, z_ccb - 0.035), (x_ccb - 0.10, 0.12, brace_z)], 0.012),
                 "shell", "body_steel", "interior", thickness=sheet.dash_beam_brace_m,
                 note="beam-to-tunnel brace, 24 mm tube")


def steering_column(car: Car, lay: Layout):
    # segments <= 0.08 m: the column jacket is the steel closest to the steering-column mount,
    # and W there converged only once its segments were <= 0.1 m (0.25 m left W 1 % off;
    # docs/studies/mesh-refinement.md)
    wall = lay.dims.sheet_thickness.steering_column_m
    car.add("steering_column", tube([lay.col0, lay.col1], 0.025, max_seg=0.08), "shell", "body_steel", "interior",
            thickness=wall,
            note=f"steering column jacket tube 50 mm ({mm(wall, 1)} mm wall stands in for jacket + shaft)")

"""Floor pan: front floor with the transmission tunnel, heel kick, rear floor and boot floor as one grid."""

from __future__ import annotations

import math

import numpy as np

from .layout import Layout
from .mesh import PANEL_EDGE_M, grid_mesh, ndiv, polyline_nodes
from .model import Car, mm


def floor_pan(car: Car, lay: Layout):
    b, WB = lay.dims.body, lay.dims.size.wheelbase_m
    zf, x_heel, tunnel = b.floor_z_m, b.heel_kick_x_m, b.tunnel_height_m
    x_k1 = min(x_heel - 0.15, -WB + 0.50)
    x_k2 = min(x_k1 - 0.15, -WB + 0.30)
    floor_ctrl = [(b.toe_board_x_m, zf), (x_heel, zf), (x_heel - 0.10, zf + 0.13), (x_k1, zf + 0.13),
                  (x_k2, b.rear_floor_z_m), (lay.x_rs + 0.10, b.rear_floor_z_m)]
    fx = polyline_nodes(floor_ctrl, PANEL_EDGE_M)
    y_wide, y_narrow = lay.hw - 0.15, lay.y_wh_in - 0.04
    x_n0, x_n1 = -WB + lay.r_wh + 0.15, -WB + lay.r_wh + 0.03

    def floor_half(x):
        if x >= x_n0:
            return y_wide
        if x <= x_n1:
            return y_narrow
        s = (x_n0 - x) / (x_n0 - x_n1)
        return y_wide + (y_narrow - y_wide) * s

    def tunnel_h(x, y):
        if tunnel <= 0:
            return 0.0
        mx = 1.0 if x >= x_heel else max(0.0, 1.0 - (x_heel - x) / 0.10)
        ay = abs(y)
        sy = 1.0 if ay <= 0.10 else (0.0 if ay >= 0.20 else math.cos(0.5 * math.pi * (ay - 0.10) / 0.10) ** 2)
        return tunnel * mx * sy

    # grid columns across y: tunnel top and flanks (|y| = 0, 0.10, 0.20), then ~0.2 m out to the
    # floor edge (scaled with the floor half width where it narrows at the rear wheelhouses)
    y_in = 0.20 if tunnel > 0 else 0.0
    n_out = ndiv(y_wide - y_in, PANEL_EDGE_M)
    P = []
    for x, z in fx:
        hwf = floor_half(x)
        outer = list(y_in + (hwf - y_in) * np.arange(1, n_out + 1) / n_out)
        half = ([0.10, 0.20] if tunnel > 0 else []) + outer
        ys = [-v for v in half[::-1]] + [0.0] + half
        P.append([(x, y, z + tunnel_h(x, y)) for y in ys])
    sheet = lay.dims.sheet_thickness.floor_pan_m
    car.add("floor_pan", grid_mesh(np.array(P)), "shell", "body_steel", "body", thickness=sheet,
            note=(f"front floor with transmission tunnel, heel kick, rear floor and boot floor, {mm(sheet, 1)} mm"
                  if lay.petrol else
                  f"flat floor over the HV battery, heel kick, rear floor over the drive unit, {mm(sheet, 1)} mm"))

"""Phone mounts (positions the tests check for clearance) and the cabin box for field grids."""

from __future__ import annotations

import numpy as np

from .layout import Layout
from .model import Car


def _r(v):
    return [round(float(a), 3) for a in v]


def mounts(car: Car, lay: Layout):
    b, i, H = lay.dims.body, lay.dims.interior, lay.dims.size.height_m
    x_cowl, zc, x_header = b.cowl_x_m, b.cowl_z_m, b.roof_header_x_m
    x_ccb, z_ccb, zf = lay.x_ccb, i.cross_car_beam_z_m, b.floor_z_m
    g0 = np.array([x_cowl, zc])
    g1 = np.array([x_header, H - 0.04])
    d = (g1 - g0) / np.linalg.norm(g1 - g0)
    n_in = np.array([-d[1], d[0]])  # glass normal into the cabin (down/back)
    if n_in[1] > 0:
        n_in = -n_in
    ws = g0 + 0.35 * (g1 - g0) + 0.06 * n_in
    col0, col1 = np.asarray(lay.col0), np.asarray(lay.col1)
    cpt = col0 + 0.80 * (col1 - col0)
    console_z = zf + (0.33 if lay.petrol else 0.36)
    car.mounts = {
        "windshield": (_r([ws[0], 0.0, ws[1]]), "suction mount on the windshield, centre, low on the glass "
                                                "(phone ~6 cm inboard of the glass)"),
        "dashboard": (_r([x_cowl - 0.45, 0.0, zc + 0.06]), "dashboard top, centre, behind the windshield base"),
        "vent_left": (_r([x_ccb - 0.20, 0.11, z_ccb + 0.16]), "clip on the left centre-stack air vent"),
        "vent_right": (_r([x_ccb - 0.20, -0.11, z_ccb + 0.16]), "clip on the right centre-stack air vent"),
        "console": (_r([i.front_h_point_x_m + 0.45, 0.0, console_z]), "phone tray in the centre console, ahead of "
                                                                       "the gear lever / armrest"),
        "cup_holder": (_r([i.front_h_point_x_m + 0.20, 0.0, zf + 0.30]), "phone standing in the front cup holder"),
        "steering_column": (_r([cpt[0], 0.37 - 0.11, cpt[2] + 0.03]), "holder clamped to the right side of the "
                                                                       "steering column, behind the wheel"),
    }
    car.cabin = (_r([i.rear_backrest_xz_m[1][0] + 0.05, -(lay.hw - 0.12), zf + 0.03]),
                 _r([x_cowl - 0.05, lay.hw - 0.12, H - 0.08]))

"""Seat steel: front seat rails and frames, rear bench cushion frame, rear backrest panel."""

from __future__ import annotations

from .layout import Layout
from .mesh import concat, extrude_profile, resample
from .model import Car, mm
from .shapes import chamfer, tube


def front_seats(car: Car, lay: Layout):
    i, zf, sheet = lay.dims.interior, lay.dims.body.floor_z_m, lay.dims.sheet_thickness
    for side, yc in (("left", 0.37), ("right", -0.37)):
        xh, zh = i.front_h_point_x_m, i.front_h_point_z_m
        for k, dy in (("inner", -0.16 if yc > 0 else 0.16), ("outer", 0.18 if yc > 0 else -0.18)):
            car.add(f"seat_rail_{side}_{k}", tube([(xh + 0.32, yc + dy, zf + 0.06), (xh - 0.25, yc + dy, zf + 0.06)],
                                                  (0.04, 0.03)),
                    "shell", "body_steel", "interior", thickness=sheet.seat_rail_m,
                    note=f"front seat slide rail, {mm(sheet.seat_rail_m, 1)} mm")
        cush = chamfer([(xh + 0.25, yc - 0.22, zh - 0.05), (xh + 0.25, yc + 0.22, zh - 0.05),
                        (xh - 0.20, yc + 0.22, zh - 0.05), (xh - 0.20, yc - 0.22, zh - 0.05)], 0.05)
        back = chamfer([(xh - 0.16, yc - 0.22, zh + 0.02), (xh - 0.16, yc + 0.22, zh + 0.02),
                        (xh - 0.40, yc + 0.22, zh + 0.60), (xh - 0.40, yc - 0.22, zh + 0.60)], 0.05)
        car.add(f"front_seat_{side}_frame",
                concat(tube(cush, 0.012, closed=True), tube(back, 0.012, closed=True)),
                "shell", "body_steel", "interior", thickness=sheet.front_seat_frame_m,
                note=f"front seat cushion and backrest frames, 24 mm tube, {mm(sheet.front_seat_frame_m, 1)} mm")


def rear_seat(car: Car, lay: Layout):
    i, sheet = lay.dims.interior, lay.dims.sheet_thickness
    xr, zr = i.rear_h_point_x_m, i.rear_cushion_z_m
    yb = lay.y_wh_in - 0.06
    rc = chamfer([(xr + 0.30, -yb, zr), (xr + 0.30, yb, zr), (xr - 0.15, yb, zr), (xr - 0.15, -yb, zr)], 0.06)
    car.add("rear_seat_cushion_frame", tube(rc, 0.012, closed=True), "shell", "body_steel", "interior",
            thickness=sheet.rear_seat_cushion_frame_m, note="rear bench cushion frame, 24 mm tube")
    (bx0, bz0), (bx1, bz1) = i.rear_backrest_xz_m
    car.add("rear_backrest_panel", extrude_profile(resample([(bx0, bz0), (bx1, bz1)], 0.12), lay.y_wh_in - 0.05),
            "shell", "body_steel", "interior", thickness=sheet.rear_backrest_panel_m,
            note="folding rear backrest steel back panel" + ("" if lay.sedan else
                 " (the steel bulkhead between cabin and boot of this hatchback)"))

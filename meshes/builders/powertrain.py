"""Petrol powertrain: engine block, gear cluster, driveshafts, exhaust (the EV's is in ``ev_drive``)."""

from __future__ import annotations

import numpy as np

from .ev_drive import ev_drive
from .layout import Layout
from .model import AXIS_Y, MU0, Car, mm
from .shapes import oval_can, solid_box, solid_cyl, solid_rod, tube

FERRITIC_STAINLESS = dict(
    mu_r=100.0, remanence_T=[0.0, 0.0, 0.0], ferromagnetic=True,
    source="Ferritic stainless exhaust steel (AISI 409/439): ferromagnetic, initial relative "
           "permeability of order 10^2 (lower than mild steel; maximum permeability ~10^3 in "
           "manufacturers' soft-magnetic stainless data). 100 is an estimate, uncertain by x2.")


def powertrain(car: Car, lay: Layout):
    if lay.petrol:
        engine_and_gearbox(car, lay)
        exhaust(car, lay)
    else:
        ev_drive(car, lay)


def engine_and_gearbox(car: Car, lay: Layout):
    e, g = lay.dims.engine, lay.dims.gearbox
    R, tf = lay.dims.size.tyre_radius_m, lay.dims.size.track_front_m
    car.add("engine_block", solid_box(e.extents_m), "solid", "cast_iron", "powertrain", position=e.centre_m,
            remanence=e.remanence_T,
            note=e.description + "; the box envelopes crankcase, cylinders and the steel crankshaft. "
            "Remanence: grey iron keeps a few mT after machining/handling; ~5 mT in the metal x ~0.3 "
            "fill of the envelope gives the per-part value (moment J*V/mu0 = "
            f"{np.linalg.norm(e.remanence_T) * np.prod(e.extents_m) / MU0:.0f} A m^2). The aluminium head is omitted.")
    car.add("gearbox_gears", solid_cyl(g.radius_m, g.length_m), "solid", "forged_steel", "powertrain",
            position=g.centre_m, rotation=AXIS_Y, remanence=(0.0, 0.0, 0.0003),
            note="manual/DSG gear cluster, shafts and differential (case-hardened steel) as one solid; the "
                 "aluminium case is non-magnetic and omitted; 0.3 mT residual remanence (fill-scaled)")
    for side, y0, y1 in (("left", g.centre_m[1] + g.length_m / 2 + 0.01, tf / 2 - 0.10),
                         ("right", g.centre_m[1] - g.length_m / 2 - 0.01, -(tf / 2 - 0.10))):
        car.add(f"driveshaft_{side}", solid_rod((0.0, y0, 0.30), (0.0, y1, R), 0.015), "solid",
                "forged_steel", "powertrain", note="front driveshaft, 30 mm forged steel")


def exhaust(car: Car, lay: Layout):
    """Down-pipe, tunnel pipe and rear pipe to a transverse silencer behind the rear axle."""
    WB, x_toe, x_heel = lay.dims.size.wheelbase_m, lay.dims.body.toe_board_x_m, lay.dims.body.heel_kick_x_m
    xm = -WB - (0.35 if lay.dims.vehicle.style == "hatch3" else 0.55)
    pipe = [(-0.10, -0.12, 0.55), (-0.12, -0.06, 0.30), (-0.28, 0.0, 0.16), (x_toe - 0.02, 0.0, 0.17),
            (x_toe - 0.30, 0.0, 0.30), (x_heel + 0.05, 0.0, 0.30), (x_heel - 0.05, -0.05, 0.28),
            (-WB + 0.45, -0.12, 0.18), (xm + 0.16, -0.15, 0.20)]
    car.materials["ferritic_stainless"] = dict(FERRITIC_STAINLESS)
    sheet = lay.dims.sheet_thickness
    car.add("exhaust_pipe", tube(pipe, 0.025), "shell", "ferritic_stainless", "powertrain",
            thickness=sheet.exhaust_pipe_m,
            note=f"exhaust down-pipe, tunnel pipe and rear pipe, 50 mm x {mm(sheet.exhaust_pipe_m, 1)} mm")
    car.add("rear_muffler", oval_can(0.15, 0.09, 0.50), "shell", "ferritic_stainless", "powertrain",
            thickness=sheet.rear_muffler_m,
            position=(xm, -0.10, 0.26), rotation=AXIS_Y,
            note=f"transverse rear silencer, closed oval can 300 x 180 x 500 mm, {mm(sheet.rear_muffler_m, 1)} mm")

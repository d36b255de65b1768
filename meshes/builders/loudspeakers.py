"""Loudspeaker magnets: woofer ring magnets in the doors (or rear side trims) and dashboard tweeters."""

from __future__ import annotations

import math

from .layout import Layout
from .model import AXIS_MINUS_Y, AXIS_Y, MU0, Car
from .shapes import solid_cyl, solid_ring

#: remanence [T] of the woofer magnet materials
WOOFER_REMANENCE_T = {"ferrite": 0.39, "ndfeb": 1.28}


def woofers(car: Car, lay: Layout):
    sp, b = lay.dims.loudspeakers, lay.dims.body
    od, id_, t = sp.magnet_outer_diameter_m, sp.magnet_inner_diameter_m, sp.magnet_thickness_m
    J = WOOFER_REMANENCE_T[sp.magnet]
    vol = math.pi / 4 * (od ** 2 - id_ ** 2) * t
    ring = solid_ring(id_ / 2, od / 2, t, sections=16)
    spk_note = (f"woofer {sp.magnet} ring magnet {od * 1000:.0f}/{id_ * 1000:.0f} x "
                f"{t * 1000:.0f} mm, polarized along its axis towards the cone (the cabin); "
                f"moment {J * vol / MU0:.1f} A m^2; steel pole plates omitted")
    zst = b.sill_top_z_m
    spk_pos = [("speaker_front_left", (b.hinge_pillar_x_m - 0.30, zst + 0.17))]
    if lay.sedan:
        spk_pos.append(("speaker_rear_left", (b.b_pillar_x_m - 0.32, zst + 0.17)))
    for name, (x, z) in spk_pos:
        y = lay.y_skin(z) - lay.dims.closures.door_thickness_m + 0.04
        car.add(name, ring, "solid", sp.magnet, "audio", position=(x, y, z), rotation=AXIS_MINUS_Y, note=spk_note)
        car.add(name.replace("left", "right"), ring, "solid", sp.magnet, "audio", position=(x, -y, z),
                rotation=AXIS_Y, note=spk_note)
    if not lay.sedan:
        for side, s in (("left", 1), ("right", -1)):
            car.add(f"speaker_rear_{side}", ring, "solid", sp.magnet, "audio",
                    position=(-lay.dims.size.wheelbase_m + lay.r_wh + 0.07, s * 0.74, 0.62),
                    rotation=AXIS_MINUS_Y if s > 0 else AXIS_Y,
                    note=spk_note + "; rear side-trim speaker (3-door car)")


def tweeters(car: Car, lay: Layout):
    tw = solid_cyl(0.010, 0.005, sections=12)
    b = lay.dims.body
    for side, s in (("left", 1), ("right", -1)):
        car.add(f"tweeter_dash_{side}", tw, "solid", "ndfeb", "audio",
                position=(b.cowl_x_m - 0.12, s * (lay.hw - 0.22), b.cowl_z_m + 0.02),
                note=f"dashboard-corner tweeter, NdFeB disc 20 x 5 mm polarized up; moment "
                     f"{1.28 * math.pi * 0.01 ** 2 * 0.005 / MU0:.2f} A m^2")

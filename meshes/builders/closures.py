"""Closures: bonnet, doors with their side-impact beams, boot lid and parcel shelf or tailgate."""

from __future__ import annotations

import numpy as np

from .layout import Layout
from .mesh import concat, extrude_profile, resample
from .model import Car, mm
from .shapes import door_box, tube


def hood(car: Car, lay: Layout):
    x_fs, x_cowl, sheet = lay.x_fs, lay.dims.body.cowl_x_m, lay.dims.sheet_thickness
    hood_prof = resample([(x_fs, lay.dims.body.hood_front_z_m - 0.07)] +
                         [(x, lay.hood_z(x)) for x in np.linspace(x_fs - 0.03, x_cowl + 0.06, 7)], 0.25)
    car.add("hood", extrude_profile(hood_prof, lay.hw - 0.06, crown=0.03), "shell", "body_steel", "closures",
            thickness=sheet.hood_m,
            note=f"bonnet outer skin, {mm(sheet.hood_m, 1)} mm (inner frame folded into the same sheet)")


def doors(car: Car, lay: Layout):
    b, WB = lay.dims.body, lay.dims.size.wheelbase_m
    zst, zb, x_B = b.sill_top_z_m, b.belt_line_z_m, b.b_pillar_x_m
    dt, sheet = lay.dims.closures.door_thickness_m, lay.dims.sheet_thickness
    front_door_x = (b.hinge_pillar_x_m - 0.05, x_B + 0.06)
    door_list = [("door_front", front_door_x)]
    if lay.sedan:
        door_list.append(("door_rear", (x_B - 0.06, lay.dims.closures.rear_door_rear_x_m)))
    for name, (x0, x1) in door_list:
        m = door_box(min(x0, x1), max(x0, x1), lambda x: lay.arch_bottom(x, -WB, zst + 0.02, lay.r_arch + 0.06), zb,
                     lay.y_skin, dt)
        car.add_pair(name, m, "shell", "body_steel", "closures", thickness=sheet.door_m,
                     note=f"door as a closed box: outer skin + inner panel ({mm(sheet.door_m, 1)} mm) joined at the "
                          "hems; "
                          "frameless above the belt line (window frame omitted)")
        beam_z = zst + 0.28
        beam_y = lay.y_skin(beam_z) - dt + 0.075
        x_end = max(x1 + 0.08, -WB + lay.r_arch + 0.14)  # rear doors: stop ahead of the wheel-arch cut-out
        car.add_pair(name + "_impact_beam", tube([(x0 - 0.08, beam_y, beam_z), (x_end, beam_y, beam_z - 0.06)],
                                                 0.016),
                     "shell", "high_strength_steel", "closures", thickness=sheet.door_impact_beam_m,
                     note="side-impact beam inside the door, HSS tube 32 mm, "
                          f"{mm(sheet.door_impact_beam_m, 0)} mm wall")


def rear_closure(car: Car, lay: Layout):
    """Sedan: boot lid and the parcel shelf under the rear window; hatchback: the tailgate."""
    hw, x_rs, sheet = lay.hw, lay.x_rs, lay.dims.sheet_thickness
    if lay.sedan:
        xd, zd = lay.dims.closures.deck_xz_m
        lid = resample([(xd - 0.02, zd), (x_rs + 0.10, zd - 0.04), (x_rs + 0.01, zd - 0.11), (x_rs, 0.80)], 0.2)
        car.add("trunk_lid", extrude_profile(lid, hw - 0.16, crown=0.02), "shell", "body_steel", "closures",
                thickness=sheet.trunk_lid_m, note=f"boot lid, {mm(sheet.trunk_lid_m, 1)} mm")
        (x0, x1), zs = lay.dims.body.parcel_shelf_x_m, lay.dims.body.parcel_shelf_z_m
        car.add("parcel_shelf", extrude_profile(resample([(x0, zs), (x1, zs)], 0.15), hw - 0.24), "shell",
                "body_steel", "body", thickness=sheet.parcel_shelf_m,
                note="rear parcel shelf (steel bulkhead between cabin and boot under the rear window)")
    else:
        xg, zg = lay.dims.closures.hatch_glass_base_xz_m
        xr, H = lay.dims.body.roof_rear_x_m, lay.dims.size.height_m
        top = [(xr - 0.01, H - 0.045), (xr - 0.03, H - 0.10)]
        low = resample([(xg, zg), (x_rs + 0.005, zg - 0.10), (x_rs, 0.60)], 0.12)
        hatch = concat(extrude_profile(top, lay.hr - 0.04), extrude_profile(low, hw - 0.10))
        car.add("rear_hatch", hatch, "shell", "body_steel", "closures", thickness=sheet.rear_hatch_m,
                note=f"tailgate: header above the rear glass + lower panel below it, {mm(sheet.rear_hatch_m, 1)} mm")

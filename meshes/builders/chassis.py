"""Chassis: subframes and suspension links, wheel hubs, brake discs or drums, steel wheels."""

from __future__ import annotations

from .layout import Layout
from .model import AXIS_Y, Car, mm
from .shapes import chamfer, rim_shell, solid_cyl, solid_ring, tube


def suspension(car: Car, lay: Layout):
    """Front subframe and control arms; twist-beam (hatchback) or multi-link (sedan) rear axle."""
    s = lay.dims.size
    WB, R, tf, tr, y_sub = s.wheelbase_m, s.tyre_radius_m, s.track_front_m, s.track_rear_m, lay.y_sub
    sheet = lay.dims.sheet_thickness
    sub_f = chamfer([(0.25, y_sub, 0.24), (-0.30 if not lay.petrol else -0.40, y_sub, 0.24),
                     (-0.30 if not lay.petrol else -0.40, -y_sub, 0.24), (0.25, -y_sub, 0.24)], 0.08)
    car.add("front_subframe", tube(sub_f, (0.08, 0.06), closed=True, up=(0, 0, 1)), "shell", "body_steel",
            "chassis", thickness=sheet.front_subframe_m,
            note=f"front subframe (cradle), pressed steel box section, {mm(sheet.front_subframe_m, 1)} mm")
    car.add_pair("front_control_arm", tube([(0.0, y_sub + 0.05, 0.24), (0.0, tf / 2 - 0.12, 0.21)], 0.02),
                 "shell", "body_steel", "chassis", thickness=sheet.front_control_arm_m,
                 note=f"lower control arm, steel, {mm(sheet.front_control_arm_m, 0)} mm")
    if lay.dims.vehicle.style == "hatch3":
        ya = tr / 2 - 0.10
        twist = [(-WB + 0.50, 0.60, 0.24), (-WB + 0.25, 0.61, 0.27), (-WB, ya, R)]
        car.add_pair("rear_trailing_arm", tube(twist, 0.03), "shell", "body_steel", "chassis",
                     thickness=sheet.rear_trailing_arm_m,
                     note=f"twist-beam axle trailing arm, {mm(sheet.rear_trailing_arm_m, 0)} mm")
        car.add("rear_twist_beam", tube([(-WB + 0.25, -0.57, 0.28), (-WB + 0.25, 0.57, 0.28)], 0.04),
                "shell", "body_steel", "chassis", thickness=sheet.rear_twist_beam_m,
                note=f"twist-beam cross member, {mm(sheet.rear_twist_beam_m, 0)} mm")
    else:
        zr = 0.28 if lay.petrol else 0.20
        sub_r = chamfer([(-WB + 0.42, 0.45, zr), (-WB - 0.30, 0.45, zr), (-WB - 0.30, -0.45, zr),
                         (-WB + 0.42, -0.45, zr)], 0.08)
        car.add("rear_subframe", tube(sub_r, (0.07, 0.06), closed=True), "shell", "body_steel", "chassis",
                thickness=sheet.rear_subframe_m,
                note=f"rear (multi-link) subframe, pressed steel box section, {mm(sheet.rear_subframe_m, 1)} mm")
        for tag, dx in (("front", 0.15), ("rear", -0.15)):
            car.add_pair(f"rear_link_{tag}", tube([(-WB + dx, 0.49, zr), (-WB + dx, tr / 2 - 0.12, 0.25)], 0.015),
                         "shell", "body_steel", "chassis", thickness=sheet.rear_link_m,
                         note=f"rear lateral link, {mm(sheet.rear_link_m, 0)} mm")


def wheels_and_brakes(car: Car, lay: Layout):
    """Per axle: hub, brake disc (or rear drum), and the wheel if it is steel."""
    s, brakes = lay.dims.size, lay.dims.brakes
    R = s.tyre_radius_m
    for axle, x, track in (("front", 0.0, s.track_front_m), ("rear", -s.wheelbase_m, s.track_rear_m)):
        yh = track / 2
        car.add_pair(f"hub_{axle}", solid_cyl(0.06, 0.08), "solid", "forged_steel", "chassis",
                     position=(x, yh - 0.03, R), rotation=AXIS_Y, note="wheel hub + bearing, forged steel")
        if axle == "front" or brakes.rear == "disc":
            r_o, t = ((brakes.front_disc_radius_m, brakes.front_disc_thickness_m) if axle == "front"
                      else (brakes.rear_disc_radius_m, brakes.rear_disc_thickness_m))
            car.add_pair(f"brake_disc_{axle}", solid_ring(0.078, r_o, t), "solid", "cast_iron", "chassis",
                         position=(x, yh - 0.07, R), rotation=AXIS_Y,
                         note=f"grey cast-iron brake disc {2 * r_o * 1000:.0f} x {t * 1000:.0f} mm "
                              "(vented discs as a solid envelope)")
        else:
            car.add_pair("brake_drum_rear", solid_ring(0.09, 0.115, 0.045), "solid", "cast_iron", "chassis",
                         position=(x, yh - 0.05, R), rotation=AXIS_Y, note="rear brake drum 203 mm, grey cast iron")
        if lay.dims.wheels.rims == "steel":
            wall = lay.dims.sheet_thickness.wheel_rim_m
            car.add_pair(f"wheel_rim_{axle}", rim_shell(0.19, 0.152, 0.02), "shell", "body_steel", "chassis",
                         thickness=wall, position=(x, yh, R), rotation=AXIS_Y,
                         note=f"6J x 15 pressed-steel wheel (barrel + disc), {mm(wall, 0)} mm")

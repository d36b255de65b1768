"""Body-in-white: roof, pillars, sills, firewall, front structure, wings, quarters and wheelhouses."""

from __future__ import annotations

import numpy as np

from .layout import Layout
from .mesh import SECTION_SEGMENT_M, extrude_profile, outline_between, planar_panel, resample, side_panel
from .model import Car, mm
from .shapes import tube, wheelhouse


def _section(points, size, up=(0, 1, 0)):
    """A body closed section (pillar, sill, rail, beam): rectangular tube, long segments."""
    return tube(points, size, up=up, max_seg=SECTION_SEGMENT_M)


def roof(car: Car, lay: Layout):
    H = lay.dims.size.height_m
    x_header, x_roof_rear, x_B = lay.dims.body.roof_header_x_m, lay.dims.body.roof_rear_x_m, lay.dims.body.b_pillar_x_m
    hr, sheet = lay.hr, lay.dims.sheet_thickness
    if lay.dims.vehicle.roof == "steel":
        prof = resample([(x_header - 0.02, H - 0.035), (0.5 * (x_header + x_roof_rear), H - 0.005),
                         (x_roof_rear + 0.02, H - 0.045)], 0.2)
        car.add("roof", extrude_profile(prof, hr - 0.04, crown=0.035), "shell", "body_steel", "body",
                thickness=sheet.roof_m,
                note=f"roof panel, {mm(sheet.roof_m, 1)} mm mild steel (typical outer-panel gauge 0.65-0.75 mm)")
    else:
        prof = [(x_header + 0.02, H - 0.05), (x_header - 0.07, H - 0.035), (x_header - 0.16, H - 0.025)]
        car.add("roof_front_header", extrude_profile(prof, hr - 0.04, crown=0.03), "shell",
                "body_steel", "body", thickness=sheet.roof_front_header_m,
                note="glass roof (Model 3): only the front header is sheet steel; the glass is absent")
        for tag, x in (("b", x_B), ("c", x_roof_rear)):
            car.add(f"roof_bow_{tag}", _section([(x, -(hr - 0.04), H - 0.06), (x, hr - 0.04, H - 0.06)], (0.04, 0.06),
                                                up=(0.0, 0.0, 1.0)),
                    "shell", "high_strength_steel", "body", thickness=sheet.roof_bow_m,
                    note="roof cross-bow under the glass roof (closed section)")
    rail = [(x_header, hr, H - 0.06), (0.5 * (x_header + x_roof_rear), hr + 0.01, H - 0.05),
            (x_roof_rear, hr, H - 0.07)]
    car.add_pair("roof_rail", _section(rail, (0.06, 0.05)), "shell", "high_strength_steel", "body",
                 thickness=sheet.roof_rail_m, note="roof side rail, closed HSS section 60x50 mm")


def pillars_and_sills(car: Car, lay: Layout):
    b, H, WB = lay.dims.body, lay.dims.size.height_m, lay.dims.size.wheelbase_m
    hw, hr, sheet = lay.hw, lay.hr, lay.dims.sheet_thickness
    zst, zb, zc = b.sill_top_z_m, b.belt_line_z_m, b.cowl_z_m
    x_hinge, x_cowl, x_header, x_B = b.hinge_pillar_x_m, b.cowl_x_m, b.roof_header_x_m, b.b_pillar_x_m
    a_pillar = [(x_hinge, hw - 0.07, zst + 0.02), (x_hinge, hw - 0.07, zc - 0.05),
                (x_cowl - 0.03, hw - 0.09, zc + 0.02), (x_header, hr, H - 0.085)]
    car.add_pair("a_pillar", _section(a_pillar, (0.06, 0.08)), "shell", "high_strength_steel", "body",
                 thickness=sheet.a_pillar_m, note="hinge pillar + A pillar, press-hardened closed section 60x80 mm")
    b_pillar = [(x_B, hw - 0.07, zst + 0.02), (x_B, hw - 0.075, zb), (x_B, hr + 0.01, H - 0.10)]
    car.add_pair("b_pillar", _section(b_pillar, (0.06, 0.10)), "shell", "high_strength_steel", "body",
                 thickness=sheet.b_pillar_m,
                 note="B pillar, press-hardened boron steel (22MnB5), closed section 60x100 mm")
    if lay.sedan:
        xd, zd = lay.dims.closures.deck_xz_m
        c_pillar = [(xd - 0.02, hw - 0.10, zd + 0.01), (b.roof_rear_x_m + 0.02, hr, H - 0.085)]
        c_sec = (0.05, 0.16)
    else:
        c_pillar = [(b.roof_rear_x_m + 0.18, hw - 0.06, zb + 0.01), (b.roof_rear_x_m + 0.02, hr, H - 0.085)]
        c_sec = (0.05, 0.14)
    car.add_pair("c_pillar", _section(c_pillar, c_sec), "shell", "high_strength_steel", "body",
                 thickness=sheet.c_pillar_m, note="C pillar incl. sail panel, closed section")
    x_sill0 = -(lay.r_arch + 0.02)
    x_sill1 = -WB + lay.r_arch + 0.02
    car.add_pair("sill", _section([(x_sill0, hw - 0.07, (0.17 + zst) / 2), (x_sill1, hw - 0.07, (0.17 + zst) / 2)],
                                  (0.10, zst - 0.17)),
                 "shell", "high_strength_steel", "body", thickness=sheet.sill_m,
                 note="side sill (rocker), closed HSS section")


def front_structure(car: Car, lay: Layout):
    """Firewall, inner wings, crash rails and beams, rear end panel."""
    b, tf = lay.dims.body, lay.dims.size.track_front_m
    hw, x_fs, x_rs, y_rail, sheet = lay.hw, lay.x_fs, lay.x_rs, lay.y_rail, lay.dims.sheet_thickness
    zf, zc, x_fw = b.floor_z_m, b.cowl_z_m, b.firewall_x_m
    fw = resample([(b.toe_board_x_m, zf), (x_fw, zf + 0.28), (x_fw, zc - 0.12), (b.cowl_x_m + 0.03, zc - 0.12),
                   (b.cowl_x_m, zc - 0.02)], 0.12)
    car.add("firewall", extrude_profile(fw, hw - 0.14), "shell", "body_steel", "body", thickness=sheet.firewall_m,
            note="bulkhead between engine bay and cabin: toe board, dash panel, plenum (cowl) up to the "
                 f"windshield base, {mm(sheet.firewall_m, 1)} mm" if lay.petrol else
                 "front bulkhead between frunk and cabin, toe board, plenum up to the windshield base")
    apron = side_panel(x_fw + 0.02, 0.45, lambda x: 0.50, lambda x: lay.hood_z(x) - 0.06, lambda x, z: tf / 2 - 0.20)
    car.add_pair("front_apron", apron, "shell", "body_steel", "body", thickness=sheet.front_apron_m,
                 note=f"inner wing / strut tower panel, {mm(sheet.front_apron_m, 1)} mm")
    rail_pts = [(x_fs - 0.07, y_rail, 0.42), (x_fw + 0.10, y_rail, 0.41), (x_fw - 0.05, y_rail, zf - 0.07)]
    if lay.petrol:
        rail_pts.append((b.heel_kick_x_m, y_rail, zf - 0.07))
    car.add_pair("front_rail", _section(rail_pts, (0.08, 0.10)), "shell", "high_strength_steel", "body",
                 thickness=sheet.front_rail_m, note="front longitudinal (crash) rail, closed section 80x100 mm")
    car.add("front_bumper_beam", _section([(x_fs - 0.03, -(y_rail + 0.12), 0.45), (x_fs - 0.03, y_rail + 0.12, 0.45)],
                                          (0.06, 0.10), up=(1, 0, 0)),
            "shell", "high_strength_steel", "body", thickness=sheet.bumper_beam_m,
            note="front crash beam, closed section")
    car.add("rear_bumper_beam", _section([(x_rs + 0.03, -(lay.y_wh_in - 0.02), 0.50),
                                          (x_rs + 0.03, lay.y_wh_in - 0.02, 0.50)], (0.07, 0.10), up=(1, 0, 0)),
            "shell", "high_strength_steel", "body", thickness=sheet.bumper_beam_m,
            note="rear crash beam, closed section")
    car.add("rear_end_panel", extrude_profile([(x_rs + 0.08, 0.40), (x_rs + 0.08, 0.49), (x_rs + 0.08, 0.58)],
                                              hw - 0.10),
            "shell", "body_steel", "body", thickness=sheet.rear_end_panel_m,
            note="rear end (back) panel below the boot opening")


def side_panels(car: Car, lay: Layout):
    """Front wings and rear quarters with their wheel-arch cut-outs, rear wheelhouses."""
    b, WB, R = lay.dims.body, lay.dims.size.wheelbase_m, lay.dims.size.tyre_radius_m
    hw, zst, zb, sheet = lay.hw, b.sill_top_z_m, b.belt_line_z_m, lay.dims.sheet_thickness

    def in_side_plane(q):
        return np.column_stack([q[:, 0], np.full(len(q), hw - 0.02), q[:, 1]])

    wing = planar_panel(outline_between(b.hinge_pillar_x_m - 0.02, lay.x_fs,
                                        lambda x: lay.arch_bottom(x, 0.0, 0.50 if x > 0 else zst + 0.01),
                                        lambda x: lay.hood_z(x) - 0.01),
                        in_side_plane)
    car.add_pair("front_wing", wing, "shell", "body_steel", "body", thickness=sheet.front_wing_m,
                 note=f"front wing (fender) with wheel-arch cut-out, {mm(sheet.front_wing_m, 1)} mm")
    xq0 = (lay.dims.closures.rear_door_rear_x_m - 0.06) if lay.sedan else (b.b_pillar_x_m - 0.06)

    def quarter_top(x):
        if lay.sedan:
            xd, zd = lay.dims.closures.deck_xz_m
            s = np.clip((xq0 - x) / (xq0 - xd), 0.0, 1.0)
            return zb + (zd - 0.02 - zb) * s
        return zb

    quarter = planar_panel(outline_between(lay.x_rs, xq0,
                                           lambda x: lay.arch_bottom(x, -WB, zst + 0.01 if x > -WB else 0.45),
                                           quarter_top),
                           in_side_plane)
    car.add_pair("rear_quarter", quarter, "shell", "body_steel", "body", thickness=sheet.rear_quarter_m,
                 note=f"rear quarter panel (body-side outer) with wheel-arch cut-out, {mm(sheet.rear_quarter_m, 1)} mm")
    wh = wheelhouse(-WB, R, lay.r_wh, lay.y_wh_in, hw - 0.04, 0.10)
    car.add_pair("rear_wheelhouse", wh, "shell", "body_steel", "body", thickness=sheet.rear_wheelhouse_m,
                 note=f"rear wheelhouse inner (arch + inner wall above the axle), {mm(sheet.rear_wheelhouse_m, 1)} mm")

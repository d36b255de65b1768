"""Electrics: the DC current paths (12 V loads, starter and charging, HV battery to the drive unit).

Each circuit is a closed polyline carrying one current; body returns are drawn as polylines
standing for the spread current in the sheet. Motor phase currents are AC and omitted.
"""

from __future__ import annotations

from .ev_drive import cell_block
from .layout import Layout
from .model import Car, Circuit


def circuits(car: Car, lay: Layout):
    if lay.petrol:
        petrol_circuits(car, lay)
    else:
        ev_circuits(car, lay)


def _stations(lay: Layout):
    b = lay.dims.body
    return (lay.x_ccb, lay.dims.interior.cross_car_beam_z_m, b.cowl_z_m, b.firewall_x_m, b.hinge_pillar_x_m,
            b.floor_z_m, lay.hw)


def petrol_circuits(car: Car, lay: Layout):
    x_ccb, z_ccb, zc, x_fw, x_hinge, zf, hw = _stations(lay)
    tf, x_rear = lay.dims.size.track_front_m, lay.x_rear
    bp, bn = (-0.05, 0.40, 0.82), (-0.05, 0.50, 0.82)  # 12 V battery terminals, engine bay front left
    car.circuits += [
        Circuit("starter", [bp, (-0.10, 0.30, 0.62), (-0.08, 0.11, 0.42), (0.06, 0.11, 0.40),
                            (0.10, tf / 2 - 0.30, 0.47), bn], 150.0, "dc_12v",
                note="cranking: battery + -> starter at the bell housing -> engine block -> ground strap -> "
                     "left rail -> battery -; 150 A nominal (peaks 300 A, seconds only)"),
        Circuit("alternator", [(0.37, -0.05, 0.55), (0.36, 0.20, 0.62), (0.05, 0.40, 0.80), bp, bn,
                               (0.12, tf / 2 - 0.30, 0.47), (0.30, 0.12, 0.40)], 40.0, "dc_12v",
                note="charging: alternator B+ -> battery +, return battery - -> body -> engine strap -> "
                     "alternator case; 40 A while driving"),
        Circuit("dash_12v", [bp, (0.05, 0.45, 0.85), (x_fw + 0.02, 0.55, zc - 0.18),
                             (x_ccb + 0.05, 0.55, z_ccb + 0.06), (x_ccb + 0.05, 0.0, z_ccb + 0.06),
                             (x_ccb - 0.10, 0.0, z_ccb + 0.16), (x_hinge - 0.10, hw - 0.15, 0.50),
                             (x_fw, hw - 0.20, 0.45), (0.10, tf / 2 - 0.30, 0.47), bn],
                15.0, "dc_12v",
                note="battery + -> fuse box on the battery -> through the bulkhead -> along the cross-car beam "
                     "-> infotainment/cluster -> ground stud at the left A-pillar foot -> body return "
                     "(polyline stands in for the spread body current) -> battery -; 15 A"),
        Circuit("rear_loads_12v", [(0.05, 0.45, 0.85), (x_fw + 0.02, 0.60, zc - 0.20),
                                   (x_hinge - 0.06, hw - 0.15, 0.40), (x_rear + 0.40, hw - 0.15, 0.45),
                                   (x_rear + 0.15, 0.55, 0.80), (x_rear + 0.20, 0.0, 0.50),
                                   (-1.0, 0.0, zf - 0.02), (0.10, tf / 2 - 0.30, 0.47), bn, bp],
                8.0, "dc_12v",
                note="fuse box -> loom along the left sill -> rear lamps / fuel pump -> body return along the "
                     "floor -> battery; 8 A"),
    ]


def ev_circuits(car: Car, lay: Layout):
    x_ccb, z_ccb, zc, x_fw, x_hinge, zf, hw = _stations(lay)
    WB = lay.dims.size.wheelbase_m
    bp, bn = (0.30, -0.30, 0.62), (0.30, -0.20, 0.62)  # 12 V battery in the frunk, front right
    bat = lay.dims.hv_battery
    cx0, cx1, _, cz0, _ = cell_block(bat)
    x_pack_front, x_pack_rear, z_lid = bat.x_m[0], bat.x_m[1], bat.z_m[1]
    x_front, x_back, x_turn, x_out = cx0 - 0.05, cx1, cx1 + 0.05, x_pack_rear - 0.10  # serpentine ends, DC link
    z_cells, z_term, z_link = cz0 + 0.05, z_lid - 0.02, z_lid + 0.02  # in the cells, at the terminals, DC link
    y0, y1, y2, y3 = bat.module_strings_y_m
    hv = [(x_back, -0.015, z_term), (x_back, y0, z_cells), (x_front, y0, z_cells), (x_front, y1, z_cells),
          (x_turn, y1, z_cells), (x_turn, y2, z_cells), (x_front, y2, z_cells), (x_front, y3, z_cells),
          (x_back, y3, z_cells), (x_back, 0.015, z_term), (x_out, 0.015, z_link), (-WB + 0.26, 0.015, 0.45),
          (-WB + 0.26, -0.015, 0.45), (x_out, -0.015, z_link)]
    x_dcdc, x_fwd = x_pack_rear + 0.15, x_pack_front - 0.20  # DC-DC converter on the pack; cable forward end
    strings = ", ".join(f"{y:+.2f}" for y in bat.module_strings_y_m)
    car.circuits += [
        Circuit("hv_dc", hv, 60.0, "hv_dc",
                note="one closed HV loop: pack - terminal -> four longitudinal module strings in series "
                     f"(serpentine at y = {strings} m) -> pack + terminal -> DC link to the "
                     "inverter on the rear drive unit and back, supply and return 30 mm apart; 60 A = ~21 kW "
                     "at 350 V (steady 100-110 km/h). Motor phase currents are AC and omitted."),
        Circuit("dcdc_12v", [(x_dcdc, 0.05, z_lid + 0.03), (x_dcdc, 0.05, z_lid + 0.06), (x_fwd, 0.05, z_lid + 0.06),
                             (x_fw + 0.05, 0.05, 0.55), bp, bn, (x_fw + 0.05, -0.05, 0.45),
                             (x_fwd, -0.05, zf - 0.01), (x_dcdc, -0.05, zf - 0.01)],
                25.0, "dc_12v",
                note="DC-DC converter on the pack -> 12 V cable forward along the floor centre -> 12 V battery; "
                     "return through the body floor; 25 A"),
        Circuit("dash_12v", [bp, (0.10, -0.30, 0.70), (x_fw - 0.02, -0.50, zc - 0.15),
                             (x_ccb + 0.05, -0.50, z_ccb + 0.06), (x_ccb + 0.05, 0.0, z_ccb + 0.06),
                             (x_ccb - 0.10, 0.0, z_ccb + 0.16), (x_hinge - 0.10, -(hw - 0.15), 0.50),
                             (x_fw, -(hw - 0.20), 0.45), (0.20, -0.30, 0.50), bn],
                15.0, "dc_12v",
                note="12 V battery -> front body controller -> cross-car beam -> centre screen / cluster -> "
                     "ground stud at the right A-pillar foot -> body return -> battery -; 15 A"),
    ]

"""Battery-electric drive: HV battery (steel tray, lid, cell block) and the rear drive unit."""

from __future__ import annotations

import math

import numpy as np

from .layout import Layout
from .mesh import PANEL_EDGE_M, concat, grid_mesh, ndiv
from .model import AXIS_Y, MU0, STEEL_DENSITY, Car, mm
from .shapes import solid_box, solid_cyl, solid_ring, solid_rod


def ev_drive(car: Car, lay: Layout):
    hv_battery(car, lay)
    rear_drive_unit(car, lay)


def hv_battery(car: Car, lay: Layout):
    bat, sheet = lay.dims.hv_battery, lay.dims.sheet_thickness
    (x0, x1), yh, (z0, z1) = bat.x_m, bat.half_width_m, bat.z_m
    xs = np.linspace(x0, x1, ndiv(abs(x1 - x0), PANEL_EDGE_M) + 1)
    ys = np.linspace(-yh, yh, ndiv(2 * yh, PANEL_EDGE_M) + 1)
    zs = np.linspace(z0, z1 - 0.01, ndiv(z1 - 0.01 - z0, PANEL_EDGE_M) + 1)
    # bottom and the four walls on common nodes (shared vertices along the bottom edges and corners)
    tray = grid_mesh(np.array([[(x, y, z0) for y in ys] for x in xs]))
    walls = [grid_mesh(np.array([[(xw, y, z) for z in zs] for y in ys])) for xw in (x0, x1)]
    walls += [grid_mesh(np.array([[(x, yw, z) for z in zs] for x in xs])) for yw in (yh, -yh)]
    tray_mesh = concat(tray, *walls)
    car.add("hv_battery_tray", tray_mesh, "shell", "body_steel", "hv", thickness=sheet.hv_battery_tray_m,
            note=f"HV battery enclosure: steel tray bottom + walls, {mm(sheet.hv_battery_tray_m, 1)} mm. "
                 "Enclosure materials differ by maker "
                 "(many packs use aluminium extrusions); steel is the magnetically conservative choice - set "
                 "material = \"aluminium\" to remove it.")
    lid = grid_mesh(np.array([[(x, y, z1) for y in ys] for x in xs]))
    car.add("hv_battery_lid", lid, "shell", "body_steel", "hv", thickness=sheet.hv_battery_lid_m,
            note=f"HV battery lid, {mm(sheet.hv_battery_lid_m, 1)} mm steel (or aluminium/composite)")
    cx0, cx1, cy, cz0, cz1 = cell_block(bat)
    car.materials["cell_can_array"] = cell_can_array(bat, (cx0 - cx1) * 2 * cy * (cz1 - cz0))
    car.add("hv_battery_cells", solid_box((cx0 - cx1, 2 * cy, cz1 - cz0)), "solid", "cell_can_array", "hv",
            position=((cx0 + cx1) / 2, 0.0, (cz0 + cz1) / 2),
            note="cell modules as one block with the effective (anisotropic) permeability of the steel cans")


def cell_block(bat):
    """The cells' block inside the tray: front and rear x, half width, bottom and top z."""
    (x0, x1), yh, (z0, z1) = bat.x_m, bat.half_width_m, bat.z_m
    return x0 - 0.05, x1 + 0.05, yh - 0.05, z0 + 0.03, z1 - 0.05


def cell_can_array(bat, v_block: float) -> dict:
    """Effective (anisotropic) permeability of the vertical cells' steel cans filling a block of v_block m^3."""
    n_cells, d, h, t_can, mu_can = (bat.cell_count, bat.cell_diameter_m, bat.cell_height_m, bat.can_thickness_m,
                                    bat.can_mu_r)
    v_cells = n_cells * math.pi / 4 * d * d * h
    v_steel = n_cells * (math.pi * d * h + 2 * math.pi / 4 * d * d) * t_can
    fill = v_cells / v_block
    chi_can_ax = (v_steel / n_cells) / (math.pi / 4 * d * d * h) * (mu_can - 1)  # can as a filled cylinder
    N_ax = bat.can_axial_demagnetizing_factor
    mu_ax = 1 + fill * chi_can_ax / (1 + (1 - fill) * N_ax * chi_can_ax)
    q = ((d / 2 - t_can) / (d / 2)) ** 2
    alpha = (mu_can ** 2 - 1) * (1 - q) / ((mu_can + 1) ** 2 - (mu_can - 1) ** 2 * q)
    mu_tr = (1 + fill * alpha) / (1 - fill * alpha)
    return dict(
        mu_r=[round(mu_tr, 2), round(mu_tr, 2), round(mu_ax, 2)], remanence_T=[0.0, 0.0, 0.0],
        ferromagnetic=True,
        source=(f"Effective medium for {n_cells} vertical {bat.cell_format} cells ({d * 1000:.0f} x {h * 1000:.0f} mm, "
                f"nickel-plated low-carbon steel cans {t_can * 1000:.2f} mm, can mu_r {mu_can:.0f} as body steel) in a "
                f"{v_block:.3f} m^3 block: cell fill "
                f"{fill:.2f}, steel fraction {v_steel / v_block:.3f} ({v_steel * STEEL_DENSITY:.0f} kg). Axial (z): "
                f"Maxwell-Garnett with the can as a filled cylinder of chi {chi_can_ax:.1f} and depolarization "
                f"{N_ax} -> {mu_ax:.2f}. Transverse (x, y): 2D Maxwell-Garnett with the thin-shell polarizability "
                f"{alpha:.2f} -> {mu_tr:.2f}. Low because the steel is dilute and split into separate cans."))


def rear_drive_unit(car: Car, lay: Layout):
    """PMSM stator, rotor core, NdFeB poles, reduction gears, half-shafts.

    8 poles, not 6: the solver voxelizes solids on cubic grids, which have the 90-degree
    symmetry of an 8-pole rotor (every pattern invariant under a quarter turn has no net
    moment across the axis) but not the 60-degree one of a 6-pole rotor; with 6 poles the
    stator's induced moment came out 290 A m^2 at the default pitch and 130 A m^2 at 2/3 of it,
    where symmetry says ~0, and dominated b at every mount (docs/studies/mesh-refinement.md).
    """
    m, WB = lay.dims.motor, lay.dims.size.wheelbase_m
    R, tr = lay.dims.size.tyre_radius_m, lay.dims.size.track_rear_m
    off = m.centre_from_rear_axle_m
    mc = (-WB + off[0], off[1], off[2])
    stack = m.stack_length_m
    car.add("motor_stator", solid_ring(m.stator_inner_radius_m, m.stator_outer_radius_m, stack, sections=24), "solid",
            "electrical_steel", "powertrain", position=mc, rotation=AXIS_Y,
            note=f"PMSM stator lamination stack, OD {2 * m.stator_outer_radius_m * 1000:.0f} / "
                 f"ID {2 * m.stator_inner_radius_m * 1000:.0f} mm, {stack * 1000:.0f} mm (est. for a ~200 kW rear "
                 "motor); copper windings and aluminium housing omitted (non-magnetic)")
    car.add("motor_rotor_core", solid_ring(m.rotor_inner_radius_m, m.rotor_outer_radius_m, stack, sections=24),
            "solid", "electrical_steel", "powertrain", position=mc, rotation=AXIS_Y, note="rotor lamination stack")
    w, t, br, n_poles = m.magnet_width_m, m.magnet_thickness_m, m.magnet_remanence_T, m.pole_count
    mag = solid_box((w, stack - 0.005, t))
    m_each = br * w * (stack - 0.005) * t / MU0
    for k in range(n_poles):
        th = 360.0 / n_poles * (k + 0.5)
        r = m.magnet_radius_m
        pos = (mc[0] + r * math.sin(math.radians(th)), mc[1], mc[2] + r * math.cos(math.radians(th)))
        car.add(f"motor_magnet_{k}", mag, "solid", "ndfeb", "powertrain", position=tuple(round(v, 5) for v in pos),
                rotation=(0.0, th, 0.0), remanence=(0.0, 0.0, br if k % 2 == 0 else -br),
                note=f"rotor pole {k}: sintered NdFeB {w * 1000:.0f} x {(stack - 0.005) * 1000:.0f} x "
                     f"{t * 1000:.0f} mm, radially polarized "
                     f"({'N' if k % 2 == 0 else 'S'} out), {m_each:.1f} A m^2 each; {n_poles} alternating poles cancel "
                     "to first order (surface-magnet stand-in for the interior-PM rotor)")
    g = m.gears_centre_from_rear_axle_m
    car.add("reduction_gears", solid_cyl(m.gears_radius_m, m.gears_length_m), "solid", "forged_steel", "powertrain",
            position=(-WB + g[0], g[1], g[2]), rotation=AXIS_Y, remanence=(0.0, 0.0, 0.0003),
            note="single-speed reduction gears + differential, case-hardened steel envelope; 0.3 mT residual")
    for side, y0, y1 in (("left", 0.20, tr / 2 - 0.10), ("right", 0.03, -(tr / 2 - 0.10))):
        car.add(f"halfshaft_{side}", solid_rod((-WB, y0, R), (-WB, y1, R), 0.015), "solid", "forged_steel",
                "powertrain", note="rear half-shaft, 30 mm forged steel")

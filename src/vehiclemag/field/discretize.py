"""The discretization of a vehicle's magnetic parts into sheet triangles and cells: its settings, and the run.

* Shells (sheets; the mesh is the mid-surface) are cut into triangles no longer
  than ``shell_edge_m`` on any edge; each triangle carries a uniform tangential
  polarization, whose field is that of line charges on its edges
  (:mod:`vehiclemag.field.sheet`). Flat cuboid cells were tried first and
  rejected: squares of a triangle's area do not tile a curved sheet, the charges
  at their mismatched faces do not cancel, and a mu_r = 300 spherical shell's
  shielding factor came out 2-3x wrong at 1,280 cells (docs/architecture.md).
* Solids (watertight volumes) are voxelized in their own frame (or along their principal
  axes, when they are turned in it) on a regular grid that tiles the part's bounding
  box, about ``solid_pitch_m`` apart (finer for small parts, so each has at least
  ``min_solid_cells``; one layer as thick as the part along an axis thinner than the
  pitch: a magnet plate, a brake disc, whose cells then hold the volume the part fills
  in them, :func:`vehiclemag.field.solid_grid.voxelize`); iron in a
  magnet's field gets its own finer grid (``magnet_iron_pitch_m``). The cells tile
  exactly (faces of neighbours coincide, so their surface charges cancel: cubes
  scaled to the mesh volume would leave gaps or overlaps whose charges spoil the
  solution at high mu_r). A staircase that misses its part's volume beyond the warning
  tolerance is re-gridded finer (twice at most). The staircase volume error falls with the pitch; for
  remanence the polarization is scaled by mesh volume / cell volume so the remanent
  moment is exact at any pitch. Cells of different parts closer than a pitch would
  overlap; they are cut apart (:mod:`vehiclemag.field.cell_overlaps`), and
  intersecting meshes are refused.

The stages live in their own modules: the shells' triangles in
:mod:`vehiclemag.field.sheet_meshing`, the solids' cells in :mod:`vehiclemag.field.solid_cells`,
the refinement where parts meet in :mod:`vehiclemag.field.contact_refinement`, and the
elements they make in :mod:`vehiclemag.field.elements`; here are the settings of all of
them (:class:`Discretization`) and :func:`discretize`, which runs them on a vehicle.
All element data are in the body frame [m, T].
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

from vehiclemag.errors import InputError
from vehiclemag.field.contact_refinement import refine_contacts
from vehiclemag.field.elements import SHEET_ELEMENTS, Cells, Model, Sheets, empty_cells
from vehiclemag.field.sheet_meshing import focus_refine, free_edge_split, mount_refine, shell_triangles
from vehiclemag.field.solid_cells import solid_cell_parts
from vehiclemag.vehicle.parts import Component, Vehicle


@dataclass(frozen=True)
class Discretization:
    """Cell sizes of the magnetostatic model (a mesh-refinement study picks the default).

    shell_edge_m : longest triangle edge of shell (sheet) elements [m].
    solid_pitch_m : voxel pitch of solids [m].
    min_solid_cells : fewest cells of any solid part.
    near_ratio : exact cuboid field inside this many cell sizes, expansion beyond
        (see :mod:`vehiclemag.field.kernel`).
    contact_grade, contact_field_T, contact_min_edge_m : sheet triangles near permanent
        magnets (|J_r| >= 0.05 T: a loudspeaker 3 cm behind a door skin) are split until
        no edge exceeds ``grade * d`` (``d`` the distance to the nearest magnet cell),
        ``grade = contact_grade * sqrt(max(1, contact_field_T / |B_m|))`` with ``|B_m|``
        the magnets' field at the triangle, nor goes below ``contact_min_edge_m`` [m]:
        the error a triangle adds to the moment a magnet induces scales as
        ``|B_m| (edge / d)^2``, so the grading relaxes where the magnets' field is weak
        (a tweeter's, a multipole rotor's). Default from the study of a woofer 4 cm
        from a door skin (tests/test_magnetostatics.py, docs/studies/mesh-refinement.md).
    magnet_iron_pitch_m, magnet_iron_field_T : voxel pitch [m] of a permeable solid
        (mu_r >= 10) in which the permanent magnets' field (their cells as dipoles) reaches
        ``magnet_iron_field_T`` [T] (an EV motor's stator and rotor core, which the
        magnets' flux closes through: 20-140 mT at their cells; the reduction gears 25 mm
        from the magnets see 2 mT). On the 0.08 m grid the EV's 44 mm-wall stator comes
        out as 16 cubes of twice its volume, and its induced moment, ~0 by the symmetry of
        the 8 alternating poles, is tens of A m^2 and moves with the pitch (docs/architecture.md).
    weak_solid_pitch_m : voxel pitch [m] of weakly magnetic solids (mu_r < 10, no
        remanence: the EV's cell-can array, mu_r 2.2-5.2), whose induced polarization is
        smooth: at 0.16 m instead of 0.08 m the EV's W at its mounts changed by < 1e-4 and
        b by 0.001 uT, with 2,124 unknowns fewer (docs/studies/mesh-refinement.md).
    contact_levels, contact_m : where a sheet and a permeable solid (mu_r >= 10)
        come closer than ``contact_m`` [m] (parts bolted together: a gearbox by a
        rail, a hub in a rim), the sheet triangles there are split (1 -> 4) and the
        solid's cubes split into 8, this many times. Off by default: it matters only when
        cubes reach past their parts (a gearbox 12 mm from a rail then moves W at the
        windshield by 1.7 %); with cells that tile their parts, one level changes b
        by <= 0.9 % (<= 0.004 uT) and W by <= 0.11 % at every preset's mounts for 3-38 %
        more unknowns (the study's ``contact`` level, docs/studies/mesh-refinement.md).
    mount_grade, mount_min_edge_m : shell triangles are split until no edge exceeds
        ``mount_grade`` times their distance to the vehicle's nearest mount point, nor
        goes below ``mount_min_edge_m`` [m] (a 50 mm steering-column tube 0.1 m from its
        mount, meshed at 0.2 m, changed W there by 1 % under refinement; against a fine
        reference W at that mount is off by 1.9 % without this grading, 0.95 % at grade
        1.0, 0.6 % at 0.5).
    magnet_average_ratio : a sheet triangle closer to a magnet cell than this many times its
        longest edge answers the magnet's field averaged over the triangle instead of the
        field at its centroid (:mod:`vehiclemag.field.magnet_averaging`; 0 turns it off); the
        uniform sheet element only.
    average_thin_cells : the cells of thin solids (one or two layers) answer the field
        averaged over them (the Galerkin test, :mod:`vehiclemag.field.cell_averaging`)
        instead of the field at their centre. Off by default: neither test reaches the
        in-plane moment of a high-mu thin part at the default resolution, and they err in
        opposite directions (collocation above, averaging below: a 0.2 x 0.12 m, 2 %-thick
        plate at mu_r 300 on 60 / 240 / 960 cells +6.3 / +2.5 / +1.3 % and -12.2 / -5.3 /
        -1.3 % of the midpoint of the two at 960 cells; a 2 %-thick spheroid at its 88 default
        cells +21.9 % and -9.9 % of its exact moment; tests/test_thin_parts.py).
    thin_rim_levels : the cell columns of a plate-like thin solid (one or two layers, at most
        a quarter as thick as its footprint is wide: a brake disc; not a hub) that is
        permeable (mu_r >= 10) and not a magnet are split in the plane (1 -> 4) this many times
        where they touch its footprint's boundary (:mod:`vehiclemag.field.thin_grading`), the
        interior keeping the pitch. Off (0) by default. On a brake-disc-like ring (r
        0.03-0.128 m, 22 mm, mu_r 150) at its default 36 cells the in-plane / perpendicular
        moment is +28.7 / -10.7 % of a fine-grid reference, at 2 levels (224 cells) -0.35 /
        -1.6 %; but a 2 %-thick square-edged plate (mu_r 300) stays at +4.5 % (the centre rule's
        error is its coarse interior's) and a 2 %-thick spheroid at +9.4 % (its stepped taper),
        and at 1 / 2 levels the presets hold 936-1,104 / 3,048-3,624 more unknowns (brake discs
        and drums; the hatchback's W at its mounts moved by <= 1e-4 and b by <= 0.15 uT)
        (tests/test_thin_parts.py, docs/validation.md).
    sheet_element : ``"flux"`` (the default: the flux across each edge, Rao-Wilton-Glisson
        functions, Galerkin, no line charges at folds; :mod:`vehiclemag.field.sheet_flux`; the
        shells' meshes made conforming first): a long tube's centre at 24 triangles around
        within 0.3 % of the sheet limit at mu_r 300 and 1000, second order on a spherical
        shell, and on a creased open tub with free edges and a remanence 2-6x nearer the
        limit both elements converge to than the uniform element at 0.1 m triangles
        (docs/validation.md). ``"uniform"`` (a uniform tangential polarization per triangle,
        collocated at its centroid: :mod:`vehiclemag.field.sheet`; first order where sheets
        curve tightly and shield strongly, -7.5 % on that tube at mu_r 1000) or ``"linear"``
        (continuous, linear over the triangles, two unknowns per vertex, tested at the
        centroids, mass lumped) or ``"linear_galerkin"`` (the same, tested by 9 points per
        triangle with the exact mass matrix, 9 times the collocation points), kept for
        comparison; see :mod:`vehiclemag.field.sheet_linear`. Only the uniform element takes
        ``magnet_average_ratio`` averaging (the others test each triangle at several points).
    plate_cells : permeable plate-like solids (a brake disc, a steel plate; at most
        ``PLATE_RATIO`` as thick as wide) on a grid of their own
        (:func:`~vehiclemag.field.solid_grid.plate_counts`: in-plane pitch from the
        thickness, layers through it), graded toward the rim until its rim columns are no
        wider than it is thick (at least one level), tested averaged: a 1-10 %-thick
        plate's moment within 2.0 % in-plane and 0.8 % perpendicular (benchmarks/bench_thin_plates.py), where the
        default cells are off by up to +9.7 % in-plane and -8.1 % perpendicular; a
        brake-disc-like ring -0.4 / -1.9 % on 256 cells (default 36: +28.7 / -10.7 %); a flat
        spheroid's tapered rim still -7.9 / -6.1 / +0.6 % in-plane at 2 / 5 / 10 %. On by
        default (the presets' solves 32 / 48 / 50 s with it on a quiet 2-core host, against 14 / 26
        / 32 s without; docs/validation.md); False: the plain voxel cells.
    free_edge_levels : the shells' triangles with a corner on a free edge split (1 -> 4)
        that many times, the meshes made conforming (:func:`~vehiclemag.field.sheet_meshing.free_edge_split`):
        a thin permeable sheet's magnetization turns parallel to a free edge within a layer
        some ``chi t / 2`` wide (0.1-0.2 m), which 0.3 m triangles do not resolve. Off (0)
        by default (docs/studies/mesh-refinement.md).
    focus_points_m, focus_radius_m, focus_edge_m : optional local refinement: shell
        triangles whose centroid lies within ``focus_radius_m`` of any of the points
        (a flat tuple x0, y0, z0, x1, ...) are split until no edge exceeds
        ``focus_edge_m``. The mesh-refinement study uses it to refine around the
        mounts (a uniform halving of every edge does not fit a dense solver).
    """

    shell_edge_m: float = 0.30
    solid_pitch_m: float = 0.08
    min_solid_cells: int = 8
    near_ratio: float = 4.0
    contact_levels: int = 0
    contact_m: float = 0.05
    contact_grade: float = 0.7
    contact_min_edge_m: float = 0.025
    contact_field_T: float = 3e-4
    magnet_iron_pitch_m: float = 0.02
    weak_solid_pitch_m: float = 0.16
    magnet_iron_field_T: float = 0.01
    mount_grade: float = 0.7
    mount_min_edge_m: float = 0.05
    magnet_average_ratio: float = 4.0
    average_thin_cells: bool = False
    thin_rim_levels: int = 0
    plate_cells: bool = True
    sheet_element: str = "flux"
    free_edge_levels: int = 0
    focus_points_m: tuple = ()
    focus_radius_m: float = 0.0
    focus_edge_m: float = 0.0

    def __post_init__(self):
        for name in ("shell_edge_m", "solid_pitch_m", "magnet_iron_pitch_m", "weak_solid_pitch_m", "near_ratio"):
            v = getattr(self, name)
            if not (np.isfinite(v) and v > 0):
                raise InputError(f"Discretization.{name} must be > 0, got {v!r}")
        if not (np.isfinite(self.magnet_average_ratio) and self.magnet_average_ratio >= 0):
            raise InputError(f"Discretization.magnet_average_ratio must be >= 0, got {self.magnet_average_ratio!r}")
        if not (isinstance(self.thin_rim_levels, (int, np.integer)) and 0 <= self.thin_rim_levels <= 6):
            raise InputError(f"Discretization.thin_rim_levels must be an integer 0-6, got {self.thin_rim_levels!r}")
        if not (isinstance(self.free_edge_levels, (int, np.integer)) and 0 <= self.free_edge_levels <= 4):
            raise InputError(f"Discretization.free_edge_levels must be an integer 0-4, got {self.free_edge_levels!r}")
        if not isinstance(self.plate_cells, (bool, np.bool_)):
            raise InputError(f"Discretization.plate_cells must be true or false, got {self.plate_cells!r}")
        if self.min_solid_cells < 1:
            raise InputError("Discretization.min_solid_cells must be >= 1")
        if self.sheet_element not in SHEET_ELEMENTS:
            raise InputError(f"Discretization.sheet_element must be one of {', '.join(SHEET_ELEMENTS)}, "
                             f"got {self.sheet_element!r}")

    def as_dict(self) -> dict:
        return asdict(self)


def _chi_body(component: Component) -> np.ndarray:
    R = component.R_body_from_component.as_matrix()
    return R @ np.diag(component.material.susceptibility) @ R.T


def _conforming_part(part, free_edge_levels: int = 0):
    """A sheet part (v, f, per-face arrays) made conforming (:func:`conforming`) and graded
    toward its free edges (:func:`free_edge_split`), the new faces keeping their parent's
    thickness, susceptibility, remanence and component."""
    v, f, parent = free_edge_split(part[0], part[1], free_edge_levels)
    return (v, f, *(np.ascontiguousarray(a[parent]) for a in part[2:]))


def discretize(vehicle: Vehicle, disc: Discretization = Discretization()) -> Model:
    """Sheets and cells of every magnetic component (non-magnetic parts get none)."""
    names = []
    sheet_parts = []
    mounts_m = np.array([m.position_body_m for m in vehicle.mounts.values()]).reshape(-1, 3)
    solids = []  # (part index, component, chi, jr) of the solid parts, cells resolved together
    for comp in vehicle.magnetic_components:
        idx = len(names)
        names.append(comp.name)
        chi = _chi_body(comp)
        jr = comp.R_body_from_component.apply(comp.material.remanence_T)
        if comp.kind == "shell":
            v, f = focus_refine(*shell_triangles(comp, disc.shell_edge_m), disc)
            v, f = mount_refine(v, f, mounts_m, disc)
            n = len(f)
            sheet_parts.append((v, f, np.full(n, comp.thickness_m), np.broadcast_to(chi, (n, 3, 3)),
                                np.broadcast_to(jr, (n, 3)), np.full(n, idx)))
        else:
            solids.append((idx, comp, chi, jr))
    cell_parts, report, own_grid = solid_cell_parts(solids, disc) if solids else ([], None, frozenset())
    if not names:
        raise InputError(f"vehicle {vehicle.name!r} has no magnetic component")
    names = tuple(names)
    sheet_parts, cell_parts = refine_contacts(sheet_parts, cell_parts, disc, own_grid)
    if disc.sheet_element == "flux" or disc.free_edge_levels:
        sheet_parts = [_conforming_part(p, disc.free_edge_levels) for p in sheet_parts]
    if sheet_parts:
        offsets = np.cumsum([0] + [len(p[0]) for p in sheet_parts[:-1]])
        faces = np.concatenate([p[1] + o for p, o in zip(sheet_parts, offsets)])
        cat = [np.concatenate([p[k] for p in sheet_parts]) for k in range(6)]
        sheets = Sheets(cat[0], faces.astype(np.int64), cat[2], np.ascontiguousarray(cat[3]),
                        np.ascontiguousarray(cat[4]), cat[5].astype(np.int32))
    else:
        sheets = Sheets(np.zeros((0, 3)), np.zeros((0, 3), np.int64), np.zeros(0),
                        np.zeros((0, 3, 3)), np.zeros((0, 3)), np.zeros(0, np.int32))
    if cell_parts:
        cat = [np.concatenate([p[k] for p in cell_parts]) for k in range(7)]
        cells = Cells(cat[0], cat[1], cat[2], np.ascontiguousarray(cat[3]),
                      np.ascontiguousarray(cat[4]), cat[5].astype(np.int32), names, averaged=cat[6])
    else:
        cells = empty_cells(names)
    return Model(sheets, cells, names, report, disc.sheet_element)

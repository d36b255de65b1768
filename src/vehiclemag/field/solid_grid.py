"""The voxel grid of one solid part: regular cells that tile its bounding box.

A solid is voxelized in its own frame, or along its principal axes when they are turned
in it (:func:`grid_frame`), on a grid about ``pitch`` apart (finer for small parts, so
each has at least ``min_cells`` cells). A part whose thinnest axis holds at most
``THIN_LAYERS`` cells (a plate, a brake disc, a magnet) keeps every cell it fills, with
the volume it fills there (:mod:`vehiclemag.field.solid_fill`); with
``Discretization.average_thin_cells`` its cells answer the field averaged over them
(:mod:`vehiclemag.field.cell_averaging`), with ``Discretization.thin_rim_levels`` a plate's
columns are split toward its rim (:mod:`vehiclemag.field.thin_grading`); with
``Discretization.plate_cells`` a permeable plate gets a grid of its own (:func:`plate_counts`:
its in-plane pitch from its thickness and width, layers through it), graded toward its rim
and tested averaged; thicker parts keep the cells whose centre is inside. :func:`check_resolved` warns when the cells do not hold the
part's volume (the grid does not resolve it).
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np
import trimesh

from vehiclemag.errors import InputError, ThinSolidWarning
from vehiclemag.field.solid_fill import cell_fill
from vehiclemag.field.thin_grading import rim_graded_cells
from vehiclemag.vehicle.parts import Component

#: cells filled less than this are left out (their volume is below the sub-sampling's resolution)
MIN_FILL = 0.02
#: a solid is thin (its cells get their filled volume) when its thinnest axis holds this many cells or fewer
THIN_LAYERS = 2
#: |cell volume / mesh volume - 1| above which a solid counts as unresolved (warned): a thin
#: part's cells hold its volume up to the sampling across the rays; a thicker part's staircase
#: of whole cells misses it by up to ~20 % on coarse grids (a sphere on 136 cells)
THIN_VOLUME_TOL = 0.05
VOLUME_TOL = 0.25
#: finer grids (pitch / 1.5 each) tried for a part whose cells miss its volume by more than
#: these tolerances, the one closest to its volume kept (the hatchback's and sedan's
#: gearbox, a 0.2 m cylinder on a 3 x 3 x 4 grid, held 131 % of its volume and its moment
#: was +27 % / +8 % (radial / axial) of the 20 mm grid's; on 4 x 4 x 5: 98 %, -7.7 % / -7.0 %,
#: tests/test_thin_parts.py)
MAX_VOLUME_REFINES = 2
#: a thin part is graded toward its rim (``rim_levels``) when it is at most this thick
#: against the smaller side of its footprint's box (a plate, a brake disc: not a hub 2/3 as
#: thick as wide, which only happens to hold two layers)
PLATE_RATIO = 0.25
#: a permeable plate's own grid (``Discretization.plate_cells``, :func:`plate_counts`): in its
#: plane at most ``PLATE_PITCH_RATIO`` thicknesses apart and ``PLATE_MIN_COLUMNS`` across its
#: footprint's smaller side, layers at most ``PLATE_LAYER_RATIO`` of that pitch thick, the
#: columns graded toward its rim until the rim columns are no wider than the plate is thick
#: (:func:`plate_rim_levels`), each cell answering the field averaged over it. Why
#: (benchmarks/bench_thin_plates.py, 0.2 x 0.12 m plates 1-10 % thick, mu_r 300 / 1000): a
#: high-mu_r plate's in-plane magnetization is set by the charge on its rim, which gathers
#: toward the rim within about a thickness (the in-plane pitch and the rim columns must follow
#: the thickness: at 2.5 thicknesses one rim level instead of two left the 2 % plate at -3.2 /
#: -3.5 %; 2.5 / 3 / 4 thicknesses put the 1 % plate at -1.9 / -1.4 / -1.9 % on 2,088 / 1,628 /
#: 1,071 cells, the 2 % at -2.1 / -1.9 / -2.2 %, mu_r 300) and toward the rim face's corners (one
#: layer through a 5 % plate cost 3.2 %); the averaged test is a lower bound, below the
#: reference on every plate, where the centre rule on the same cells was +3.2 / +4.2 % above it
#: on the 1 % plate (mu_r 300 / 1000, 2.5 thicknesses)
PLATE_PITCH_RATIO = 3.0
PLATE_LAYER_RATIO = 0.5
PLATE_MIN_COLUMNS = 8
#: a part is gridded along its principal axes when that box is this much smaller
PRINCIPAL_BOX_GAIN = 0.8


@dataclass(frozen=True)
class SolidGrid:
    """The cells of one solid, body frame: ``center`` (n, 3), ``dims`` (n, 3), ``axes``
    (n, 3, 3) as in :class:`~vehiclemag.field.elements.Cells`; ``thin``: the part was
    gridded as thin (one or two layers holding its filled volume); ``step`` (3,) the grid's
    cell sides [m]; ``resolved``: cell volume / mesh volume; ``plate``: on a plate's own
    grid (:func:`plate_counts`)."""

    center: np.ndarray
    dims: np.ndarray
    axes: np.ndarray
    thin: bool
    step: np.ndarray
    resolved: float
    plate: bool = False


def voxelize(component: Component, pitch_m: float, min_cells: int, rim_levels: int = 0,
             plate: bool = False) -> SolidGrid:
    """The cells of a solid component (see :func:`solid_cells`), without the warning;
    ``plate``: a plate-like part gets its grid from its thickness (:func:`plate_counts`)."""
    R_frame = grid_frame(component.mesh_component)
    mesh = component.mesh_component
    if R_frame is not None:
        mesh = trimesh.Trimesh(mesh.vertices @ R_frame, mesh.faces, process=False)
    volume = float(mesh.volume)
    pitch = min(pitch_m, (volume / min_cells) ** (1.0 / 3.0))
    lo, hi = mesh.bounds
    across = int(np.argmin(hi - lo))
    plate_grid = plate and is_plate(hi - lo, across)
    tried = []  # grids with at least min_cells cells: (|volume error|, order, grid)
    refines = 0
    for _ in range(8 + MAX_VOLUME_REFINES):
        if plate_grid:
            counts = plate_counts(hi - lo, across, pitch)
        else:
            counts = np.maximum(1, np.ceil((hi - lo) / pitch - 1e-9).astype(int))
        step = (hi - lo) / counts
        thin = across if plate_grid else int(np.lexsort((step, counts))[0])  # the axis with the fewest cells
        if counts[thin] <= THIN_LAYERS or plate_grid:
            fill = cell_fill(mesh, lo, step, counts)
            kept = np.flatnonzero(fill.fraction >= MIN_FILL)
            held = float(fill.fraction[kept].sum()) * float(np.prod(step)) / volume
        else:
            grid = np.stack(np.meshgrid(*[lo[k] + (np.arange(counts[k]) + 0.5) * step[k] for k in range(3)],
                                        indexing="ij"), axis=-1).reshape(-1, 3)
            fill, kept = None, np.flatnonzero(mesh.contains(grid))
            held = len(kept) * float(np.prod(step)) / volume
        if len(kept) >= min_cells:
            tried.append((abs(held - 1.0), len(tried), (counts, step, thin, fill, kept)))
            unresolved = abs(held - 1.0) > (THIN_VOLUME_TOL if fill is not None else VOLUME_TOL)
            if not unresolved or refines == MAX_VOLUME_REFINES:
                break
            refines += 1  # a staircase that misses the volume: a finer grid, the best one kept
        elif _ + 1 - refines >= 8:  # eight grids too coarse for min_cells: the last is kept
            break
        pitch /= 1.5
    if tried:
        counts, step, thin, fill, kept = min(tried)[2]
    elif len(kept) == 0:  # fewer than min_cells on the finest grid is kept, none is refused
        raise InputError(f"component {component.name!r}: solid too thin to voxelize")
    if plate_grid:
        rim_levels = max(rim_levels, plate_rim_levels((hi - lo)[thin], step, thin))
    if fill is not None and rim_levels > 0 and is_plate(hi - lo, thin):
        # the columns along the footprint's rim split in the plane (thin_grading)
        cell_lo, dims, frac, cen = rim_graded_cells(mesh, lo, step, counts, thin, rim_levels, MIN_FILL)
    else:
        idx = np.stack(np.unravel_index(kept, counts), axis=1)
        cell_lo = lo + idx * step
        dims = np.broadcast_to(step, (len(kept), 3)).copy()
        if fill is not None:
            frac, cen = fill.fraction[kept], fill.centroid[kept]
    local = cell_lo + dims / 2
    if fill is not None:
        # each cell shrunk through the thickness to the volume it holds, placed on the
        # centroid of that volume (shrinking there opens no gap between neighbours)
        dims[:, thin] = frac * step[thin]
        half = dims[:, thin] / 2
        local[:, thin] = np.clip(cen[:, thin], cell_lo[:, thin] + half, cell_lo[:, thin] + step[thin] - half)
    R_grid = component.R_body_from_component.as_matrix()
    if R_frame is not None:
        local = local @ R_frame.T
        R_grid = R_grid @ R_frame
    center = local @ component.R_body_from_component.as_matrix().T + component.position_body_m
    axes = np.broadcast_to(R_grid, (len(dims), 3, 3)).copy()
    return SolidGrid(center, dims, axes, fill is not None, step, float(dims.prod(axis=1).sum()) / volume, plate_grid)


def plate_counts(extent, across: int, pitch: float) -> np.ndarray:
    """Cells along each axis (3,) of a plate ``extent`` (3,) thin across axis ``across``: in
    its plane at most ``pitch``, ``PLATE_PITCH_RATIO`` thicknesses and 1 / ``PLATE_MIN_COLUMNS``
    of the footprint's smaller side apart, through its thickness layers at most
    ``PLATE_LAYER_RATIO`` of that in-plane pitch thick. A 0.2 x 0.12 m plate: 1 % thick
    34 x 20 x 1, 2 % 17 x 10 x 1, 5 % 14 x 8 x 2, 10 % 14 x 8 x 3 (before the rim grading:
    2, 2, 1, 1 levels, :func:`plate_rim_levels`)."""
    extent = np.asarray(extent, float)
    t = extent[across]
    h = min(pitch, PLATE_PITCH_RATIO * t, np.delete(extent, across).min() / PLATE_MIN_COLUMNS)
    counts = np.maximum(1, np.ceil(extent / h - 1e-9).astype(int))
    counts[across] = max(1, int(np.ceil(t / (PLATE_LAYER_RATIO * h) - 1e-9)))
    return counts


def plate_rim_levels(thickness_m: float, step, across: int) -> int:
    """Rim levels of a plate ``thickness_m`` thick on a grid of cell sides ``step`` (3,), thin
    across ``across``: enough for the rim columns to be no wider than the plate is thick (its
    rim charge gathers within about a thickness), at least one."""
    h = np.delete(np.asarray(step, float), across).max()
    return max(1, int(np.ceil(np.log2(h / thickness_m) - 1e-9)))


def is_plate(extent, thin: int) -> bool:
    """The box ``extent`` (3,) is a plate across axis ``thin`` (see ``PLATE_RATIO``)."""
    extent = np.asarray(extent, float)
    return bool(extent[thin] <= PLATE_RATIO * np.delete(extent, thin).min())


def check_resolved(component: Component, grid: SolidGrid, stacklevel: int = 3) -> None:
    """Warn (:class:`~vehiclemag.errors.ThinSolidWarning`) when the cells do not hold the
    part's volume: by more than ``THIN_VOLUME_TOL`` for a thin part, ``VOLUME_TOL`` else."""
    if abs(grid.resolved - 1.0) > (THIN_VOLUME_TOL if grid.thin else VOLUME_TOL):
        warnings.warn(ThinSolidWarning(
            f"component {component.name!r}: its cells hold {100 * grid.resolved:.0f} % of its volume on a "
            f"{1e3 * grid.step.min():.0f}-{1e3 * grid.step.max():.0f} mm grid, which does not resolve it "
            "(walls or ribs thinner than the cells); refine Discretization.solid_pitch_m"), stacklevel=stacklevel)


def solid_cells(component: Component, pitch_m: float, min_cells: int):
    """Cells of a solid component: (center, dims, axes), body frame.

    A regular grid in the part's own frame that tiles its bounding box exactly: along each
    axis ``ceil(extent / pitch)`` cells (finer until the part has ``min_cells`` cells),
    each ``extent / count`` long, so no cell reaches past the box (a 90 mm battery block
    on a 80 mm grid of cubes reached 35 mm past both faces, through the tray under it).
    A part whose principal axes are turned against its frame (a tilted plate) is gridded
    along them instead when that shrinks its box (:func:`grid_frame`).

    A thin part, whose thickness holds at most ``THIN_LAYERS`` cells (a plate, a brake disc,
    a magnet), keeps every cell it fills, with the volume it fills there: integrated
    exactly through the thickness (:mod:`vehiclemag.field.solid_fill`), it shrinks the
    cell through the thickness, and the shrunk cell sits on the centroid of that volume.
    Keeping only the cells whose centre is inside lost its rim and kept full-height cells
    where it tapers: a 2 %-thick steel spheroid's moment came out +22 % / +56 % (in-plane /
    perpendicular field) of the exact one, -40 % / +229 % turned 30 degrees in its frame;
    with the fill +22 % / -0.5 %, turned or not (tests/test_thin_parts.py). Thicker parts keep the
    cells whose centre is inside: shrinking their boundary cells (along the axis the inside
    part lies off-centre) opens gaps between neighbours, and a mu_r 1001 sphere's moment at
    1,184 cells went from +7 % to +15 %. Warns when the cells do not hold the part's
    volume (:func:`check_resolved`)."""
    grid = voxelize(component, pitch_m, min_cells)
    check_resolved(component, grid)
    return grid.center, grid.dims, grid.axes


def grid_frame(mesh: trimesh.Trimesh):
    """Rotation (3, 3), columns = grid axes in the part's frame, when the part's principal
    axes of inertia give a bounding box below ``PRINCIPAL_BOX_GAIN`` times its own (a plate
    tilted in its frame, whose own box is mostly air); None otherwise (a part modelled along
    its axes, a cube, a sphere: the frame stays, and so do their cells)."""
    box = np.prod(np.ptp(mesh.vertices, axis=0))
    vec = np.array(mesh.principal_inertia_vectors, dtype=float).T  # columns
    if not np.all(np.isfinite(vec)) or abs(abs(np.linalg.det(vec)) - 1) > 1e-6:
        return None
    if np.linalg.det(vec) < 0:
        vec[:, 2] *= -1
    turned = np.prod(np.ptp(mesh.vertices @ vec, axis=0))
    return vec if turned < PRINCIPAL_BOX_GAIN * box else None


def contains_body(component: Component, points_body_m) -> np.ndarray:
    """(k,) bool: the solid's mesh contains the body-frame points."""
    R = component.R_body_from_component.as_matrix()
    local = (np.asarray(points_body_m, float).reshape(-1, 3) - component.position_body_m) @ R
    return component.mesh_component.contains(local)

"""The cells of all solid parts together: each on its grid, their overlaps cut apart, remanence exact.

Each solid is voxelized on its own grid (:func:`vehiclemag.field.solid_grid.voxelize`):
weakly magnetic solids coarser, iron in the magnets' field finer
(:mod:`vehiclemag.field.material_classes`); cells of different parts that overlap are cut
apart (:mod:`vehiclemag.field.cell_overlaps`); and each part's remanence is scaled by its
mesh volume over its cells' so that its remanent moment is exact at any pitch.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from vehiclemag.errors import InputError
from vehiclemag.field.cell_overlaps import resolve_overlaps
from vehiclemag.field.material_classes import is_magnet, is_permeable, is_weak_solid, magnet_cells, magnet_field_T
from vehiclemag.field.solid_grid import check_resolved, contains_body, voxelize

if TYPE_CHECKING:
    from vehiclemag.field.discretize import Discretization


def solid_cell_parts(solids, disc: Discretization):
    """The cells of the solid parts, ``solids`` = [(part index, component, chi_body, J_r body)]:
    each voxelized on its grid (weakly magnetic solids at ``weak_solid_pitch_m``, iron in the
    magnets' field at ``magnet_iron_pitch_m``, the rest at ``solid_pitch_m``), the overlaps
    between parts cut apart (:func:`~vehiclemag.field.cell_overlaps.resolve_overlaps`), the
    remanence scaled so each part's remanent moment is exact. Returns (cell parts,
    :class:`~vehiclemag.field.cell_overlaps.OverlapReport`, the part indices on the
    magnet-iron grid)."""
    # rim grading where a thin part's moment depends on it: permeable (chi N_in-plane ~ 1 and
    # more), not a magnet (chi 0.1: the plain cells are within 0.3 % of Aharoni's prism)
    steel = [is_permeable(chi) and not is_magnet(jr) for _i, _c, chi, jr in solids]
    plates = [disc.plate_cells and s for s in steel]
    levels = [disc.thin_rim_levels if s else 0 for s in steel]
    grids = [voxelize(comp, disc.weak_solid_pitch_m if is_weak_solid(comp) else disc.solid_pitch_m,
                      disc.min_solid_cells, lv, pl) for (_idx, comp, _chi, _jr), lv, pl in zip(solids, levels, plates)]
    magnets = magnet_cells((g.center, g.dims, np.broadcast_to(jr, g.center.shape))
                           for g, (_i, _c, _x, jr) in zip(grids, solids))
    own_grid = set()
    if len(magnets[0]):
        for k, (idx, comp, chi, jr) in enumerate(solids):
            if (is_permeable(chi) and not is_magnet(jr)
                    and magnet_field_T(grids[k].center, magnets).max() >= disc.magnet_iron_field_T):
                # iron the magnets' flux closes through, on its own finer grid
                grids[k] = voxelize(comp, min(disc.magnet_iron_pitch_m, disc.solid_pitch_m),
                                    disc.min_solid_cells, levels[k], plates[k])
                own_grid.add(idx)
    for g, (_idx, comp, _chi, _jr) in zip(grids, solids):
        check_resolved(comp, g, stacklevel=4)  # on the grid each part is solved on
    raw = [(g.center, g.dims, g.axes) for g in grids]
    c, d, a, part, report = resolve_overlaps(
        np.concatenate([r[0] for r in raw]), np.concatenate([r[1] for r in raw]),
        np.concatenate([r[2] for r in raw]),
        np.concatenate([np.full(len(r[0]), k) for k, r in enumerate(raw)]),
        np.array([np.linalg.norm(s[3]) for s in solids]),
        lambda k, pts: contains_body(solids[k][1], pts), [s[1].name for s in solids])
    cell_parts = []
    for k, (idx, comp, chi, jr) in enumerate(solids):
        sel = part == k
        n = int(sel.sum())
        if n == 0:
            raise InputError(f"component {comp.name!r}: no cell left after removing its overlaps "
                             "with neighbouring solids (refine Discretization.solid_pitch_m)")
        # remanence scaled so the remanent moment is exact: mesh volume / cell volume
        fill = comp.volume_m3 / float(np.prod(d[sel], axis=1).sum())
        cell_parts.append((c[sel], d[sel], a[sel], np.broadcast_to(chi, (n, 3, 3)),
                           np.broadcast_to(jr * fill, (n, 3)), np.full(n, idx),
                           np.full(n, grids[k].thin and (disc.average_thin_cells or grids[k].plate))))
    return cell_parts, report, frozenset(own_grid)

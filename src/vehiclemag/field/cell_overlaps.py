"""Cells of different solid parts must not overlap.

Each solid is voxelized on its own grid (:func:`vehiclemag.field.solid_grid.voxelize`),
and a cell exists where its centre lies inside the part, so a cell reaches up to half a
pitch (more along its diagonal) beyond the part's surface. Two parts closer than that
(a wheel hub 18 mm inside its brake disc's bore, a gearbox 15 mm from the engine block, a
rotor core 1 mm under its magnets) get cells that overlap: the overlap counts permeable
volume twice, and a collocation point inside another part's cell couples the two far
more strongly than the real parts are coupled. In the sedan this made the solution
jump under refinement (a front hub's field at the windshield mount went from 2e-4 to
9e-2 per tesla when the pitch went from 80 to 53 mm; docs/architecture.md).

Overlaps are removed, pair by pair, after voxelization:

* Cells whose axes agree up to a signed permutation (parts sharing a frame, or turned by
  quarter turns) are trimmed: both are cut at the middle of their overlap, along the axis
  of least penetration. They become cuboids (the cell kernel takes any rectangular
  prism); no cell is added or lost.
* Other pairs (a magnet turned 22.5 degrees about the rotor axis): the cell of the weaker
  part (the smaller remanence; the iron under a magnet, not the magnet) pulls in its face
  towards the other along the one of its axes that costs it least, by the least amount
  that separates the two (found to 1/256 of its side). A cell that no such cut separates
  is dropped (none in the presets).

Cells only shrink, and only within an overlap, which lies within half a pitch of the two
parts' surfaces: the cells approach the parts' volumes as the pitch falls. The volume each
part loses is reported (:class:`OverlapReport`). A cell centre inside *another* part's mesh
means the two meshes themselves intersect (two solids in one place), which is an input
error, named with both parts.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

from vehiclemag.errors import InputError

#: Overlap depth below which two cells count as touching [m].
TOUCH_M = 1e-7


@dataclass(frozen=True)
class OverlapReport:
    """What :func:`resolve_overlaps` changed: aligned pairs trimmed, cells shrunk against a
    turned neighbour, cells dropped, and each solid part's cell volume before and after [m^3]
    (in the order of ``names``)."""

    names: tuple[str, ...]
    trimmed_pairs: int
    shrunk_cells: int
    dropped_cells: int
    volume_before_m3: tuple[float, ...]
    volume_after_m3: tuple[float, ...]

    def as_dict(self) -> dict:
        """JSON-ready summary: the counts and, per part whose cells changed, the cell volume
        before and after [cm^3]."""
        changed = {n: [round(a * 1e6, 1), round(b * 1e6, 1)]
                   for n, a, b in zip(self.names, self.volume_before_m3, self.volume_after_m3)
                   if abs(a - b) > 1e-9 * max(a, 1e-12)}
        return {"trimmed_pairs": self.trimmed_pairs,
                "shrunk_cells": self.shrunk_cells,
                "dropped_cells": self.dropped_cells, "cell_volume_before_after_cm3": changed}


def box_overlap_depth(ci, di, ai, cj, dj, aj) -> np.ndarray:
    """Least penetration depth [m] of pairs of boxes over the 15 separating axes (<= 0: apart).

    ci, cj (m, 3) centres; di, dj (m, 3) side lengths; ai, aj (m, 3, 3) body-from-box
    rotations (columns = box axes)."""
    t = cj - ci
    cand = [ai[:, :, k] for k in range(3)] + [aj[:, :, k] for k in range(3)]
    cand += [np.cross(ai[:, :, k], aj[:, :, l]) for k in range(3) for l in range(3)]
    depth = np.full(len(t), np.inf)
    for axis in cand:
        norm = np.linalg.norm(axis, axis=1)
        ok = norm > 1e-9  # parallel edge pairs give no axis
        u = axis / np.where(ok, norm, 1.0)[:, None]
        ri = np.einsum("mk,mk->m", np.abs(np.einsum("mjk,mj->mk", ai, u)), di) / 2
        rj = np.einsum("mk,mk->m", np.abs(np.einsum("mjk,mj->mk", aj, u)), dj) / 2
        d = ri + rj - np.abs(np.einsum("mj,mj->m", t, u))
        depth = np.where(ok, np.minimum(depth, d), depth)
    return depth


def overlapping_pairs(center, dims, axes, part) -> np.ndarray:
    """(m, 2) index pairs of cells of different parts whose boxes overlap by > TOUCH_M."""
    if len(center) < 2:
        return np.zeros((0, 2), dtype=np.int64)
    radius = np.linalg.norm(dims, axis=1) / 2
    pairs = cKDTree(center).query_pairs(2 * radius.max(), output_type="ndarray")
    if len(pairs) == 0:
        return np.zeros((0, 2), dtype=np.int64)
    i, j = pairs[:, 0], pairs[:, 1]
    near = (part[i] != part[j]) & (np.linalg.norm(center[i] - center[j], axis=1) < radius[i] + radius[j])
    pairs = pairs[near]
    i, j = pairs[:, 0], pairs[:, 1]
    depth = box_overlap_depth(center[i], dims[i], axes[i], center[j], dims[j], axes[j])
    return pairs[depth > TOUCH_M]


def _aligned(ai, aj) -> bool:
    m = np.abs(ai.T @ aj)
    return bool(np.allclose(m, np.round(m), atol=1e-9) and np.allclose(np.round(m).sum(axis=0), 1.0))


def _trim_cuts(center, dims, axes, i, j):
    """Cuts that separate the aligned cells i and j at the middle of their overlap along the
    axis of least penetration: [(cell, axis, upper, bound)], ``bound`` the new face in the
    cell's own coordinates (from its centre); [] if no cut leaves both a positive size."""
    t = center[j] - center[i]
    hi = dims[i] / 2
    m = axes[i].T @ axes[j]  # i-from-j
    hj = np.abs(m) @ (dims[j] / 2)  # j's half sides along i's axes
    tl = axes[i].T @ t
    pen = hi + hj - np.abs(tl)
    for k in np.argsort(pen, kind="stable"):
        if pen[k] <= TOUCH_M or tl[k] == 0.0:
            continue
        lo, up = max(-hi[k], tl[k] - hj[k]), min(hi[k], tl[k] + hj[k])  # overlap interval, i's frame
        cut = (lo + up) / 2
        kj = int(np.argmax(np.abs(m[k])))  # j's axis along i's axis k
        sign = np.sign(m[k, kj])
        if tl[k] > 0:  # i keeps x <= cut, j keeps x >= cut
            if cut + hi[k] <= TOUCH_M or tl[k] + hj[k] - cut <= TOUCH_M:
                continue
            return [(i, k, True, cut), (j, kj, sign < 0, sign * (cut - tl[k]))]
        if hi[k] - cut <= TOUCH_M or cut - (tl[k] - hj[k]) <= TOUCH_M:
            continue
        return [(i, k, False, cut), (j, kj, sign > 0, sign * (cut - tl[k]))]
    return []


def check_meshes_disjoint(center, part, pairs, inside, names) -> None:
    """Raise if, for a pair of overlapping cells, a cell centre of one part lies inside the
    other part's mesh (the two solids' meshes intersect), naming both parts."""
    for p, q in sorted({(int(part[i]), int(part[j])) for i, j in pairs}):
        for a, b in ((p, q), (q, p)):
            pts = center[part == a]
            hit = inside(b, pts)
            if hit.any():
                raise InputError(
                    f"solid components {names[a]!r} and {names[b]!r} intersect: {int(hit.sum())} cell "
                    f"centre(s) of {names[a]!r} (e.g. body point {np.round(pts[hit][0], 4).tolist()} m) "
                    f"lie inside {names[b]!r}; two solids cannot fill the same space (move or trim a mesh)")


def _shrink_cuts(center, dims, axes, weak, other, steps: int = 256, pairs_per_block: int = 128) -> list:
    """For each pair (weak[p], other[p]), the cut of cell ``weak[p]`` that separates it from
    the cell ``other[p]`` (turned against it): its face towards the other pulled in along the
    one of its axes that costs the least, by the least amount (to 1/steps of its side). A list
    of (i, axis, upper, bound) as in :func:`_trim_cuts`, or None where no such cut separates
    them. Every pair's 3 axes x (steps - 1) trial boxes go through one
    :func:`box_overlap_depth` call per block of pairs (a call per pair and axis took the EV's
    480 rotor cells 2.9 s)."""
    frac = np.arange(1, steps) / steps
    S = len(frac)
    out = []
    for lo in range(0, len(weak), pairs_per_block):
        wi, oj = np.asarray(weak[lo: lo + pairs_per_block]), np.asarray(other[lo: lo + pairs_per_block])
        m = len(wi)
        t = center[oj] - center[wi]  # (m, 3)
        e = axes[wi]  # (m, 3, 3), columns the weak cell's axes
        s = np.where(np.einsum("mj,mjk->mk", t, e) >= 0, 1.0, -1.0)  # (m, 3): towards the other
        cut = frac[None, None, :] * dims[wi][:, :, None]  # (m, k, S)
        c = center[wi][:, None, None, :] - (s[:, :, None, None] * np.swapaxes(e, 1, 2)[:, :, None, :]
                                            * (cut[..., None] / 2))  # (m, k, S, 3)
        d = np.broadcast_to(dims[wi][:, None, None, :], (m, 3, S, 3)).copy()
        for k in range(3):
            d[:, k, :, k] -= cut[:, k]
        rep = lambda x: np.broadcast_to(x[:, None, None], (m, 3, S) + x.shape[1:]).reshape((-1,) + x.shape[1:])  # noqa: E731
        depth = box_overlap_depth(c.reshape(-1, 3), d.reshape(-1, 3), rep(axes[wi]),
                                  rep(center[oj]), rep(dims[oj]), rep(axes[oj])).reshape(m, 3, S)
        ok = depth <= TOUCH_M
        first = np.where(ok.any(axis=2), ok.argmax(axis=2), S)  # (m, 3): the least cut per axis
        for p in range(m):
            k = int(np.argmin(first[p]))  # the least cut; the first axis of equal ones
            if first[p, k] == S:
                out.append(None)
                continue
            c_k = cut[p, k, first[p, k]]
            out.append((wi[p], k, s[p, k] > 0, s[p, k] * (dims[wi[p], k] / 2 - c_k)))
    return out


def resolve_overlaps(center, dims, axes, part, strength, inside, names):
    """Remove the overlaps between cells of different parts (see module docstring).

    center, dims, axes, part : the cells (body frame) and their part index;
    strength (n_parts,) : |J_r| of each part (the weaker part's cell gives way to a turned one);
    inside(part_index, points (k, 3)) -> (k,) bool : the part's mesh contains the points;
    names : part names (for messages). Returns (center, dims, axes, part, OverlapReport).

    Every cut is found on the cells as voxelized and all are applied together (each face
    moves to the innermost of its cuts), so the result does not depend on the order of the
    cells: mirror-image parts get mirror-image cells.
    """
    center, dims, axes = (np.array(x, dtype=float) for x in (center, dims, axes))
    part = np.asarray(part).copy()
    n_parts = len(names)
    vol_before = np.bincount(part, weights=np.prod(dims, axis=1), minlength=n_parts)
    pairs = overlapping_pairs(center, dims, axes, part)
    check_meshes_disjoint(center, part, pairs, inside, names)
    lo, hi = -dims / 2, dims / 2  # faces in each cell's own coordinates
    trimmed = 0
    shrunk = set()
    drop = np.zeros(len(center), dtype=bool)
    all_cuts, turned = [], []
    for i, j in pairs:
        cuts = _trim_cuts(center, dims, axes, i, j) if _aligned(axes[i], axes[j]) else []
        if cuts:
            trimmed += 1
            all_cuts += cuts
        else:
            # the weaker part's cell (smaller remanence; then the larger cell) gives way
            key_i = (strength[part[i]], -np.prod(dims[i]))
            key_j = (strength[part[j]], -np.prod(dims[j]))
            turned.append((j, i) if key_j < key_i else (i, j))
    if turned:
        weak, other = (np.array(x, dtype=np.int64) for x in zip(*turned))
        for w, cut in zip(weak, _shrink_cuts(center, dims, axes, weak, other)):
            if cut is None:
                drop[w] = True
            else:
                all_cuts.append(cut)
                shrunk.add(int(w))
    for cell, k, upper, bound in all_cuts:
            if upper:
                hi[cell, k] = min(hi[cell, k], bound)
            else:
                lo[cell, k] = max(lo[cell, k], bound)
    drop |= np.any(hi - lo <= TOUCH_M, axis=1)
    center = center + np.einsum("nij,nj->ni", axes, (lo + hi) / 2)
    dims = hi - lo
    keep = ~drop
    center, dims, axes, part = center[keep], dims[keep], axes[keep], part[keep]
    left = overlapping_pairs(center, dims, axes, part)
    if len(left):  # cannot happen: each pair's cut separates it, and cuts only shrink cells
        raise RuntimeError(f"{len(left)} overlapping cell pairs left after resolution")
    vol_after = np.bincount(part, weights=np.prod(dims, axis=1), minlength=n_parts)
    report = OverlapReport(tuple(names), trimmed, len(shrunk), int(drop.sum()),
                           tuple(map(float, vol_before)), tuple(map(float, vol_after)))
    return center, dims, axes, part, report

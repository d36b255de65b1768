"""The point-rule interaction tensor of uniformly polarized rectangular cells.

A cell is a rectangular prism with centre ``c`` [m], side lengths ``a`` [m] along
its own axes (the columns of ``R``, global-from-local) and a uniform polarization
``J`` [T]. Its field at a point ``p`` is ``mu0 * H(p) = -N(p - c) @ J`` with the
3x3 tensor ``N`` of this module (``N`` at the cell's own centre is its
demagnetizing-factor tensor, trace 1). This is the "point" interaction rule of
magpylib-material-response (field of the source cell at the observer's centre).

* Near the cell (``|d| < near_ratio * max(a)``): magpylib's exact closed form of
  the cuboid field, three evaluations (one per polarization axis).
* Farther: the field of a uniformly polarized body is the volume average of the
  point-dipole field over the body, ``N(d) = <f(d - s)>_s`` with the dipole
  tensor ``f_ij = -V/(4 pi) d_i d_j (1/r)``. A Taylor expansion to second order,
  with ``<s_k^2> = a_k^2/12`` in the cell's own axes, gives
  ``N = -V/(4 pi) [d_i d_j (1/r) + sum_k w_k d_i d_j d_k d_k (1/r)] + O((a/r)^4)``,
  ``w_k = a_k^2 / 24``, with the fourth derivative of ``1/r`` in closed form
  (``105 x_i x_j x_k x_l / r^9 - 15 (6 delta-x-x terms) / r^7 + 3 (3 delta-delta
  terms) / r^5``). It vanishes for a cube (``1/r`` is harmonic), as it must.

``tests/test_kernel.py`` checks the expansion against the exact form at the
switch distance: relative error below 1e-3 at the default ratio 4 (measured
9e-4 for cubes and 10:1:0.01 plates), 2e-4 at 6, falling as (a/r)^4.
"""

from __future__ import annotations

import magpylib as magpy
import numpy as np

from vehiclemag.frames import MU0

#: Exact closed form inside this many of the source cell's longest side.
NEAR_RATIO = 4.0


def dipole_tensor(d, volume):
    """``N`` of a point dipole of volume ``V`` [m^3] at displacements ``d`` (..., 3) [m]:
    ``N = -V (3 d dᵀ - r² I) / (4π r⁵)``, its six distinct entries computed directly."""
    d = np.asarray(d, dtype=float)
    x, y, z = d[..., 0], d[..., 1], d[..., 2]
    r2 = x * x + y * y + z * z
    c = np.asarray(volume, dtype=float) / (-4.0 * np.pi * r2 * r2 * np.sqrt(r2))
    out = np.empty(d.shape[:-1] + (3, 3))
    c3 = 3.0 * c
    out[..., 0, 0] = c * (3.0 * x * x - r2)
    out[..., 1, 1] = c * (3.0 * y * y - r2)
    out[..., 2, 2] = c * (3.0 * z * z - r2)
    out[..., 0, 1] = out[..., 1, 0] = c3 * x * y
    out[..., 0, 2] = out[..., 2, 0] = c3 * x * z
    out[..., 1, 2] = out[..., 2, 1] = c3 * y * z
    return out


def far_tensor(d, dims, axes):
    """Second-order volume-averaged-dipole expansion of ``N`` (see module docstring).

    d : (m, 3) displacement observer - cell centre, global frame [m]
    dims : (m, 3) cell side lengths [m]
    axes : (m, 3, 3) global-from-local rotation matrices (columns = cell axes)
    """
    x = np.einsum("mji,mj->mi", axes, d)  # local frame
    r2 = np.einsum("mi,mi->m", x, x)[:, None, None]
    xx = x[:, :, None] * x[:, None, :]
    eye = np.eye(3)
    w = dims**2 / 24.0
    s1 = np.einsum("mk,mk->m", w, x * x)[:, None, None]
    w_tot = w.sum(axis=1)[:, None, None]
    wi = w[:, :, None] + w[:, None, :]
    hess = (3.0 * xx - r2 * eye) / r2**2.5
    corr = (
        105.0 * xx * s1 / r2**4.5
        - 15.0 * (eye * s1 + (2.0 * wi + w_tot) * xx) / r2**3.5
        + 3.0 * (w_tot * eye + 2.0 * w[:, :, None] * eye) / r2**2.5
    )
    vol = np.prod(dims, axis=1)[:, None, None]
    n_local = -vol / (4.0 * np.pi) * (hess + corr)
    return np.einsum("mij,mjk,mlk->mil", axes, n_local, axes)


def exact_tensor(d, dims, axes):
    """Exact point-rule ``N`` from magpylib's cuboid closed form (same args as :func:`far_tensor`)."""
    m = len(d)
    out = np.empty((m, 3, 3))
    if m == 0:
        return out
    from scipy.spatial.transform import Rotation

    rot = Rotation.from_matrix(axes)
    zeros = np.zeros((m, 3))
    for k in range(3):
        # unit global polarization e_k [T], given to magpylib in the cell's own frame
        pol_local = np.einsum("mji,j->mi", axes, np.eye(3)[k])
        h = magpy.func.cuboid_field(
            "H", observers=d, dimensions=dims, polarizations=pol_local,
            positions=zeros, orientations=rot,
        )
        out[:, :, k] = -MU0 * np.reshape(h, (m, 3))
    return out


def interaction_tensor(d, dims, axes, near_ratio: float = NEAR_RATIO):
    """``N`` for pairs: exact near the cell, expansion beyond ``near_ratio * max(dims)``.

    ``near_ratio = inf`` uses the exact form everywhere (for validation).
    """
    d = np.asarray(d, dtype=float)
    r = np.sqrt(np.einsum("mi,mi->m", d, d))
    near = r < near_ratio * dims.max(axis=1)
    out = np.empty((len(d), 3, 3))
    if near.any():
        out[near] = exact_tensor(d[near], dims[near], axes[near])
    far = ~near
    if far.any():
        cube = np.ptp(dims, axis=1) <= 1e-12 * dims.max(axis=1)
        # for a cube the second-order correction vanishes identically (1/r is harmonic):
        # the dipole is the expansion, at a third of the cost
        fc, fn = far & cube, far & ~cube
        if fc.any():
            out[fc] = dipole_tensor(d[fc], np.prod(dims[fc], axis=1))
        if fn.any():
            out[fn] = far_tensor(d[fn], dims[fn], axes[fn])
    return out

"""The flux element's own block ``S^-1 (G + D P D^T) S^-1``, written row by row in parallel.

``D`` (n, C) is sparse with two or three entries a row (the divergence of an edge function on
its triangles and its edge face), ``P`` (C, C) the dense potential matrix, ``G`` (n, n) the
sparse mass matrix and ``S`` the diagonal of the scales. Written as sparse-times-dense
products this block took scipy's single-threaded products and (rows, n) float64 temporaries
(on the sedan 4.4 s and 0.4 GB); here each row is ``D_m P`` gathered once into a buffer of C
and then ``D`` applied to it, on a thread per core, straight into the matrix's own dtype.

The arithmetic is that of the products it replaces, in the same order (``D_m P`` summed over
``D_m``'s entries in storage order, then each ``D_n`` the same way, then ``+ G``, ``* s_m^-1``,
``* s_n^-1``), and compiled without fast-math, so the block is the same to the last bit
(``tests/test_sheet_flux.py`` compares it with the products).
"""

from __future__ import annotations

import numba
import numpy as np
from scipy import sparse


@numba.njit(nogil=True, cache=True, error_model="numpy", parallel=True)
def _block(d_ptr, d_idx, d_val, P, g_ptr, g_idx, g_val, inv, out):  # pragma: no cover - compiled
    n = out.shape[0]
    C = P.shape[0]
    for m in numba.prange(n):
        dp = np.zeros(C)
        for i in range(d_ptr[m], d_ptr[m + 1]):
            c, v = d_idx[i], d_val[i]
            for j in range(C):
                dp[j] += v * P[c, j]
        g = np.zeros(n)
        for i in range(g_ptr[m], g_ptr[m + 1]):
            g[g_idx[i]] += g_val[i]
        im = inv[m]
        for k in range(n):
            s = 0.0
            for i in range(d_ptr[k], d_ptr[k + 1]):
                s += d_val[i] * dp[d_idx[i]]
            out[m, k] = (s + g[k]) * im * inv[k]


def galerkin_block(divergence, potential, mass, scale, dtype=np.float64, out: np.ndarray | None = None) -> np.ndarray:
    """(n, n) in ``dtype``: ``S^-1 (G + D P D^T) S^-1`` for ``divergence`` D (n, C) sparse,
    ``potential`` P (C, C) dense, ``mass`` G (n, n) sparse and ``scale`` s (n,); written into
    ``out`` (n, n) if given (a view into the whole operator: no (n, n) temporary)."""
    D = sparse.csr_matrix(divergence)
    G = sparse.csr_matrix(mass)
    n = D.shape[0]
    P = np.ascontiguousarray(potential, dtype=float)
    if P.shape != (D.shape[1], D.shape[1]) or G.shape != (n, n) or np.shape(scale) != (n,):
        raise ValueError(f"shapes do not match: D {D.shape}, P {P.shape}, G {G.shape}, s {np.shape(scale)}")
    if out is None:
        out = np.empty((n, n), dtype=dtype)
    elif out.shape != (n, n):
        raise ValueError(f"out is {out.shape}, the block is {(n, n)}")
    _block(D.indptr.astype(np.int64), D.indices.astype(np.int64), D.data.astype(float), P,
           G.indptr.astype(np.int64), G.indices.astype(np.int64), G.data.astype(float),
           1.0 / np.asarray(scale, float), out)
    return out

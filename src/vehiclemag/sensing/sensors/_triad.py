"""What every three-axis part does to its input: shared by the magnetometer and the IMU.

The output stage of a real part, applied to the clean reading ``x`` (N, 3) in the
sensor frame: white noise of a given density at the output rate, quantization to
the resolution, and saturation at the measurement range (flagged, the value being
the rail as the part reports it). Plus the helpers the error models share:
misalignment matrices, bias random walks, seeded draws.
"""

from __future__ import annotations

import numpy as np

from vehiclemag.errors import InputError


def misalignment_matrix(m) -> np.ndarray:
    """The source paper's misalignment matrix (its Eq. 7) for small angles ``m`` (3,) [rad]:

    [[1, -m_z, m_y], [m_z, 1, -m_x], [-m_y, m_x, 1]].
    """
    mx, my, mz = np.asarray(m, float)
    return np.array([[1.0, -mz, my], [mz, 1.0, -mx], [-my, mx, 1.0]])


def white_noise_sigma(noise_density, rate_hz: float) -> np.ndarray:
    """Per-sample 1-sigma [unit] of white noise of density [unit/sqrt(Hz)] sampled at ``rate_hz``
    with a brick-wall anti-alias filter at Nyquist: sigma = density * sqrt(rate / 2)."""
    return np.broadcast_to(np.asarray(noise_density, float), (3,)) * np.sqrt(rate_hz / 2.0)


#: Random walks are generated on knots at most this far apart [s] and interpolated linearly:
#: bias instability is a slow process, and this keeps long drives cheap (the variance of the
#: walk at the knots is exact; between knots it is the bridge's mean).
WALK_KNOT_S = 0.1


def random_walk(rng: np.random.Generator, t_s, sigma_per_sqrt_s) -> np.ndarray | None:
    """A 3-axis random walk at times ``t_s`` (N,), 0 at the first sample, variance sigma^2 (t - t0)
    at the knots (every :data:`WALK_KNOT_S`, linear in between); None if sigma is 0."""
    sig = np.broadcast_to(np.asarray(sigma_per_sqrt_s, float), (3,))
    if not np.any(sig > 0):
        return None
    t = np.asarray(t_s, float)
    n = len(t)
    if n == 0:
        return np.zeros((0, 3))
    span = t[-1] - t[0]
    m = int(np.ceil(span / WALK_KNOT_S)) + 1
    if m >= n:  # sample-rate walk
        knots_t = t
    else:
        knots_t = t[0] + np.linspace(0.0, span, m)
    steps = rng.standard_normal((len(knots_t), 3))
    steps *= np.sqrt(np.diff(knots_t, prepend=knots_t[:1]))[:, None]
    steps *= sig
    walk = np.cumsum(steps, axis=0)
    if knots_t is t:
        return walk
    out = np.empty((n, 3))
    for j in range(3):
        out[:, j] = np.interp(t, knots_t, walk[:, j])
    return out


def output_stage(x, rng: np.random.Generator, *, noise_sigma, resolution, full_scale, gain=None, offsets=()):
    """Noise, quantization, saturation of readings ``x`` (N, 3); ``x`` is not modified.

    noise_sigma : (3,) per-sample 1-sigma [unit] (0: no noise).
    resolution : LSB [unit] (0: no quantization); values are rounded to the nearest LSB.
    full_scale : (3,) [unit] the rail; |value| beyond it reads as +-rail and is flagged
        (None or inf: never saturates).
    gain, offsets : the part's input stage, folded in: the clean reading is
        ``gain @ x + sum(offsets)`` (gain (3, 3), each offset (3,) or (N, 3)), computed block by
        block and not stored (default: ``x`` is the clean reading).
    Returns (readings (N, 3), saturated (N,) bool: some axis at the rail).

    The noise is drawn straight into the output, sample by sample (x y z), in blocks of
    :data:`BLOCK_ROWS` rows that stay in cache for the arithmetic after it; consecutive
    blocks continue the generator's stream, so the draws are those of one
    ``standard_normal((N, 3))``.
    """
    x = np.asarray(x, dtype=float)
    sig = np.broadcast_to(np.asarray(noise_sigma, float), (3,))
    noisy = bool(np.any(sig > 0))
    quantized = bool(resolution and resolution > 0)
    fs = None if full_scale is None else np.broadcast_to(np.asarray(full_scale, float), (3,))
    out = np.empty(x.shape)
    sat = np.zeros(len(x), bool)
    gain_T = None if gain is None else np.asarray(gain, float).T
    offsets = [np.asarray(c, float) for c in offsets]
    clean = np.empty((min(len(x), BLOCK_ROWS), 3))
    for a in range(0, len(x), BLOCK_ROWS):
        o = out[a:a + BLOCK_ROWS]
        if gain_T is None and not offsets:
            c = x[a:a + BLOCK_ROWS]
        else:
            c = clean[:len(o)]
            if gain_T is None:
                c[...] = x[a:a + BLOCK_ROWS]
            else:
                np.matmul(x[a:a + BLOCK_ROWS], gain_T, out=c)
            for off in offsets:
                c += off if off.ndim == 1 else off[a:a + BLOCK_ROWS]
        if noisy:
            rng.standard_normal(out=o)
            o *= sig
            o += c
        else:
            o[...] = c
        if quantized:
            o /= resolution
            np.rint(o, out=o)
            o *= resolution
        if fs is not None:
            over = np.abs(o) >= fs
            s = over[:, 0] | over[:, 1] | over[:, 2]  # (any(axis=1) over 3 columns is ~10x slower)
            if s.any():
                sat[a:a + BLOCK_ROWS] = s
                np.clip(o, -fs, fs, out=o)
    return out, sat


def check_positive(name: str, value, allow_zero: bool = True, allow_inf: bool = False) -> None:
    v = np.asarray(value, float)
    bad = (np.isnan(v) | (np.isinf(v) & (not allow_inf))) | (v < 0 if allow_zero else v <= 0)
    if bad.any():
        raise InputError(f"{name}: expected {'>= 0' if allow_zero else '> 0'} finite values, got {value!r}")


#: Rows per product in :func:`rows_matmul`. Small enough that OpenBLAS computes each block on
#: the calling thread (its gemm goes multi-threaded above m*n*k = 262,144; a (360,000, 3) x (3, 3)
#: product in one call took 134 ms on this shared 2-core machine, 2.4 ms in blocks), large
#: enough that the per-call overhead is negligible.
BLOCK_ROWS = 8192


def rows_matmul(v, M, out=None) -> np.ndarray:
    """``v @ M`` for many rows ``v`` (N, K) and one small matrix ``M`` (K, J), in blocks of
    :data:`BLOCK_ROWS` rows (numpy's einsum is ~5x slower; one BLAS call spawns threads)."""
    v = np.asarray(v, dtype=float)
    M = np.asarray(M, dtype=float)
    if v.ndim == 1:
        return v @ M
    if out is None:
        out = np.empty((len(v), M.shape[1]))
    for a in range(0, len(v), BLOCK_ROWS):
        np.matmul(v[a:a + BLOCK_ROWS], M, out=out[a:a + BLOCK_ROWS])
    return out


def apply(M, v) -> np.ndarray:
    """``M @ v`` for row vectors ``v`` (N, 3) and one matrix ``M`` (3, 3), or per-row matrices
    (N, 3, 3)."""
    M = np.asarray(M, float)
    if M.ndim == 2:
        return rows_matmul(v, M.T)
    return np.einsum("nij,nj->ni", M, v)


def apply_transpose(M, v) -> np.ndarray:
    """``M.T @ v`` row-wise (the inverse of a rotation ``M``)."""
    M = np.asarray(M, float)
    if M.ndim == 2:
        return rows_matmul(v, M)
    return np.einsum("nji,nj->ni", M, v)


def cos_sin(angle_rad) -> tuple[np.ndarray, np.ndarray]:
    """(cos, sin) of ``angle_rad`` from the tangent of the half angle t = tan(x / 2):
    cos = (1 - t^2) / (1 + t^2), sin = 2 t / (1 + t^2).

    numpy's float64 ``tan`` is vectorized (SIMD) where its ``cos`` and ``sin`` are not: both
    together cost ~6x less this way (3 ms instead of 18 ms for 360,000 angles here). Within
    ~3e-16 of ``np.cos``/``np.sin`` (absolute) and cos^2 + sin^2 = 1 to ~6e-16 (tested); at
    x = pi, t ~ 1.6e16 and the formulas give (-1, 1.2e-16) like np.cos/np.sin.
    """
    t = np.tan(0.5 * np.asarray(angle_rad, float))
    t2 = t * t
    d = 1.0 / (t2 + 1.0)
    c = 1.0 - t2
    c *= d
    s = t + t
    s *= d
    return c, s


class Attitude:
    """``R_world_from_body`` of :func:`vehiclemag.frames.attitude` (Rz(a) Ry(b) Rx(g) with
    a = pi/2 - heading, b = -pitch, g = roll) applied as three plane rotations: the trig is
    computed once and no (N, 3, 3) array is built (scipy's from_euler, or building the
    matrices, costs 5-30x more on long drives)."""

    def __init__(self, heading_rad, pitch_rad, roll_rad):
        a = np.pi / 2 - np.asarray(heading_rad, float)
        b = -np.asarray(pitch_rad, float)
        g = np.asarray(roll_rad, float)
        self._trig = np.array([*cos_sin(a), *cos_sin(b), *cos_sin(g)])  # (6, N)
        self.ca, self.sa, self.cb, self.sb, self.cg, self.sg = self._trig

    def __len__(self) -> int:
        return len(self.ca)

    def to_world(self, v_body) -> np.ndarray:
        """R v for body vectors (N, 3) or one (3,) broadcast to N."""
        return self._by_blocks(_rotate_to_world, v_body)

    def to_body(self, v_world) -> np.ndarray:
        """R^T v for world vectors (N, 3) or one (3,) broadcast to N."""
        return self._by_blocks(_rotate_to_body, v_world)

    def to_body_rows(self, v_world, rows: slice, out) -> np.ndarray:
        """R^T v for the samples ``rows`` (a slice) only: ``v_world`` and ``out`` hold those rows
        (k, 3). For callers that work through a drive block by block."""
        _rotate_to_body(*self._trig[:, rows], v_world, out)
        return out

    def _by_blocks(self, rotate, v) -> np.ndarray:
        # blocks of BLOCK_ROWS samples keep the temporaries in cache (~1.6x faster than whole columns)
        n = len(self.ca)
        v = np.broadcast_to(np.asarray(v, float), (n, 3))
        out = np.empty((n, 3))
        for a in range(0, n, BLOCK_ROWS):
            rotate(*self._trig[:, a:a + BLOCK_ROWS], v[a:a + BLOCK_ROWS], out[a:a + BLOCK_ROWS])
        return out

    def up_in_body(self, scale: float = 1.0) -> np.ndarray:
        """``scale`` times R^T (0, 0, 1), the world's up in the body frame (N, 3): the last row
        of R, (-sin b, cos b sin g, cos b cos g), without a rotation."""
        out = np.empty((len(self.ca), 3))
        np.multiply(self.sb, -scale, out=out[:, 0])
        c = self.cb * scale
        np.multiply(c, self.sg, out=out[:, 1])
        np.multiply(c, self.cg, out=out[:, 2])
        return out


# The rotations of one block write each product into its own array (in-place updates, the
# result straight into the output's columns): the same arithmetic, in the same order, as
# ``x, y = ca x - sa y, sa x + ca y`` but half the temporaries and no final stack.

def _rotate_to_world(ca, sa, cb, sb, cg, sg, v, out) -> None:
    x, y, z = v[:, 0], v[:, 1], v[:, 2]
    ox, oy, oz = out[:, 0], out[:, 1], out[:, 2]
    y1 = cg * y; y1 -= sg * z  # Rx(g)
    z1 = sg * y; z1 += cg * z
    x2 = cb * x; x2 += sb * z1  # Ry(b)
    np.multiply(cb, z1, out=oz); oz -= sb * x
    np.multiply(ca, x2, out=ox); ox -= sa * y1  # Rz(a)
    np.multiply(sa, x2, out=oy); oy += ca * y1


def _rotate_to_body(ca, sa, cb, sb, cg, sg, v, out) -> None:
    x, y, z = v[:, 0], v[:, 1], v[:, 2]
    ox, oy, oz = out[:, 0], out[:, 1], out[:, 2]
    x1 = ca * x; x1 += sa * y  # Rz(-a)
    y1 = ca * y; y1 -= sa * x
    np.multiply(cb, x1, out=ox); ox -= sb * z  # Ry(-b)
    z2 = sb * x1; z2 += cb * z
    np.multiply(cg, y1, out=oy); oy += sg * z2  # Rx(-g)
    np.multiply(cg, z2, out=oz); oz -= sg * y1

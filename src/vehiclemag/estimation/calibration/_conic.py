"""Ellipse geometry shared by the 2D fits and the Cramér-Rao bound.

Model (2D): ``x_i = c + A u(φ_i) + noise``, ``u(φ) = (cos φ, sin φ)``, with the
centre ``c`` (2,), a symmetric forward map ``A = [[a11, a12], [a12, a22]]`` and
one nuisance angle ``φ_i`` per sample. Parameter order: ``(c0, c1, a11, a12, a22)``.
"""

from __future__ import annotations

import numpy as np

N_PARAMS = 5


def sqrtm_spd(m) -> np.ndarray:
    """Symmetric square root of a symmetric positive-definite matrix."""
    w, v = np.linalg.eigh(m)
    return (v * np.sqrt(w)) @ v.T


def conic_to_centre_matrix(coef):
    """Conic ``A x² + B xy + C y² + D x + E y + F = 0`` -> (centre (2,), M (2,2)) with
    ``(x - c)ᵀ M (x - c) = 1``; None if it is not a real ellipse."""
    a, b, c, d, e, f = coef
    q = np.array([[a, b / 2], [b / 2, c]])
    if 4 * a * c - b * b <= 0:
        return None
    centre = np.linalg.solve(2 * q, -np.array([d, e]))
    k = -(centre @ q @ centre + d * centre[0] + e * centre[1] + f)
    m = q / k
    if np.any(np.linalg.eigvalsh(m) <= 0):
        return None
    return centre, m


def halir_flusser(x, y, weights=None):
    """Direct least-squares ellipse fit (Fitzgibbon et al. 1999, in the numerically
    stable form of Halir & Flusser 1998) on data normalised to zero mean, unit RMS;
    ``weights`` (N,) > 0 weight each point's algebraic residual (default equal).

    Returns (centre (2,), M (2,2), condition) in the original units, or None when
    the data define no ellipse. ``condition`` is that of the normalised scatter matrix.
    """
    x = np.asarray(x, float)
    y = np.asarray(y, float)
    w = np.ones(len(x)) if weights is None else np.asarray(weights, float)
    mx, my = np.average(x, weights=w), np.average(y, weights=w)
    s = np.sqrt(np.average((x - mx) ** 2 + (y - my) ** 2, weights=w))
    if not s > 0:
        return None
    u, v = (x - mx) / s, (y - my) / s
    sw = np.sqrt(w)[:, None]
    d1 = np.stack([u * u, u * v, v * v], axis=1) * sw
    d2 = np.stack([u, v, np.ones_like(u)], axis=1) * sw
    s1, s2, s3 = d1.T @ d1, d1.T @ d2, d2.T @ d2
    cond = float(np.linalg.cond(np.block([[s1, s2], [s2.T, s3]])))
    try:
        t = -np.linalg.solve(s3, s2.T)
    except np.linalg.LinAlgError:
        return None
    mm = s1 + s2 @ t
    mm = np.array([mm[2] / 2, -mm[1], mm[0] / 2])  # C1^-1 M
    w, vec = np.linalg.eig(mm)
    vec = np.real(vec)
    crit = 4 * vec[0] * vec[2] - vec[1] ** 2
    ok = np.flatnonzero(crit > 0)
    if ok.size == 0:
        return None
    a1 = vec[:, ok[0]]
    coef = np.concatenate([a1, t @ a1])
    cm = conic_to_centre_matrix(coef)
    if cm is None:
        return None
    centre_u, m_u = cm
    return np.array([mx, my]) + s * centre_u, m_u / s**2, cond


def _unpack(theta):
    c = theta[:2]
    a = np.array([[theta[2], theta[3]], [theta[3], theta[4]]])
    return c, a


def normal_equations(x, theta, phi):
    """Gauss-Newton pieces of ``min Σ|x_i - c - A u(φ_i)|²`` with the angles eliminated.

    Returns (S (5,5), rhs (5,), h (N,), g_phi (N,), H (N,5), cost) where ``S`` is the
    Schur complement ``Σ J_θᵀ (I - J_φ J_φᵀ/|J_φ|²) J_θ``; at zero residual
    ``S / σ²`` is the Fisher information of θ with the angles as nuisance.
    """
    c, a = _unpack(theta)
    cs, sn = np.cos(phi), np.sin(phi)
    u = np.stack([cs, sn], axis=1)
    du = np.stack([-sn, cs], axis=1)
    r = x - c - u @ a.T  # (N,2); a symmetric
    jphi = -(du @ a.T)  # (N,2)
    n = x.shape[0]
    jth = np.zeros((n, 2, N_PARAMS))
    jth[:, 0, 0] = -1.0
    jth[:, 1, 1] = -1.0
    jth[:, 0, 2] = -cs
    jth[:, 0, 3] = -sn
    jth[:, 1, 3] = -cs
    jth[:, 1, 4] = -sn
    h = np.einsum("ij,ij->i", jphi, jphi)
    g_phi = np.einsum("ij,ij->i", jphi, r)
    hmat = np.einsum("ikp,ik->ip", jth, jphi)  # (N,5) J_θᵀ J_φ
    s = np.einsum("ikp,ikq->pq", jth, jth) - np.einsum("ip,iq->pq", hmat / h[:, None], hmat)
    rhs = np.einsum("ikp,ik->p", jth, r) - (hmat * (g_phi / h)[:, None]).sum(axis=0)
    return s, rhs, h, g_phi, hmat, float(np.sum(r * r))


def geometric_fit(x, centre0, a0, *, max_iter: int = 50, tol: float = 1e-9):
    """Maximum-likelihood (orthogonal distance) ellipse fit by Gauss-Newton on
    (θ, φ_1..φ_N) with the angles eliminated by the Schur complement.

    Stops when the cost falls by less than ``tol`` (relative) in a step: near the
    minimum ``Δcost ≈ δᵀSδ``, so 1e-9 leaves parameter errors far below the CRLB.
    Returns (centre, A, phi, cost, S, iterations, converged).
    """
    x = np.asarray(x, float)
    theta = np.array([centre0[0], centre0[1], a0[0, 0], a0[0, 1], a0[1, 1]], float)
    _, a = _unpack(theta)
    v = (x - theta[:2]) @ np.linalg.inv(a).T
    phi = np.arctan2(v[:, 1], v[:, 0])
    s, rhs, h, g_phi, hmat, cost = normal_equations(x, theta, phi)
    converged = False
    it = 0
    for it in range(1, max_iter + 1):
        try:
            dth = -np.linalg.solve(s, rhs)
        except np.linalg.LinAlgError:
            break
        dphi = -(g_phi + hmat @ dth) / h
        step = 1.0
        for _ in range(30):
            th_new, phi_new = theta + step * dth, phi + step * dphi
            out = normal_equations(x, th_new, phi_new)
            if out[5] <= cost:
                break
            step *= 0.5
        else:
            break
        theta, phi = th_new, phi_new
        s, rhs, h, g_phi, hmat, new_cost = out
        done = cost - new_cost <= tol * max(cost, 1e-300) or np.max(np.abs(step * dth)) <= 1e-10 * np.max(np.abs(theta))
        cost = new_cost
        if done:
            converged = True
            break
    c, a = _unpack(theta)
    return c, a, phi, cost, s, it, converged

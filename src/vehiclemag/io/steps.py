"""Steps in a magnetometer's field strength: an OS recalibrating an already calibrated field.

A phone OS that calibrates its magnetometer (Sensor Logger's ``Magnetometer``) changes the hard
iron it removes from time to time, and the field it reports jumps by tens of µT. Turning the
car does not change the size of a calibrated field, so the jumps show in ``|b|``: over
``block_s`` block medians, a step at block ``k`` is where the medians of the two ``window_s``
windows after it both differ from those of the two windows before it by at least
``min_step_T``, all four differences with the same sign (the smallest is the step; the largest
of each plateau, one per two windows). A disturbance that comes and goes within a window (a passing
truck, a bridge) is no step.
"""

from __future__ import annotations

import numpy as np


def field_steps(t_s, b_T, *, min_step_T: float = 10e-6, window_s: float = 10.0, block_s: float = 1.0):
    """[(t_s, step_T), ...] of the persistent steps of ``|b|`` (module docstring), in time order."""
    t = np.asarray(t_s, float)
    mag = np.linalg.norm(np.asarray(b_T, float), axis=1)
    if len(t) < 3:
        return []
    edges = np.arange(t[0], t[-1] + block_s, block_s)
    idx = np.searchsorted(edges, t, side="right") - 1
    tb, mb = [], []
    for k in np.unique(idx):
        sel = idx == k
        tb.append(float(t[sel][0]))
        mb.append(float(np.median(mag[sel])))
    tb, mb = np.array(tb), np.array(mb)
    w = max(1, int(round(window_s / block_s)))
    diff = np.full(len(mb), 0.0)
    for k in range(2 * w, len(mb) - 2 * w + 1):
        if tb[k + 2 * w - 1] - tb[k - 2 * w] > 6 * window_s:  # not across a gap in the samples
            continue
        before = (np.median(mb[k - 2 * w:k - w]), np.median(mb[k - w:k]))
        after = (np.median(mb[k:k + w]), np.median(mb[k + w:k + 2 * w]))
        d = np.array([a - b for a in after for b in before])
        if np.all(d > 0) or np.all(d < 0):
            diff[k] = d[np.argmin(np.abs(d))]
    out, k = [], 0
    while k < len(diff):
        if abs(diff[k]) >= min_step_T:
            a = np.abs(diff[k:k + 2 * w])
            top = np.flatnonzero(a >= 0.9 * a.max())  # the plateau of a clean step: its middle
            j = k + int(round(float(np.median(top))))
            out.append((float(tb[j]), float(diff[j])))
            k = j + 2 * w
        else:
            k += 1
    return out


def describe_steps(steps, *, limit: int = 5) -> str:
    """``"3 steps of |b| >= ...: t = 120 s (+23 µT), ..."`` for a note or a reason."""
    parts = [f"t = {t:.0f} s ({d * 1e6:+.0f} µT)" for t, d in steps[:limit]]
    more = f" and {len(steps) - limit} more" if len(steps) > limit else ""
    return ", ".join(parts) + more


__all__ = ["describe_steps", "field_steps"]

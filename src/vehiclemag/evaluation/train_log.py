"""Train on one log, score on another: the two logs joined on one clock, and the time split.

A calibration manoeuvre (parking-lot circles) and the drive it is meant for are often two
files. :func:`join_for_training` puts the training log first and the scored log after it,
``gap_s`` later, so that the protocol of :func:`vehiclemag.evaluation.evaluate.evaluate_log`
(fit on the samples before the cut, score after it; causal filters run through; nothing of
the scored part reaches a fit) applies unchanged with the cut at the junction. The gap is
longer than the GNSS interpolation span of :meth:`SensorLog.to_calibration_data`, so no
course is interpolated across the junction.

:func:`split_time` cuts one log by *valid* time: a recording pause (a gap between samples
longer than ``max_gap_s``) does not count towards the training share.
"""

from __future__ import annotations

import numpy as np

from vehiclemag.errors import InputError
from vehiclemag.sensing.sensor_log import SensorLog, Stream

#: Time from the training log's last sample to the scored log's first one on the joined clock [s].
JOIN_GAP_S = 5.0


def _join_stream(name, a: Stream | None, b: Stream | None, shift_s: float, dropped: list):
    if a is None and b is None:
        return None
    if a is None or b is None:
        dropped.append(f"{name} stream (only in the {'scored' if a is None else 'training'} log)")
        return None
    tcol = "t_true_s" if name == "truth" else "t_s"
    cols = {}
    for key in a.columns:
        if key not in b.columns:
            dropped.append(f"{name}.{key} (only in the training log)")
            continue
        va, vb = np.asarray(a[key]), np.asarray(b[key])
        if va.shape[1:] != vb.shape[1:]:
            raise InputError(f"train log: column {name}.{key} has shape {va.shape[1:]} in the training log and "
                             f"{vb.shape[1:]} in the scored log")
        cols[key] = np.concatenate([va, vb + shift_s if key == tcol else vb])
    dropped += [f"{name}.{key} (only in the scored log)" for key in b.columns if key not in a.columns]
    return Stream(name, cols, labels={**a.labels, **b.labels})


def join_for_training(train_log: SensorLog, log: SensorLog, *, gap_s: float = JOIN_GAP_S):
    """(joined log, t_split_s, notes): ``train_log`` then ``log`` shifted to start ``gap_s``
    after it; the samples before ``t_split_s`` are the training log's.

    Constants and metadata are the scored log's (its Earth field, its date). Both logs must
    describe the same mount: different ``R_body_from_phone`` constants are an error (a
    calibration does not carry over to another mount). Streams or columns present in only
    one log are left out and listed in the notes."""
    if not isinstance(train_log, SensorLog):
        raise InputError(f"train log: expected a SensorLog, got {type(train_log).__name__}")
    ra, rb = train_log.constants.get("R_body_from_phone"), log.constants.get("R_body_from_phone")
    if ra is not None and rb is not None and not np.allclose(ra, rb, atol=1e-9):
        raise InputError("train log: its mount (R_body_from_phone) differs from the scored log's; a calibration "
                         "does not carry over to another mount")
    t_end = float(max(s.t_s[-1] for s in train_log.streams().values() if len(s)))
    t0 = float(min(s.t_s[0] for s in log.streams().values() if len(s)))
    shift = t_end + float(gap_s) - t0
    dropped: list = []
    streams = {n: _join_stream(n, getattr(train_log, n), getattr(log, n), shift, dropped)
               for n in ("mag", "acc", "gyro", "gnss", "truth")}
    consts = dict(log.constants)
    if ra is not None and rb is None:
        consts["R_body_from_phone"] = ra
    meta = dict(log.metadata)
    if "t0_utc" not in meta and "t0_utc" in train_log.metadata:
        meta["t0_utc"] = train_log.metadata["t0_utc"]
        meta["t0_utc_from"] = "training log"
    joined = SensorLog(constants=consts, metadata=meta, **streams)
    notes = [f"trained on a separate log ({len(train_log.mag)} magnetometer samples), scored on all of this one"]
    if dropped:
        notes.append("left out of the joined logs: " + ", ".join(dropped))
    return joined, t0 + shift - 0.5 * float(gap_s), notes


def split_time(t_s, train_fraction: float, *, max_gap_s: float | None = None):
    """(t_split_s, gaps): the cut where ``train_fraction`` of the log's *valid* time has passed,
    and the gaps [(start_s, length_s), ...] longer than ``max_gap_s`` (default: 20 median
    sample intervals, at least 1 s), whose length counts as no time."""
    t = np.asarray(t_s, float)
    dt = np.diff(t)
    if max_gap_s is None:
        max_gap_s = max(1.0, 20.0 * float(np.median(dt))) if len(dt) else 1.0
    gap = dt > max_gap_s
    valid = np.concatenate([[0.0], np.cumsum(np.where(gap, 0.0, dt))])
    k = int(np.searchsorted(valid, float(train_fraction) * valid[-1], side="left"))
    k = min(max(k, 1), len(t) - 1)
    # the cut between sample k-1 and k (in a gap: at its start, so the gap belongs to neither part)
    t_split = float(t[k - 1] + min(dt[k - 1], max_gap_s) * 0.5) if gap[k - 1] else float(
        t[k - 1] + (float(train_fraction) * valid[-1] - valid[k - 1]))
    gaps = [(float(t[i]), float(dt[i])) for i in np.flatnonzero(gap)]
    return t_split, gaps


__all__ = ["JOIN_GAP_S", "join_for_training", "split_time"]

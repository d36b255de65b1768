"""The one place the batch runner meets the evaluation: a log in, ``{method: {metric: value}}`` out.

It calls :func:`vehiclemag.evaluation.evaluate.evaluate_log` (time split at ``train_fraction``,
truth reference, tilt from the accelerometer and gyroscope, the mount known) and keeps its
``as_dict()`` contract per method: numbers (None -> NaN, so every result column is a
float), the text ``status`` (ok / flagged / refused) and, if asked for, ``reason``.
"""

from __future__ import annotations

import math

from vehiclemag.evaluation import evaluate as _ev

#: Calibration methods a spec may name; ``"all"`` means :data:`DEFAULT_METHODS`.
METHODS = _ev.METHODS
DEFAULT_METHODS = _ev.DEFAULT_METHODS
#: Text entries per method: ``status`` is always kept, ``reason`` on request.
TEXT = ("status", "reason")
STATUS = "status"
#: Numeric metrics per method a spec may keep (NaN when a method refused).
METRICS = tuple(k for k in _ev.METRIC_KEYS if k not in TEXT) + ("reason",)


def _value(key, v):
    if key in TEXT:
        return "" if v is None else str(v)
    if v is None:
        return math.nan
    return float(v)


def evaluate(log, methods, train_fraction: float) -> dict[str, dict]:
    """``{method: {metric: float | str}}`` for every method of ``methods``."""
    d = _ev.evaluate_log(log, methods=list(methods), train_fraction=train_fraction).as_dict()
    out = {}
    for m in methods:
        e = d["methods"].get(m, {})
        out[m] = {k: _value(k, e.get(k)) for k in (*METRICS, STATUS)}
    return out

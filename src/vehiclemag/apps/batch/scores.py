"""The one place the batch runner reads the evaluation: an evaluation in, ``{method: {metric: value}}`` out.

The evaluation is that of the drive chain (:meth:`vehiclemag.chain.DriveChain.run` with
``evaluate``: :func:`vehiclemag.evaluation.evaluate_log` with the time split at
``train_fraction``, truth reference, tilt from the accelerometer and gyroscope, the mount
known). Its ``as_dict()`` contract is kept per method: numbers (None -> NaN, so every result
column is a float), the text ``status`` (ok / flagged / refused) and, if asked for, ``reason``.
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


def method_scores(evaluation, methods) -> dict[str, dict]:
    """``{method: {metric: float | str}}`` of ``evaluation`` for every method of ``methods``."""
    d = evaluation.as_dict()
    out = {}
    for m in methods:
        e = d["methods"].get(m, {})
        out[m] = {k: _value(k, e.get(k)) for k in (*METRICS, STATUS)}
    return out

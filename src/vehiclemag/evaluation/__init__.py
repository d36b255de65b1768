"""Evaluation of calibrators on a log: protocol, scores against truth or GNSS, bounds.

:func:`evaluate_log` runs the steps of :mod:`.evaluate` (protocol, tilt, strategies,
truth, bounds) and returns an :class:`Evaluation` whose methods keep the per-sample
headings they were scored on.
"""

from vehiclemag.evaluation.evaluate import (  # noqa: F401
    DEFAULT_METHODS,
    METHODS,
    METRIC_KEYS,
    Evaluation,
    HeadingSeries,
    MethodEvaluation,
    Protocol,
    evaluate_log,
)

"""Evaluation of calibrators on a log: protocol, scores against truth or GNSS, bounds."""

from vehiclemag.evaluation.evaluate import (  # noqa: F401
    DEFAULT_METHODS,
    METHODS,
    METRIC_KEYS,
    Evaluation,
    MethodEvaluation,
    evaluate_log,
)

"""Shared output helpers for the CLI: one JSON object on stdout with ``--json``."""

from __future__ import annotations

import json
import sys

import numpy as np


def _default(obj):
    if isinstance(obj, np.ndarray):
        return obj.tolist()
    if isinstance(obj, np.generic):
        return obj.item()
    raise TypeError(f"not JSON serializable: {type(obj).__name__}")


def print_json(obj) -> None:
    """Print ``obj`` as one JSON object on stdout."""
    json.dump(obj, sys.stdout, default=_default, allow_nan=False)
    sys.stdout.write("\n")


def add_json_flag(parser) -> None:
    parser.add_argument("--json", action="store_true", help="print one JSON object on stdout")

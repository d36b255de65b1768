"""Shared output helpers for the CLI: one JSON object on stdout with ``--json``, and the checks of
an output path, made before the work that fills it (a solve or a drive takes minutes; a typo in
``--out`` must not cost them, nor overwrite an input).

JSON: NaN and +-inf (a metric that is undefined, a limit that is none) are written as ``null``,
everywhere, so that every ``--json`` output is standard JSON that any parser reads.
"""

from __future__ import annotations

import json
import math
import os
import sys
from pathlib import Path

import numpy as np

from vehiclemag.errors import InputError


def _default(obj):
    if isinstance(obj, np.ndarray):
        return obj.tolist()
    if isinstance(obj, np.generic):
        return obj.item()
    if isinstance(obj, Path):
        return str(obj)
    raise TypeError(f"not JSON serializable: {type(obj).__name__}")


def finite_or_null(obj):
    """``obj`` with every non-finite float (NaN, +-inf), in any nesting, replaced by None."""
    if isinstance(obj, dict):
        return {k: finite_or_null(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [finite_or_null(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return finite_or_null(obj.tolist())
    if isinstance(obj, np.generic):
        obj = obj.item()
    if isinstance(obj, float) and not math.isfinite(obj):
        return None
    return obj


def json_text(obj, *, indent=None) -> str:
    """Standard JSON (no NaN/Infinity tokens) of ``obj``; see :func:`finite_or_null`."""
    return json.dumps(finite_or_null(obj), default=_default, allow_nan=False, indent=indent)


def print_json(obj) -> None:
    """Print ``obj`` as one JSON object on stdout."""
    sys.stdout.write(json_text(obj) + "\n")
    sys.stdout.flush()  # a closed pipe is reported here, inside the CLI's guard


def add_json_flag(parser) -> None:
    parser.add_argument("--json", action="store_true", help="print one JSON object on stdout")


def _same_file(a: Path, b) -> bool:
    try:
        return b is not None and Path(b).exists() and a.exists() and a.samefile(b)
    except OSError:
        return False


def check_output_file(path, option: str, *, inputs=()) -> Path:
    """``path`` as a file that can be written: not a folder, in a folder that exists and is
    writable, and none of ``inputs`` (files the command reads). Raises InputError naming ``option``."""
    if path is None:
        return None
    p = Path(path).expanduser()
    if p.is_dir():
        raise InputError(f"{option} {path}: is a folder; expected a file name")
    for src in inputs:
        if _same_file(p, src):
            raise InputError(f"{option} {path}: is an input of this command ({src}); it would be "
                             "overwritten: give another file name")
    parent = p.parent
    if not parent.is_dir():
        what = "is a file, not a folder" if parent.exists() else "does not exist"
        raise InputError(f"{option} {path}: the folder {parent} {what}")
    if not os.access(parent, os.W_OK | os.X_OK) or (p.exists() and not os.access(p, os.W_OK)):
        raise InputError(f"{option} {path}: not writable (permission denied)")
    return p


def check_output_dir(path, option: str) -> Path:
    """``path`` as a folder that exists or can be made: not a file, its nearest existing ancestor a
    writable folder."""
    p = Path(path).expanduser()
    if p.exists() and not p.is_dir():
        raise InputError(f"{option} {path}: is a file; expected a folder (it is created if missing)")
    q = p
    while not q.exists():
        q = q.parent
    if not q.is_dir():
        raise InputError(f"{option} {path}: {q} is a file, not a folder")
    if not os.access(q, os.W_OK | os.X_OK):
        raise InputError(f"{option} {path}: {q} is not writable (permission denied)")
    return p

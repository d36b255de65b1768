"""On-disk cache of expensive results, keyed by a hash of everything that affects them.

An entry is one ``.npz`` file named by its key. It holds the arrays, the key itself,
a SHA-256 checksum of the arrays and a JSON header. Loading checks all three: a
truncated, corrupt or stale entry (another key, another format version) is
reported as a miss and recomputed by the caller. Writes go to a temporary file in
the cache folder and are moved into place with ``os.replace``, so two processes
writing one entry never leave a half-written file (the last complete write wins,
and both wrote the same content).

The folder is ``$VEHICLEMAG_CACHE`` if set, else ``~/.cache/vehiclemag``. The cache is an
optimisation only: a folder that cannot be made, read or written (read-only, full disk) is a
:class:`~vehiclemag.errors.CacheWarning` and a miss, never the loss of a computed answer.
"""

from __future__ import annotations

import hashlib
import json
import os
import tempfile
import warnings
import zipfile
from pathlib import Path

import numpy as np

from vehiclemag import __version__
from vehiclemag.errors import CacheWarning

#: Bump when the layout of cached entries changes.
FORMAT_VERSION = 1


def cache_dir() -> Path:
    root = os.environ.get("VEHICLEMAG_CACHE")
    path = Path(root) if root else Path.home() / ".cache" / "vehiclemag"
    path.mkdir(parents=True, exist_ok=True)
    return path


def make_key(kind: str, *parts) -> str:
    """SHA-256 key of ``kind``, the package and format versions, and ``parts`` (JSON-able)."""
    payload = json.dumps(
        {"kind": kind, "version": __version__, "format": FORMAT_VERSION, "parts": parts},
        sort_keys=True,
        default=_jsonable,
    )
    return hashlib.sha256(payload.encode()).hexdigest()


def _jsonable(obj):
    if isinstance(obj, np.ndarray):
        return hashlib.sha256(np.ascontiguousarray(obj).tobytes()).hexdigest() + str(obj.shape)
    if isinstance(obj, (np.floating, np.integer)):
        return obj.item()
    if isinstance(obj, Path):
        return str(obj)
    raise TypeError(f"cannot hash {type(obj).__name__} into a cache key")


def _checksum(arrays: dict) -> str:
    h = hashlib.sha256()
    for name in sorted(arrays):
        a = np.ascontiguousarray(arrays[name])
        h.update(name.encode())
        h.update(str(a.dtype).encode())
        h.update(str(a.shape).encode())
        h.update(a.tobytes())
    return h.hexdigest()


def path_for(kind: str, key: str) -> Path:
    return cache_dir() / f"{kind}-{key[:32]}.npz"


def save(kind: str, key: str, arrays: dict, header: dict) -> Path | None:
    """Write an entry atomically; returns its path, or None (with a CacheWarning) when the
    cache folder cannot be written."""
    meta = {"key": key, "checksum": _checksum(arrays), "header": header, "format": FORMAT_VERSION}
    try:
        target = path_for(kind, key)
        fd, tmp = tempfile.mkstemp(dir=target.parent, prefix=target.stem, suffix=".tmp")
    except OSError as err:
        return _unwritable(err)
    try:
        with os.fdopen(fd, "wb") as fh:
            np.savez(fh, __meta__=np.frombuffer(json.dumps(meta).encode(), dtype=np.uint8), **arrays)
        os.replace(tmp, target)
    except OSError as err:
        Path(tmp).unlink(missing_ok=True)
        return _unwritable(err)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return target


def _unwritable(err: OSError) -> None:
    where = os.environ.get("VEHICLEMAG_CACHE") or "~/.cache/vehiclemag"
    warnings.warn(f"cache folder {where} not writable ({err.strerror or err}); the result is not cached "
                  "(set VEHICLEMAG_CACHE to a writable folder to keep it)", CacheWarning, stacklevel=3)
    return None


def load(kind: str, key: str):
    """``(arrays, header)`` of a valid entry, or ``None`` (missing, corrupt or stale)."""
    try:
        target = path_for(kind, key)
        if not target.is_file():
            return None
    except OSError:  # no cache folder can be made: a miss (save warns)
        return None
    try:
        with np.load(target, allow_pickle=False) as data:
            meta = json.loads(bytes(data["__meta__"]).decode())
            arrays = {k: data[k] for k in data.files if k != "__meta__"}
    except (OSError, ValueError, KeyError, zipfile.BadZipFile, json.JSONDecodeError, EOFError):
        return None
    if meta.get("key") != key or meta.get("format") != FORMAT_VERSION:
        return None
    if meta.get("checksum") != _checksum(arrays):
        return None
    return arrays, meta.get("header", {})

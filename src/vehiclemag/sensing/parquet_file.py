"""Reading the Parquet files vehiclemag writes: one table with a JSON header under a metadata key."""

from __future__ import annotations

import json
from pathlib import Path

from vehiclemag.errors import InputError

#: The Parquet schema-metadata key holding vehiclemag's JSON header.
META_KEY = b"vehiclemag"


def read_table(path, what: str, fmt: str):
    """``(table, header)`` of a vehiclemag Parquet file whose header says ``format == fmt``.

    ``what`` names the kind of file in errors (``"trajectory file"``, ``"sensor log"``).
    """
    import pyarrow as pa
    import pyarrow.parquet as pq

    path = Path(path)
    if not path.is_file():
        raise InputError(f"{what} {path}: not found")
    try:
        table = pq.read_table(path)
    except (pa.ArrowInvalid, OSError) as err:
        raise InputError(f"{what} {path}: not a readable Parquet file ({err})") from None
    raw = (table.schema.metadata or {}).get(META_KEY)
    if raw is None:
        raise InputError(f"{what} {path}: no 'vehiclemag' metadata (not written by vehiclemag?)")
    meta = json.loads(raw)
    if meta.get("format") != fmt:
        raise InputError(f"{what} {path}: format {meta.get('format')!r}, expected {fmt!r}")
    return table, meta

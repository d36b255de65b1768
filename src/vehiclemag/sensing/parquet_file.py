"""Reading the Parquet files vehiclemag writes: one table with a JSON header under a metadata key."""

from __future__ import annotations

import json
from pathlib import Path

from vehiclemag.errors import InputError

#: The Parquet schema-metadata key holding vehiclemag's JSON header.
META_KEY = b"vehiclemag"


def sniff(path) -> tuple[str, str]:
    """What ``path`` is, without reading its data: ``("vehiclemag", "")``, ``("other", "")`` (a
    Parquet file of another program), ``("damaged", why)`` (begins as Parquet but its footer
    cannot be read: truncated, or a copy cut short) or ``("not-parquet", "")``."""
    import pyarrow.parquet as pq

    path = Path(path)
    with open(path, "rb") as fh:
        if fh.read(4) != b"PAR1":
            return "not-parquet", ""
        fh.seek(0, 2)
        size = fh.tell()
        fh.seek(max(size - 4, 0))
        if size < 12 or fh.read(4) != b"PAR1":
            return "damaged", (f"a Parquet file cut short ({size} bytes, no end marker): truncated, "
                               "e.g. by an interrupted copy or a full disk")
    try:
        meta = pq.read_schema(path).metadata or {}
    except Exception as err:  # noqa: BLE001 - pyarrow raises several types for a damaged footer
        return "damaged", f"a corrupt Parquet file (its footer cannot be read: {err})"
    return ("vehiclemag" if META_KEY in meta else "other"), ""


def read_table(path, what: str, fmt: str):
    """``(table, header)`` of a vehiclemag Parquet file whose header says ``format == fmt``.

    ``what`` names the kind of file in errors (``"trajectory file"``, ``"sensor log"``).
    """
    import pyarrow as pa
    import pyarrow.parquet as pq

    path = Path(path)
    if not path.is_file():
        raise InputError(f"{what} {path}: not found")
    kind, why = sniff(path)
    if kind == "damaged":
        raise InputError(f"{what} {path}: {why}; expected a whole Parquet file written by vehiclemag")
    if kind == "not-parquet":
        raise InputError(f"{what} {path}: not a Parquet file (it does not begin with the Parquet "
                         "marker PAR1); expected a Parquet file written by vehiclemag")
    try:
        table = pq.read_table(path)
    except (pa.ArrowException, OSError) as err:
        raise InputError(f"{what} {path}: a corrupt Parquet file (its data cannot be read: {err})") from None
    raw = (table.schema.metadata or {}).get(META_KEY)
    if raw is None:
        raise InputError(f"{what} {path}: a Parquet file without 'vehiclemag' metadata (written by another "
                         "program); expected one written by vehiclemag")
    try:
        meta = json.loads(raw)
    except (ValueError, UnicodeDecodeError):
        raise InputError(f"{what} {path}: its 'vehiclemag' metadata is not JSON (corrupt file)") from None
    if not isinstance(meta, dict):
        raise InputError(f"{what} {path}: its 'vehiclemag' metadata is not a JSON object (corrupt file)")
    if meta.get("format") != fmt:
        raise InputError(f"{what} {path}: format {meta.get('format')!r}, expected {fmt!r}")
    return table, meta

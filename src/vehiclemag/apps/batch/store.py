"""The results of a batch on disk: a Parquet dataset that only ever grows by whole files.

Layout of the output folder ``DIR``::

    DIR/spec.toml               the spec as given (the latest run of the folder)
    DIR/batch.json              name, spec hash, run count, columns, plan, started/finished times
    DIR/.lock                   held (flock) by the one batch writing the folder: pid, host, start
    DIR/results/part-*.parquet  one row per completed run: configuration columns + metrics
    DIR/failures/part-*.parquet one row per failed attempt: configuration, error, traceback

Every part is written to a temporary file in the same folder and moved into place with
``os.replace`` (atomic on POSIX), so a killed batch leaves whole parts or none, never a
half-written one; readers ignore the temporary files. Rows are buffered and flushed as
one part every ``flush_rows`` rows or ``flush_s`` seconds (and at the end), so a kill
loses at most the last few seconds of runs, which ``--resume`` computes again.
:func:`completed_ids` is what ``--resume`` skips; :func:`read_results` drops duplicate
run ids (keeps the first), which a batch killed between writing a part and ending could make.
:func:`folder_lock` keeps a second batch out of a folder while one runs there.
"""

from __future__ import annotations

import contextlib
import json
import os
import socket
import tempfile
import time
import uuid
from pathlib import Path

from vehiclemag.errors import InputError

RESULTS = "results"
FAILURES = "failures"
FAILURE_COLUMNS = ("error_type", "error", "traceback", "elapsed_s", "worker", "finished_at")


def _write_table(table, folder: Path) -> Path:
    import pyarrow.parquet as pq

    folder.mkdir(parents=True, exist_ok=True)
    name = f"part-{time.strftime('%Y%m%dT%H%M%S')}-{uuid.uuid4().hex[:12]}.parquet"
    fd, tmp = tempfile.mkstemp(dir=folder, prefix=".tmp-", suffix=".parquet")
    os.close(fd)
    try:
        pq.write_table(table, tmp)
        with open(tmp, "rb") as fh:
            os.fsync(fh.fileno())
        os.replace(tmp, folder / name)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return folder / name


def _table(rows: list[dict], columns: list[str]):
    import pyarrow as pa

    return pa.Table.from_pylist([{c: r.get(c) for c in columns} for r in rows])


class ResultStore:
    """Appends result and failure rows to ``DIR`` in atomic parts."""

    def __init__(self, out_dir, columns: list[str], failure_columns: list[str], *,
                 flush_rows: int = 64, flush_s: float = 10.0):
        self.dir = Path(out_dir)
        self.columns = list(columns)
        self.failure_columns = list(failure_columns)
        self.flush_rows = flush_rows
        self.flush_s = flush_s
        self._rows: list[dict] = []
        self._failures: list[dict] = []
        self._last = time.monotonic()
        (self.dir / RESULTS).mkdir(parents=True, exist_ok=True)
        (self.dir / FAILURES).mkdir(parents=True, exist_ok=True)

    def add(self, row: dict) -> None:
        self._rows.append(row)
        self._maybe_flush()

    def add_failure(self, record: dict) -> None:
        self._failures.append(record)
        self._maybe_flush()

    def _maybe_flush(self):
        if (len(self._rows) + len(self._failures) >= self.flush_rows
                or time.monotonic() - self._last >= self.flush_s):
            self.flush()

    def flush(self) -> None:
        if self._rows:
            _write_table(_table(self._rows, self.columns), self.dir / RESULTS)
            self._rows = []
        if self._failures:
            _write_table(_table(self._failures, self.failure_columns), self.dir / FAILURES)
            self._failures = []
        self._last = time.monotonic()


def _parts(folder: Path) -> list[Path]:
    return sorted(p for p in folder.glob("part-*.parquet") if p.is_file())


def _read(folder: Path):
    import pyarrow as pa
    import pyarrow.parquet as pq

    parts = _parts(folder)
    if not parts:
        return None
    return pa.concat_tables([pq.read_table(p) for p in parts], promote_options="default")


def completed_ids(out_dir) -> set[str]:
    """Run ids with a result row in ``DIR/results`` (what ``--resume`` skips)."""
    import pyarrow.parquet as pq

    ids: set[str] = set()
    for p in _parts(Path(out_dir) / RESULTS):
        ids.update(pq.read_table(p, columns=["run_id"]).column("run_id").to_pylist())
    return ids


def read_results(out_dir):
    """All result rows as a ``pyarrow.Table``, each run id once (the first written), or None."""
    t = _read(Path(out_dir) / RESULTS)
    if t is None:
        return None
    first = {}
    for i, rid in enumerate(t.column("run_id").to_pylist()):
        first.setdefault(rid, i)
    return t if len(first) == t.num_rows else t.take(sorted(first.values()))


def read_failures(out_dir):
    """All failure records (every attempt) as a ``pyarrow.Table``, or None."""
    return _read(Path(out_dir) / FAILURES)


LOCK = ".lock"


@contextlib.contextmanager
def folder_lock(out_dir):
    """Hold ``DIR/.lock`` (an exclusive ``flock``) for the duration; InputError naming the
    batch that holds it when another process does. The OS drops the lock when its holder
    dies, however it dies, so a killed batch never leaves the folder locked."""
    import fcntl

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    fh = open(out / LOCK, "a+")
    try:
        try:
            fcntl.flock(fh.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            fh.seek(0)
            holder = fh.read().strip() or "another process"
            raise InputError(f"--out {out}: another batch is writing this folder ({holder}); wait for it "
                             "to end, or give another folder") from None
        fh.seek(0)
        fh.truncate()
        fh.write(f"pid {os.getpid()} on {socket.gethostname()}, since "
                 f"{time.strftime('%Y-%m-%d %H:%M:%S', time.localtime())}\n")
        fh.flush()
        yield
    finally:
        fh.close()  # releases the lock


def write_manifest(out_dir, manifest: dict) -> None:
    """``DIR/batch.json``, atomically."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=out, prefix=".tmp-", suffix=".json")
    with os.fdopen(fd, "w") as fh:
        json.dump(manifest, fh, indent=1, sort_keys=True)
    os.replace(tmp, out / "batch.json")


def read_manifest(out_dir) -> dict:
    p = Path(out_dir) / "batch.json"
    return json.loads(p.read_text()) if p.is_file() else {}

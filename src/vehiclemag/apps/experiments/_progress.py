"""A progress line on stderr and a parallel map that drives it (no dependencies).

``Progress`` redraws one line (``label  [#####.....]  12/40  8 s``) at most every
0.2 s when stderr is a terminal, and prints a line per 10 % otherwise (logs, CI);
``quiet=True`` prints nothing. ``parallel_map`` runs a picklable function over items
in a process pool of ``workers`` (1: in this process), in order; on Linux the pool
forks, so module-level state prepared before the call is shared without pickling.
"""

from __future__ import annotations

import sys
import time


class Progress:
    def __init__(self, label: str, total: int, *, quiet: bool = False, stream=None):
        self.label = label
        self.total = max(int(total), 1)
        self.done = 0
        self.quiet = quiet
        self.stream = stream or sys.stderr
        self.t0 = time.perf_counter()
        self._last = 0.0
        self._last_decile = -1
        self._tty = bool(getattr(self.stream, "isatty", lambda: False)())
        self._draw(force=True)

    def _draw(self, force=False):
        if self.quiet:
            return
        now = time.perf_counter()
        el = now - self.t0
        if self._tty:
            if not force and now - self._last < 0.2 and self.done < self.total:
                return
            width = 24
            k = int(width * self.done / self.total)
            self.stream.write(f"\r{self.label:<28} [{'#' * k}{'.' * (width - k)}] "
                              f"{self.done}/{self.total}  {el:5.0f} s")
            self.stream.flush()
        else:
            decile = int(10 * self.done / self.total)
            if decile != self._last_decile:
                self._last_decile = decile
                self.stream.write(f"{self.label}: {self.done}/{self.total} ({el:.0f} s)\n")
                self.stream.flush()
        self._last = now

    def update(self, n: int = 1):
        self.done = min(self.total, self.done + n)
        self._draw()

    def close(self):
        self.done = self.total
        self._draw(force=True)
        if self._tty and not self.quiet:
            self.stream.write("\n")
            self.stream.flush()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False


def parallel_map(fn, items, *, workers: int = 1, label: str = "", quiet: bool = False) -> list:
    """``[fn(item) for item in items]``, in a pool of ``workers`` processes when > 1, with progress."""
    items = list(items)
    out = [None] * len(items)
    with Progress(label or getattr(fn, "__name__", "working"), len(items), quiet=quiet) as bar:
        if workers <= 1 or len(items) <= 1:
            for i, item in enumerate(items):
                out[i] = fn(item)
                bar.update()
            return out
        import multiprocessing
        from concurrent.futures import ProcessPoolExecutor, as_completed

        # fork: workers inherit what the experiment prepared (solved vehicles, the drive) for free
        ctx = multiprocessing.get_context("fork") if "fork" in multiprocessing.get_all_start_methods() else None
        with ProcessPoolExecutor(max_workers=workers, mp_context=ctx) as pool:
            futures = {pool.submit(fn, item): i for i, item in enumerate(items)}
            for fut in as_completed(futures):
                out[futures[fut]] = fut.result()
                bar.update()
    return out

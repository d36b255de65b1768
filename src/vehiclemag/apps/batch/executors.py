"""Where the runs execute, behind one interface: a local process pool (default) or Dask.

``Executor.map_unordered(fn, items)`` yields ``(index, result)`` as results complete.
``fn`` is a module-level function (it is pickled by reference) that does not raise for
a failing item (:func:`vehiclemag.apps.batch.runs.execute` returns failures as data); what
can still go wrong is the infrastructure (a worker process killed or crashing), which
the executors report as :class:`WorkerLost` results for the items it took down.

* :class:`LocalExecutor` — ``concurrent.futures.ProcessPoolExecutor`` with the *spawn*
  start method (no fork of a parent that may hold libsumo, threads or open files) and
  ``max_tasks_per_child``: libsumo is process-global, so each worker process runs one
  simulation at a time and is replaced after a number of runs. A broken pool (a worker
  killed by the OS) is rebuilt, and the items that were in flight are retried one at a time;
  one that kills its worker while running alone is given up as :class:`WorkerLost`.
  A worker whose batch was killed exits within a second (it watches its parent).
* :class:`DaskExecutor` — ``dask.distributed``: a scheduler address (a cluster) or a
  local cluster of N single-threaded worker processes. This module is the only place
  dask is imported, lazily; it is the optional extra ``vehiclemag[dask]``.
"""

from __future__ import annotations

import abc
import multiprocessing
import os
import threading
import time
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass

from vehiclemag.errors import InputError


@dataclass(frozen=True)
class WorkerLost:
    """The worker process running an item died (killed, crashed) before returning."""

    message: str


class Executor(abc.ABC):
    """Runs ``fn(item)`` for many items on some workers."""

    name: str = ""
    n_workers: int = 1

    @abc.abstractmethod
    def map_unordered(self, fn, items):
        """Yield ``(index, fn(items[index]))`` (or ``(index, WorkerLost)``) as they complete."""

    def close(self) -> None:
        pass

    def describe(self) -> dict:
        return {"executor": self.name, "workers": self.n_workers}

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False


#: Worker processes run one item each: one BLAS/OpenMP thread per process (as Dask's nanny does,
#: ``distributed.nanny.pre-spawn-environ``), so N workers use N cores, not N x cores.
SINGLE_THREAD_ENV = {"OMP_NUM_THREADS": "1", "OPENBLAS_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}


#: How often a worker checks that the batch that started it is still there [s].
PARENT_POLL_S = 1.0


def _exit_when_orphaned(parent_pid: int, poll_s: float) -> None:
    # A killed batch (SIGKILL, OOM killer) cannot stop its pool; its workers are re-parented
    # (getppid changes) and would compute runs nobody stores. Portable, unlike PR_SET_PDEATHSIG.
    while True:
        time.sleep(poll_s)
        if os.getppid() != parent_pid:
            os._exit(1)


def _worker_init():
    # runs in the fresh (spawned) worker before any task, i.e. before numpy is imported there
    for k, v in SINGLE_THREAD_ENV.items():
        os.environ.setdefault(k, v)
    threading.Thread(target=_exit_when_orphaned, args=(os.getppid(), PARENT_POLL_S), daemon=True,
                     name="vehiclemag-orphan-watch").start()


class LocalExecutor(Executor):
    """A process pool on this machine: ``workers`` processes (default: the CPU count)."""

    name = "process-pool"

    def __init__(self, workers: int | None = None, *, max_tasks_per_child: int = 50, max_in_flight: int | None = None):
        n = workers if workers is not None else (os.cpu_count() or 1)
        if n < 1:
            raise InputError(f"--workers {n}: expected >= 1")
        self.n_workers = int(n)
        self.max_tasks_per_child = int(max_tasks_per_child)
        self.max_in_flight = max_in_flight or 4 * self.n_workers
        self._pool = None

    def _new_pool(self):
        return ProcessPoolExecutor(max_workers=self.n_workers, mp_context=multiprocessing.get_context("spawn"),
                                   max_tasks_per_child=self.max_tasks_per_child, initializer=_worker_init)

    def map_unordered(self, fn, items):
        items = list(items)
        todo = list(range(len(items)))[::-1]  # a stack: pop() gives items in order
        suspects: list[int] = []  # in flight when a worker died: retried one at a time
        alone = False  # the one running item is a suspect running by itself
        if self._pool is None:  # kept between calls: the workers keep their imports and caches
            self._pool = self._new_pool()
        running = {}
        while todo or suspects or running:
            source = suspects if suspects else todo
            try:
                if suspects:
                    if not running:  # drain first, then run a suspect alone
                        i = suspects.pop()
                        running[self._pool.submit(fn, items[i])] = i
                        alone = True
                else:
                    while todo and len(running) < self.max_in_flight:
                        i = todo.pop()
                        running[self._pool.submit(fn, items[i])] = i
            except BrokenProcessPool:
                source.append(i)
            lost = []
            if running:
                done, _ = wait(running, return_when=FIRST_COMPLETED)
                for fut in done:
                    i = running.pop(fut)
                    try:
                        result = fut.result()
                    except BrokenProcessPool:
                        lost.append(i)
                        continue
                    alone = False
                    yield i, result
            if lost or self._broken():
                # every item still in flight died with the pool: rebuild it
                lost += list(running.values())
                running.clear()
                self._pool.shutdown(wait=False, cancel_futures=True)
                self._pool = self._new_pool()
                if alone:  # it ran by itself: it killed its worker
                    for i in lost:
                        yield i, WorkerLost("the worker process died while running this item (killed by the "
                                            "OS, out of memory, or a crash in native code)")
                else:
                    suspects.extend(sorted(set(lost), reverse=True))
                alone = False

    def _broken(self) -> bool:
        return bool(getattr(self._pool, "_broken", False))

    def close(self) -> None:
        if self._pool is not None:
            self._pool.shutdown(wait=True, cancel_futures=True)
            self._pool = None


class DaskExecutor(Executor):
    """Dask distributed: ``scheduler="tcp://host:8786"`` or ``local_workers=N`` (a LocalCluster).

    A local cluster has N worker processes with one thread each (libsumo is process-global;
    :mod:`vehiclemag.apps.batch.runs` also serialises SUMO within a process, so multi-threaded
    workers of a real cluster are safe). Workers must import ``vehiclemag`` and, to share the
    vehicle solves, see the same ``$VEHICLEMAG_CACHE`` folder (a shared file system).
    """

    name = "dask"

    def __init__(self, *, scheduler: str | None = None, local_workers: int | None = None):
        if (scheduler is None) == (local_workers is None):
            raise InputError("DaskExecutor: give a scheduler address or a number of local workers")
        try:
            from dask.distributed import Client, LocalCluster
        except ImportError:
            raise InputError("the Dask executor needs dask[distributed]: pip install 'vehiclemag[dask]'") from None
        self._cluster = None
        if scheduler is not None:
            try:
                self._client = Client(scheduler, timeout="20s")
            except (OSError, TimeoutError) as err:
                raise InputError(f"--scheduler {scheduler}: cannot connect ({err})") from None
            self.n_workers = max(1, sum(w.get("nthreads", 1) for w in
                                        self._client.scheduler_info().get("workers", {}).values()))
            self.name = f"dask {scheduler}"
        else:
            if local_workers < 1:
                raise InputError(f"--dask-local {local_workers}: expected >= 1")
            self._cluster = LocalCluster(n_workers=int(local_workers), threads_per_worker=1, processes=True,
                                         dashboard_address=None)
            self._client = Client(self._cluster)
            self.n_workers = int(local_workers)
            self.name = "dask-local"

    def map_unordered(self, fn, items):
        from dask.distributed import as_completed

        items = list(items)
        futures = {}
        for i, item in enumerate(items):
            key = f"vehiclemag-{getattr(item, 'run_id', i)}-{i}"
            futures[self._client.submit(fn, item, key=key, pure=False)] = i
        for fut in as_completed(futures):
            i = futures[fut]
            try:
                result = fut.result()
            except Exception as err:  # KilledWorker, CancelledError, ...
                result = WorkerLost(f"{type(err).__name__}: {err}")
            fut.release()
            yield i, result

    def close(self) -> None:
        if getattr(self, "_client", None) is not None:
            self._client.close()
            self._client = None
        if self._cluster is not None:
            self._cluster.close()
            self._cluster = None


def make_executor(*, workers: int | None = None, scheduler: str | None = None,
                  dask_local: int | None = None) -> Executor:
    """The executor the CLI flags ask for (at most one of them; default a local process pool)."""
    given = [x is not None for x in (workers, scheduler, dask_local)]
    if sum(given) > 1:
        raise InputError("give at most one of --workers, --scheduler, --dask-local")
    if scheduler is not None:
        return DaskExecutor(scheduler=scheduler)
    if dask_local is not None:
        return DaskExecutor(local_workers=dask_local)
    return LocalExecutor(workers)

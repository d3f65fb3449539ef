"""Where parallel jobs run: the one place that makes executors for the experiments and the tuner.

Every job function is a pure, picklable top-level function of its job, so results are identical whatever runs
them. :func:`open_executor` gives one of

* :class:`SerialExecutor` -- each call runs at once in this process (``workers=1``);
* a local ``ProcessPoolExecutor`` with the ``spawn`` start method (the caller may hold threads: a dask client,
  progress bars; forking a threaded process can deadlock);
* a dask.distributed cluster's executor (``scheduler="tcp://host:8786"``), always with ``pure=False``: a
  resubmitted job gets a new key (dask would otherwise hand back a cached failure), and no two jobs are merged
  behind the caller's back (the experiments de-duplicate by cell key themselves).

On top of it, :class:`cpgwalk.experiments.runner.Runner` adds the cell cache and a budget, and
:class:`optimize.executors.EvalPool` adds retries. Batches of rollouts (:func:`cpgwalk.sim.batch.map_jobs`) take
any executor made here (``executor=``); without one they use a shared local pool that lives for the process.
"""

from __future__ import annotations

import multiprocessing
from concurrent.futures import Executor, Future, ProcessPoolExecutor
from dataclasses import dataclass
from typing import Any, Callable

from .sim.batch import default_workers

__all__ = ["SerialExecutor", "ExecutorHandle", "open_executor", "default_workers"]


class SerialExecutor(Executor):
    """Runs each submitted call immediately in this process (``--workers 1``).

    An exception is delivered through the future (and retried like any); a call that ends the process
    (``os._exit``) ends the caller too -- use a pool to be protected from that."""

    def submit(self, fn: Callable, /, *args: Any, **kwargs: Any) -> Future:
        f: Future = Future()
        try:
            f.set_result(fn(*args, **kwargs))
        except BaseException as exc:  # noqa: BLE001 - delivered through the future like any executor
            f.set_exception(exc)
        return f


@dataclass
class ExecutorHandle:
    """How to build the executor (again, after a local pool broke), how to release it, and what it is."""

    factory: Callable[[], Executor]
    description: str
    serial: bool = False
    close: Callable[[], None] | None = None  # e.g. closes the dask client


def open_executor(workers: int | None = None, scheduler: str | None = None) -> ExecutorHandle:
    """The executor for ``workers`` local processes (default: all cores; 1: this process) or, with
    ``scheduler``, for a dask.distributed cluster (``workers`` is then ignored)."""
    if scheduler:
        try:
            from distributed import Client
        except ImportError as exc:  # pragma: no cover - a core dependency
            raise RuntimeError("--scheduler needs dask.distributed: pip install 'dask[distributed]'") from exc
        client = Client(scheduler, set_as_default=False)
        n = len(client.scheduler_info().get("workers", {}))
        return ExecutorHandle(lambda: client.get_executor(pure=False), f"dask scheduler {scheduler} ({n} workers)",
                              close=client.close)
    workers = workers or default_workers()
    if workers < 1:
        raise ValueError(f"workers = {workers}: must be >= 1")
    if workers == 1:
        return ExecutorHandle(SerialExecutor, "serial (this process)", serial=True)
    ctx = multiprocessing.get_context("spawn")
    return ExecutorHandle(lambda: ProcessPoolExecutor(max_workers=workers, mp_context=ctx),
                          f"process pool ({workers} workers)")

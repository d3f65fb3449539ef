"""Where parallel jobs run: the executors of the experiments and the tuner (local ones from :mod:`cpgwalk.pools`).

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
any executor made here (``executor=``); without one they use :func:`cpgwalk.pools.shared_pool`, a local pool
of the same module that lives for the process.
"""

from __future__ import annotations

from concurrent.futures import Executor
from dataclasses import dataclass
from typing import Callable

from .pools import SerialExecutor, default_workers, local_pool

__all__ = ["SerialExecutor", "ExecutorHandle", "open_executor", "default_workers"]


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
    from .sim.warm import compile_core

    if scheduler:
        try:
            from distributed import Client
        except ImportError as exc:  # pragma: no cover - a core dependency
            raise RuntimeError("--scheduler needs dask.distributed: pip install 'dask[distributed]'") from exc
        compile_core()  # workers on this machine then only read numba's cache (cpgwalk.sim.warm)
        client = Client(scheduler, set_as_default=False)
        n = len(client.scheduler_info().get("workers", {}))
        return ExecutorHandle(lambda: client.get_executor(pure=False), f"dask scheduler {scheduler} ({n} workers)",
                              close=client.close)
    workers = workers or default_workers()
    if workers < 1:
        raise ValueError(f"workers = {workers}: must be >= 1")
    if workers == 1:
        return ExecutorHandle(SerialExecutor, "serial (this process)", serial=True)
    compile_core()
    return ExecutorHandle(lambda: local_pool(workers, "spawn"), f"process pool ({workers} workers)")

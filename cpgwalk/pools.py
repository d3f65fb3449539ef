"""Local executors: the one place that builds process pools (and the in-process executor) for every client.

* :func:`default_workers` -- the cores this process may use (the default worker count everywhere);
* :class:`SerialExecutor` -- each call runs at once in this process (``workers=1``);
* :func:`local_pool` -- a ``ProcessPoolExecutor`` of ``workers`` processes with a chosen start method;
* :func:`shared_pool` -- a :func:`local_pool` kept alive between batches (:func:`cpgwalk.sim.batch.map_jobs`).

:func:`cpgwalk.executors.open_executor` builds on these for the experiments and the tuner and adds
dask.distributed; this module imports no dask, so the model layer (``cpgwalk.sim``) can use it.
"""

from __future__ import annotations

import atexit
import multiprocessing
import os
import signal
from concurrent.futures import Executor, Future, ProcessPoolExecutor
from typing import Any, Callable

__all__ = ["SerialExecutor", "default_workers", "local_pool", "shared_pool", "shutdown_pools"]


def default_workers() -> int:
    """Cores this process may use (the default worker count of batches, the tuner and the experiments)."""
    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)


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


def _worker_init() -> None:
    """Worker initializer.

    * Ctrl-C reaches the whole foreground process group, but only the parent handles it (it cancels what has
      not started, lets the running evaluations end and shuts the pool down). A worker that took it too printed
      a KeyboardInterrupt traceback per process, from inside the pool's queue.
    * A worker whose parent is gone (``kill -9``, or a wrapper that killed it) exits within a second, instead of
      waiting on the pool's queue for ever (it no longer dies of the Ctrl-C it ignores).
    """
    import threading
    import time

    signal.signal(signal.SIGINT, signal.SIG_IGN)
    parent = os.getppid()

    def _watch() -> None:
        while os.getppid() == parent:
            time.sleep(0.5)
        os._exit(1)

    threading.Thread(target=_watch, name="cpgwalk-parent-watch", daemon=True).start()


def local_pool(workers: int, start_method: str | None = None) -> ProcessPoolExecutor:
    """A process pool of ``workers`` processes (which leave Ctrl-C to the parent).

    Parameters
    ----------
    workers : int, >= 1
    start_method : {None, "spawn", "fork", "forkserver"}
        None: the platform default (fork on Linux: the cheapest start, used by the shared batch pool of a
        process that holds no threads); "spawn" where the caller may hold threads (a dask client, progress
        bars), since forking a threaded process can deadlock.
    """
    if workers < 1:
        raise ValueError(f"workers = {workers}: must be >= 1")
    ctx = multiprocessing.get_context(start_method) if start_method else None
    return ProcessPoolExecutor(max_workers=workers, mp_context=ctx, initializer=_worker_init)


_POOLS: dict[int, ProcessPoolExecutor] = {}
"""Process pools kept between batches, by worker count (see :func:`shared_pool`)."""


def shared_pool(workers: int) -> ProcessPoolExecutor:
    """A :func:`local_pool` of ``workers`` kept alive between batches (shut down at interpreter exit).

    Starting a pool costs each worker a fresh import of the package and a load of the compiled core from numba's
    cache: measured 3.9 s for a batch of two 0.5 s rollouts on a fresh 2-worker pool on this machine, against
    0.2 s for one such rollout in-process (issue 9). Reusing the pool pays that once per process, not per batch.
    """
    ex = _POOLS.get(workers)
    if ex is None:
        ex = _POOLS[workers] = local_pool(workers)
    return ex


def drop_shared_pool(workers: int) -> None:
    """Forget the shared pool of ``workers`` (after it broke), so that the next call starts a fresh one."""
    _POOLS.pop(workers, None)


def shutdown_pools() -> None:
    """Shut down the pools of :func:`shared_pool` (also run at interpreter exit)."""
    while _POOLS:
        _, ex = _POOLS.popitem()
        ex.shutdown(wait=True, cancel_futures=True)


atexit.register(shutdown_pools)

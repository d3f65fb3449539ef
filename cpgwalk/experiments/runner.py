"""Parallel execution of experiment jobs with the cell cache (one executor for a whole run).

:class:`Runner` maps a picklable top-level function over jobs on a :class:`concurrent.futures.Executor`: a
local process pool (``spawn``; default all cores) or a dask cluster, both from
:func:`cpgwalk.executors.open_executor`, or, with one worker, the current process. :meth:`Runner.map_cached`
stores each finished cell in the :class:`~cpgwalk.experiments.cache.CellCache` the moment it finishes, skips
cells the cache holds and can stop after a budget of new cells (``max_new``), which is how a long sweep is run
in chunks.

Results are independent of the executor: every job is a pure function of its inputs, and fresh results are
returned in their stored (JSON round-tripped) form, exactly as a later run reads them from the cache.
"""

from __future__ import annotations

from concurrent.futures import Executor, Future, as_completed
from dataclasses import dataclass, field
from typing import Any, Callable, Sequence

from ..executors import open_executor
from ..pools import default_workers
from .cache import CellCache

__all__ = ["Runner", "MapStats", "default_workers"]


@dataclass
class MapStats:
    """Counts of one :meth:`Runner.map_cached` call."""

    total: int = 0
    cached: int = 0
    computed: int = 0
    pending: int = 0  # not computed because the budget of new cells ran out
    computed_keys: list[str] = field(default_factory=list)

    def add(self, other: "MapStats") -> None:
        self.total += other.total
        self.cached += other.cached
        self.computed += other.computed
        self.pending += other.pending
        self.computed_keys += other.computed_keys


class Runner:
    """Where jobs run.

    Parameters
    ----------
    workers : int, optional
        Local worker processes (default: all cores). 1 runs every job in this process.
    scheduler : str, optional
        Address of a dask.distributed scheduler (``tcp://host:8786``); overrides ``workers``.
    executor : Executor, optional
        Use this executor (not shut down by :meth:`close`).
    progress : bool
        Show a tqdm bar per map.
    max_new : int, optional
        Budget of new cells over the runner's life (``None``: unlimited); see :meth:`map_cached`.
    """

    def __init__(self, workers: int | None = None, scheduler: str | None = None, executor: Executor | None = None,
                 progress: bool = False, max_new: int | None = None):
        if workers is not None and workers < 1:
            raise ValueError(f"workers = {workers}: must be >= 1")
        if max_new is not None and max_new < 0:
            raise ValueError(f"max_new = {max_new}: must be >= 0")
        self.workers = workers or default_workers()
        self.scheduler = scheduler
        self.progress = progress
        self.remaining = max_new
        self._executor = executor
        self._own = executor is None
        self._client = None
        self.stats = MapStats()

    # ------------------------------------------------------------------ executor
    @property
    def serial(self) -> bool:
        return self._executor is None and self.scheduler is None and self.workers <= 1

    def executor(self) -> Executor | None:
        """The executor (created on first use); None when jobs run in this process."""
        if self._executor is not None or self.serial:
            return self._executor
        handle = open_executor(self.workers, self.scheduler)  # spawn pool or dask (pure=False)
        self._client = handle.close
        self._executor = handle.factory()
        return self._executor

    def close(self, cancel: bool = False) -> None:
        """Shut down an executor this runner created (and its dask client)."""
        if self._executor is not None and self._own:
            try:
                self._executor.shutdown(wait=not cancel, cancel_futures=cancel)
            except TypeError:  # executors without cancel_futures
                self._executor.shutdown(wait=not cancel)
            self._executor = None
        if self._client is not None:
            self._client()
            self._client = None

    def __enter__(self) -> "Runner":
        return self

    def __exit__(self, exc_type, exc, tb) -> None:
        self.close(cancel=exc_type is not None)

    # ------------------------------------------------------------------ mapping
    def _bar(self, total: int, desc: str):
        if not self.progress or total == 0:
            return None
        from ..progress import bar

        return bar(total=total, desc=desc)

    def _run(self, fn: Callable[[Any], Any], jobs: Sequence[Any], on_done: Callable[[int, Any], None],
             desc: str) -> None:
        bar = self._bar(len(jobs), desc)
        try:
            ex = self.executor()
            if ex is None:
                for i, job in enumerate(jobs):
                    on_done(i, fn(job))
                    if bar is not None:
                        bar.update(1)
                return
            futs: dict[Future, int] = {ex.submit(fn, job): i for i, job in enumerate(jobs)}
            try:
                for f in as_completed(futs):
                    on_done(futs[f], f.result())
                    if bar is not None:
                        bar.update(1)
            except BaseException:
                for f in futs:
                    f.cancel()
                raise
        finally:
            if bar is not None:
                bar.close()

    def map(self, fn: Callable[[Any], Any], jobs: Sequence[Any], desc: str = "jobs") -> list[Any]:
        """``[fn(j) for j in jobs]`` on the executor, in job order (no cache, no budget)."""
        out: list[Any] = [None] * len(jobs)

        def done(i: int, r: Any) -> None:
            out[i] = r

        self._run(fn, list(jobs), done, desc)
        return out

    def map_cached(self, fn: Callable[[Any], dict], jobs: Sequence[Any], keys: Sequence[str], cache: CellCache,
                   kind: str = "", desc: str = "cells") -> tuple[list[dict | None], MapStats]:
        """Results of ``fn`` over ``jobs``, taken from ``cache`` where present, else computed and stored.

        Each computed result is appended to the cache as soon as it finishes. With a budget (``max_new``), at
        most that many new cells are computed over the runner's life; the others are returned as ``None`` and
        counted in ``stats.pending``. Duplicate keys are computed once.

        Returns
        -------
        (results, stats) : results in job order (a dict per cell, ``None`` if pending).
        """
        if len(jobs) != len(keys):
            raise ValueError("jobs and keys must have the same length")
        stats = MapStats(total=len(jobs))
        todo: dict[str, int] = {}
        for i, k in enumerate(keys):
            if k in cache:
                stats.cached += 1
            elif k not in todo:
                todo[k] = i
        order = list(todo.items())
        if self.remaining is not None:
            allowed = min(self.remaining, len(order))
            order = order[:allowed]
            self.remaining -= allowed
        todo_keys = [k for k, _ in order]

        def done(j: int, result: dict) -> None:
            cache.put(todo_keys[j], result, kind)
            stats.computed_keys.append(todo_keys[j])

        self._run(fn, [jobs[i] for _, i in order], done, desc)
        stats.computed = len(stats.computed_keys)
        results = [cache.get(k) for k in keys]
        stats.pending = sum(r is None for r in results)
        self.stats.add(stats)
        return results, stats

"""Where evaluations run: in-process, a local process pool, or a dask.distributed cluster; with retries.

:class:`EvalPool` maps a picklable top-level function over jobs on a :class:`concurrent.futures.Executor`
and survives failing workers:

* An exception raised *by the executor* for one job (a dask ``KilledWorker``, a lost connection, an exception
  escaping the function) counts as an attempt; the job is resubmitted up to ``retries`` times, then reported
  as failed (the tuner gives it the penalty cost and logs it).
* A worker process that dies in a local pool breaks the whole ``ProcessPoolExecutor`` (every pending job
  fails with ``BrokenProcessPool`` and the culprit is unknown). The pool is then rebuilt and the affected jobs
  are resubmitted one at a time, so a second break is attributed to the job that caused it; the ambiguous
  first break is not counted against any job.

Dask itself reschedules a task whose worker died (up to ``distributed.scheduler.allowed-failures``) before
it reports ``KilledWorker``; that retry is invisible here.

The executor itself comes from :func:`cpgwalk.executors.open_executor` (serial, a local ``spawn`` pool, or
dask with ``pure=False``), the one executor factory of the experiments and the tuner.
"""

from __future__ import annotations

import traceback
from concurrent.futures import Executor, Future, as_completed
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass
from typing import Any, Callable, Sequence

from cpgwalk.executors import SerialExecutor, open_executor

__all__ = ["EvalPool", "Outcome", "SerialExecutor", "open_pool"]


@dataclass
class Outcome:
    """The result of one job: ``value`` (None if failed), the number of ``attempts`` and the last ``error``."""

    value: Any
    attempts: int
    error: str = ""

    @property
    def failed(self) -> bool:
        return self.value is None

    @property
    def retried(self) -> bool:
        return self.attempts > 1


def _describe(exc: BaseException) -> str:
    return "".join(traceback.format_exception_only(type(exc), exc)).strip()


class EvalPool:
    """An executor plus the retry policy (see the module docstring).

    Parameters
    ----------
    factory : callable
        Builds a fresh executor (called again after a local pool broke).
    retries : int
        Resubmissions allowed per job after its first failed attempt.
    close : callable, optional
        Called once by :meth:`close` after the executor is shut down (e.g. closes a dask client).
    description : str
        For the log, e.g. ``process pool (2 workers)``.
    """

    def __init__(self, factory: Callable[[], Executor], retries: int = 2, close: Callable[[], None] | None = None,
                 description: str = ""):
        self._factory = factory
        self.retries = retries
        self._close = close
        self.description = description
        self.executor = factory()
        self.rebuilds = 0

    def _rebuild(self) -> None:
        try:
            self.executor.shutdown(wait=False)
        except Exception:  # noqa: BLE001 - a broken pool may fail to shut down cleanly
            pass
        self.executor = self._factory()
        self.rebuilds += 1

    def _submit(self, fn: Callable[[Any], Any], job: Any) -> Future:
        try:
            return self.executor.submit(fn, job)
        except BrokenProcessPool:  # a worker died while the pool was idle (e.g. killed between generations)
            self._rebuild()
            return self.executor.submit(fn, job)

    def map(self, fn: Callable[[Any], Any], jobs: Sequence[Any]) -> list[Outcome]:
        """``fn(job)`` for every job, in job order, with retries; never raises for a failed job.

        ``fn`` must not return None (None marks a failed job). ``Outcome.attempts`` counts every submission of
        the job (so a job re-run after a pool break shows 2); the retry limit counts only the failures that can
        be blamed on the job.
        """
        n = len(jobs)
        values: list[Any] = [None] * n
        attempts = [0] * n
        strikes = [0] * n
        errors = [""] * n
        todo = list(range(n))
        isolate = False
        while todo:
            batches = [[i] for i in todo] if isolate else [todo]
            again: list[int] = []
            for batch in batches:
                futs = {self._submit(fn, jobs[i]): i for i in batch}
                broke = False
                for f in as_completed(futs):
                    i = futs[f]
                    attempts[i] += 1
                    try:
                        values[i] = f.result()
                        errors[i] = ""
                        continue
                    except BrokenProcessPool as exc:
                        broke = True
                        strikes[i] += 1 if isolate else 0  # alone in the pool: this job killed its worker
                        errors[i] = _describe(exc)
                    except Exception as exc:  # noqa: BLE001 - any executor-side failure is retried
                        strikes[i] += 1
                        errors[i] = _describe(exc)
                    again.append(i)
                if broke:
                    self._rebuild()
                    isolate = True
            todo = [i for i in again if strikes[i] <= self.retries]
        return [Outcome(values[i], attempts[i], errors[i] if values[i] is None else "") for i in range(n)]

    def close(self, cancel: bool = False) -> None:
        """Shut the executor down; ``cancel`` drops the evaluations not yet started (on an interrupt)."""
        try:
            try:
                self.executor.shutdown(wait=True, cancel_futures=cancel)
            except TypeError:  # dask's ClientExecutor has no cancel_futures
                self.executor.shutdown(wait=True)
        finally:
            if self._close is not None:
                self._close()

    def __enter__(self) -> "EvalPool":
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close(cancel=exc[0] is not None)


def open_pool(workers: int | None = None, scheduler: str | None = None, retries: int = 2) -> EvalPool:
    """The evaluation pool for the command line.

    Parameters
    ----------
    workers : int, optional
        Local worker processes (default: all cores); 1 runs in this process. Ignored with ``scheduler``.
    scheduler : str, optional
        Address of a dask.distributed scheduler (``tcp://host:8786``): evaluate on that cluster.
    retries : int
        See :class:`EvalPool`.
    """
    h = open_executor(workers, scheduler)
    return EvalPool(h.factory, retries, close=h.close, description=h.description)

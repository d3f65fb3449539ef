"""A batch of independent rollouts on any ``concurrent.futures.Executor`` (process pool by default).

Each job carries its own config (parameters, perturbations, seed-derived noise already applied); jobs are
pure functions of their inputs, so results are identical serially, in a process pool or on dask.
"""

from __future__ import annotations

import atexit
import os
from concurrent.futures import Executor, ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass, field
from typing import Any, Callable, Iterable, Sequence

from ..config import Config


@dataclass(frozen=True)
class RolloutJob:
    """One rollout: a config, a duration [s] (default: ``scenario.duration_s``) and optional residual."""

    config: Config
    seconds: float | None = None
    residual: tuple[float, ...] | None = None
    tag: Any = None
    keep_trajectory: bool = False
    extra: dict = field(default_factory=dict)


def run_job(job: RolloutJob) -> dict:
    """Run one job in the current process; returns ``{"tag", "summary", "trajectory"?}``."""
    from ..measures import summarize
    from .simulator import Simulator

    sim = Simulator(job.config)
    traj = sim.rollout(job.seconds, residual=None if job.residual is None else list(job.residual))
    out = {"tag": job.tag, "summary": summarize(traj, **job.extra)}
    if job.keep_trajectory:
        out["trajectory"] = traj
    return out


def default_workers() -> int:
    """Cores this process may use (the default worker count of batches, the tuner and the experiments)."""
    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)


_POOLS: dict[int, ProcessPoolExecutor] = {}
"""Process pools kept between :func:`map_jobs` calls, by worker count (see :func:`shared_pool`)."""


def shared_pool(workers: int) -> ProcessPoolExecutor:
    """A process pool of ``workers`` kept alive between batches (shut down at interpreter exit).

    Starting a pool costs each worker a fresh import of the package and a load of the compiled core from numba's
    cache: measured 3.9 s for a batch of two 0.5 s rollouts on a fresh 2-worker pool on this machine, against
    0.2 s for one such rollout in-process (issue 9). Reusing the pool pays that once per process, not per batch.
    """
    ex = _POOLS.get(workers)
    if ex is None:
        ex = _POOLS[workers] = ProcessPoolExecutor(max_workers=workers)
    return ex


def shutdown_pools() -> None:
    """Shut down the pools of :func:`shared_pool` (also run at interpreter exit)."""
    while _POOLS:
        _, ex = _POOLS.popitem()
        ex.shutdown(wait=True, cancel_futures=True)


atexit.register(shutdown_pools)


def map_jobs(fn: Callable[[Any], Any], jobs: Sequence[Any], executor: Executor | None = None,
             workers: int | None = None, progress: bool = False, desc: str = "rollouts") -> list[Any]:
    """``[fn(j) for j in jobs]`` on ``executor`` (default: the :func:`shared_pool` of ``workers``), in order.

    With one worker (``workers=1``, or one core) the jobs run in this process. A pool that broke (a worker died)
    is dropped, so the next call starts a fresh one; the error is raised.
    """
    if executor is None and (workers or default_workers()) <= 1:
        return [fn(j) for j in _bar(jobs, progress, desc)]
    n = workers or default_workers()
    ex = executor or shared_pool(n)
    try:
        futs = [ex.submit(fn, j) for j in jobs]
        results = [None] * len(futs)
        index = {f: i for i, f in enumerate(futs)}
        from concurrent.futures import as_completed
        for f in _bar(as_completed(futs), progress, desc, total=len(futs)):
            results[index[f]] = f.result()
        return results
    except BrokenProcessPool:
        if executor is None:
            _POOLS.pop(n, None)
        raise


def _bar(it: Iterable, enabled: bool, desc: str, total: int | None = None):
    if not enabled:
        return it
    from tqdm.auto import tqdm
    return tqdm(it, desc=desc, total=total, leave=False)


def rollout_batch(jobs: Sequence[RolloutJob], executor: Executor | None = None, workers: int | None = None,
                  progress: bool = False) -> list[dict]:
    """Run independent rollouts on all cores (or the given executor); results in job order."""
    return map_jobs(run_job, jobs, executor, workers, progress)

"""A batch of independent rollouts on any ``concurrent.futures.Executor`` (process pool by default).

Each job carries its own config (parameters, perturbations, seed-derived noise already applied); jobs are
pure functions of their inputs, so results are identical serially, in a process pool or on dask.
"""

from __future__ import annotations

from concurrent.futures import Executor
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass, field
from typing import Any, Callable, Iterable, Sequence

from ..config import Config
from ..pools import default_workers, drop_shared_pool, shared_pool, shutdown_pools
from .warm import compile_core

__all__ = ["RolloutJob", "run_job", "map_jobs", "rollout_batch", "default_workers", "shared_pool",
           "shutdown_pools"]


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


def map_jobs(fn: Callable[[Any], Any], jobs: Sequence[Any], executor: Executor | None = None,
             workers: int | None = None, progress: bool = False, desc: str = "rollouts") -> list[Any]:
    """``[fn(j) for j in jobs]`` on ``executor`` (default: :func:`cpgwalk.pools.shared_pool` of ``workers``), in order.

    With one worker (``workers=1``, or one core) the jobs run in this process. A pool that broke (a worker died)
    is dropped, so the next call starts a fresh one; the error is raised.
    """
    if executor is None and (workers or default_workers()) <= 1:
        return [fn(j) for j in _bar(jobs, progress, desc)]
    n = workers or default_workers()
    compile_core()  # the workers then only read numba's cache (cpgwalk.sim.warm)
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
            drop_shared_pool(n)
        raise


def _bar(it: Iterable, enabled: bool, desc: str, total: int | None = None):
    if not enabled:
        return it
    from ..progress import bar
    return bar(it, desc=desc, total=total)


def rollout_batch(jobs: Sequence[RolloutJob], executor: Executor | None = None, workers: int | None = None,
                  progress: bool = False) -> list[dict]:
    """Run independent rollouts on all cores (or the given executor); results in job order."""
    return map_jobs(run_job, jobs, executor, workers, progress)

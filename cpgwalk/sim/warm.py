"""Compile (or load) the core in this process before worker processes start, so that they only read numba's cache.

numba writes its on-disk cache without a lock: worker processes that compile the same functions at the same time
overwrite one another's index and data files, and a process that then loads a mismatched pair can crash with a
segmentation fault (numba issues #4807, "Cache causes Segmentation Faults when generated in parallel", with
dask.distributed workers; and #10128). :func:`compile_core` runs one short rollout here, which compiles every
kernel entry point the Simulator calls (or loads it from the cache) and, on a fresh install, writes the cache
once. Pools and clusters on this machine started afterwards find a complete cache and only read it.

A dask cluster on other machines has its own caches; there, warm each worker once (``client.run`` with
:func:`compile_core`) before a parallel run.
"""

from __future__ import annotations

__all__ = ["compile_core"]

_DONE = False


def compile_core() -> None:
    """Make sure this process has the compiled core (float64 entry points), writing numba's cache if it is empty.

    The first call costs a load of the cache (about a second) or, on a fresh install, the compilation (about a
    minute); later calls return at once.
    """
    global _DONE
    if _DONE:
        return
    from .model import ground_height, landmarks
    from .simulator import Simulator

    sim = Simulator.from_config("paper", overrides={"integrator.dt_s": 1e-3})
    sim.set_fall_check(False)
    traj = sim.rollout(0.01)  # initial state, prime, refresh_command, run, record
    landmarks(traj.q[-1], sim.P)
    ground_height(float(traj.com[-1, 0]), sim.P)
    _DONE = True

"""Real-time factor of the compiled simulator (issue: core simulator, "Benchmark").

Prints, and writes to ``--json FILE``:

* ``rtf_single_core``: simulated seconds per wall second (median of ``--repeats``) of a ``--seconds`` rollout of
  the full model with controller at dt = 0.1 ms RK4, in this process (one core);
* ``rtf_batch_aggregate``: aggregate factor of a batch of ``2 * cores`` such rollouts on a process pool with
  ``cores`` workers (total simulated seconds / wall seconds, median of repeats), and ``batch_speedup``, the
  median over repeats of aggregate / single, where each repeat times one single-core rollout and one batch back
  to back (the machine's speed drifts, so only side-by-side ratios are comparable);
* ``rtf_fast`` and ``fast_dt_s``: the single-core factor at the fast step (``integrator.fast_dt_s`` of the config,
  ``--fast``; chosen by ``bench/fidelity.py``), timed in the same repeats right beside ``rtf_single_core``, and
  ``fast_speedup``, the median of the per-repeat ratios rtf_fast / rtf_single_core;
* ``rtf_free_aggregate`` and ``free_speedup``: the same batch run by ``cores`` free-running processes (no pool,
  no task messages: each process loads the core, waits at a barrier, then runs its two rollouts), timed in the
  same repeats; ``free_speedup`` is the machine's own ceiling for ``cores`` simultaneous simulations, and
  ``batch_efficiency`` = ``batch_speedup / free_speedup`` (median of the per-repeat ratios) is what the pool
  keeps of it (issue 9, "batch throughput");
* ``cores``: the workers used;
* ``overhead_*``: what a batch pays besides simulating (issue 9): ``overhead_config_load_ms`` (YAML load and
  validation of a config), ``overhead_job_unpickle_ms`` (a pickled :class:`~cpgwalk.sim.batch.RolloutJob`),
  ``overhead_fresh_pool_s`` / ``overhead_shared_pool_s`` (wall time of a batch of ``cores`` 0.5 s rollouts
  through :func:`~cpgwalk.sim.batch.rollout_batch` on a fresh pool, and again on the reused pool);
* ``rtf_dt_0p5ms``, ``rtf_dt_1ms`` and ``..._max_dev_rad``: the same single-core factor at dt = 0.5 ms and 1 ms,
  and the largest joint-angle deviation from the 0.1 ms reference over the run (rad).

The run keeps going after a fall (fall detection is switched off) so that every repeat simulates the same
number of steps; ``status_reference`` and ``time_walked_reference_s`` say what the model did. The default config
is the walking gait ``docs/fidelity/realtime.json`` was measured on, ``configs/tuned_stiff.yaml`` (the default
``configs/tuned.yaml`` up to session 8), for a representative load; ``--config tuned`` measures today's default.

Usage::

    python bench/realtime.py [--config configs/tuned_stiff.yaml] [--seconds 10] [--repeats 3] [--json FILE]
    python bench/realtime.py --config configs/tuned_stiff.yaml --json docs/fidelity/realtime.json
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from cpgwalk import Simulator, load_config  # noqa: E402
from cpgwalk.io import atomic_write_text  # noqa: E402
from cpgwalk.measures import summarize  # noqa: E402
from cpgwalk.pools import default_workers  # noqa: E402


def _sim(path: str, overrides: dict) -> Simulator:
    """A simulator whose fall check never fires, so every repeat runs the full number of steps."""
    sim = Simulator.from_config(path, overrides)
    sim.set_fall_check(False)
    return sim


def _timed_rollout(args: tuple[str, float, dict]) -> tuple[float, float]:
    """(simulated s, wall s) of one rollout; top-level so a process pool can run it."""
    path, seconds, overrides = args
    sim = _sim(path, overrides)
    t0 = time.perf_counter()
    sim.step_seconds(seconds)
    wall = time.perf_counter() - t0
    return sim.time, wall


def _warm(path: str) -> None:
    _sim(path, {}).step(10)


def single_core(path: str, seconds: float, repeats: int, overrides: dict | None = None) -> float:
    rtfs = []
    for _ in range(repeats):
        simulated, wall = _timed_rollout((path, seconds, overrides or {}))
        rtfs.append(simulated / wall)
    return statistics.median(rtfs)


def _batch_once(ex: ProcessPoolExecutor, path: str, seconds: float, workers: int) -> float:
    """Aggregate factor of one batch of ``2 * workers`` rollouts on the pool ``ex``."""
    jobs = [(path, seconds, {"integrator.dt_s": 1e-4})] * (2 * workers)
    t0 = time.perf_counter()
    results = list(ex.map(_timed_rollout, jobs))
    wall = time.perf_counter() - t0
    return sum(r[0] for r in results) / wall


def _free_worker(path: str, seconds: float, n: int, barrier, queue) -> None:
    """One free-running process of :func:`free_once`: warm up, wait for the others, run ``n`` rollouts."""
    _warm(path)
    barrier.wait()
    t0 = time.perf_counter()
    simulated = sum(_timed_rollout((path, seconds, {"integrator.dt_s": 1e-4}))[0] for _ in range(n))
    queue.put((simulated, t0, time.perf_counter()))


def free_once(path: str, seconds: float, workers: int) -> float:
    """Aggregate factor of ``2 * workers`` rollouts run by ``workers`` independent processes (two each) that
    start together at a barrier: total simulated seconds / (last end - first start). ``time.perf_counter`` is
    the system-wide monotonic clock on Linux, so the processes' times are comparable."""
    import multiprocessing as mp

    ctx = mp.get_context("spawn")
    barrier, queue = ctx.Barrier(workers), ctx.Queue()
    procs = [ctx.Process(target=_free_worker, args=(path, seconds, 2, barrier, queue)) for _ in range(workers)]
    for p in procs:
        p.start()
    results = [queue.get() for _ in procs]
    for p in procs:
        p.join()
    return sum(r[0] for r in results) / (max(r[2] for r in results) - min(r[1] for r in results))


def single_and_batch(path: str, seconds: float, repeats: int, workers: int, fast_dt: float
                     ) -> dict[str, float]:
    """Single-core factor, batch aggregate factor and speed-up, fast-step factor and speed-up, and the
    free-running processes' aggregate factor and speed-up, each the median over ``repeats`` (keys as in the
    module docstring).

    Each repeat measures one single-core rollout at 0.1 ms, one at the fast step, then one batch and one run of
    free processes right after them, so the speed-ups are medians of ratios taken side by side (this machine's
    speed drifts by tens of percent from minute to minute).
    """
    singles, batches, ratios, fasts, fratios, frees, free_ratios, eff = [], [], [], [], [], [], [], []
    _timed_rollout((path, 0.01, {"integrator.dt_s": fast_dt}))
    with ProcessPoolExecutor(max_workers=workers) as ex:
        list(ex.map(_warm, [path] * workers))  # import + load the compiled cache in every worker first
        for _ in range(repeats):
            simulated, wall = _timed_rollout((path, seconds, {"integrator.dt_s": 1e-4}))
            singles.append(simulated / wall)
            simulated, wall = _timed_rollout((path, seconds, {"integrator.dt_s": fast_dt}))
            fasts.append(simulated / wall)
            fratios.append(fasts[-1] / singles[-1])
            batches.append(_batch_once(ex, path, seconds, workers))
            ratios.append(batches[-1] / singles[-1])
            if workers > 1:
                frees.append(free_once(path, seconds, workers))
                free_ratios.append(frees[-1] / singles[-1])
                eff.append(ratios[-1] / free_ratios[-1])
    med = statistics.median
    out = {"rtf_single_core": med(singles), "rtf_fast": med(fasts), "fast_speedup": med(fratios),
           "rtf_batch_aggregate": med(batches), "batch_speedup": med(ratios)}
    if frees:
        out.update(rtf_free_aggregate=med(frees), free_speedup=med(free_ratios), batch_efficiency=med(eff))
    return out


def overheads(path: str, workers: int) -> dict[str, float]:
    """Per-job costs of a batch besides simulating (see the module docstring)."""
    import pickle

    from cpgwalk.sim.batch import RolloutJob, rollout_batch, shutdown_pools

    t0 = time.perf_counter()
    for _ in range(5):
        cfg = load_config(path)
    load_ms = (time.perf_counter() - t0) / 5 * 1e3
    blob = pickle.dumps(RolloutJob(cfg, 0.5))
    t0 = time.perf_counter()
    for _ in range(5):
        pickle.loads(blob)
    unpickle_ms = (time.perf_counter() - t0) / 5 * 1e3
    jobs = [RolloutJob(cfg, 0.5)] * workers
    shutdown_pools()
    t0 = time.perf_counter()
    rollout_batch(jobs, workers=workers)
    fresh = time.perf_counter() - t0
    t0 = time.perf_counter()
    rollout_batch(jobs, workers=workers)
    shared = time.perf_counter() - t0
    shutdown_pools()
    return {"overhead_config_load_ms": load_ms, "overhead_job_unpickle_ms": unpickle_ms,
            "overhead_job_pickle_kB": len(blob) / 1e3, "overhead_fresh_pool_s": fresh,
            "overhead_shared_pool_s": shared}


def max_deviation(path: str, seconds: float, dt: float, ref_q: np.ndarray, ref_t: np.ndarray) -> float:
    tr = _sim(path, {"integrator.dt_s": dt}).rollout(seconds)
    n = min(len(tr.t), len(ref_t))
    return float(np.max(np.abs(tr.q[:n, 2:] - ref_q[:n, 2:])))


def main(argv: list[str] | None = None) -> dict:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--config", default=str(Path(__file__).resolve().parents[1] / "configs" / "tuned_stiff.yaml"),
                    help="config (default configs/tuned_stiff.yaml, the gait of docs/fidelity/realtime.json)")
    ap.add_argument("--seconds", type=float, default=10.0)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--workers", type=int, default=default_workers())
    ap.add_argument("--json", type=Path, default=None)
    a = ap.parse_args(argv)
    cfg = load_config(a.config)
    if abs(cfg.integrator.dt_s - 1e-4) > 1e-12:
        print(f"note: {a.config} has dt = {cfg.integrator.dt_s}; the reference is measured at dt = 1e-4")
    _warm(a.config)
    ref_sim = Simulator.from_config(a.config, {"integrator.dt_s": 1e-4})
    ref_with_fall = summarize(ref_sim.rollout(a.seconds))
    ref = _sim(a.config, {"integrator.dt_s": 1e-4}).rollout(a.seconds)

    out: dict = {"config": a.config, "seconds": a.seconds, "repeats": a.repeats, "status_no_fall_run": ref.status,
                 "simulated_s_no_fall_run": ref.end_time,
                 "status_reference": ref_with_fall["status"],
                 "time_walked_reference_s": ref_with_fall["time_walked_s"]}
    fast_dt = cfg.integrator.fast_dt_s
    timed = single_and_batch(a.config, a.seconds, a.repeats, a.workers, fast_dt)
    out["rtf_single_core"] = timed.pop("rtf_single_core")
    out["rtf_fast"] = timed.pop("rtf_fast")
    out["fast_dt_s"] = fast_dt
    out["fast_speedup"] = timed.pop("fast_speedup")
    out["cores"] = a.workers
    out.update(timed)
    for dt, key in ((5e-4, "rtf_dt_0p5ms"), (1e-3, "rtf_dt_1ms")):
        _timed_rollout((a.config, 0.01, {"integrator.dt_s": dt}))
        out[key] = single_core(a.config, a.seconds, a.repeats, {"integrator.dt_s": dt})
        out[key + "_max_dev_rad"] = max_deviation(a.config, a.seconds, dt, ref.q, ref.t)
    if a.workers > 1:
        out.update(overheads(a.config, a.workers))
    out["cpu_count"] = os.cpu_count()
    for k, v in out.items():
        print(f"{k:>28}: {v:.4g}" if isinstance(v, float) else f"{k:>28}: {v}")
    if a.json:
        atomic_write_text(a.json, json.dumps(out, indent=2) + "\n")
    return out


if __name__ == "__main__":
    main()

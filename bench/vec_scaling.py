"""Why the vectorised env does not scale on 2 cores (issue 12): env steps/s of

* one env stepped in this process;
* two envs stepped freely, each in its own process (no synchronisation: what the hardware gives);
* two envs stepped in lock-step through pipes (what ``SubprocVecEnv`` and Gymnasium's ``AsyncVectorEnv`` do:
  send both actions, wait for both results), with each worker's CPU share;
* ``SubprocVecEnv`` with 2 envs (stable-baselines3, if installed);
* ``BatchedSubprocVecEnv`` (``cpgwalk.envs.batched_vec_env``, needs stable-baselines3): ``--workers`` processes
  (default 2) with K envs each (``--per-worker``, default 2 4 8), all K stepped per message, so one lock-step
  round trip carries K env steps per worker; with each worker's CPU share.

All in one run, interleaved in every repeat, so the ratios compare (the machine is noisy); medians of
``--repeats``. Ratios are to the single env of the same run, and to the two free-running processes (what the
cores give at the time: on a machine loaded by another job no lock-step setup can pass that ceiling).

    python bench/vec_scaling.py [--seconds 3] [--repeats 3] [--workers 2] [--per-worker 2 4 8] [--json FILE]
"""

from __future__ import annotations

import argparse
import json
import multiprocessing as mp
import os
import statistics
import time
from concurrent.futures import ProcessPoolExecutor

import numpy as np

# the RL task's env (examples/hyperparams/task.yml), on the gait docs/rl/vec_scaling.json was measured on
ENV_KW = {"config": "tuned_stiff", "action_mode": "residual", "frame_skip": 100, "reset_noise_scale": 2e-4}


def make():
    import gymnasium as gym

    import cpgwalk  # noqa: F401 - registers the env

    return gym.make("cpgwalk/CPGWalk-v0", **ENV_KW)


def free_steps(seconds: float) -> float:
    """Steps/s of one env stepped as fast as it goes in this process."""
    env = make()
    env.reset(seed=0)
    z = np.zeros(env.action_space.shape, np.float32)
    for _ in range(20):
        env.step(z)
    t0, n = time.perf_counter(), 0
    while time.perf_counter() - t0 < seconds:
        _, _, te, tr, _ = env.step(z)
        n += 1
        if te or tr:
            env.reset()
    return n / (time.perf_counter() - t0)


def _worker(conn) -> None:
    env = make()
    env.reset(seed=0)
    while True:
        cmd, a = conn.recv()
        if cmd == "close":
            return
        out = env.step(a)
        if out[2] or out[3]:
            env.reset()
        conn.send(out)


def _cpu_s(pid: int) -> float:
    """User + system CPU seconds of process ``pid`` so far (Linux ``/proc``)."""
    with open(f"/proc/{pid}/stat") as fh:
        f = fh.read().rsplit(")", 1)[1].split()  # fields after the command name (which may hold spaces)
    return (int(f[11]) + int(f[12])) / os.sysconf("SC_CLK_TCK")


def lockstep(seconds: float, n_envs: int = 2) -> tuple[float, list[float]]:
    """Steps/s of ``n_envs`` worker processes stepped in lock-step over pipes, and each worker's CPU share."""
    ctx = mp.get_context("forkserver")
    pipes = [ctx.Pipe() for _ in range(n_envs)]
    procs = [ctx.Process(target=_worker, args=(c,), daemon=True) for _, c in pipes]
    for p in procs:
        p.start()
    z = np.zeros(18, np.float32)

    def rnd():
        for m, _ in pipes:
            m.send(("step", z))
        for m, _ in pipes:
            m.recv()

    for _ in range(20):
        rnd()
    c0 = [_cpu_s(p.pid) for p in procs]
    t0, n = time.perf_counter(), 0
    while time.perf_counter() - t0 < seconds:
        rnd()
        n += n_envs
    el = time.perf_counter() - t0
    share = [(_cpu_s(p.pid) - a) / el for p, a in zip(procs, c0, strict=True)]
    for m, _ in pipes:
        m.send(("close", None))
    for p in procs:
        p.join()
    return n / el, share


def subproc(seconds: float, n_envs: int = 2) -> float | None:
    try:
        from stable_baselines3.common.vec_env import SubprocVecEnv
    except ImportError:
        return None
    v = SubprocVecEnv([make] * n_envs)
    v.reset()
    za = np.zeros((n_envs, *v.action_space.shape), np.float32)
    for _ in range(20):
        v.step(za)
    t0, n = time.perf_counter(), 0
    while time.perf_counter() - t0 < seconds:
        v.step(za)
        n += n_envs
    el = time.perf_counter() - t0
    v.close()
    return n / el


def batched(seconds: float, n_workers: int = 2, per_worker: int = 4) -> tuple[float, list[float]] | None:
    """Steps/s of ``BatchedSubprocVecEnv`` with ``n_workers`` processes of ``per_worker`` envs each, and each
    worker's CPU share (``None`` without stable-baselines3)."""
    try:
        from cpgwalk.envs.batched_vec_env import BatchedSubprocVecEnv
    except ImportError:
        return None
    n_envs = n_workers * per_worker
    v = BatchedSubprocVecEnv([make] * n_envs, n_workers=n_workers)
    v.seed(0)
    v.reset()
    za = np.zeros((n_envs, *v.action_space.shape), np.float32)
    for _ in range(20):
        v.step(za)
    c0 = [_cpu_s(p.pid) for p in v.processes]
    t0, n = time.perf_counter(), 0
    while time.perf_counter() - t0 < seconds:
        v.step(za)
        n += n_envs
    el = time.perf_counter() - t0
    share = [(_cpu_s(p.pid) - a) / el for p, a in zip(v.processes, c0, strict=True)]
    v.close()
    return n / el, share


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seconds", type=float, default=3.0)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--workers", type=int, default=2, help="worker processes of the batched rows (default 2)")
    ap.add_argument("--per-worker", type=int, nargs="*", default=[2, 4, 8],
                    help="envs per worker of the batched rows (default 2 4 8; none: no batched rows)")
    ap.add_argument("--json", default=None)
    a = ap.parse_args()
    if a.seconds <= 0 or a.repeats < 1 or a.workers < 1 or any(k < 1 for k in a.per_worker):
        ap.error("--seconds must be > 0 and --repeats, --workers, --per-worker >= 1")
    rows: dict[str, list[float]] = {"single": [], "free_2_procs": [], "lockstep_2": [], "subproc_2": []}
    rows.update({f"batched_{a.workers}x{k}": [] for k in a.per_worker})
    shares: list[float] = []
    batched_shares: dict[str, list[float]] = {f"batched_{a.workers}x{k}": [] for k in a.per_worker}
    for _ in range(a.repeats):
        rows["single"].append(free_steps(a.seconds))
        with ProcessPoolExecutor(2) as ex:
            rows["free_2_procs"].append(sum(ex.map(free_steps, [a.seconds] * 2)))
        sps, sh = lockstep(a.seconds)
        rows["lockstep_2"].append(sps)
        shares += sh
        s = subproc(a.seconds)
        if s is not None:
            rows["subproc_2"].append(s)
        for k in a.per_worker:
            b = batched(a.seconds, a.workers, k)
            if b is not None:
                rows[f"batched_{a.workers}x{k}"].append(b[0])
                batched_shares[f"batched_{a.workers}x{k}"] += b[1]
    med = {k: statistics.median(v) for k, v in rows.items() if v}
    share_med = {k: statistics.median(v) for k, v in batched_shares.items() if v}
    out = {"steps_per_s_median": med, "ratio_to_single": {k: v / med["single"] for k, v in med.items()},
           "ratio_to_free_2_procs": {k: v / med["free_2_procs"] for k, v in med.items()},
           "lockstep_worker_cpu_share_median": statistics.median(shares),
           "batched_worker_cpu_share_median": share_med, "steps_per_s_runs": {k: v for k, v in rows.items() if v},
           "repeats": a.repeats, "seconds": a.seconds, "cpu_count": os.cpu_count()}
    print(f"{'setup':>14}  {'env steps/s':>11}  {'x single':>8}  {'x free 2':>8}  worker CPU share "
          f"(medians of {a.repeats})")
    for k, v in med.items():
        sh = share_med.get(k, out["lockstep_worker_cpu_share_median"] if k == "lockstep_2" else None)
        print(f"{k:>14}  {v:11.0f}  {v / med['single']:7.2f}x  {v / med['free_2_procs']:7.2f}x  "
              f"{'' if sh is None else f'{sh:.0%}'}")
    if a.json:
        from cpgwalk.io import atomic_write_text

        atomic_write_text(a.json, json.dumps(out, indent=2) + "\n")


if __name__ == "__main__":
    main()

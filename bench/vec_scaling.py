"""Why the vectorised env does not scale on 2 cores (issue 12): env steps/s of

* one env stepped in this process;
* two envs stepped freely, each in its own process (no synchronisation: what the hardware gives);
* two envs stepped in lock-step through pipes (what ``SubprocVecEnv`` and Gymnasium's ``AsyncVectorEnv`` do:
  send both actions, wait for both results), with each worker's CPU share;
* ``SubprocVecEnv`` with 2 envs (stable-baselines3, if installed).

All in one run, so the ratios compare (the machine is noisy); medians of ``--repeats``.

    python bench/vec_scaling.py [--seconds 3] [--repeats 3] [--json FILE]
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

ENV_KW = {"action_mode": "residual", "frame_skip": 100, "reset_noise_scale": 2e-4}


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
    tck = os.sysconf("SC_CLK_TCK")

    def cpu(p):
        f = open(f"/proc/{p.pid}/stat").read().split()
        return (int(f[13]) + int(f[14])) / tck

    c0 = [cpu(p) for p in procs]
    t0, n = time.perf_counter(), 0
    while time.perf_counter() - t0 < seconds:
        rnd()
        n += n_envs
    el = time.perf_counter() - t0
    share = [(cpu(p) - a) / el for p, a in zip(procs, c0)]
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


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seconds", type=float, default=3.0)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--json", default=None)
    a = ap.parse_args()
    rows: dict[str, list[float]] = {"single": [], "free_2_procs": [], "lockstep_2": [], "subproc_2": []}
    shares: list[float] = []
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
    med = {k: statistics.median(v) for k, v in rows.items() if v}
    out = {"steps_per_s_median": med, "ratio_to_single": {k: v / med["single"] for k, v in med.items()},
           "lockstep_worker_cpu_share_median": statistics.median(shares), "repeats": a.repeats,
           "seconds": a.seconds, "cpu_count": os.cpu_count()}
    for k, v in med.items():
        print(f"{k:>14}: {v:7.0f} env steps/s  ({v / med['single']:.2f}x)")
    print(f"lock-step workers use {out['lockstep_worker_cpu_share_median']:.0%} of a core each")
    if a.json:
        from cpgwalk.io import atomic_write_text

        atomic_write_text(a.json, json.dumps(out, indent=2) + "\n")


if __name__ == "__main__":
    main()

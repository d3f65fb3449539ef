"""Env steps per second and the overhead of ``cpgwalk/CPGWalk-v0`` over the bare simulator.

Side by side in one process: the bare :class:`cpgwalk.Simulator` (``sim.step(frame_skip)``, ``sim.reset()``
after a fall), the raw :class:`~cpgwalk.envs.walk.CPGWalkEnv` and the ``gym.make`` env (with its
``PassiveEnvChecker``, ``OrderEnforcing`` and ``TimeLimit`` wrappers), each making the same number of
``frame_skip``-step simulator calls with the zero action (so all three follow the identical trajectory, reset
noise off). The order of the three is rotated every repeat; the reported times are medians over repeats.

Usage::

    python bench/env_overhead.py                    # defaults: frame_skip 100, 2000 steps x 7 repeats
    python bench/env_overhead.py --json out.json    # also write the numbers

Overhead = t_env / t_bare - 1 (median of the per-repeat ratios). Goal: < 10 % at the default control period.
"""

from __future__ import annotations

import argparse
import json
import platform
import statistics
import sys
import time
from pathlib import Path

import gymnasium as gym
import numpy as np

import cpgwalk  # noqa: F401  (registers the env)
from cpgwalk import Simulator
from cpgwalk.config import atomic_write_text
from cpgwalk.envs.walk import CPGWalkEnv


def run_bare(sim: Simulator, n: int, frame_skip: int) -> tuple[float, int]:
    sim.reset()
    resets = 0
    t0 = time.perf_counter()
    for _ in range(n):
        if sim.step(frame_skip) != "walking":
            sim.reset()
            resets += 1
    return time.perf_counter() - t0, resets


def run_env(env: gym.Env, n: int) -> tuple[float, int]:
    env.reset(seed=0)
    zero = np.zeros(env.action_space.shape, dtype=np.float32)
    resets = 0
    t0 = time.perf_counter()
    for _ in range(n):
        _, _, terminated, truncated, _ = env.step(zero)
        if terminated or truncated:
            env.reset()
            resets += 1
    return time.perf_counter() - t0, resets


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--config", default=None, help="config YAML (default: the env's default, configs/paper.yaml)")
    p.add_argument("--frame-skip", type=int, default=100, help="integration steps per control step (default 100)")
    p.add_argument("--action-mode", default="residual", help="env action mode (default residual)")
    p.add_argument("--steps", type=int, default=2000, help="control steps per repeat (default 2000)")
    p.add_argument("--repeats", type=int, default=7, help="repeats; medians are reported (default 7)")
    p.add_argument("--json", type=Path, default=None, metavar="FILE", help="also write the results as JSON")
    args = p.parse_args(argv)

    kw = dict(config=args.config, action_mode=args.action_mode, frame_skip=args.frame_skip, reset_noise_scale=0.0)
    raw = CPGWalkEnv(**kw)
    made = gym.make("cpgwalk/CPGWalk-v0", **kw)
    sim = Simulator(raw.config)
    fs = args.frame_skip
    # warm-up: JIT compilation / numba cache loading, first-call costs
    run_bare(sim, 50, fs)
    run_env(raw, 50)
    run_env(made, 50)

    runners = {"bare": lambda: run_bare(sim, args.steps, fs), "env": lambda: run_env(raw, args.steps),
               "gym_make": lambda: run_env(made, args.steps)}
    times: dict[str, list[float]] = {k: [] for k in runners}
    resets: dict[str, int] = {}
    order = list(runners)
    for r in range(args.repeats):
        for name in order[r % 3:] + order[:r % 3]:
            t, k = runners[name]()
            times[name].append(t)
            resets[name] = k
    if len(set(resets.values())) != 1:
        print(f"warning: different numbers of episodes {resets}; the runs did not follow the same trajectory",
              file=sys.stderr)

    med = {k: statistics.median(v) for k, v in times.items()}
    ratio = {k: statistics.median([e / b - 1.0 for e, b in zip(times[k], times["bare"])]) for k in ("env", "gym_make")}
    n = args.steps
    result = {
        "frame_skip": fs, "control_period_s": raw.dt, "action_mode": raw.action_mode, "steps_per_repeat": n,
        "repeats": args.repeats, "episodes_per_repeat": resets["bare"],
        "bare_sim_steps_per_s": n / med["bare"], "env_steps_per_s": n / med["env"],
        "gym_make_env_steps_per_s": n / med["gym_make"],
        "bare_us_per_step": 1e6 * med["bare"] / n, "env_us_per_step": 1e6 * med["env"] / n,
        "gym_make_us_per_step": 1e6 * med["gym_make"] / n,
        "env_overhead": ratio["env"], "gym_make_overhead": ratio["gym_make"],
        "real_time_factor_env": n * raw.dt / med["env"],
        "times_s": times, "python": platform.python_version(), "machine": platform.machine(),
    }
    print(f"control period {raw.dt * 1e3:.1f} ms (frame_skip {fs}), {n} steps x {args.repeats} repeats, "
          f"{resets['bare']} episodes per repeat")
    print(f"  bare simulator : {result['bare_sim_steps_per_s']:8.0f} steps/s  ({result['bare_us_per_step']:.1f} us)")
    print(f"  CPGWalkEnv     : {result['env_steps_per_s']:8.0f} steps/s  ({result['env_us_per_step']:.1f} us)"
          f"  overhead {100 * ratio['env']:+.1f} %")
    print(f"  gym.make env   : {result['gym_make_env_steps_per_s']:8.0f} steps/s  "
          f"({result['gym_make_us_per_step']:.1f} us)  overhead {100 * ratio['gym_make']:+.1f} %")
    if args.json is not None:
        atomic_write_text(args.json, json.dumps(result, indent=2) + "\n")
        print(f"wrote {args.json}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

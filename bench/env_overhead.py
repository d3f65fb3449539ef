"""Env steps per second and the overhead of ``cpgwalk/CPGWalk-v0`` over the bare simulator.

Side by side in one process: the bare :class:`cpgwalk.Simulator` (``sim.step(frame_skip)``, ``sim.reset()``
after a fall), the raw :class:`~cpgwalk.envs.walk.CPGWalkEnv` and the ``gym.make`` env (with its
``PassiveEnvChecker``, ``OrderEnforcing`` and ``TimeLimit`` wrappers), each making the same number of
``frame_skip``-step simulator calls with the zero action (so all follow the identical trajectory, reset
noise off), plus a second bare simulator as an A/A control whose "overhead" shows the measurement noise.
They run in short interleaved blocks whose order is rotated every repeat, so a change of the
machine's load affects all alike; the reported times are medians over repeats.
Times are process CPU time (``time.process_time``), which is robust against other jobs on a shared machine;
the wall-clock figures are reported beside them.

Usage::

    python bench/env_overhead.py                    # defaults: frame_skip 100, 500-step blocks x 21 repeats
    python bench/env_overhead.py --json out.json    # also write the numbers

Overhead = t_env / t_bare - 1 (median of the per-repeat ratios, CPU time). Goal: < 10 % at the default control period.
On a busy machine the side-by-side figure is noisy; the attribution line times the env's own Python code and
the simulator call inside the same env steps, which measures the same overhead independently of the load.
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
from cpgwalk.envs.walk import DEFAULT_CONFIG, CPGWalkEnv
from cpgwalk.io import atomic_write_text


def run_bare(sim: Simulator, n: int, frame_skip: int) -> tuple[float, float, int]:
    """(CPU s, wall s, episodes) for ``n`` calls of ``sim.step(frame_skip)``, resetting after a fall."""
    sim.reset()
    resets = 0
    c0, w0 = time.process_time(), time.perf_counter()
    for _ in range(n):
        if sim.step(frame_skip) != "walking":
            sim.reset()
            resets += 1
    return time.process_time() - c0, time.perf_counter() - w0, resets


def run_env(env: gym.Env, n: int) -> tuple[float, float, int]:
    """(CPU s, wall s, episodes) for ``n`` zero-action ``env.step`` calls, resetting at the episode end."""
    env.reset(seed=0)
    zero = np.zeros(env.action_space.shape, dtype=np.float32)
    resets = 0
    c0, w0 = time.process_time(), time.perf_counter()
    for _ in range(n):
        _, _, terminated, truncated, _ = env.step(zero)
        if terminated or truncated:
            env.reset()
            resets += 1
    return time.process_time() - c0, time.perf_counter() - w0, resets


def attribute(env: CPGWalkEnv, n: int) -> tuple[float, float]:
    """(us per step inside ``Simulator.step``, us per step outside it) over ``n`` zero-action env steps.

    Times the simulator call inside each env step (a wrapper on the instance, ~0.2 us of its own), so the
    env's own Python cost is separated from the simulator's in the very same steps, whatever the machine load.
    """
    sim = env.sim
    inner = sim.step
    spent = [0.0]

    def timed(n_steps, residual=None):
        t = time.perf_counter()
        status = inner(n_steps, residual)
        spent[0] += time.perf_counter() - t
        return status

    sim.step = timed
    try:
        env.reset(seed=0)
        zero = np.zeros(env.action_space.shape, dtype=np.float32)
        t0 = time.perf_counter()
        for _ in range(n):
            _, _, terminated, truncated, _ = env.step(zero)
            if terminated or truncated:
                spent_before_reset = time.perf_counter()
                env.reset()
                t0 += time.perf_counter() - spent_before_reset  # resets are not part of a step
        total = time.perf_counter() - t0
    finally:
        del sim.step
    return 1e6 * spent[0] / n, 1e6 * (total - spent[0]) / n


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--config", default=None, help=f"config YAML (default: the env's default, {DEFAULT_CONFIG.name})")
    p.add_argument("--frame-skip", type=int, default=100, help="integration steps per control step (default 100)")
    p.add_argument("--action-mode", default="residual", help="env action mode (default residual)")
    p.add_argument("--steps", type=int, default=500, help="control steps per block (default 500)")
    p.add_argument("--repeats", type=int, default=21,
                   help="repeats of the four interleaved blocks; medians are reported (default 21)")
    p.add_argument("--json", type=Path, default=None, metavar="FILE", help="also write the results as JSON")
    args = p.parse_args(argv)

    kw = dict(config=args.config, action_mode=args.action_mode, frame_skip=args.frame_skip, reset_noise_scale=0.0)
    raw = CPGWalkEnv(**kw)
    made = gym.make("cpgwalk/CPGWalk-v0", **kw)
    sim = Simulator(raw.config)
    sim_again = Simulator(raw.config)  # A/A control: a second bare simulator measures the noise floor
    fs = args.frame_skip
    # warm-up: JIT compilation / numba cache loading, first-call costs
    run_bare(sim, 50, fs)
    run_bare(sim_again, 50, fs)
    run_env(raw, 50)
    run_env(made, 50)

    runners = {"bare": lambda: run_bare(sim, args.steps, fs), "env": lambda: run_env(raw, args.steps),
               "bare_again": lambda: run_bare(sim_again, args.steps, fs),
               "gym_make": lambda: run_env(made, args.steps)}
    cpu: dict[str, list[float]] = {k: [] for k in runners}
    wall: dict[str, list[float]] = {k: [] for k in runners}
    resets: dict[str, int] = {}
    order = list(runners)
    for r in range(args.repeats):
        for name in order[r % len(order):] + order[:r % len(order)]:
            c, w, k = runners[name]()
            cpu[name].append(c)
            wall[name].append(w)
            resets[name] = k
    if len(set(resets.values())) != 1:
        print(f"warning: different numbers of episodes {resets}; the runs did not follow the same trajectory",
              file=sys.stderr)

    def overhead(times: dict[str, list[float]], k: str) -> float:
        return statistics.median([e / b - 1.0 for e, b in zip(times[k], times["bare"], strict=True)])

    attr = [attribute(raw, args.steps) for _ in range(args.repeats)]
    sim_us = statistics.median(a for a, _ in attr)
    py_us = statistics.median(b for _, b in attr)

    n = args.steps
    med = {k: statistics.median(v) for k, v in cpu.items()}
    med_wall = {k: statistics.median(v) for k, v in wall.items()}
    result = {
        "frame_skip": fs, "control_period_s": raw.dt, "action_mode": raw.action_mode, "steps_per_repeat": n,
        "repeats": args.repeats, "episodes_per_repeat": resets["bare"], "clock": "process CPU time (wall in *_wall)",
        "bare_sim_steps_per_s": n / med["bare"], "env_steps_per_s": n / med["env"],
        "gym_make_env_steps_per_s": n / med["gym_make"],
        "bare_us_per_step": 1e6 * med["bare"] / n, "env_us_per_step": 1e6 * med["env"] / n,
        "gym_make_us_per_step": 1e6 * med["gym_make"] / n,
        "env_overhead": overhead(cpu, "env"), "gym_make_overhead": overhead(cpu, "gym_make"),
        "noise_floor_bare_vs_bare": overhead(cpu, "bare_again"),
        "env_overhead_wall": overhead(wall, "env"), "gym_make_overhead_wall": overhead(wall, "gym_make"),
        "env_steps_per_s_wall": n / med_wall["env"], "bare_sim_steps_per_s_wall": n / med_wall["bare"],
        "real_time_factor_env": n * raw.dt / med_wall["env"],
        "attributed_sim_us_per_step": sim_us, "attributed_env_python_us_per_step": py_us,
        "attributed_env_overhead": py_us / sim_us,
        "cpu_s": cpu, "wall_s": wall, "python": platform.python_version(), "machine": platform.machine(),
    }
    print(f"control period {raw.dt * 1e3:.1f} ms (frame_skip {fs}), {n} steps x {args.repeats} repeats, "
          f"{resets['bare']} episodes per repeat; medians, process CPU time (wall clock in brackets)")
    print(f"  bare simulator : {result['bare_sim_steps_per_s']:8.0f} steps/s  ({result['bare_us_per_step']:.1f} us)"
          f"  [{result['bare_sim_steps_per_s_wall']:.0f} steps/s]")
    print(f"  CPGWalkEnv     : {result['env_steps_per_s']:8.0f} steps/s  ({result['env_us_per_step']:.1f} us)"
          f"  overhead {100 * result['env_overhead']:+.1f} %  [{100 * result['env_overhead_wall']:+.1f} %]")
    print(f"  gym.make env   : {result['gym_make_env_steps_per_s']:8.0f} steps/s  "
          f"({result['gym_make_us_per_step']:.1f} us)  overhead {100 * result['gym_make_overhead']:+.1f} %  "
          f"[{100 * result['gym_make_overhead_wall']:+.1f} %]")
    print(f"  bare again     : {n / med['bare_again']:8.0f} steps/s  (A/A control: "
          f"{100 * result['noise_floor_bare_vs_bare']:+.1f} % is the noise of this measurement)")
    print(f"  attribution    : {py_us:.1f} us of env Python per step next to {sim_us:.1f} us in Simulator.step "
          f"(wall clock, same steps) = {100 * py_us / sim_us:+.1f} %")
    if args.json is not None:
        atomic_write_text(args.json, json.dumps(result, indent=2) + "\n")
        print(f"wrote {args.json}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""How often a gait falls from the env's noisy starts without any push: for each start-noise scale of
``cpgwalk/CPGWalk-v0`` (``reset_noise_scale``), 16 episodes of 6 s (600 control steps of 10 ms, the RL task's
length) with seeds 0-15 and a zero residual action; a fall ends an episode (``terminated``). Prints the count and
the seeds that fell with their fall times. Our choices: the three scales (the env default 5e-3, 1e-3 and the RL
task's 2e-4), 16 seeds, 6 s. Output of record: ``docs/gait/start_noise.txt``.

    python docs/gait/start_noise.py tuned tuned_heel tuned_stiff > docs/gait/start_noise.txt
"""

from __future__ import annotations

import sys

import gymnasium as gym
import numpy as np

import cpgwalk  # noqa: F401  (registers the env)

SCALES = (5e-3, 1e-3, 2e-4)


def falls(config: str, scale: float, seeds: int = 16) -> dict[int, float]:
    """{seed: fall time [s]} of the ``seeds`` unpushed 6 s episodes of ``config`` that end in a fall."""
    out = {}
    for seed in range(seeds):
        env = gym.make("cpgwalk/CPGWalk-v0", config=config, action_mode="residual", frame_skip=100,
                       reset_noise_scale=scale, max_episode_steps=600)
        env.reset(seed=seed)
        action = np.zeros(env.action_space.shape)
        steps = 0
        while True:
            _, _, terminated, truncated, _ = env.step(action)
            steps += 1
            if terminated or truncated:
                if terminated:
                    out[seed] = steps * 0.01
                break
        env.close()
    return out


def main(names: list[str]) -> int:
    from cpgwalk.config import ConfigError, load_config

    try:
        for name in names:
            load_config(name)  # one clear line for a bad name, before any work
    except ConfigError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    for name in names:
        for s in SCALES:
            f = falls(name, s)
            detail = ", ".join(f"{k}: {v:.2f} s" for k, v in f.items())
            print(f"{name} reset_noise_scale {s:g}: fell in {len(f)} of 16" + (f" (seed: fall time {detail})"
                                                                                if f else ""), flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:] or ["tuned"]))

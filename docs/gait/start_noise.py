"""How often a gait falls from the env's noisy starts without any push: for each start-noise scale of
``cpgwalk/CPGWalk-v0`` (``reset_noise_scale``), 16 episodes of 6 s (600 control steps of 10 ms, the RL task's
length) with seeds 0-15 and a zero residual action; a fall ends an episode (``terminated``).

    python docs/gait/start_noise.py tuned tuned_stiff
"""

from __future__ import annotations

import sys

import gymnasium as gym
import numpy as np

import cpgwalk  # noqa: F401  (registers the env)

SCALES = (5e-3, 1e-3, 2e-4)


def falls(config: str, scale: float, seeds: int = 16) -> int:
    """Number of the ``seeds`` unpushed 6 s episodes of ``config`` that end in a fall."""
    n = 0
    for seed in range(seeds):
        env = gym.make("cpgwalk/CPGWalk-v0", config=config, action_mode="residual", frame_skip=100,
                       reset_noise_scale=scale, max_episode_steps=600)
        env.reset(seed=seed)
        action = np.zeros(env.action_space.shape)
        while True:
            _, _, terminated, truncated, _ = env.step(action)
            if terminated or truncated:
                n += int(terminated)
                break
        env.close()
    return n


if __name__ == "__main__":
    for name in sys.argv[1:] or ["tuned"]:
        print(name, ", ".join(f"reset_noise_scale {s:g}: fell in {falls(name, s)} of 16" for s in SCALES), flush=True)

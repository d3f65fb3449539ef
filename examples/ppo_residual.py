"""PPO on residual muscle inputs of the Aoi et al. (2010) walker, trained under random pushes.

The policy adds 18 residual inputs to the paper's muscle commands (``action_mode="residual"``). Training runs on
a vectorised env (SB3 ``SubprocVecEnv``, or ``DummyVecEnv`` with ``--vec dummy``) whose every episode gets a
random horizontal push on the HAT (``push_randomization``). The trained policy is saved, loaded back and
evaluated with the zero-residual baseline (the paper's controller alone) on the same held-out pushes (drawn from
a separate random stream, passed with ``reset(options={"push": ...})``, same reset seeds for both).

Success = an episode of ``--episode-seconds`` without a fall. Results are printed and written to
``OUT/results.json``; ``OUT`` also gets the model (``ppo_residual.zip``) and the resolved model config.

Example (about a minute on 2 cores)::

    python examples/ppo_residual.py --out /tmp/ppo_residual --timesteps 20000 --n-envs 2 --seed 0
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from pathlib import Path

import gymnasium as gym
import numpy as np

import cpgwalk  # noqa: F401  (registers cpgwalk/CPGWalk-v0)
from cpgwalk.config import atomic_write_text, dump_config

ENV_ID = "cpgwalk/CPGWalk-v0"


def parse_args(argv: list[str] | None = None) -> argparse.Namespace:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--out", type=Path, required=True, help="output folder (model, results.json, config)")
    p.add_argument("--timesteps", type=int, default=20_000, help="PPO training steps (default 20000)")
    p.add_argument("--n-envs", type=int, default=2, help="parallel training envs (default 2)")
    p.add_argument("--seed", type=int, default=0, help="seed of training, pushes and evaluation (default 0)")
    p.add_argument("--vec", choices=("subproc", "dummy"), default="subproc",
                   help="vectorisation: SB3 SubprocVecEnv (processes) or DummyVecEnv (default subproc)")
    p.add_argument("--config", default=None, help="model config YAML (default: the env's, configs/tuned.yaml)")
    p.add_argument("--frame-skip", type=int, default=100, help="0.1 ms steps per control step (default 100)")
    p.add_argument("--episode-seconds", type=float, default=6.0, help="episode length [s] (default 6)")
    p.add_argument("--push-force", type=float, default=100.0, help="max |push force| [N] (default 100)")
    p.add_argument("--reset-noise", type=float, default=1e-3, help="env reset_noise_scale (default 1e-3)")
    p.add_argument("--log-std-init", type=float, default=-2.0,
                   help="initial log std of the Gaussian policy (default -2: small residuals at first)")
    p.add_argument("--push-start", type=float, nargs=2, default=(1.5, 4.0), metavar=("LO", "HI"),
                   help="push start time range [s] (default 1.5 4.0)")
    p.add_argument("--push-duration", type=float, default=0.1, help="push duration [s] (default 0.1, as the paper)")
    p.add_argument("--eval-episodes", type=int, default=10, help="held-out pushes for evaluation (default 10)")
    p.add_argument("--n-steps", type=int, default=256, help="PPO rollout length per env (default 256)")
    p.add_argument("--device", default="cpu", help="torch device (default cpu)")
    return p.parse_args(argv)


def evaluate(policy, env: gym.Env, pushes: list[dict], seeds: list[int]) -> dict:
    """Run one episode per held-out push; ``policy(obs) -> action``."""
    episodes = []
    for push, seed in zip(pushes, seeds, strict=True):
        obs, _ = env.reset(seed=seed, options={"push": push})
        ret, n, terminated, truncated = 0.0, 0, False, False
        while not (terminated or truncated):
            obs, r, terminated, truncated, info = env.step(policy(obs))
            ret += float(r)
            n += 1
        gm = env.unwrapped.gait_measures()
        episodes.append({"push": push, "seed": seed, "return": ret, "steps": n, "fell": bool(terminated),
                         "diverged": bool(info["diverged"]), "time_walked_s": gm["time_walked_s"],
                         "distance_m": gm["distance_m"]})
    returns = np.array([e["return"] for e in episodes])
    return {
        "mean_return": float(returns.mean()), "std_return": float(returns.std()),
        "success_rate": float(np.mean([not e["fell"] for e in episodes])),
        "mean_time_walked_s": float(np.mean([e["time_walked_s"] for e in episodes])),
        "mean_distance_m": float(np.mean([e["distance_m"] for e in episodes])),
        "episodes": episodes,
    }


def main(argv: list[str] | None = None) -> int:
    args = parse_args(argv)
    try:
        import torch
        from stable_baselines3 import PPO
        from stable_baselines3.common.env_util import make_vec_env
        from stable_baselines3.common.vec_env import DummyVecEnv, SubprocVecEnv
    except ImportError as exc:
        print(f"this example needs the [rl] extra (stable-baselines3, torch): {exc}", file=sys.stderr)
        return 2
    torch.set_num_threads(1)  # the envs use the cores; small MLPs gain nothing from more threads

    out: Path = args.out
    out.mkdir(parents=True, exist_ok=True)
    push_range = {"force_N": (-args.push_force, args.push_force), "start_s": tuple(args.push_start),
                  "duration_s": (args.push_duration, args.push_duration)}
    env_kwargs = {"config": args.config, "action_mode": "residual", "frame_skip": args.frame_skip,
                  "reset_noise_scale": args.reset_noise}
    probe = gym.make(ENV_ID, **env_kwargs)
    dt = probe.unwrapped.dt
    max_steps = max(1, int(round(args.episode_seconds / dt)))
    dump_config(probe.unwrapped.config, out / "config.resolved.yaml", header="model config of this PPO run")
    probe.close()

    # ------------------------------------------------------------------ training (vectorised, random pushes)
    vec_cls = SubprocVecEnv if args.vec == "subproc" and args.n_envs > 1 else DummyVecEnv
    venv = make_vec_env(ENV_ID, n_envs=args.n_envs, seed=args.seed, vec_env_cls=vec_cls,
                        env_kwargs={**env_kwargs, "push_randomization": push_range, "max_episode_steps": max_steps})
    model = PPO("MlpPolicy", venv, n_steps=args.n_steps, batch_size=64, n_epochs=5, learning_rate=3e-4,
                gamma=0.99, gae_lambda=0.95, policy_kwargs={"net_arch": [64, 64], "log_std_init": args.log_std_init},
                seed=args.seed, device=args.device, verbose=0)
    t0 = time.perf_counter()
    model.learn(total_timesteps=args.timesteps)
    train_s = time.perf_counter() - t0
    venv.close()
    model_path = out / "ppo_residual.zip"
    model.save(model_path)

    # ------------------------------------------------------------------ load back and check it is the same policy
    loaded = PPO.load(model_path, device=args.device)
    probe_obs = np.stack([gym.make(ENV_ID, **env_kwargs).reset(seed=s)[0] for s in range(3)])
    same = np.array_equal(model.predict(probe_obs, deterministic=True)[0],
                          loaded.predict(probe_obs, deterministic=True)[0])
    if not same:
        print("error: the loaded policy differs from the trained one", file=sys.stderr)
        return 1

    # ------------------------------------------------------------------ held-out evaluation: trained vs baseline
    eval_rng = np.random.default_rng(np.random.SeedSequence(args.seed).spawn(2)[1])  # not the training stream
    pushes = [{"force_N": float(eval_rng.uniform(*push_range["force_N"])),
               "start_s": float(eval_rng.uniform(*push_range["start_s"])),
               "duration_s": args.push_duration} for _ in range(args.eval_episodes)]
    seeds = [int(s) for s in eval_rng.integers(10**6, 2 * 10**6, args.eval_episodes)]
    eval_env = gym.make(ENV_ID, max_episode_steps=max_steps, **env_kwargs)
    zero = np.zeros(eval_env.action_space.shape, np.float32)
    trained = evaluate(lambda o: loaded.predict(o, deterministic=True)[0], eval_env, pushes, seeds)
    baseline = evaluate(lambda o: zero, eval_env, pushes, seeds)
    eval_env.close()

    results = {
        "command": " ".join([Path(sys.argv[0]).name, *(sys.argv[1:] if argv is None else argv)]),
        "args": {k: (str(v) if isinstance(v, Path) else v) for k, v in vars(args).items()},
        "env": {"id": ENV_ID, **env_kwargs, "control_period_s": dt, "max_episode_steps": max_steps,
                "push_randomization": push_range},
        "train": {"timesteps": int(model.num_timesteps), "wall_s": train_s, "vec_env": vec_cls.__name__,
                  "n_envs": args.n_envs},
        "model_path": str(model_path), "loaded_policy_matches": same,
        "trained": trained, "baseline": baseline,
    }
    atomic_write_text(out / "results.json", json.dumps(results, indent=2, allow_nan=False,
                                                       default=lambda v: None) + "\n")

    print(f"PPO residual: {model.num_timesteps} steps in {train_s:.1f} s ({vec_cls.__name__}, {args.n_envs} envs); "
          f"held-out pushes: {args.eval_episodes} episodes of {args.episode_seconds:g} s")
    print(f"{'':10s} {'return':>16s} {'success':>8s} {'walked [s]':>11s} {'distance [m]':>13s}")
    for name, r in (("trained", trained), ("baseline", baseline)):
        print(f"{name:10s} {r['mean_return']:8.2f} +- {r['std_return']:5.2f} {r['success_rate']:8.2f} "
              f"{r['mean_time_walked_s']:11.2f} {r['mean_distance_m']:13.2f}")
    print(f"wrote {out / 'results.json'} and {model_path}")
    return 0 if all(math.isfinite(r["mean_return"]) for r in (trained, baseline)) else 1


if __name__ == "__main__":
    sys.exit(main())

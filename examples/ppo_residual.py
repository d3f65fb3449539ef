"""Residual RL on the Aoi et al. (2010) walker: learn muscle-input residuals that recover from pushes.

The policy adds 18 residual inputs to the spinal controller's muscle commands (``action_mode="residual"`` of
``cpgwalk/CPGWalk-v0``) on ``configs/tuned_stiff.yaml``, the default gait up to session 8, which the committed
policies in ``docs/rl/`` were trained on (``env_kwargs.config`` of the task pins it). Every training episode gets
one horizontal push on the HAT (magnitude, direction, onset and duration drawn from
``examples/hyperparams/task.yml``); a curriculum scales the push magnitudes up from 60 % to 100 % over the first
30 % of training. Observations are normalised with SB3's ``VecNormalize`` (its statistics are saved beside the
policy). The env itself is unchanged: reward, dynamics and termination are the registered env's
(``help(cpgwalk.envs.walk.CPGWalkEnv)``), so the env id stays ``-v0``.

Sub-commands
------------
``train``     train PPO or SAC (hyper-parameters in RL Zoo YAML: ``examples/hyperparams/{ppo,sac}.yml``) on
              ``--workers`` processes that each step a group of the envs per message (``--vec batched``,
              :class:`cpgwalk.envs.batched_vec_env.BatchedSubprocVecEnv`; or ``--vec subproc``, SB3's
              ``SubprocVecEnv`` with a process per env; or ``--vec dummy``); writes ``OUT/policy.zip``,
              ``OUT/vecnormalize.pkl``, ``OUT/run.json``, ``OUT/logs/`` (SB3 ``progress.csv`` + TensorBoard,
              ``monitor_*.csv``), ``OUT/learning_curve.png``.
``evaluate``  N held-out push episodes drawn from ``--seed`` (``np.random.Generator``) for the policy and for
              the zero-residual baseline on the *same* pushes and reset seeds; writes a JSON with success rates
              (Wilson 95 % intervals), returns and every push.
``bench``     env steps/s: one env in-process and the vectorised setups (``SubprocVecEnv`` with 2 and 4 envs;
              ``BatchedSubprocVecEnv`` with 2 workers x 2 and 2 x 4 envs).
``video``     one held-out push as a GIF, for the policy (or the baseline with ``--baseline``).
``plot``      redraw ``learning_curve.png`` of a training folder.

Examples::

    python examples/ppo_residual.py train --algo ppo --out runs/ppo --timesteps 2000000 --max-minutes 15
    python examples/ppo_residual.py evaluate --policy docs/rl/ppo/policy.zip --episodes 200 --seed 1 \\
        --json docs/rl/ppo/heldout.json
    python examples/ppo_residual.py video --policy docs/rl/ppo/policy.zip --seed 3 --gif /tmp/ppo.gif

Bad input (a missing file, a wrong value) prints one line ``error: ...`` and exits with status 2.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
import os
import pickle
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

import gymnasium as gym
import numpy as np
import yaml

import cpgwalk  # noqa: F401  (registers cpgwalk/CPGWalk-v0)
from cpgwalk.io import atomic_write_bytes, atomic_write_text

HERE = Path(__file__).resolve().parent
HYPERPARAMS = HERE / "hyperparams"
ENV_ID = "cpgwalk/CPGWalk-v0"
ALGOS = ("ppo", "sac")
RL_EXTRA = "this command needs the [rl] extra: pip install 'stable-baselines3>=2.3' 'torch>=2.2' tensorboard"
ZOO_RUNNER_KEYS = ("n_envs", "n_timesteps", "policy", "normalize")


class UsageError(Exception):
    """Bad input: reported as one line ``error: ...`` with exit status 2."""


# ============================================================================================ task
@dataclass
class Task:
    """The push-recovery task (``examples/hyperparams/task.yml``).

    Attributes
    ----------
    env_kwargs : dict
        Keywords of ``gym.make(ENV_ID, ...)`` (action mode, frame skip, residual scale, ...).
    episode_seconds : float
        Episode length [s] (``max_episode_steps`` = round(episode_seconds / control period)).
    force_N, start_s, duration_s : (float, float)
        Uniform ranges of the push magnitude [N], onset [s] and duration [s].
    direction : str
        ``"both"`` (sign + or - with probability 1/2), ``"forward"`` or ``"backward"``.
    curriculum_start, curriculum_ramp : float
        Training only: push-magnitude scale at step 0, and the fraction of training after which it is 1.
    val_episodes, val_every, val_seed : int
        Validation pushes during training (a seed of its own).
    """

    env_kwargs: dict = field(default_factory=dict)
    episode_seconds: float = 6.0
    force_N: tuple[float, float] = (60.0, 160.0)
    start_s: tuple[float, float] = (1.5, 3.0)
    duration_s: tuple[float, float] = (0.1, 0.1)
    direction: str = "both"
    curriculum_start: float = 0.6
    curriculum_ramp: float = 0.3
    val_episodes: int = 24
    val_every: int = 300_000
    val_seed: int = 987654321

    @classmethod
    def load(cls, path: str | os.PathLike) -> "Task":
        """Read and check a task YAML; raises :class:`UsageError` on any problem."""
        path = Path(path)
        if not path.is_file():
            raise UsageError(f"task file {path} not found")
        try:
            d = yaml.safe_load(path.read_text()) or {}
        except yaml.YAMLError as exc:
            raise UsageError(f"task file {path}: not valid YAML ({str(exc).splitlines()[0]})") from None
        return cls.from_dict(d, str(path))

    @classmethod
    def from_dict(cls, d: dict, where: str = "task") -> "Task":
        """Build from the YAML layout (or from :meth:`to_dict`); raises :class:`UsageError`."""
        if not isinstance(d, dict):
            raise UsageError(f"{where}: expected a mapping")
        if d.get("env_id", ENV_ID) != ENV_ID:
            raise UsageError(f"{where}: env_id must be {ENV_ID}, got {d.get('env_id')!r}")
        push, cur, val = d.get("push") or {}, d.get("curriculum") or {}, d.get("validation") or {}

        def rng(name: str, default: tuple[float, float]) -> tuple[float, float]:
            v = push.get(name, default)
            try:
                lo, hi = (float(x) for x in v)
            except (TypeError, ValueError):
                raise UsageError(f"{where}: push.{name} must be [low, high], got {v!r}") from None
            if not (math.isfinite(lo) and math.isfinite(hi) and 0 <= lo <= hi):
                raise UsageError(f"{where}: push.{name} must be finite with 0 <= low <= high, got {v!r}")
            return lo, hi

        t = cls(env_kwargs=dict(d.get("env_kwargs") or {}), episode_seconds=float(d.get("episode_seconds", 6.0)),
                force_N=rng("force_N", (60.0, 160.0)), start_s=rng("start_s", (1.5, 3.0)),
                duration_s=rng("duration_s", (0.1, 0.1)), direction=str(push.get("direction", "both")),
                curriculum_start=float(cur.get("start_level", 0.6)),
                curriculum_ramp=float(cur.get("ramp_fraction", 0.3)),
                val_episodes=int(val.get("episodes", 24)), val_every=int(val.get("every_steps", 300_000)),
                val_seed=int(val.get("seed", 987654321)))
        if t.direction not in ("both", "forward", "backward"):
            raise UsageError(f"{where}: push.direction must be both, forward or backward, got {t.direction!r}")
        if not (math.isfinite(t.episode_seconds) and t.episode_seconds > 0):
            raise UsageError(f"{where}: episode_seconds must be > 0, got {t.episode_seconds!r}")
        if t.start_s[1] + t.duration_s[1] > t.episode_seconds:
            raise UsageError(f"{where}: the latest push ends after the episode ({t.episode_seconds} s)")
        if not (0 <= t.curriculum_start <= 1 and 0 <= t.curriculum_ramp <= 1):
            raise UsageError(f"{where}: curriculum start_level and ramp_fraction must be in [0, 1]")
        if t.env_kwargs.get("action_mode", "residual") != "residual":
            raise UsageError(f"{where}: env_kwargs.action_mode must be residual (the baseline is a zero residual)")
        if t.val_episodes < 0 or t.val_every < 1:
            raise UsageError(f"{where}: validation.episodes must be >= 0 and every_steps >= 1")
        return t

    def to_dict(self) -> dict:
        """The YAML layout (stored in ``run.json``)."""
        return {"env_id": ENV_ID, "env_kwargs": self.env_kwargs, "episode_seconds": self.episode_seconds,
                "push": {"force_N": list(self.force_N), "direction": self.direction, "start_s": list(self.start_s),
                         "duration_s": list(self.duration_s)},
                "curriculum": {"start_level": self.curriculum_start, "ramp_fraction": self.curriculum_ramp},
                "validation": {"episodes": self.val_episodes, "every_steps": self.val_every, "seed": self.val_seed}}

    def make_env(self, **extra) -> gym.Env:
        """``gym.make`` of the task's env with its time limit (``extra`` adds keywords, e.g. render_mode)."""
        probe_dt = self.env_kwargs.get("frame_skip", 100) * 1e-4
        env = gym.make(ENV_ID, max_episode_steps=self.max_steps(probe_dt), **self.env_kwargs, **extra)
        dt = env.unwrapped.dt
        if self.max_steps(dt) != env.spec.max_episode_steps:  # a config with another integrator step
            env.close()
            env = gym.make(ENV_ID, max_episode_steps=self.max_steps(dt), **self.env_kwargs, **extra)
        return env

    def max_steps(self, dt: float) -> int:
        """Control steps per episode."""
        return max(1, int(round(self.episode_seconds / dt)))

    def sample_push(self, rng: np.random.Generator, level: float = 1.0) -> dict[str, float]:
        """One push ``{"force_N", "start_s", "duration_s"}`` (force signed) from the task's ranges.

        ``level`` scales the magnitude range (curriculum); the draws are always made in the same order
        (magnitude, sign, onset, duration), so a seed gives the same onsets at every level.
        """
        mag = float(rng.uniform(*self.force_N)) * level
        sign = rng.random() < 0.5
        if self.direction == "forward":
            sign = False
        elif self.direction == "backward":
            sign = True
        return {"force_N": -mag if sign else mag, "start_s": float(rng.uniform(*self.start_s)),
                "duration_s": float(rng.uniform(*self.duration_s))}

    def heldout(self, seed: int, n: int) -> list[dict]:
        """``n`` held-out episodes ``{"push", "reset_seed"}`` drawn from ``np.random.default_rng(seed)``."""
        rng = np.random.default_rng(seed)
        return [{"push": self.sample_push(rng), "reset_seed": int(rng.integers(2**31 - 1))} for _ in range(n)]


class PushTask(gym.Wrapper):
    """Gives every episode without a ``push`` option a random push of the :class:`Task` (curriculum ``level``).

    Pushes are drawn from a generator seeded from the env's own seed stream, so a seeded vector env is
    reproducible. At the end of an episode ``info["is_success"]`` is True when it ended without a fall (SB3 logs
    it as ``rollout/success_rate``) and ``info["push_force_N"]`` is the episode's push.
    """

    def __init__(self, env: gym.Env, task: Task, level: float = 1.0):
        super().__init__(env)
        self.task = task
        self.level = float(level)
        self._rng = np.random.default_rng()
        self._push: dict[str, float] = {}

    def set_level(self, level: float) -> None:
        """Curriculum: scale the push magnitude range by ``level`` (from the next episode on)."""
        self.level = float(level)

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        if seed is not None:
            self._rng = np.random.default_rng(np.random.SeedSequence(seed).spawn(1)[0])
        options = dict(options or {})
        if "push" not in options:
            options["push"] = self.task.sample_push(self._rng, self.level)
        self._push = options["push"]
        return self.env.reset(seed=seed, options=options)

    def step(self, action):
        obs, r, terminated, truncated, info = self.env.step(action)
        if terminated or truncated:
            info["is_success"] = bool(not terminated)
            info["push_force_N"] = float(self._push.get("force_N", 0.0))
        return obs, r, terminated, truncated, info


# ============================================================================================ hyper-parameters
def load_hyperparams(path: str | os.PathLike, torch_nn=None) -> dict:
    """Read an RL Zoo hyper-parameter YAML and return the entry of ``cpgwalk/CPGWalk-v0``.

    ``policy_kwargs`` and ``normalize`` may be strings, as in the Zoo (``"dict(net_arch=[64, 64])"``); they are
    evaluated with only ``dict``, ``nn`` (``torch.nn``), ``True``, ``False`` and ``None`` in scope.
    """
    path = Path(path)
    if not path.is_file():
        raise UsageError(f"hyper-parameter file {path} not found")
    try:
        d = yaml.safe_load(path.read_text()) or {}
    except yaml.YAMLError as exc:
        raise UsageError(f"{path}: not valid YAML ({str(exc).splitlines()[0]})") from None
    if not isinstance(d, dict) or ENV_ID not in d or not isinstance(d[ENV_ID], dict):
        raise UsageError(f"{path}: needs a top-level mapping {ENV_ID!r} (RL Zoo format)")
    hp = dict(d[ENV_ID])
    scope = {"dict": dict, "nn": torch_nn, "True": True, "False": False, "None": None}
    for key in ("policy_kwargs", "normalize"):
        if isinstance(hp.get(key), str):
            try:
                hp[key] = eval(hp[key], {"__builtins__": {}}, scope)  # noqa: S307  (RL Zoo convention)
            except Exception as exc:  # noqa: BLE001
                raise UsageError(f"{path}: {key} {hp[key]!r} does not evaluate ({exc})") from None
    return hp


# ============================================================================================ statistics
def wilson(k: int, n: int, z: float = 1.959963984540054) -> tuple[float, float]:
    """Wilson score interval (95 % by default) of a binomial proportion ``k / n``; (0, 1) when n = 0."""
    if n == 0:
        return 0.0, 1.0
    p = k / n
    den = 1 + z * z / n
    centre = (p + z * z / (2 * n)) / den
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / den
    lo = 0.0 if k == 0 else max(0.0, centre - half)  # exact ends (rounding leaves ~1e-17 otherwise)
    hi = 1.0 if k == n else min(1.0, centre + half)
    return lo, hi


def newcombe_diff(k1: int, n1: int, k2: int, n2: int) -> tuple[float, float]:
    """Newcombe's (method 10) 95 % interval of p1 - p2 from the two Wilson intervals (unpaired, conservative
    for paired data)."""
    p1, p2 = k1 / n1, k2 / n2
    l1, u1 = wilson(k1, n1)
    l2, u2 = wilson(k2, n2)
    d = p1 - p2
    return d - math.sqrt((p1 - l1) ** 2 + (u2 - p2) ** 2), d + math.sqrt((u1 - p1) ** 2 + (p2 - l2) ** 2)


def summarize(episodes: list[dict]) -> dict:
    """success_rate (+ Wilson interval), return_mean/std, mean time walked and distance of episode records."""
    n = len(episodes)
    k = sum(e["success"] for e in episodes)
    ret = np.array([e["return"] for e in episodes], float)
    lo, hi = wilson(k, n)
    return {"success_rate": k / n if n else math.nan, "success_ci95": [lo, hi], "successes": int(k),
            "return_mean": float(ret.mean()) if n else math.nan, "return_std": float(ret.std()) if n else math.nan,
            "time_walked_mean_s": float(np.mean([e["time_walked_s"] for e in episodes])) if n else math.nan,
            "distance_mean_m": float(np.mean([e["distance_m"] for e in episodes])) if n else math.nan}


# ============================================================================================ policies
class LoadedPolicy:
    """A trained policy and its observation normalisation, as a callable ``obs -> action`` (deterministic).

    Parameters
    ----------
    policy_path : path
        The SB3 zip (``policy.zip``). Beside it: ``run.json`` (algorithm, task) and ``vecnormalize.pkl``.
    """

    def __init__(self, policy_path: str | os.PathLike, device: str = "cpu"):
        policy_path = Path(policy_path)
        if not policy_path.is_file():
            raise UsageError(f"policy file {policy_path} not found")
        meta_path = policy_path.parent / "run.json"
        if not meta_path.is_file():
            raise UsageError(f"{meta_path} not found (train writes it beside the policy)")
        try:
            self.meta = json.loads(meta_path.read_text())
            algo = self.meta["algo"]
            self.task = Task.from_dict(self.meta["task"], str(meta_path))
        except (json.JSONDecodeError, KeyError, TypeError) as exc:
            raise UsageError(f"{meta_path}: not a run.json of this script ({exc})") from None
        if algo not in ALGOS:
            raise UsageError(f"{meta_path}: unknown algo {algo!r}")
        sb3 = _import_sb3()
        try:
            self.model = sb3[algo.upper()].load(policy_path, device=device)
        except Exception as exc:  # noqa: BLE001  (a corrupt zip raises many kinds)
            raise UsageError(f"{policy_path}: cannot load the {algo.upper()} policy ({type(exc).__name__}: {exc})") \
                from None
        self.algo = algo
        self.obs_rms = None
        vn_path = policy_path.parent / self.meta.get("vecnormalize", "vecnormalize.pkl")
        if self.meta.get("vecnormalize"):
            if not vn_path.is_file():
                raise UsageError(f"{vn_path} not found (the policy was trained with VecNormalize)")
            with open(vn_path, "rb") as fh:
                vn = pickle.load(fh)  # a VecNormalize without its venv; only its statistics are used
            self.obs_rms, self.clip_obs, self.epsilon = vn.obs_rms, float(vn.clip_obs), float(vn.epsilon)

    def normalize(self, obs: np.ndarray) -> np.ndarray:
        """The observation as the policy saw it in training (VecNormalize's frozen statistics)."""
        if self.obs_rms is None:
            return obs
        o = (obs - self.obs_rms.mean) / np.sqrt(self.obs_rms.var + self.epsilon)
        return np.clip(o, -self.clip_obs, self.clip_obs).astype(np.float32)

    def __call__(self, obs: np.ndarray) -> np.ndarray:
        return self.model.predict(self.normalize(obs), deterministic=True)[0]


def _import_sb3() -> dict:
    try:
        import torch
        from stable_baselines3 import PPO, SAC
    except ImportError as exc:
        raise UsageError(f"{RL_EXTRA} ({exc})") from None
    torch.set_num_threads(1)  # the envs use the cores; small MLPs gain nothing from more threads
    return {"PPO": PPO, "SAC": SAC, "torch": torch}


def run_episode(env: gym.Env, policy: Callable[[np.ndarray], np.ndarray], push: dict, reset_seed: int) -> dict:
    """One episode with a given push and reset seed; returns its record (return, success, time walked, ...)."""
    obs, _ = env.reset(seed=reset_seed, options={"push": push})
    ret, n, terminated, truncated, info = 0.0, 0, False, False, {}
    while not (terminated or truncated):
        obs, r, terminated, truncated, info = env.step(policy(obs))
        ret += float(r)
        n += 1
    gm = env.unwrapped.gait_measures()
    return {"return": ret, "steps": n, "success": bool(not terminated), "fell": bool(info.get("fell", False)),
            "diverged": bool(info.get("diverged", False)), "time_walked_s": float(gm["time_walked_s"]),
            "distance_m": float(gm["distance_m"])}


def _eval_chunk(args: tuple) -> tuple[list[dict], list[dict]]:
    """Worker: (policy path or None, task dict, episodes) -> (policy records, baseline records)."""
    policy_path, task_d, episodes = args
    task = Task.from_dict(task_d)
    env = task.make_env()
    zero = np.zeros(env.action_space.shape, np.float32)
    pol = LoadedPolicy(policy_path) if policy_path else None
    out_p, out_b = [], []
    for ep in episodes:
        if pol is not None:
            out_p.append(run_episode(env, pol, ep["push"], ep["reset_seed"]))
        out_b.append(run_episode(env, lambda o: zero, ep["push"], ep["reset_seed"]))
    env.close()
    return out_p, out_b


def evaluate_heldout(policy_path: str | None, task: Task, episodes: list[dict], workers: int = 1) -> dict:
    """Run the policy (if given) and the zero-residual baseline on the same held-out episodes."""
    workers = max(1, min(workers, len(episodes)))
    chunks = [episodes[i::workers] for i in range(workers)]
    jobs = [(policy_path, task.to_dict(), c) for c in chunks]
    if workers == 1:
        results = [_eval_chunk(jobs[0])]
    else:
        import multiprocessing as mp
        from concurrent.futures import ProcessPoolExecutor

        with ProcessPoolExecutor(workers, mp_context=mp.get_context("spawn")) as ex:
            results = list(ex.map(_eval_chunk, jobs))
    pol = [None] * len(episodes)
    base = [None] * len(episodes)
    for w, (rp, rb) in enumerate(results):  # undo the round-robin split
        for j, idx in enumerate(range(w, len(episodes), workers)):
            base[idx] = rb[j]
            if rp:
                pol[idx] = rp[j]
    out = {"baseline": summarize(base), "baseline_episodes": base}
    if policy_path:
        out["policy"] = summarize(pol)
        out["policy_episodes"] = pol
    return out


# ============================================================================================ training
def _callbacks(task: Task, total: int, max_minutes: float | None, val_fn):
    from stable_baselines3.common.callbacks import BaseCallback

    class Curriculum(BaseCallback):
        """Push-magnitude level: ``start_level`` at step 0, linear to 1 at ``ramp_fraction`` of training
        (of the steps, or of the wall-time budget ``--max-minutes`` if that comes first)."""

        def __init__(self):
            super().__init__()
            self.level = None

        def _level(self) -> float:
            # progress through training: by steps, or by wall time when a budget is given (whichever is further)
            prog = (self.num_timesteps - self.start) / total
            if max_minutes is not None:
                prog = max(prog, (time.perf_counter() - self.t0) / (60 * max_minutes))
            frac = 1.0 if task.curriculum_ramp <= 0 else min(1.0, prog / task.curriculum_ramp)
            return task.curriculum_start + (1.0 - task.curriculum_start) * frac

        def _on_training_start(self) -> None:
            self.t0 = time.perf_counter()
            self.start = self.num_timesteps
            self._apply()

        def _apply(self) -> None:
            lvl = round(self._level(), 3)
            if lvl != self.level:
                self.training_env.env_method("set_level", lvl)
                self.level = lvl
            self.logger.record("curriculum/level", self.level)

        def _on_step(self) -> bool:
            if self.n_calls % 64 == 0:
                self._apply()
            return True

    class Progress(BaseCallback):
        """tqdm progress bar (steps, steps/s), and a wall-time budget that stops training cleanly."""

        def _on_training_start(self) -> None:
            from tqdm import tqdm

            self.t0 = time.perf_counter()
            self.last = self.num_timesteps  # > 0 when a run is resumed
            self.bar = tqdm(total=self.last + total, initial=self.last, unit="step", dynamic_ncols=True,
                            mininterval=2.0, file=sys.stderr)

        def _on_step(self) -> bool:
            self.bar.update(self.num_timesteps - self.last)
            self.last = self.num_timesteps
            if max_minutes is not None and time.perf_counter() - self.t0 > 60 * max_minutes:
                self.bar.write(f"wall-time budget of {max_minutes:g} min reached at {self.num_timesteps} steps")
                return False
            return True

        def _on_training_end(self) -> None:
            self.bar.close()

    class Validation(BaseCallback):
        """Held-out validation pushes every ``val_every`` steps (success rate, return) into the logs."""

        def __init__(self):
            super().__init__()
            self.next = 0
            self.history: list[dict] = []

        def _on_step(self) -> bool:
            if val_fn is not None and self.num_timesteps >= self.next:
                self.next = self.num_timesteps + task.val_every
                t0 = time.perf_counter()
                s = val_fn(self.model, self.training_env)
                s.update(timesteps=int(self.num_timesteps), wall_s=time.perf_counter() - t0)
                self.history.append(s)
                self.logger.record("val/success_rate", s["success_rate"])
                self.logger.record("val/return_mean", s["return_mean"])
            return True

    return Curriculum(), Progress(), Validation()


VEC_CHOICES = ("batched", "subproc", "dummy")


def check_vec_args(kind: str, workers: int | None, n_envs: int) -> None:
    """Raise :class:`UsageError` (one line) for an unknown ``--vec`` or a ``--workers`` outside ``[1, n_envs]``."""
    if kind not in VEC_CHOICES:
        raise UsageError(f"--vec {kind!r}: choose one of {', '.join(VEC_CHOICES)}")
    if workers is not None and kind != "batched":
        raise UsageError(f"--workers applies to --vec batched only (got --vec {kind})")
    if workers is not None and not 1 <= workers <= n_envs:
        raise UsageError(f"--workers must be from 1 to the number of envs ({n_envs}), got {workers}")


def make_vec_env(kind: str, env_fns: list[Callable[[], gym.Env]], workers: int | None = None):
    """The vectorised env of ``--vec``: ``batched`` (``workers`` processes, each stepping a contiguous group of the
    envs per message; default ``min(len(env_fns), os.cpu_count())`` processes), ``subproc`` (SB3's
    ``SubprocVecEnv``, one process per env) or ``dummy`` (all envs in this process). One env is always a
    ``DummyVecEnv``: a worker process could only add a round trip per step.

    Returns
    -------
    (VecEnv, int)
        The vectorised env and its number of worker processes (0: the envs run in this process).
    """
    from stable_baselines3.common.vec_env import DummyVecEnv, SubprocVecEnv

    n = len(env_fns)
    check_vec_args(kind, workers, n)
    if n == 1 or kind == "dummy":
        return DummyVecEnv(env_fns), 0
    from cpgwalk.sim.warm import compile_core

    compile_core()  # the worker processes then only read numba's cache (cpgwalk.sim.warm)
    if kind == "subproc":
        return SubprocVecEnv(env_fns), n
    from cpgwalk.envs.batched_vec_env import BatchedSubprocVecEnv

    venv = BatchedSubprocVecEnv(env_fns, n_workers=workers)
    return venv, venv.n_workers


def cmd_train(args: argparse.Namespace) -> int:
    task = Task.load(args.task)
    sb3 = _import_sb3()
    torch = sb3["torch"]
    from stable_baselines3.common.logger import configure
    from stable_baselines3.common.monitor import Monitor
    from stable_baselines3.common.vec_env import VecNormalize

    hp_path = args.hyperparams or HYPERPARAMS / f"{args.algo}.yml"
    hp = load_hyperparams(hp_path, torch.nn)
    n_envs = int(args.n_envs or hp.get("n_envs", 1))
    total = int(args.timesteps or hp.get("n_timesteps", 100_000))
    if n_envs < 1 or total < 1:
        raise UsageError("--n-envs and --timesteps must be >= 1")
    check_vec_args(args.vec, args.workers, n_envs)
    if args.max_minutes is not None and not args.max_minutes > 0:
        raise UsageError("--max-minutes must be > 0")
    normalize = hp.get("normalize", False)
    norm_kwargs = normalize if isinstance(normalize, dict) else ({} if normalize else None)
    algo_kwargs = {k: v for k, v in hp.items() if k not in ZOO_RUNNER_KEYS}
    overrides: dict[str, Any] = {}
    for kv in args.set or []:
        key, sep, val = kv.partition("=")
        if not sep:
            raise UsageError(f"--set {kv!r}: use KEY=VALUE")
        overrides[key] = yaml.safe_load(val)
    algo_kwargs.update(overrides)
    policy_kwargs = dict(algo_kwargs.pop("policy_kwargs", {}) or {})
    residual_init = bool(algo_kwargs.pop("residual_init", args.algo == "sac"))

    out: Path = args.out
    prev = None
    if args.resume is not None:  # continue a finished run: its policy, statistics, logs and history
        prev_meta = args.resume / "run.json"
        if not (prev_meta.is_file() and (args.resume / "policy.zip").is_file()):
            raise UsageError(f"--resume {args.resume}: needs run.json and policy.zip from a train run")
        prev = json.loads(prev_meta.read_text())
        if prev.get("algo") != args.algo:
            raise UsageError(f"--resume {args.resume}: that run is {prev.get('algo')}, not {args.algo}")
        if args.resume.resolve() == out.resolve():
            raise UsageError("--resume needs another --out folder than the run it continues")
        task = Task.from_dict(prev["task"], str(prev_meta))
    out.mkdir(parents=True, exist_ok=True)
    logs = out / "logs"
    logs.mkdir(exist_ok=True)
    for old in logs.glob("monitor_*.csv"):
        old.unlink()
    if prev is not None:
        import shutil

        for i, f in enumerate(sorted((args.resume / "logs").glob("monitor_*.csv"))):
            shutil.copy(f, logs / f"monitor_prev{i}.monitor.csv")

    def thunk(rank: int):
        def make():
            env = PushTask(task.make_env(), task, level=task.curriculum_start)
            return Monitor(env, str(logs / f"monitor_{rank}"), info_keywords=("is_success", "push_force_N"))
        return make

    venv, vec_workers = make_vec_env(args.vec, [thunk(i) for i in range(n_envs)], args.workers)
    vec_name = type(venv).__name__
    venv.seed(args.seed)
    algo_cls = sb3[args.algo.upper()]
    if prev is not None:
        if prev.get("vecnormalize"):
            venv = VecNormalize.load(str(args.resume / prev["vecnormalize"]), venv)
            venv.training = True
            norm_kwargs = {}
        if "policy_kwargs" in overrides:
            venv.close()
            raise UsageError("--set policy_kwargs cannot change the network of a resumed run")
        # --set on resume replaces the saved attributes (e.g. n_steps=128 for 32 envs: the same 4096-step rollout)
        model = algo_cls.load(args.resume / "policy.zip", env=venv, device=args.device,
                              custom_objects=dict(overrides) or None)
        hp = {**prev["hyperparams"], **overrides}
        task_cb = dataclasses.replace(task, curriculum_start=1.0)  # the curriculum was done in that run
    else:
        if norm_kwargs is not None:
            venv = VecNormalize(venv, **norm_kwargs)
        try:
            model = algo_cls(hp.get("policy", "MlpPolicy"), venv, seed=args.seed, device=args.device, verbose=0,
                             policy_kwargs=policy_kwargs, **algo_kwargs)
        except TypeError as exc:
            venv.close()
            raise UsageError(f"{hp_path}: {exc}") from None
        if residual_init and args.algo == "sac":
            _residual_init_sac(model, torch)
        task_cb = task
    try:
        import torch.utils.tensorboard  # noqa: F401  (SB3's tensorboard output needs the tensorboard package)

        formats = ["csv", "tensorboard"]
    except ImportError:
        formats = ["csv"]
    model.set_logger(configure(str(logs), formats))

    val_eps = task.heldout(task.val_seed, task.val_episodes)
    dt = 1e-4 * task.env_kwargs.get("frame_skip", 100)
    val_env = task.make_env() if val_eps else None

    def val_fn(m, training_env):
        obs_norm = training_env.normalize_obs if isinstance(training_env, VecNormalize) else (lambda o: o)
        recs = [run_episode(val_env, lambda o: m.predict(obs_norm(o), deterministic=True)[0], e["push"],
                            e["reset_seed"]) for e in val_eps]
        return summarize(recs)

    cur, prog, val = _callbacks(task_cb, total, args.max_minutes, val_fn if val_eps else None)
    if prev is not None:
        val.history = list(prev.get("validation") or [])
        if val.history and val.history[-1].get("timesteps") == model.num_timesteps:
            val.history.pop()  # measured again at the start of this stage
    procs = f" in {vec_workers} worker processes" if vec_workers else ""
    print(f"training {args.algo.upper()} for up to {total} steps on {n_envs} {vec_name} envs{procs} "
          f"({hp_path}); logs in {logs}", file=sys.stderr)
    t0 = time.perf_counter()
    try:
        model.learn(total_timesteps=total, callback=[cur, val, prog], reset_num_timesteps=prev is None)
    except KeyboardInterrupt:
        print("interrupted: saving the policy as it is", file=sys.stderr)
    train_s = time.perf_counter() - t0
    stages = list((prev or {}).get("stages") or ([{k: prev.get(k) for k in ("timesteps", "train_wall_s", "command")}]
                                                 if prev else []))
    stages.append({"timesteps": int(model.num_timesteps), "train_wall_s": train_s,
                   "command": " ".join(["python", "examples/ppo_residual.py", *sys.argv[1:]])})
    train_s = sum(st["train_wall_s"] for st in stages)  # all stages of this policy
    steps = int(model.num_timesteps)
    final_val = None
    if val_eps and val.history and val.history[-1]["timesteps"] == steps:
        final_val = val.history[-1]  # the callback validated the last step already
    elif val_eps:
        final_val = val_fn(model, venv)
        final_val.update(timesteps=steps)
        val.history.append(final_val)

    # ------------------------------------------------------------------ save (each file atomically)
    tmp = out / ".policy.tmp.zip"
    model.save(tmp)
    os.replace(tmp, out / "policy.zip")
    if isinstance(venv, VecNormalize):
        atomic_write_bytes(out / "vecnormalize.pkl", pickle.dumps(venv))  # VecNormalize drops its venv
    venv.close()
    if val_env is not None:
        val_env.close()
    zero_val = None
    if val_eps:
        zero_val = evaluate_heldout(None, task, val_eps, workers=min(2, os.cpu_count() or 1))["baseline"]
    meta = {
        "algo": args.algo, "env_id": ENV_ID, "task": task.to_dict(), "control_period_s": dt,
        "max_episode_steps": task.max_steps(dt),
        "vecnormalize": "vecnormalize.pkl" if norm_kwargs is not None else None,
        "hyperparams_file": str(hp_path), "hyperparams": _jsonable(hp), "overrides": args.set or [],
        "seed": args.seed, "n_envs": n_envs, "vec_env": vec_name, "vec_workers": vec_workers,
        "timesteps": steps, "timesteps_requested": total, "train_wall_s": train_s,
        "train_steps_per_s": steps / train_s if train_s > 0 else None,
        "validation": val.history, "validation_baseline": zero_val, "stages": stages,
        "resumed_from": str(args.resume) if prev is not None else None,
        "command": " ".join(["python", "examples/ppo_residual.py", *sys.argv[1:]]),
        "versions": _versions(),
    }
    atomic_write_text(out / "run.json", json.dumps(meta, indent=2, allow_nan=False, default=_json_default) + "\n")
    plot_learning_curve(out)
    print(f"{args.algo.upper()}: {steps} steps in {train_s:.0f} s ({steps / max(train_s, 1e-9):.0f} steps/s); "
          f"wrote {out / 'policy.zip'}, run.json, learning_curve.png")
    if final_val is not None:
        print(f"validation ({task.val_episodes} pushes): success {final_val['success_rate']:.2f}, return "
              f"{final_val['return_mean']:.1f}; zero residual: success {zero_val['success_rate']:.2f}, "
              f"return {zero_val['return_mean']:.1f}")
    return 0


def _residual_init_sac(model, torch) -> None:
    """Start SAC's actor at a zero residual with a small std (last layers: zero weights, log-std bias ln 0.1)."""
    with torch.no_grad():
        for actor in (model.actor,):
            actor.mu.weight.zero_()
            actor.mu.bias.zero_()
            actor.log_std.weight.zero_()
            actor.log_std.bias.fill_(math.log(0.1))


def _jsonable(v):
    if isinstance(v, dict):
        return {str(k): _jsonable(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [_jsonable(x) for x in v]
    if isinstance(v, (str, int, float, bool)) or v is None:
        return v
    return repr(v)


def _json_default(v):
    if isinstance(v, (np.floating, np.integer)):
        return v.item()
    return repr(v)


def _versions() -> dict:
    import platform

    out = {"python": platform.python_version(), "numpy": np.__version__, "gymnasium": gym.__version__}
    for mod in ("stable_baselines3", "torch"):
        try:
            out[mod] = __import__(mod).__version__
        except ImportError:
            pass
    return out


# ============================================================================================ learning curve
def plot_learning_curve(run_dir: Path) -> Path:
    """``learning_curve.png``: training episodes (return, success) and validation success vs the baseline."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    run_dir = Path(run_dir)
    meta = json.loads((run_dir / "run.json").read_text())
    rows = []
    for f in sorted((run_dir / "logs").glob("monitor_*.csv")):
        with open(f) as fh:
            lines = fh.read().splitlines()
        if len(lines) < 2:
            continue
        t_start = float(json.loads(lines[0][1:]).get("t_start", 0.0))  # first line: #{JSON header}
        hdr = lines[1].split(",")
        for ln in lines[2:]:
            vals = ln.split(",")
            if len(vals) == len(hdr):
                row = dict(zip(hdr, vals, strict=True))
                row["t"] = t_start + float(row["t"])  # wall clock: files of several stages interleave right
                rows.append(row)
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    n_envs = max(1, int(meta.get("n_envs", 1)))
    if rows:
        rows.sort(key=lambda r: float(r["t"]))
        lengths = np.array([int(r["l"]) for r in rows])
        steps = np.cumsum(lengths)  # all envs together, in wall-clock order of episode ends
        # a resumed run whose earlier monitor files are not at hand (e.g. a committed policy folder): its
        # episodes are shifted to the end, so that the last one ends at most one episode per env (the episodes
        # still running when training stopped) before the run's total step count; no shift when all are there
        unfinished = n_envs * int(meta.get("max_episode_steps", 0))
        steps += max(0, int(meta.get("timesteps", 0)) - int(steps[-1]) - unfinished)
        ret = np.array([float(r["r"]) for r in rows])
        succ = np.array([r["is_success"] == "True" for r in rows], float)
        w = max(1, min(100, len(rows) // 10))
        kern = np.ones(w) / w
        axes[0].plot(steps, ret, ".", ms=2, alpha=0.3, color="0.6")
        if len(rows) >= w:
            axes[0].plot(steps[w - 1:], np.convolve(ret, kern, "valid"), color="C0", label=f"mean of {w}")
            axes[1].plot(steps[w - 1:], np.convolve(succ, kern, "valid"), color="C0",
                         label=f"training episodes (curriculum pushes, mean of {w})")
    axes[0].set_xlabel("environment steps")
    axes[0].set_ylabel("episode return")
    axes[0].set_title(f"{meta['algo'].upper()} training episodes ({n_envs} envs)")
    axes[0].legend(loc="lower right", fontsize=8)
    val = [v for v in meta.get("validation") or [] if "timesteps" in v]
    if val:
        x = [v["timesteps"] for v in val]
        axes[1].plot(x, [v["success_rate"] for v in val], "o-", color="C1",
                     label=f"policy, {meta['task']['validation']['episodes']} validation pushes")
        lo = [v["success_ci95"][0] for v in val]
        hi = [v["success_ci95"][1] for v in val]
        axes[1].fill_between(x, lo, hi, color="C1", alpha=0.15)
    zb = meta.get("validation_baseline")
    if zb:
        axes[1].axhline(zb["success_rate"], color="k", ls="--", label="zero residual, same validation pushes")
    axes[1].set_ylim(-0.02, 1.02)
    axes[1].set_xlabel("environment steps")
    axes[1].set_ylabel("success rate (no fall in the episode)")
    axes[1].legend(loc="lower right", fontsize=8)
    fig.suptitle(f"{meta['algo'].upper()} residual policy, {meta['timesteps']} steps, "
                 f"{meta['train_wall_s'] / 60:.1f} min wall", fontsize=10)
    fig.tight_layout()
    path = run_dir / "learning_curve.png"
    tmp = run_dir / ".learning_curve.tmp.png"
    fig.savefig(tmp, dpi=90)
    plt.close(fig)
    os.replace(tmp, path)
    return path


# ============================================================================================ evaluate
def cmd_evaluate(args: argparse.Namespace) -> int:
    if args.episodes < 1:
        raise UsageError(f"--episodes must be >= 1, got {args.episodes}")
    if args.workers < 1:
        raise UsageError(f"--workers must be >= 1, got {args.workers}")
    pol = LoadedPolicy(args.policy)  # checks the files before any work
    task = Task.load(args.task) if args.task else pol.task
    if args.json.exists() and args.json.is_dir():
        raise UsageError(f"--json {args.json} is a folder")
    episodes = task.heldout(args.seed, args.episodes)
    t0 = time.perf_counter()
    res = evaluate_heldout(str(args.policy), task, episodes, workers=args.workers)
    wall = time.perf_counter() - t0
    p, b = res["policy"], res["baseline"]
    pe, be = res["policy_episodes"], res["baseline_episodes"]
    paired = {"both": sum(x["success"] and y["success"] for x, y in zip(pe, be, strict=True)),
              "policy_only": sum(x["success"] and not y["success"] for x, y in zip(pe, be, strict=True)),
              "baseline_only": sum(y["success"] and not x["success"] for x, y in zip(pe, be, strict=True)),
              "neither": sum(not x["success"] and not y["success"] for x, y in zip(pe, be, strict=True))}
    n = args.episodes
    out = {
        "policy": p, "baseline": b, "episodes": n, "seed": args.seed,
        "success_difference": p["success_rate"] - b["success_rate"],
        "success_difference_ci95": list(newcombe_diff(p["successes"], n, b["successes"], n)),
        "paired_outcomes": paired,
        "algo": pol.algo, "policy_file": str(args.policy), "policy_timesteps": pol.meta.get("timesteps"),
        "task": task.to_dict(), "wall_s": wall, "workers": args.workers,
        "pushes": [{**e["push"], "reset_seed": e["reset_seed"], "policy_success": x["success"],
                    "baseline_success": y["success"], "policy_return": x["return"], "baseline_return": y["return"],
                    "policy_time_walked_s": x["time_walked_s"], "baseline_time_walked_s": y["time_walked_s"]}
                   for e, x, y in zip(episodes, pe, be, strict=True)],
        "command": " ".join(["python", "examples/ppo_residual.py", *sys.argv[1:]]),
        "interval_method": "Wilson score 95 % for each success rate; Newcombe (method 10) for the difference",
    }
    atomic_write_text(args.json, json.dumps(out, indent=2, allow_nan=False, default=_json_default) + "\n")
    print(f"{pol.algo.upper()} policy vs zero residual on {n} held-out pushes (seed {args.seed}), {wall:.0f} s wall")
    for name, r in (("policy", p), ("baseline", b)):
        lo, hi = r["success_ci95"]
        print(f"  {name:9s} success {r['success_rate']:.3f} [{lo:.3f}, {hi:.3f}]  return "
              f"{r['return_mean']:7.1f} +- {r['return_std']:6.1f}")
    print(f"  paired: {paired}; wrote {args.json}")
    return 0


# ============================================================================================ bench
def _workers_x_envs(text: str) -> tuple[int, int]:
    """``"2x4"`` -> ``(2, 4)``: 2 worker processes with 4 envs each (``bench --batched``)."""
    w, sep, k = text.lower().partition("x")
    try:
        if not sep:
            raise ValueError
        w, k = int(w), int(k)
    except ValueError:
        raise UsageError(f"--batched {text!r}: use WORKERSxENVS, e.g. 2x4") from None
    if w < 1 or k < 1:
        raise UsageError(f"--batched {text!r}: workers and envs per worker must be >= 1")
    return w, k


def cmd_bench(args: argparse.Namespace) -> int:
    task = Task.load(args.task)
    import stable_baselines3  # noqa: F401  (fail before any timing when the RL extra is missing)

    if args.seconds <= 0:
        raise UsageError("--seconds must be > 0")
    if any(n < 1 for n in args.n_envs):
        raise UsageError(f"--n-envs must be >= 1, got {args.n_envs}")
    batched = [_workers_x_envs(wk) for wk in args.batched]
    results: dict[str, Any] = {"task": task.to_dict(), "cpu_count": os.cpu_count()}

    def timed(step_fn, n_per_call: int) -> float:
        t0 = time.perf_counter()
        n = 0
        while time.perf_counter() - t0 < args.seconds:
            step_fn()
            n += n_per_call
        return n / (time.perf_counter() - t0)

    env = PushTask(task.make_env(), task)
    env.reset(seed=0)
    zero = np.zeros(env.action_space.shape, np.float32)

    def one():
        _, _, te, tr, _ = env.step(zero)
        if te or tr:
            env.reset()

    one()
    results["single_env_steps_per_s"] = timed(one, 1)
    env.close()
    print(f"1 env (in-process): {results['single_env_steps_per_s']:.0f} env steps/s")
    results["setups"] = [{"vec_env": "none (1 env in-process)", "workers": 0, "n_envs": 1,
                          "steps_per_s": results["single_env_steps_per_s"], "ratio_to_single": 1.0}]

    def bench_vec(venv, n: int, key: str, label: str, workers: int) -> float:
        venv.seed(0)
        venv.reset()
        za = np.zeros((n, *zero.shape), np.float32)
        for _ in range(20):
            venv.step(za)
        sps = timed(lambda v=venv, a=za: v.step(a), n)
        venv.close()
        ratio = sps / results["single_env_steps_per_s"]
        results[key] = sps
        results["setups"].append({"vec_env": type(venv).__name__, "workers": workers, "n_envs": n,
                                  "steps_per_s": sps, "ratio_to_single": ratio})
        print(f"{label}: {sps:.0f} env steps/s ({ratio:.2f}x)")
        return sps

    for n in args.n_envs:
        venv, workers = make_vec_env("subproc", [lambda: PushTask(task.make_env(), task) for _ in range(n)])
        bench_vec(venv, n, f"vec_{n}_steps_per_s", f"{n} envs ({type(venv).__name__})", workers)
    if args.n_envs:
        best = max(results[f"vec_{n}_steps_per_s"] for n in args.n_envs)
        results["best_scaling"] = best / results["single_env_steps_per_s"]  # SubprocVecEnv rows, as before
    from cpgwalk.envs.batched_vec_env import BatchedSubprocVecEnv

    for w, k in batched:
        venv = BatchedSubprocVecEnv([lambda: PushTask(task.make_env(), task) for _ in range(w * k)], n_workers=w)
        bench_vec(venv, w * k, f"batched_{w}x{k}_steps_per_s",
                  f"{w} workers x {k} envs (BatchedSubprocVecEnv)", w)
    if batched:
        best = max(results[f"batched_{w}x{k}_steps_per_s"] for w, k in batched)
        results["best_batched_scaling"] = best / results["single_env_steps_per_s"]
    if args.json:
        atomic_write_text(args.json, json.dumps(results, indent=2) + "\n")
    return 0


# ============================================================================================ video
def cmd_video(args: argparse.Namespace) -> int:
    from cpgwalk.envs.video import save_episode_video

    pol = LoadedPolicy(args.policy)
    ep = pol.task.heldout(args.seed, args.episode + 1)[args.episode]
    env = pol.task.make_env(render_mode="rgb_array", width=args.width, height=args.height)
    policy = None if args.baseline else pol
    s = save_episode_video(env, args.gif, policy=policy, seed=ep["reset_seed"], options={"push": ep["push"]},
                           fps=args.fps)
    env.close()
    who = "zero residual" if args.baseline else f"{pol.algo.upper()} policy"
    print(f"{who}, push {ep['push']}: {'walked' if not s['terminated'] else 'fell'} "
          f"({s['length']} steps, return {s['return']:.1f}); wrote {s['path']} ({s['n_frames']} frames)")
    return 0


# ============================================================================================ summarize
def cmd_summarize(args: argparse.Namespace) -> int:
    """Join evaluation JSONs (one per algorithm), their run.json and a bench JSON into one results file."""
    out: dict[str, Any] = {"note": "numbers from the committed commands; see the README's reinforcement-learning "
                                   "section"}
    for f in args.evals:
        if not f.is_file():
            raise UsageError(f"{f} not found")
        try:
            ev = json.loads(f.read_text())
            algo = ev["algo"]
            run = json.loads((Path(ev["policy_file"]).parent / "run.json").read_text())
        except (json.JSONDecodeError, KeyError, OSError) as exc:
            raise UsageError(f"{f}: not an evaluate JSON of this script ({exc})") from None
        key = algo if algo not in out else f"{algo}_seed{ev['seed']}"  # a further seed of the same policy
        out[key] = {k: ev[k] for k in ("policy", "baseline", "episodes", "seed", "success_difference",
                                       "success_difference_ci95", "paired_outcomes", "wall_s")}
        out[key].update(evaluation_file=str(f), policy_file=ev["policy_file"], command=ev["command"],
                         train={k: run.get(k) for k in ("timesteps", "timesteps_requested", "train_wall_s",
                                                        "train_steps_per_s", "n_envs", "vec_env", "vec_workers",
                                                        "command")})
    for algo in ALGOS:  # several seeds of one policy: pooled success rates (the pushes are independent draws)
        runs = [v for k, v in out.items() if k == algo or k.startswith(f"{algo}_seed")]
        if len(runs) > 1:
            n = sum(r["episodes"] for r in runs)
            pooled = {"episodes": n, "seeds": [r["seed"] for r in runs]}
            for side in ("policy", "baseline"):
                k = sum(r[side]["successes"] for r in runs)
                pooled[side] = {"success_rate": k / n, "success_ci95": list(wilson(k, n)), "successes": k,
                                "return_mean": sum(r[side]["return_mean"] * r["episodes"] for r in runs) / n}
            kp, kb = pooled["policy"]["successes"], pooled["baseline"]["successes"]
            pooled["success_difference"] = (kp - kb) / n
            pooled["success_difference_ci95"] = list(newcombe_diff(kp, n, kb, n))
            out[f"{algo}_pooled"] = pooled
    if args.bench:
        if not args.bench.is_file():
            raise UsageError(f"{args.bench} not found")
        out["env_steps_per_s"] = json.loads(args.bench.read_text())
    atomic_write_text(args.json, json.dumps(out, indent=2, allow_nan=False, default=_json_default) + "\n")
    print(f"wrote {args.json}")
    return 0


# ============================================================================================ CLI
def parse_args(argv: list[str] | None = None) -> argparse.Namespace:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    sub = p.add_subparsers(dest="cmd", required=True)
    task_help = f"task YAML (default {HYPERPARAMS / 'task.yml'})"

    t = sub.add_parser("train", help="train PPO or SAC on the push-recovery task")
    t.add_argument("--algo", choices=ALGOS, required=True)
    t.add_argument("--out", type=Path, required=True, help="output folder")
    t.add_argument("--timesteps", type=int, default=None, help="env steps (default: n_timesteps of the YAML)")
    t.add_argument("--max-minutes", type=float, default=None, help="stop (and save) after this wall time")
    t.add_argument("--n-envs", type=int, default=None, help="parallel envs (default: n_envs of the YAML)")
    t.add_argument("--seed", type=int, default=0)
    t.add_argument("--vec", choices=VEC_CHOICES, default="batched",
                   help="vectorised env: batched (default; --workers processes, each stepping a group of the envs "
                        "per message), subproc (SB3's SubprocVecEnv, a process per env) or dummy (in-process)")
    t.add_argument("--workers", type=int, default=None,
                   help="worker processes of --vec batched (default min(n_envs, CPU count))")
    t.add_argument("--hyperparams", type=Path, default=None, help="RL Zoo YAML (default hyperparams/ALGO.yml)")
    t.add_argument("--task", type=Path, default=HYPERPARAMS / "task.yml", help=task_help)
    t.add_argument("--set", action="append", metavar="KEY=VALUE", help="override one hyper-parameter (YAML value)")
    t.add_argument("--device", default="cpu")
    t.add_argument("--resume", type=Path, default=None,
                   help="continue the policy of this train folder (same algo) for --timesteps more steps")

    e = sub.add_parser("evaluate", help="held-out pushes: policy vs zero residual")
    e.add_argument("--policy", type=Path, required=True, help="policy.zip (run.json and vecnormalize.pkl beside)")
    e.add_argument("--episodes", type=int, required=True)
    e.add_argument("--seed", type=int, required=True, help="seed of the held-out pushes")
    e.add_argument("--json", type=Path, required=True, help="output JSON")
    e.add_argument("--workers", type=int, default=min(2, os.cpu_count() or 1), help="processes (default 2)")
    e.add_argument("--task", type=Path, default=None, help="task YAML (default: the policy's, from run.json)")

    b = sub.add_parser("bench", help="env steps/s, 1 env and vectorised")
    b.add_argument("--task", type=Path, default=HYPERPARAMS / "task.yml", help=task_help)
    b.add_argument("--n-envs", type=int, nargs="*", default=[2, 4], help="SubprocVecEnv sizes (default 2 4)")
    b.add_argument("--batched", nargs="*", default=["2x2", "2x4"], metavar="WxK",
                   help="BatchedSubprocVecEnv setups: W workers with K envs each (default 2x2 2x4)")
    b.add_argument("--seconds", type=float, default=10.0, help="measuring time per setup (default 10)")
    b.add_argument("--json", type=Path, default=None)

    v = sub.add_parser("video", help="GIF of one held-out push")
    v.add_argument("--policy", type=Path, required=True)
    v.add_argument("--seed", type=int, default=0)
    v.add_argument("--episode", type=int, default=0, help="which episode of that seed (default 0)")
    v.add_argument("--gif", type=Path, required=True)
    v.add_argument("--baseline", action="store_true", help="the zero residual on the same push")
    v.add_argument("--fps", type=float, default=20.0)
    v.add_argument("--width", type=int, default=320)
    v.add_argument("--height", type=int, default=240)

    sm = sub.add_parser("summarize", help="join evaluate JSONs and a bench JSON into one results file")
    sm.add_argument("evals", type=Path, nargs="+", help="evaluate JSONs (one per algorithm)")
    sm.add_argument("--bench", type=Path, default=None)
    sm.add_argument("--json", type=Path, required=True)

    pl = sub.add_parser("plot", help="redraw OUT/learning_curve.png")
    pl.add_argument("run_dir", type=Path)
    return p.parse_args(argv)


def main(argv: list[str] | None = None) -> int:
    args = parse_args(argv)
    try:
        if args.cmd == "train":
            return cmd_train(args)
        if args.cmd == "evaluate":
            return cmd_evaluate(args)
        if args.cmd == "bench":
            return cmd_bench(args)
        if args.cmd == "video":
            return cmd_video(args)
        if args.cmd == "summarize":
            return cmd_summarize(args)
        if not (args.run_dir / "run.json").is_file():
            raise UsageError(f"{args.run_dir / 'run.json'} not found")
        print(plot_learning_curve(args.run_dir))
        return 0
    except UsageError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())

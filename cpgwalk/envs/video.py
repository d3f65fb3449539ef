"""Run one episode of a ``render_mode="rgb_array"`` env and save it as a GIF or MP4 (imageio).

Example
-------
>>> import gymnasium as gym, cpgwalk
>>> from cpgwalk.envs.video import save_episode_video
>>> env = gym.make("cpgwalk/CPGWalk-v0", render_mode="rgb_array")
>>> summary = save_episode_video(env, "/tmp/walk.gif", seed=0)          # zero action = the paper's controller
>>> summary = save_episode_video(env, "/tmp/ppo.mp4", policy=model)     # an SB3 model (needs imageio-ffmpeg)
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any, Callable, Sequence

import numpy as np

Policy = Callable[[np.ndarray], np.ndarray]


def _as_policy(policy: Any, action_space) -> Policy:
    if policy is None:
        zero = np.zeros(action_space.shape, dtype=action_space.dtype)
        return lambda obs: zero
    if hasattr(policy, "predict"):  # a stable-baselines3 model
        return lambda obs: policy.predict(obs, deterministic=True)[0]
    if callable(policy):
        return policy
    raise TypeError("policy must be None (zero action), a callable obs -> action or an object with predict()")


def record_episode(env, policy: Any = None, *, seed: int | None = None, options: dict | None = None,
                   max_steps: int | None = None, frame_every: int = 1) -> tuple[list[np.ndarray], dict]:
    """Run one episode and collect ``env.render()`` frames.

    Parameters
    ----------
    env : gymnasium.Env
        Made with ``render_mode="rgb_array"``.
    policy : None, callable or SB3 model
        None = the zero action; a callable ``obs -> action``; or a model with ``predict`` (deterministic).
    seed, options : passed to ``env.reset``.
    max_steps : int, optional
        Stop after this many steps (default: when the episode ends; 1000 steps if the env has no time limit).
    frame_every : int
        Keep every ``frame_every``-th frame (the first and the last are always kept).

    Returns
    -------
    (frames, summary) : list of (H, W, 3) uint8 arrays, and ``{"return", "length", "terminated", "truncated",
    "final_info"}``.
    """
    if env.render_mode != "rgb_array":
        raise ValueError(f"the env must be made with render_mode='rgb_array', not {env.render_mode!r}")
    if frame_every < 1:
        raise ValueError(f"frame_every must be >= 1, got {frame_every}")
    act = _as_policy(policy, env.action_space)
    if max_steps is None:
        has_limit = env.spec is not None and env.spec.max_episode_steps is not None
        max_steps = 10 ** 9 if has_limit else 1000
    obs, _ = env.reset(seed=seed, options=options)
    frames = [env.render()]
    ret, n, terminated, truncated, info = 0.0, 0, False, False, {}
    while n < max_steps and not (terminated or truncated):
        obs, r, terminated, truncated, info = env.step(act(obs))
        ret += float(r)
        n += 1
        if n % frame_every == 0 or terminated or truncated or n == max_steps:
            frames.append(env.render())
    return frames, {"return": ret, "length": n, "terminated": bool(terminated), "truncated": bool(truncated),
                    "final_info": info}


def write_video(frames: Sequence[np.ndarray], path: str | os.PathLike, fps: float) -> Path:
    """Write frames to ``path``: ``.gif`` (Pillow, always available) or ``.mp4`` (needs ``imageio-ffmpeg``).

    The file is written to a temporary name in the same folder and then renamed."""
    import imageio.v2 as iio

    path = Path(path)
    if not frames:
        raise ValueError("no frames to write")
    suffix = path.suffix.lower()
    if suffix not in (".gif", ".mp4"):
        raise ValueError(f"unsupported video format {path.suffix!r}: use .gif or .mp4")
    from ..io import atomic_path

    with atomic_path(path) as tmp:
        if suffix == ".gif":
            iio.mimsave(tmp, list(frames), format="GIF", duration=1000.0 / fps, loop=0)
        else:
            try:
                import imageio_ffmpeg  # noqa: F401
            except ImportError:
                raise ImportError("writing MP4 needs imageio-ffmpeg: pip install 'imageio[ffmpeg]' "
                                  "(or save a .gif)") from None
            # even frame sizes for H.264; macro_block_size=1 keeps the size as rendered
            iio.mimsave(tmp, list(frames), format="FFMPEG", fps=fps, macro_block_size=1)
    return path


def save_episode_video(env, path: str | os.PathLike, policy: Any = None, *, seed: int | None = None,
                       options: dict | None = None, max_steps: int | None = None, fps: float = 25.0) -> dict:
    """Run one episode (see :func:`record_episode`) and save it at about real time as a GIF or MP4.

    Frames are subsampled to ``fps`` (the env renders at ``metadata["render_fps"]``, 100 Hz by default).
    Returns the episode summary with ``"path"``, ``"n_frames"`` and ``"fps"`` added.
    """
    render_fps = float(env.metadata.get("render_fps", fps))
    every = max(1, int(round(render_fps / fps)))
    frames, summary = record_episode(env, policy, seed=seed, options=options, max_steps=max_steps,
                                     frame_every=every)
    out_fps = render_fps / every
    write_video(frames, path, out_fps)
    return {**summary, "path": str(path), "n_frames": len(frames), "fps": out_fps}

"""The worker process of :class:`~cpgwalk.envs.batched_vec_env.BatchedSubprocVecEnv`: one group of envs per process.

Kept apart from the ``VecEnv`` class, and free of stable-baselines3 and PyTorch, so a worker process starts
without importing them (about 3 s less per worker); it loads them only if an env function or a command needs
them (a ``Monitor`` wrapper, ``env_is_wrapped(Monitor)``). The commands are those of SB3's ``SubprocVecEnv``
worker, each applied to the whole group.
"""

from __future__ import annotations

import os
import pickle
import traceback
from typing import Any

import cloudpickle
import gymnasium as gym
import numpy as np
from gymnasium import spaces

__all__ = ["is_wrapped", "stack_obs", "worker"]


def stack_obs(obs_list: list[Any], space: spaces.Space) -> Any:
    """Stack one observation per env along a new first axis (per key of a ``Dict``, per item of a ``Tuple``).

    As ``stable_baselines3.common.vec_env.subproc_vec_env._stack_obs``.
    """
    if isinstance(space, spaces.Dict):
        return {key: np.stack([o[key] for o in obs_list]) for key in space.spaces}
    if isinstance(space, spaces.Tuple):
        return tuple(np.stack([o[i] for o in obs_list]) for i in range(len(space.spaces)))
    return np.stack(obs_list)


def is_wrapped(env: gym.Env, wrapper_class: type[gym.Wrapper]) -> bool:
    """Whether ``wrapper_class`` is one of the wrappers of ``env`` (as ``stable_baselines3.common.env_util``)."""
    while isinstance(env, gym.Wrapper):
        if isinstance(env, wrapper_class):
            return True
        env = env.env
    return False


def _as_gymnasium(env: Any) -> gym.Env:
    """A Gymnasium env as it is; anything else through SB3's ``_patch_env`` (an OpenAI Gym env, via shimmy)."""
    if isinstance(env, gym.Env):
        return env
    from stable_baselines3.common.vec_env.patch_gym import _patch_env

    return _patch_env(env)


def error_reply(exc: BaseException) -> tuple[bool, BaseException]:
    """``(False, exception)`` with the worker's traceback as a note (a ``RuntimeError`` if it does not pickle)."""
    tb = "".join(traceback.format_exception(exc))
    try:
        pickle.loads(pickle.dumps(exc))
    except Exception:  # noqa: BLE001 - any exception that does not survive the pipe is replaced
        exc = RuntimeError(f"{type(exc).__name__}: {exc}")
    exc.add_note(f"raised in a BatchedSubprocVecEnv worker (pid {os.getpid()}):\n{tb}")
    return False, exc


def worker(remote, parent_remote, env_fns_pickled: bytes) -> None:
    """Make the envs of one group and serve the parent's commands until ``"close"`` (or a closed pipe).

    Parameters
    ----------
    remote, parent_remote : multiprocessing.connection.Connection
        This worker's end of the pipe, and the parent's end (closed here, as in SB3's worker).
    env_fns_pickled : bytes
        ``cloudpickle.dumps`` of the group's list of env functions.

    Notes
    -----
    Each message is ``(cmd, data)``, as in SB3's ``SubprocVecEnv``; each reply is ``(True, result)`` or
    ``(False, exception)``: an exception (an env raising in ``step``, ``get_attr`` of a missing attribute, an
    env function failing) goes back to the parent, which raises it, and the worker keeps serving. ``step``
    steps every env of the group with its row of the actions and resets an env that is done (its last
    observation in ``info["terminal_observation"]``, ``info["TimeLimit.truncated"]`` as SB3 sets it), and
    answers ``(stacked observations, rewards, dones, infos, {local index: reset info})``. Commands that address
    envs (``env_method``, ``get_attr``, ``set_attr``, ``is_wrapped``) carry local indices and answer one value
    per index.
    """
    parent_remote.close()
    failed = None  # an exception while making the envs: the reply to every command but "close"
    envs: list[gym.Env] = []
    try:
        envs = [_as_gymnasium(fn()) for fn in cloudpickle.loads(env_fns_pickled)]
        if len({id(env.unwrapped) for env in envs}) != len(envs):
            raise ValueError("the env functions returned the same env instance twice; each call must make a new env")
        obs_space = envs[0].observation_space
    except Exception as exc:  # noqa: BLE001 - sent to the parent, which raises it
        failed = error_reply(exc)

    def step(actions) -> tuple:
        obs_list, rews, dones, infos, reset_infos = [], [], [], [], {}
        for j, env in enumerate(envs):
            obs, rew, terminated, truncated, info = env.step(actions[j])
            done = terminated or truncated
            info["TimeLimit.truncated"] = truncated and not terminated
            if done:
                info["terminal_observation"] = obs
                obs, reset_infos[j] = env.reset()
            obs_list.append(obs)
            rews.append(rew)
            dones.append(done)
            infos.append(info)
        return stack_obs(obs_list, obs_space), rews, dones, infos, reset_infos

    def reset(seeds_options) -> tuple:
        out = []
        for env, (seed, options) in zip(envs, seeds_options, strict=True):
            maybe_options = {"options": options} if options else {}
            out.append(env.reset(seed=seed, **maybe_options))
        obs, reset_infos = zip(*out, strict=True)
        return stack_obs(list(obs), obs_space), list(reset_infos)

    def has_attr(name: str) -> bool:
        try:
            for env in envs:
                env.get_wrapper_attr(name)
            return True
        except AttributeError:
            return False

    def handle(cmd: str, data: Any) -> Any:
        if cmd == "step":
            return step(data)
        if cmd == "reset":
            return reset(data)
        if cmd == "render":
            return [env.render() for env in envs]
        if cmd == "get_spaces":
            return envs[0].observation_space, envs[0].action_space
        if cmd == "has_attr":
            return has_attr(data)
        if cmd == "env_method":
            idx, name, args, kwargs = data
            return [envs[j].get_wrapper_attr(name)(*args, **kwargs) for j in idx]
        if cmd == "get_attr":
            idx, name = data
            return [envs[j].get_wrapper_attr(name) for j in idx]
        if cmd == "set_attr":
            idx, name, value = data
            for j in idx:
                setattr(envs[j], name, value)
            return [None] * len(idx)
        if cmd == "is_wrapped":
            idx, wrapper_class = data
            return [is_wrapped(envs[j], wrapper_class) for j in idx]
        raise NotImplementedError(f"`{cmd}` is not implemented in the BatchedSubprocVecEnv worker")

    while True:
        try:
            cmd, data = remote.recv()
        except (EOFError, KeyboardInterrupt):  # the parent has gone, or Ctrl-C reached the process group
            break
        if cmd == "close":
            for env in envs:
                env.close()
            remote.close()
            break
        if failed is not None:
            msg = failed
        else:
            try:
                msg = (True, handle(cmd, data))
            except KeyboardInterrupt:
                break
            except Exception as exc:  # noqa: BLE001 - sent to the parent, which raises it
                msg = error_reply(exc)
        try:
            remote.send(msg)
        except (BrokenPipeError, EOFError, ConnectionResetError):
            break
        except Exception as exc:  # noqa: BLE001 - the reply does not pickle (nothing was sent): say so instead
            remote.send(error_reply(exc))

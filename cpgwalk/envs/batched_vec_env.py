"""A stable-baselines3 ``VecEnv`` whose worker processes each step a group of envs per message (issue 12).

SB3's ``SubprocVecEnv`` runs one env per process and synchronises every process after every step: for an env
whose step is short (``cpgwalk/CPGWalk-v0`` with ``frame_skip=100``: about 0.8 ms of compiled simulation) that
round trip costs more than the step, and on 2 cores two ``SubprocVecEnv`` workers run slower than one env in
the main process (``bench/vec_scaling.py``). :class:`BatchedSubprocVecEnv` splits the envs into ``n_workers``
contiguous groups; each worker process runs its group in-process, as ``DummyVecEnv`` does, and answers one
message per ``step_async`` / ``step_wait`` with the stacked results of its group, so one round trip carries
``num_envs / n_workers`` env steps. Results (observations, rewards, dones, infos, reset infos) are those of
``DummyVecEnv`` over the same env functions and seeds, bit for bit.

This module needs the RL extra (``pip install -e ".[rl]"``); nothing else in cpgwalk imports it (``import
cpgwalk`` and ``import cpgwalk.envs`` load no stable-baselines3). The worker processes run
:func:`cpgwalk.envs.vec_worker.worker`, which imports neither stable-baselines3 nor PyTorch.
"""

from __future__ import annotations

import multiprocessing as mp
import os
import warnings
from collections import OrderedDict
from collections.abc import Callable, Sequence
from copy import deepcopy
from typing import Any

import cloudpickle
import gymnasium as gym
import numpy as np

from .vec_worker import worker

try:
    from stable_baselines3.common.vec_env.base_vec_env import VecEnv, VecEnvIndices, VecEnvObs, VecEnvStepReturn
    from stable_baselines3.common.vec_env.util import dict_to_obs, obs_space_info
except ImportError as exc:  # pragma: no cover - the message is the point
    raise ImportError(f"cpgwalk.envs.batched_vec_env needs stable-baselines3 (pip install -e \".[rl]\"): {exc}") \
        from exc

__all__ = ["BatchedSubprocVecEnv", "split_groups"]


def split_groups(n_envs: int, n_workers: int) -> list[tuple[int, int]]:
    """Split ``n_envs`` env indices into ``n_workers`` contiguous groups, as equal in size as possible.

    Parameters
    ----------
    n_envs : int
        Number of envs (>= 1).
    n_workers : int
        Number of groups, ``1 <= n_workers <= n_envs``.

    Returns
    -------
    list of (int, int)
        ``(start, stop)`` of each group; the first ``n_envs % n_workers`` groups hold one env more.

    Raises
    ------
    ValueError
        If ``n_envs < 1`` or ``n_workers`` is not in ``[1, n_envs]``.
    """
    if n_envs < 1:
        raise ValueError(f"BatchedSubprocVecEnv needs at least one env function, got {n_envs}")
    if not (isinstance(n_workers, (int, np.integer)) and 1 <= n_workers <= n_envs):
        raise ValueError(f"n_workers must be an integer from 1 to the number of envs ({n_envs}), got {n_workers!r}")
    q, r = divmod(n_envs, int(n_workers))
    bounds, start = [], 0
    for w in range(int(n_workers)):
        stop = start + q + (1 if w < r else 0)
        bounds.append((start, stop))
        start = stop
    return bounds


# ------------------------------------------------------------------------------------------- the VecEnv
class BatchedSubprocVecEnv(VecEnv):
    """Vectorised env over ``n_workers`` processes, each stepping a contiguous group of the envs per message.

    The envs ``env_fns[start:stop]`` of each group (:func:`split_groups`) are made and run inside one worker
    process, as in ``DummyVecEnv``: an env that is done is reset at once, its last observation in
    ``info["terminal_observation"]`` and its reset info in ``reset_infos``; ``info["TimeLimit.truncated"]`` is
    set as SB3 does. A step sends one message to each worker (its rows of the actions) and receives one reply
    (its group's stacked observations, rewards, dones, infos). The results equal ``DummyVecEnv``'s over the
    same ``env_fns``, seeds and options bit for bit (rewards float32, observations in the observation space's
    dtype, as ``DummyVecEnv`` stores them).

    Parameters
    ----------
    env_fns : sequence of callable
        Functions that each make a new env (picklable with cloudpickle; closures and lambdas are fine).
    n_workers : int, optional
        Number of worker processes, from 1 to ``len(env_fns)``. Default ``min(len(env_fns), os.cpu_count())``.
    start_method : str, optional
        ``multiprocessing`` start method; default ``"forkserver"`` where available, else ``"spawn"`` (as
        ``SubprocVecEnv``: both are safe with threads in the parent, and both need the main script's code under
        ``if __name__ == "__main__":``).

    Attributes
    ----------
    n_workers : int
        Number of worker processes.
    groups : list of (int, int)
        ``(start, stop)`` env indices of each worker.
    processes : list of multiprocessing.Process
        The worker processes.

    Raises
    ------
    ValueError
        If ``env_fns`` is empty or ``n_workers`` is not in ``[1, len(env_fns)]``.

    Notes
    -----
    An exception inside a worker (an env's ``step`` raising, ``get_attr`` of a missing attribute) is sent back
    and raised in the parent, with the worker's traceback as a note; the other workers' replies are received
    first, so the vector env stays in step and can be used (or closed) afterwards.

    Examples
    --------
    >>> import gymnasium as gym, cpgwalk
    >>> from cpgwalk.envs.batched_vec_env import BatchedSubprocVecEnv
    >>> venv = BatchedSubprocVecEnv([lambda: gym.make("cpgwalk/CPGWalk-v0")] * 4, n_workers=2)  # doctest: +SKIP
    >>> venv.seed(0); obs = venv.reset()  # doctest: +SKIP
    >>> venv.close()  # doctest: +SKIP
    """

    def __init__(self, env_fns: Sequence[Callable[[], gym.Env]], n_workers: int | None = None,
                 start_method: str | None = None):
        env_fns = list(env_fns)
        n_envs = len(env_fns)
        if n_workers is None:
            n_workers = max(1, min(n_envs, os.cpu_count() or 1))
        self.groups = split_groups(n_envs, n_workers)
        self.n_workers = len(self.groups)
        self.waiting = False
        self.closed = False
        if start_method is None:
            start_method = "forkserver" if "forkserver" in mp.get_all_start_methods() else "spawn"
        ctx = mp.get_context(start_method)
        self.remotes, self.work_remotes = zip(*[ctx.Pipe() for _ in self.groups], strict=True)
        self.processes = []
        for work_remote, remote, (a, b) in zip(self.work_remotes, self.remotes, self.groups, strict=True):
            args = (work_remote, remote, cloudpickle.dumps(env_fns[a:b]))
            process = ctx.Process(target=worker, args=args, daemon=True)  # daemon: never outlive a crashed parent
            process.start()
            self.processes.append(process)
            work_remote.close()
        # worker w, local index j, of each env
        self._where = [(w, i - a) for w, (a, b) in enumerate(self.groups) for i in range(a, b)]
        try:
            self.remotes[0].send(("get_spaces", None))
            observation_space, action_space = self._recv(self.remotes[0])
            super().__init__(n_envs, observation_space, action_space)
        except BaseException:
            self.close()
            raise
        self.keys, shapes, dtypes = obs_space_info(observation_space)
        self.buf_obs = OrderedDict([(k, np.zeros((n_envs, *tuple(shapes[k])), dtype=dtypes[k])) for k in self.keys])
        self.buf_rews = np.zeros((n_envs,), dtype=np.float32)
        self.buf_dones = np.zeros((n_envs,), dtype=bool)

    # ---------------------------------------------------------------------------------------- messages
    @staticmethod
    def _recv(remote) -> Any:
        ok, payload = remote.recv()
        if not ok:
            raise payload
        return payload

    def _recv_all(self, remotes) -> list[Any]:
        """One reply from each of ``remotes`` (all received before the first error is raised)."""
        replies = [remote.recv() for remote in remotes]
        for ok, payload in replies:
            if not ok:
                raise payload
        return [payload for _, payload in replies]

    def _save_obs(self, start: int, stop: int, obs: VecEnvObs) -> None:
        for key in self.keys:
            self.buf_obs[key][start:stop] = obs if key is None else obs[key]  # type: ignore[call-overload]

    def _obs_from_buf(self) -> VecEnvObs:
        return dict_to_obs(self.observation_space, deepcopy(self.buf_obs))

    def _by_worker(self, indices: VecEnvIndices) -> tuple[list[int], dict[int, list[int]]]:
        """The requested env indices, and for each worker concerned the local indices, in the request's order."""
        idx = list(self._get_indices(indices))
        local: dict[int, list[int]] = {}
        for i in idx:
            w, j = self._where[i]
            local.setdefault(w, []).append(j)
        return idx, local

    def _call(self, indices: VecEnvIndices, cmd: str, *data) -> list[Any]:
        """Send ``(cmd, (local indices, *data))`` to the workers of ``indices``; one result per index, in order."""
        idx, local = self._by_worker(indices)
        workers = list(local)
        for w in workers:
            self.remotes[w].send((cmd, (local[w], *data)))
        replies = self._recv_all([self.remotes[w] for w in workers])
        results = {w: iter(r) for w, r in zip(workers, replies, strict=True)}
        return [next(results[self._where[i][0]]) for i in idx]

    # ---------------------------------------------------------------------------------------- VecEnv API
    def step_async(self, actions: np.ndarray) -> None:
        """Send each worker its group's rows of ``actions`` (shape ``(num_envs, ...)``)."""
        for remote, (a, b) in zip(self.remotes, self.groups, strict=True):
            remote.send(("step", actions[a:b]))
        self.waiting = True

    def step_wait(self) -> VecEnvStepReturn:
        """Receive every worker's group results: observations, rewards, dones and infos of all envs."""
        try:
            results = self._recv_all(self.remotes)
        finally:
            self.waiting = False
        infos: list[dict[str, Any]] = []
        for (a, b), (obs, rews, dones, group_infos, reset_infos) in zip(self.groups, results, strict=True):
            self._save_obs(a, b, obs)
            self.buf_rews[a:b] = rews
            self.buf_dones[a:b] = dones
            infos.extend(group_infos)
            for j, info in reset_infos.items():
                self.reset_infos[a + j] = info
        return self._obs_from_buf(), np.copy(self.buf_rews), np.copy(self.buf_dones), infos

    def reset(self) -> VecEnvObs:
        """Reset every env with the seeds (:meth:`seed`) and options (:meth:`set_options`) set since the last reset."""
        for remote, (a, b) in zip(self.remotes, self.groups, strict=True):
            remote.send(("reset", [(self._seeds[i], self._options[i]) for i in range(a, b)]))
        results = self._recv_all(self.remotes)
        for (a, b), (obs, reset_infos) in zip(self.groups, results, strict=True):
            self._save_obs(a, b, obs)
            self.reset_infos[a:b] = reset_infos
        self._reset_seeds()  # seeds and options are used once
        self._reset_options()
        return self._obs_from_buf()

    def close(self) -> None:
        """Close every env and end the worker processes (a second call does nothing)."""
        if self.closed:
            return
        self.closed = True
        if self.waiting:
            for remote in self.remotes:
                try:
                    remote.recv()
                except (EOFError, OSError):
                    pass
            self.waiting = False
        for remote in self.remotes:
            try:
                remote.send(("close", None))
            except (BrokenPipeError, EOFError, OSError):  # that worker has ended already
                pass
        for process in self.processes:
            process.join(timeout=30)
            if process.is_alive():  # pragma: no cover - a worker stuck in an env's close
                process.terminate()
                process.join()
        for remote in self.remotes:
            remote.close()

    def get_images(self) -> Sequence[np.ndarray | None]:
        """Each env's ``render()`` (for ``render_mode="rgb_array"``), in env order."""
        if self.render_mode != "rgb_array":
            warnings.warn(f"The render mode is {self.render_mode}, but this method assumes it is `rgb_array` to "
                          "obtain images.", stacklevel=2)
            return [None] * self.num_envs
        for remote in self.remotes:
            remote.send(("render", None))
        return [img for group in self._recv_all(self.remotes) for img in group]

    def has_attr(self, attr_name: str) -> bool:
        """Whether every env has ``attr_name`` (looked up through its wrappers)."""
        for remote in self.remotes:
            remote.send(("has_attr", attr_name))
        return all(self._recv_all(self.remotes))

    def get_attr(self, attr_name: str, indices: VecEnvIndices = None) -> list[Any]:
        """``attr_name`` of the envs at ``indices`` (default all), looked up through their wrappers."""
        return self._call(indices, "get_attr", attr_name)

    def set_attr(self, attr_name: str, value: Any, indices: VecEnvIndices = None) -> None:
        """Set ``attr_name`` to ``value`` on the (outermost wrapper of the) envs at ``indices`` (default all)."""
        self._call(indices, "set_attr", attr_name, value)

    def env_method(self, method_name: str, *method_args, indices: VecEnvIndices = None, **method_kwargs) -> list[Any]:
        """Call ``method_name(*method_args, **method_kwargs)`` on the envs at ``indices``; their results in order."""
        return self._call(indices, "env_method", method_name, method_args, method_kwargs)

    def env_is_wrapped(self, wrapper_class: type[gym.Wrapper], indices: VecEnvIndices = None) -> list[bool]:
        """Whether each env at ``indices`` is wrapped in ``wrapper_class``."""
        return self._call(indices, "is_wrapped", wrapper_class)

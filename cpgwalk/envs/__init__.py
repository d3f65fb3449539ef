"""Gymnasium adapters of the cpgwalk simulator (the only part of cpgwalk that imports gymnasium).

``cpgwalk/CPGWalk-v0`` is registered in :mod:`cpgwalk` (``import cpgwalk``) with the string entry point
``cpgwalk.envs.walk:CPGWalkEnv``; this package is imported only when the environment is made.

* :class:`~cpgwalk.envs.walk.CPGWalkEnv` -- the walking task (observation, action modes, reward, termination).
* :mod:`cpgwalk.envs.renderer` -- the env's frames (``rgb_array`` and ``human``), separate from the task.
* :mod:`cpgwalk.envs.video` -- run an episode and save it as a GIF or MP4.
* :mod:`cpgwalk.envs.batched_vec_env` -- ``BatchedSubprocVecEnv``, a stable-baselines3 ``VecEnv`` whose worker
  processes (:mod:`cpgwalk.envs.vec_worker`) each step a group of envs per message; needs the RL extra and is
  not imported here.
"""

from __future__ import annotations

from .walk import ACTION_COMPONENTS, DEFAULT_REWARD_WEIGHTS, OBS_NAMES, CPGWalkEnv

__all__ = ["ACTION_COMPONENTS", "DEFAULT_REWARD_WEIGHTS", "OBS_NAMES", "CPGWalkEnv"]

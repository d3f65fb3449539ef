"""cpgwalk: the Aoi et al. (2010) neuromusculoskeletal walking model with a spinal CPG and phase resetting.

The package face is lazy (PEP 562): ``import cpgwalk`` or ``import cpgwalk.config`` compiles and imports nothing
heavy (no numba, cma, dask, torch or stable-baselines3); ``cpgwalk.Simulator`` and the other names below are
imported on first use. The model (config, params, core, sim, measures) imports no gymnasium, cma,
stable-baselines3, torch or dask (the import-linter contracts in ``pyproject.toml``; docs/architecture.md).

Importing ``cpgwalk`` registers the Gymnasium environment ``cpgwalk/CPGWalk-v0`` when gymnasium is installed. The
registration uses a string entry point, so only gymnasium's registry is loaded here; the env module
(:mod:`cpgwalk.envs.walk`) is imported on ``gym.make``.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

__version__ = "0.1.0"

_LAZY: dict[str, str] = {
    "Config": "cpgwalk.config",
    "ConfigError": "cpgwalk.config",
    "load_config": "cpgwalk.config",
    "Simulator": "cpgwalk.sim.simulator",
    "SimState": "cpgwalk.sim.state",
    "Trajectory": "cpgwalk.sim.trajectory",
}
__all__ = ["Config", "ConfigError", "SimState", "Simulator", "Trajectory", "load_config", "__version__"]

if TYPE_CHECKING:  # pragma: no cover - for type checkers and IDEs only
    from .config import Config, ConfigError, load_config
    from .sim.simulator import Simulator
    from .sim.state import SimState
    from .sim.trajectory import Trajectory


def __getattr__(name: str) -> Any:
    module = _LAZY.get(name)
    if module is None:
        raise AttributeError(f"module 'cpgwalk' has no attribute {name!r}")
    value = getattr(importlib.import_module(module), name)
    globals()[name] = value  # later look-ups skip __getattr__
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_LAZY))


ENV_ID = "cpgwalk/CPGWalk-v0"
ENV_ENTRY_POINT = "cpgwalk.envs.walk:CPGWalkEnv"
ENV_MAX_EPISODE_STEPS = 1000


def _register_envs() -> None:
    try:
        from gymnasium.envs.registration import register, registry
    except ImportError:
        return
    if ENV_ID not in registry:
        register(id=ENV_ID, entry_point=ENV_ENTRY_POINT, max_episode_steps=ENV_MAX_EPISODE_STEPS)


_register_envs()

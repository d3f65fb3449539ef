"""cpgwalk: the Aoi et al. (2010) neuromusculoskeletal walking model with a spinal CPG and phase resetting.

The core (config, params, core, sim, measures) imports no gymnasium, cma or stable-baselines3. Importing
``cpgwalk`` registers the Gymnasium environment ``cpgwalk/CPGWalk-v0`` when gymnasium is installed (the
registration uses a string entry point, so gymnasium's env module is only imported on ``gym.make``).
"""

from __future__ import annotations

from .config import Config, ConfigError, load_config
from .sim.simulator import Simulator
from .sim.state import SimState
from .sim.trajectory import Trajectory

__version__ = "0.1.0"
__all__ = ["Config", "ConfigError", "SimState", "Simulator", "Trajectory", "load_config", "__version__"]


def _register_envs() -> None:
    try:
        from gymnasium.envs.registration import register, registry
    except ImportError:
        return
    if "cpgwalk/CPGWalk-v0" not in registry:
        register(id="cpgwalk/CPGWalk-v0", entry_point="cpgwalk.envs.walk:CPGWalkEnv", max_episode_steps=1000)


_register_envs()

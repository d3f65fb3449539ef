"""``cpgwalk/CPGWalk-v0``: the Aoi et al. (2010) walker as a Gymnasium environment.

A thin adapter over :class:`cpgwalk.sim.simulator.Simulator`. It has no physics of its own: it maps actions to
the simulator's residual muscle input, CPG weights or posture parameters, steps it ``frame_skip`` integration
steps per control step, and reads the observation, reward terms and termination from the simulator state.
"""

from __future__ import annotations

import copy
import dataclasses
import math
import os
from typing import Any, Mapping

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from .. import shipped
from ..config import MUSCLES, Config, ConfigError, Scenario, build_dataclass, load_config, to_dict
from ..sim import model as M
from ..sim.simulator import Simulator
from ..sim.trajectory import Trajectory
from .renderer import Renderer

DEFAULT_CONFIG = shipped.path("tuned")
"""The shipped tuned walking configuration (``configs/tuned.yaml``; :mod:`cpgwalk.shipped` finds it in a wheel
install as in the source tree), used when ``config`` is None."""

ACTION_COMPONENTS: tuple[str, ...] = ("weights", "posture_gains", "residual")
"""Action components, in the order their segments appear in the action vector."""

DEFAULT_REWARD_WEIGHTS: dict[str, float] = {"forward": 1.0, "alive": 1.0, "effort": 0.1, "action": 0.1,
                                            "fall": 0.0}
"""Weights of the reward terms (see the ``Rewards`` section of :class:`CPGWalkEnv`)."""

# (name, unit, low, high) of every observation entry; the Box bounds and the clip come from this table.
_VEL = 10.0  # m/s
_RATE = 50.0  # rad/s
_GRF = 5.0  # body weights
_OBS_FIELDS: tuple[tuple[str, str, float, float], ...] = (
    ("hip_height", "m", 0.0, 2.5),
    ("trunk_pitch", "rad", -math.pi, math.pi),
    ("hip_vx", "m/s", -_VEL, _VEL),
    ("hip_vy", "m/s", -_VEL, _VEL),
    ("trunk_pitch_rate", "rad/s", -_RATE, _RATE),
    *((f"{j}_{s}", "rad", -math.pi, math.pi) for s in ("r", "l") for j in ("hip", "knee", "ankle")),
    *((f"{j}_rate_{s}", "rad/s", -_RATE, _RATE) for s in ("r", "l") for j in ("hip", "knee", "ankle")),
    ("sin_phi_r", "-", -1.0, 1.0), ("cos_phi_r", "-", -1.0, 1.0),
    ("sin_phi_l", "-", -1.0, 1.0), ("cos_phi_l", "-", -1.0, 1.0),
    ("contact_r", "-", 0.0, 1.0), ("contact_l", "-", 0.0, 1.0),
    *((f"act_{m}_{s}", "-", 0.0, 1.0) for s in ("r", "l") for m in MUSCLES),
    ("com_vx", "m/s", -_VEL, _VEL), ("com_vy", "m/s", -_VEL, _VEL),
    ("grf_x_r", "BW", -_GRF, _GRF), ("grf_y_r", "BW", -_GRF, _GRF),
    ("grf_x_l", "BW", -_GRF, _GRF), ("grf_y_l", "BW", -_GRF, _GRF),
)
OBS_NAMES: tuple[str, ...] = tuple(f[0] for f in _OBS_FIELDS)
"""Names of the observation entries, in order (47)."""

# observation gather: obs[_OX_DST] = x[_OX_SRC] (continuous state), obs[_OD_DST] = D[_OD_SRC] (discrete state)
_O_PHASE = 17  # sin/cos of the phases at 17..20, computed
_OX_DST = np.r_[np.arange(0, 17), np.arange(23, 41)]
_XQ, _XQD, _XPHI, _XACT = (M.x_index(k) for k in ("q", "qd", "phi", "act"))
_DCONTACT, _DCOM, _DGRF = (M.d_index(k) for k in ("contact", "com", "grf"))
_X_HIP = int(_XQ[0])  # hip x position in SimState.x
_D_COM_X = int(_DCOM[0])  # COM x position in SimState.D
_OX_SRC = np.r_[_XQ[1:3], _XQD[0:3], _XQ[3:], _XQD[3:], _XACT].astype(np.intp)
_OD_DST = np.r_[21, 22, 41, 42, np.arange(43, 47)]
_OD_SRC = np.r_[_DCONTACT, _DCOM[2:4], _DGRF].astype(np.intp)
_O_GRF = slice(43, 47)  # scaled by 1 / body weight

# the episode schedule accepted by reset(options=...): option name -> (config section, fields)
_SCHEDULE: dict[str, tuple[str, tuple[str, ...]]] = {
    "push": ("push", ("force_N", "start_s", "duration_s")),
    "slope": ("ground", ("slope_deg", "slope_start_m")),
    "mass": ("mass", ("delta_kg", "time_s")),
}
_OVERRIDE_SECTIONS = ("push", "ground", "mass", "fall")
_POSTURE_FLOOR = 0.1  # minimum action half-range of a posture parameter, in its own unit (see docstring)


class CPGWalkEnv(gym.Env):
    r"""
    ## Description
    The neuromusculoskeletal walker of Aoi et al. (2010), Biol. Cybern. 102:373-387: a sagittal 7-link body
    (HAT, thighs, shanks, feet; 9 degrees of freedom), 18 Hill-type muscles, a spinal CPG of two phase
    oscillators with phase resetting at foot contact and foot off (eq. 4, 7), pattern formation by five
    rectangular pulses (eq. 5-6) and delayed posture control of trunk pitch and COM velocity (eq. 8-10). The
    simulator (:class:`cpgwalk.Simulator`, RK4 with 0.1 ms steps) is the only physics; this class is the task.

    The agent acts on top of the paper's controller: it can add a residual to each muscle input
    ($u_m = \mathrm{clip}(Mov_m + Pos_m + r_m, 0, 1)$, eq. 3), change the CPG weights $w_{mi}$ (eq. 6) or the
    posture parameters (eq. 8-9), once per control step of `frame_skip` integration steps. A zero action leaves
    the paper's controller unchanged; in `"residual"` mode it reproduces `Simulator.step` exactly.

    The default config is `configs/tuned.yaml` (the paper's model with CMA-tuned nervous-system parameters for
    our substitute body; phase resetting at foot off and foot contact, `phase_reset.mode: both`, with reset
    phases calibrated for the gait), which walks for over 60 s with a zero action. With the paper's own values
    (`configs/paper.yaml`) the model falls within about 1 s. A fall ends the episode (`terminated=True`).
    (tests/test_env.py checks this docstring against the shipped defaults and the actual spaces.)

    ## Action Space
    A `Box(-1, 1, (n,), float32)`, the concatenation of the segments named in `action_mode`, always in the
    order weights, posture_gains, residual. Actions are clipped into [-1, 1]; a non-finite action (NaN, +inf or
    -inf anywhere) raises `ValueError` before the simulator is touched. Each value is held over the control period. The simulator recomputes the muscle command at the
    start of every call, so a residual or weight change acts from the first integration step of the control
    period, and a posture-parameter change reaches $Pos_m$ after the posture delay (eq. 10).

    **`"residual"`** (n = 18): residual muscle inputs $r_m = $ `residual_scale` $\times a$, added to $u_m$.

    | Num   | Action                                                      | Min | Max | Unit                    |
    |-------|-------------------------------------------------------------|-----|-----|-------------------------|
    | 0-8   | residual of the right IL, GM, VA, BFS, TA, SO, RF, BFL, GC  | -1  | 1   | `residual_scale` (u, -) |
    | 9-17  | residual of the left IL, GM, VA, BFS, TA, SO, RF, BFL, GC   | -1  | 1   | `residual_scale` (u, -) |

    **`"weights"`**: CPG weights $w_{mi} = \max(0, w^0_{mi} + $ `weight_scale` $\times a)$, shared by both legs
    ($w^0$ from the config). `weight_set="nonzero"` (default) acts on the config's non-zero weights (rows in
    muscle order, then pulse order): with `configs/paper.yaml` the paper's 12 (n = 12, the table below); in the
    default `configs/tuned.yaml` all 45 are non-zero (n = 45). `weight_set="all"` acts on all 45
    (n = 45, index $5 m + (i - 1)$ for muscle $m$ = IL, GM, VA, BFS, TA, SO, RF, BFL, GC = 0..8, pulse i = 1..5).

    | Num | Action (`weight_set="nonzero"`, paper config) | Min | Max | Unit (range with the paper config)   |
    |-----|-----------------------------------------------|-----|-----|--------------------------------------|
    | 0   | $w_{IL,3}$  (paper 1.04)                      | -1  | 1   | `weight_scale` (-): w in [0.54, 1.54] |
    | 1   | $w_{GM,5}$  (0.61)                            | -1  | 1   | `weight_scale` (-): [0.11, 1.11]      |
    | 2   | $w_{VA,1}$  (0.42)                            | -1  | 1   | `weight_scale` (-): [0, 0.92]         |
    | 3   | $w_{VA,4}$  (0.17)                            | -1  | 1   | `weight_scale` (-): [0, 0.67]         |
    | 4   | $w_{BFS,3}$ (1.09)                            | -1  | 1   | `weight_scale` (-): [0.59, 1.59]      |
    | 5   | $w_{BFS,5}$ (0.20)                            | -1  | 1   | `weight_scale` (-): [0, 0.70]         |
    | 6   | $w_{TA,1}$  (0.56)                            | -1  | 1   | `weight_scale` (-): [0.06, 1.06]      |
    | 7   | $w_{TA,4}$  (0.21)                            | -1  | 1   | `weight_scale` (-): [0, 0.71]         |
    | 8   | $w_{SO,2}$  (1.26)                            | -1  | 1   | `weight_scale` (-): [0.76, 1.76]      |
    | 9   | $w_{RF,3}$  (0.20)                            | -1  | 1   | `weight_scale` (-): [0, 0.70]         |
    | 10  | $w_{BFL,5}$ (0.20)                            | -1  | 1   | `weight_scale` (-): [0, 0.70]         |
    | 11  | $w_{GC,2}$  (0.87)                            | -1  | 1   | `weight_scale` (-): [0.37, 1.37]      |

    **`"posture_gains"`** (n = 8): posture parameter $g = g^0 + s\,a$ with half-range
    $s = $ `posture_scale` $\times \max(|g^0|, 0.1)$ (in the parameter's unit; $g^0$ from the config).

    | Num | Action                                     | Min | Max | Unit  | range with the paper config          |
    |-----|--------------------------------------------|-----|-----|-------|--------------------------------------|
    | 0   | trunk pitch reference $\hat\theta^{Trunk}$ | -1  | 1   | rad   | -0.012 +- 0.05                       |
    | 1   | COM velocity reference $\hat v^{COM}$      | -1  | 1   | m/s   | 1.4 +- 0.7                           |
    | 2   | $K^{Trunk}_{IL}$                           | -1  | 1   | 1/rad | -1.0 +- 0.5                          |
    | 3   | $K^{Trunk}_{GM}$                           | -1  | 1   | 1/rad | 2.0 +- 1.0                           |
    | 4   | $D^{Trunk}_{IL}$                           | -1  | 1   | s/rad | -0.2 +- 0.1                          |
    | 5   | $D^{Trunk}_{GM}$                           | -1  | 1   | s/rad | 0.4 +- 0.2                           |
    | 6   | $K^{COM}_{TA}$                             | -1  | 1   | s/m   | -0.4 +- 0.2                          |
    | 7   | $K^{COM}_{SO}$                             | -1  | 1   | s/m   | 0.12 +- 0.06                         |

    Combinations join components with `+` in any order, e.g. `"residual+posture_gains"` (n = 8 + 18: posture
    parameters first, then the residuals) or `"weights+posture_gains"` (n = 12 + 8). The layout is also in
    `env.unwrapped.action_slices` (component -> slice).

    ## Observation Space
    A `Box(low, high, (47,), float32)`. Every entry is **clipped** into the `[Min, Max]` given below, so the
    observation is always inside the space (the bounds are far outside normal walking; only a fall or a
    numerical blow-up reaches them). The hip x position is not observed (it is `info["x_position_hip"]`).

    | Num   | Observation                                                       | Min  | Max  | Unit            |
    |-------|-------------------------------------------------------------------|------|------|-----------------|
    | 0     | `hip_height`: hip joint (HAT base) height above the ground        | 0    | 2.5  | m               |
    | 1     | `trunk_pitch`: HAT pitch from vertical, + = leaning backward      | -pi  | pi   | rad             |
    | 2     | `hip_vx`: hip forward velocity                                    | -10  | 10   | m/s             |
    | 3     | `hip_vy`: hip vertical velocity                                   | -10  | 10   | m/s             |
    | 4     | `trunk_pitch_rate`                                                | -50  | 50   | rad/s           |
    | 5-7   | `hip_r`, `knee_r`, `ankle_r`: right joint angles (q[3:6])         | -pi  | pi   | rad             |
    | 8-10  | `hip_l`, `knee_l`, `ankle_l`: left joint angles (q[6:9])          | -pi  | pi   | rad             |
    | 11-13 | `hip_rate_r`, `knee_rate_r`, `ankle_rate_r`                       | -50  | 50   | rad/s           |
    | 14-16 | `hip_rate_l`, `knee_rate_l`, `ankle_rate_l`                       | -50  | 50   | rad/s           |
    | 17-18 | `sin_phi_r`, `cos_phi_r`: right oscillator phase (eq. 4)          | -1   | 1    | -               |
    | 19-20 | `sin_phi_l`, `cos_phi_l`: left oscillator phase                   | -1   | 1    | -               |
    | 21-22 | `contact_r`, `contact_l`: foot in contact (vertical GRF > 0)      | 0    | 1    | - (0 or 1)      |
    | 23-31 | `act_IL_r` ... `act_GC_r`: right activations $a_m$ (eq. 2)        | 0    | 1    | -               |
    | 32-40 | `act_IL_l` ... `act_GC_l`: left activations                       | 0    | 1    | -               |
    | 41-42 | `com_vx`, `com_vy`: whole-body COM velocity (eq. 9 uses `com_vx`) | -10  | 10   | m/s             |
    | 43-44 | `grf_x_r`, `grf_y_r`: right foot GRF (horizontal, vertical)       | -5   | 5    | body weights    |
    | 45-46 | `grf_x_l`, `grf_y_l`: left foot GRF                               | -5   | 5    | body weights    |

    Joint angles follow `cpgwalk.core.layout` (relative to the proximal link, anticlockwise +: hip flexion,
    knee extension and ankle dorsiflexion positive). Muscle order per leg: IL, GM, VA, BFS, TA, SO, RF, BFL, GC.
    Body weight = total body mass (without a scheduled mass change) x g. The names are in
    `cpgwalk.envs.OBS_NAMES`. After a divergence the last finite observation is returned.

    ## Rewards
    The reward is the sum of five named, weighted terms, each returned in `info["reward_<name>"]` (already
    weighted and signed, so `reward == sum(info["reward_*"])`):

    - *forward*: with `target_speed_m_s=None`, progress $w_{forward}\,\bar v$, where
      $\bar v = \Delta x_{COM} / dt$ is the whole-body COM forward velocity averaged over the control period
      $dt$ = `frame_skip` x `integrator.dt_s`; with a target speed $v^*$, tracking
      $w_{forward} \exp(-((\bar v - v^*) / \sigma)^2)$ with $\sigma$ = `speed_tolerance_m_s`. 0 after a divergence.
    - *alive*: $w_{alive}$ on every step that ends with the model still walking, else 0.
    - *effort*: $-w_{effort}\,\mathrm{mean}_m(a_m^2)$, the mean squared muscle activation at the end of the step.
    - *action*: $-w_{action}\,\mathrm{mean}(a^2)$ of the (clipped) action.
    - *fall*: $-w_{fall}$ on the step that ends in a fall or divergence, else 0.

    Default weights: `forward=1, alive=1, effort=0.1, action=0.1, fall=0` (`cpgwalk.envs.DEFAULT_REWARD_WEIGHTS`).
    The reward is always finite.

    ## Starting State
    The config's `scenario.initial_state`: by default Winter's joint angles at right heel contact in double
    support, the COM moving forward at `scenario.initial_speed_m_s` (1.4 m/s), $\phi_R = 0$, $\phi_L = \pi$
    (`cpgwalk.sim.initial.winter_heel_contact`). To it is added uniform noise $\mathcal{U}(-\epsilon, \epsilon)$,
    $\epsilon$ = `reset_noise_scale`, on every coordinate except the hip x position (8 values, m or rad) and on
    every velocity (9, m/s or rad/s), drawn from `env.np_random`; the contact anchors and delay lines are then
    re-primed with a constant history (`Simulator.make_state`). With `reset_noise_scale=0` the start is exactly
    the simulator's (`Simulator.reset()`).

    An episode schedule is set with `reset(options=...)`, for that episode only (the next reset without
    options returns to the config's schedule, or to a new random push with `push_randomization`). Missing
    fields keep the config's values; times are from the episode start.

    | option      | keys (config section)                            | example                                    |
    |-------------|--------------------------------------------------|--------------------------------------------|
    | `push`      | `force_N`, `start_s`, `duration_s` (`push`)      | `{"force_N": 60, "start_s": 2}`            |
    | `slope`     | `slope_deg`, `slope_start_m` (`ground`)          | `{"slope_deg": 2.0, "slope_start_m": 3.0}` |
    | `mass`      | `delta_kg`, `time_s` (`mass`)                    | `{"delta_kg": 10, "time_s": 3}`            |
    | `overrides` | dotted keys under `scenario.` push/ground/mass/fall | `{"scenario.fall.pitch_rad": 1.0}`      |

    Sections are those of `scenario` in the config (`cpgwalk.config.Scenario`), in N, s, deg, m and kg.
    Values are checked by the config loader (`cpgwalk.config`); unknown keys raise `ValueError`.

    ## Episode End
    ### Termination
    When the simulator reports a fall (`info["fell"]`): the hip joint's height above the ground drops below
    `fall_criterion["hip_height_m"]` (default 0.6 m) or $|$trunk pitch$|$ exceeds
    `fall_criterion["pitch_rad"]` (default 0.8 rad) (`scenario.fall` of the config). The simulator stops at a
    fall, so termination cannot be switched off. A numerical divergence (non-finite state, or a joint rate above
    1e4) also terminates, with `info["diverged"] = True`.
    ### Truncation
    By the `TimeLimit` wrapper of `gym.make`: 1000 control steps by default (10 s at the default 10 ms control
    period); change it with `gym.make(..., max_episode_steps=N)`.

    ## Info
    Every step: `reward_forward`, `reward_alive`, `reward_effort`, `reward_action`, `reward_fall`;
    `time_s`, `x_position` (COM, m), `x_position_hip` (m), `x_velocity` ($\bar v$, m/s), `distance_m` and
    `mean_speed_mps` (COM since the reset), `hip_height_m`, `trunk_pitch_rad`, `status`
    (`"walking"`, `"fell"`, `"diverged"`), `fell`, `diverged`. On the terminating step, and every
    `gait_info_every` steps if that is > 0, also the gait measures of `cpgwalk.measures` over the episode's event
    log: `time_walked_s`, `gait_cycle_s`, `gait_cycle_std_s`, `stance_fraction`, `n_cycles`, `steps_right`,
    `steps_left` (NaN where undefined, as in `cpgwalk.measures`). They are always available from
    `env.unwrapped.gait_measures()` (e.g. after a truncation). `reset` returns `time_s`, `x_position`,
    `x_position_hip` and `schedule` (the episode's push, ground and mass settings).

    ## Rendering
    `render_mode="rgb_array"`: a `(height, width, 3)` uint8 stick figure (`cpgwalk.envs.renderer.Renderer`), the
    view following the hip. `render_mode="human"`: the same figure in a matplotlib (pyplot) window, redrawn at
    every reset and step and paced to real time (`plt.pause(dt)`). **Without a display** (matplotlib falls back
    to its non-interactive Agg backend, as on a server or CI) no window can open: `"human"` then draws the same
    figure off-screen every step, without pacing and without a warning, and `render()` returns None; the figure
    is `env.unwrapped.human_figure`. To see an episode there, use `"rgb_array"` and
    `cpgwalk.envs.video.save_episode_video` (GIF/MP4). `metadata["render_fps"]` = round(1 / dt).

    ## Arguments
    ```python
    import gymnasium as gym
    import cpgwalk  # registers the environment
    env = gym.make("cpgwalk/CPGWalk-v0", action_mode="residual", frame_skip=100, ...)
    ```

    | Parameter             | Type             | Default      | Description                                            |
    |-----------------------|------------------|--------------|--------------------------------------------------------|
    | `config`              | path/dict/Config | `None`       | Model config; `None`: `configs/tuned.yaml`             |
    | `config_overrides`    | dict             | `None`       | Dotted overrides, e.g. `{"nervous.K_phi": 2.0}`        |
    | `action_mode`         | str              | `"residual"` | `residual`, `weights`, `posture_gains` or a `+` join   |
    | `weight_set`          | str              | `"nonzero"`  | `"nonzero"` (config's non-zero $w_{mi}$) or `"all"`    |
    | `phase_reset`         | str or None      | `None`       | `"none"`, `"off"`, `"contact"`, `"both"` (1)           |
    | `frame_skip`          | int              | `100`        | Integration steps (0.1 ms) per control step            |
    | `reward_weights`      | dict             | Rewards      | `forward`, `alive`, `effort`, `action`, `fall` (2)     |
    | `target_speed_m_s`    | float or None    | `None`       | None: progress; a number: speed tracking [m/s]         |
    | `speed_tolerance_m_s` | float            | `0.3`        | $\sigma$ of the speed-tracking reward [m/s]            |
    | `fall_criterion`      | dict             | `None`       | `hip_height_m` [m], `pitch_rad` [rad] (fall rule)      |
    | `reset_noise_scale`   | float            | `5e-3`       | $\epsilon$ of the start noise (m, rad, m/s, rad/s)     |
    | `push_randomization`  | dict or None     | `None`       | Random push at resets without `push` option (3)        |
    | `residual_scale`      | float            | `0.2`        | Residual muscle input per unit action                  |
    | `weight_scale`        | float            | `0.5`        | Change of $w_{mi}$ per unit action                     |
    | `posture_scale`       | float            | `0.5`        | Relative half-range of the posture parameters          |
    | `gait_info_every`     | int              | `0`          | Gait measures in `info` every N steps (0: at end)      |
    | `render_mode`         | str or None      | `None`       | `"rgb_array"` or `"human"`                             |
    | `width`, `height`     | int              | `480`, `360` | Frame size [pixels]                                    |

    (1) None keeps the config's mode. Only the mode changes; the paper pairs "off" with K_phi = 4.0, "contact"
    with 2.0 and "both" with 1.7 (App. A.1): pass `config_overrides={"nervous.K_phi": ...}` for those.
    (2) Missing keys keep the defaults.
    (3) `{field: (low, high)}`, uniform ranges for `force_N` [N], `start_s` [s], `duration_s` [s], drawn from
    `env.np_random`; fields not given keep the config's values.

    ## Version History
    * v0: Initial version.
    """

    metadata = {"render_modes": ["human", "rgb_array"], "render_fps": 100}

    def __init__(
        self,
        config: str | os.PathLike | dict | Config | None = None,
        *,
        config_overrides: Mapping[str, Any] | None = None,
        action_mode: str = "residual",
        weight_set: str = "nonzero",
        phase_reset: str | None = None,
        frame_skip: int = 100,
        reward_weights: Mapping[str, float] | None = None,
        target_speed_m_s: float | None = None,
        speed_tolerance_m_s: float = 0.3,
        fall_criterion: Mapping[str, float] | None = None,
        reset_noise_scale: float = 5e-3,
        push_randomization: Mapping[str, tuple[float, float]] | None = None,
        residual_scale: float = 0.2,
        weight_scale: float = 0.5,
        posture_scale: float = 0.5,
        gait_info_every: int = 0,
        render_mode: str | None = None,
        width: int = 480,
        height: int = 360,
    ):
        # ---------------------------------------------------------------- config and simulator
        overrides = dict(config_overrides or {})
        extra: dict[str, Any] = {}
        if phase_reset is not None:
            extra["nervous.phase_reset.mode"] = phase_reset
        for k, v in (fall_criterion or {}).items():
            if k not in ("hip_height_m", "pitch_rad"):
                raise ValueError(f"fall_criterion: unknown key {k!r}; valid keys are hip_height_m, pitch_rad")
            extra[f"scenario.fall.{k}"] = float(v)
        clash = sorted(set(extra) & set(overrides))
        if clash:
            raise ValueError(f"{', '.join(clash)} given both in config_overrides and as an argument")
        overrides.update(extra)
        self.config: Config = self._load(config, overrides)
        self.sim = Simulator(self.config)

        if not isinstance(frame_skip, (int, np.integer)) or isinstance(frame_skip, bool) or frame_skip < 1:
            raise ValueError(f"frame_skip must be an integer >= 1, got {frame_skip!r}")
        self.frame_skip = int(frame_skip)
        self.dt = self.frame_skip * self.config.integrator.dt_s
        """Control period [s]."""

        self._setup_actions(action_mode, weight_set, residual_scale, weight_scale, posture_scale, reset_noise_scale)
        self._setup_observations()
        self._setup_task(reward_weights, target_speed_m_s, speed_tolerance_m_s, reset_noise_scale, push_randomization,
                         gait_info_every)

        # ---------------------------------------------------------------- rendering (cpgwalk.envs.renderer)
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode must be one of {self.metadata['render_modes']} or None, "
                             f"got {render_mode!r}")
        self.render_mode = render_mode
        self.metadata = {**type(self).metadata, "render_fps": int(round(1.0 / self.dt))}
        self._renderer = Renderer(render_mode or "rgb_array", width, height, self.dt)
        self.width, self.height = self._renderer.width, self._renderer.height

    # ==================================================================== construction (task)
    def _setup_actions(self, action_mode: str, weight_set: str, residual_scale: float, weight_scale: float,
                       posture_scale: float, reset_noise_scale: float) -> None:
        """The action components, their slices and the action space (see the ``Action Space`` section)."""
        parts = [p.strip() for p in str(action_mode).split("+")]
        bad = [p for p in parts if p not in ACTION_COMPONENTS]
        if bad or len(set(parts)) != len(parts):
            raise ValueError(f"action_mode {action_mode!r}: use one or more of {', '.join(ACTION_COMPONENTS)} "
                             "joined by '+', each at most once")
        if weight_set not in ("nonzero", "all"):
            raise ValueError(f"weight_set must be 'nonzero' or 'all', got {weight_set!r}")
        for name, val in (("residual_scale", residual_scale), ("weight_scale", weight_scale),
                          ("posture_scale", posture_scale), ("reset_noise_scale", reset_noise_scale)):
            if not (math.isfinite(val) and val >= 0):
                raise ValueError(f"{name} must be finite and >= 0, got {val!r}")
        self.action_mode = "+".join(c for c in ACTION_COMPONENTS if c in parts)
        self.weight_set = weight_set
        self.residual_scale = float(residual_scale)
        self.weight_scale = float(weight_scale)
        self.posture_scale = float(posture_scale)

        self._w0 = self.sim.weights.ravel()  # (45,) config weights
        self._w_index = (np.flatnonzero(self._w0 > 0) if weight_set == "nonzero"
                         else np.arange(self._w0.size))
        self._w = self._w0.copy()
        g0 = self.sim.posture_gains()
        self._posture_names = tuple(g0)
        self._g0 = np.array([g0[k] for k in self._posture_names])
        self._g_span = self.posture_scale * np.maximum(np.abs(self._g0), _POSTURE_FLOOR)
        sizes = {"weights": self._w_index.size, "posture_gains": len(self._posture_names), "residual": M.N_MUSCLES}
        if "weights" in parts and sizes["weights"] == 0:
            raise ValueError("action_mode 'weights' with weight_set='nonzero': the config has no non-zero w_mi; "
                             "use weight_set='all'")
        self.action_slices: dict[str, slice] = {}
        n = 0
        for c in ACTION_COMPONENTS:
            if c in parts:
                self.action_slices[c] = slice(n, n + sizes[c])
                n += sizes[c]
        self._n_act = n
        self._use_res = "residual" in self.action_slices
        self._use_w = "weights" in self.action_slices
        self._use_g = "posture_gains" in self.action_slices
        self._a = np.zeros(n)
        self._act_shape = (n,)
        self._res = np.zeros(M.N_MUSCLES)
        self._make_views()
        self.action_space = spaces.Box(-np.ones(n, np.float32), np.ones(n, np.float32), dtype=np.float32)

    def _setup_observations(self) -> None:
        """The observation space and its clip bounds and scaling (see the ``Observation Space`` section)."""
        self._obs_lo = np.array([f[2] for f in _OBS_FIELDS])
        self._obs_hi = np.array([f[3] for f in _OBS_FIELDS])
        self.observation_space = spaces.Box(self._obs_lo.astype(np.float32), self._obs_hi.astype(np.float32),
                                            dtype=np.float32)
        self._obs = np.zeros(len(_OBS_FIELDS))
        self._last_obs = np.zeros(len(_OBS_FIELDS), np.float32)
        self._obs_scale = np.ones(len(_OBS_FIELDS))
        self._obs_scale[_O_GRF] = 1.0 / self.sim.body_weight_N

    def _setup_task(self, reward_weights: Mapping[str, float] | None, target_speed_m_s: float | None,
                    speed_tolerance_m_s: float, reset_noise_scale: float,
                    push_randomization: Mapping[str, tuple[float, float]] | None, gait_info_every: int) -> None:
        """Reward weights, speed target, start noise, push randomisation and the episode counters."""
        unknown = sorted(set(reward_weights or {}) - set(DEFAULT_REWARD_WEIGHTS))
        if unknown:
            raise ValueError(f"reward_weights: unknown term(s) {', '.join(unknown)}; "
                             f"valid: {', '.join(DEFAULT_REWARD_WEIGHTS)}")
        self.reward_weights = {**DEFAULT_REWARD_WEIGHTS, **{k: float(v) for k, v in (reward_weights or {}).items()}}
        if not all(math.isfinite(v) for v in self.reward_weights.values()):
            raise ValueError(f"reward_weights must be finite, got {self.reward_weights}")
        self._wf, self._wa, self._we, self._wc, self._wfall = (self.reward_weights[k] for k in DEFAULT_REWARD_WEIGHTS)
        if target_speed_m_s is not None and not math.isfinite(target_speed_m_s):
            raise ValueError(f"target_speed_m_s must be finite or None, got {target_speed_m_s!r}")
        if not (math.isfinite(speed_tolerance_m_s) and speed_tolerance_m_s > 0):
            raise ValueError(f"speed_tolerance_m_s must be > 0, got {speed_tolerance_m_s!r}")
        self.target_speed_m_s = None if target_speed_m_s is None else float(target_speed_m_s)
        self.speed_tolerance_m_s = float(speed_tolerance_m_s)
        self.reset_noise_scale = float(reset_noise_scale)
        self.push_randomization = self._check_push_randomization(push_randomization)
        if not isinstance(gait_info_every, (int, np.integer)) or gait_info_every < 0:
            raise ValueError(f"gait_info_every must be an integer >= 0, got {gait_info_every!r}")
        self.gait_info_every = int(gait_info_every)
        self._scenario_dict = to_dict(self.config.scenario)
        self._steps = 0
        self._com_x0 = 0.0
        self._hip_x = 0.0

    # ==================================================================== construction helpers
    def _make_views(self) -> None:
        """Views into the action buffer (one per component) and the simulator state (activations)."""
        self._a_views = {c: self._a[s] for c, s in self.action_slices.items()}
        self._x = self.sim.state.x
        self._D = self.sim.state.D
        self._act = self._x[M.X_SLICES["act"]]

    @staticmethod
    def _load(config: Any, overrides: dict[str, Any]) -> Config:
        if config is None:
            if not DEFAULT_CONFIG.exists():
                raise ConfigError(f"default config {DEFAULT_CONFIG} not found; pass config=<path to a config YAML>")
            config = DEFAULT_CONFIG
        if isinstance(config, Config):
            return load_config(to_dict(config), overrides) if overrides else config
        return load_config(config, overrides)

    @staticmethod
    def _check_push_randomization(spec: Mapping[str, Any] | None) -> dict[str, tuple[float, float]] | None:
        if not spec:
            return None
        fields = _SCHEDULE["push"][1]
        out = {}
        for k, rng in spec.items():
            if k not in fields:
                raise ValueError(f"push_randomization: unknown field {k!r}; valid fields are {', '.join(fields)}")
            lo, hi = (float(v) for v in rng)
            if not (math.isfinite(lo) and math.isfinite(hi) and lo <= hi):
                raise ValueError(f"push_randomization[{k!r}] must be a finite (low, high) with low <= high")
            out[k] = (lo, hi)
        return {k: out[k] for k in fields if k in out}  # fixed sampling order

    # ==================================================================== Gymnasium API
    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        super().reset(seed=seed)
        sim = self.sim
        cfg = self._schedule_config(options)
        if cfg is not sim.config:
            sim.set_config(cfg)  # rebuilds the parameters, so the config's weights and gains are restored
        else:
            if self._use_w:
                sim.set_weights(self._w0.reshape(9, 5))
            if self._use_g:
                sim.set_posture_gains(**dict(zip(self._posture_names, self._g0.tolist(), strict=True)))
        st = sim.initial_state()
        eps = self.reset_noise_scale
        if eps > 0:
            st = sim.perturbed_state(self.np_random, eps, st)
        sim.reset(st)
        self._make_views()  # the simulator's state arrays are new after a reset
        self._steps = 0
        self._com_x0 = float(self._D[_D_COM_X])
        self._hip_x = float(self._x[_X_HIP])
        obs = self._observe()
        sc = cfg.scenario
        info = {"time_s": sim.time, "x_position": self._com_x0, "x_position_hip": self._hip_x,
                "schedule": {"push": dataclasses.asdict(sc.push), "slope": dataclasses.asdict(sc.ground),
                             "mass": dataclasses.asdict(sc.mass)}}
        if self.render_mode == "human":
            self.render()
        return obs, info

    def step(self, action):
        if getattr(action, "shape", None) != self._act_shape:
            action = np.asarray(action, dtype=np.float64)
            if action.shape != self._act_shape:
                raise ValueError(f"action must have shape {self._act_shape}, got {action.shape}")
        # clip into [-1, 1]; a non-finite value (NaN or +-inf) is refused before anything changes
        a = self._a
        a[:] = action  # float64 copy; clipping in one dtype is faster than a mixed-dtype ufunc
        if not np.isfinite(a).all():
            bad = np.flatnonzero(~np.isfinite(a))
            raise ValueError(f"action holds non-finite value(s) at index {bad.tolist()[:5]} "
                             f"(e.g. {a[bad[0]]}); actions must be finite")
        np.minimum(np.maximum(a, -1.0, out=a), 1.0, out=a)
        sim = self.sim
        D = self._D
        if self._use_w:
            w = self._w
            w[self._w_index] = self._w0[self._w_index] + self.weight_scale * self._a_views["weights"]
            np.maximum(w, 0.0, out=w)
            sim.set_weights(w.reshape(9, 5))
        if self._use_g:
            g = self._g0 + self._g_span * self._a_views["posture_gains"]
            sim.set_posture_gains(**dict(zip(self._posture_names, g.tolist(), strict=True)))
        residual = None
        if self._use_res:
            residual = np.multiply(self._a_views["residual"], self.residual_scale, out=self._res)
        com_x_before = float(D[_D_COM_X])
        status = sim.step(self.frame_skip, residual)
        self._steps += 1
        walking = status == "walking"
        diverged = status == "diverged"

        # observation (the last finite one after a divergence)
        obs = self._last_obs.copy() if diverged else self._observe()
        # reward terms, each computed once
        if diverged:
            v = 0.0
            forward = 0.0
            effort = 0.0
            com_x = com_x_before
        else:
            com_x = float(D[_D_COM_X])
            v = (com_x - com_x_before) / self.dt
            if self.target_speed_m_s is None:
                forward = self._wf * v
            else:
                forward = self._wf * math.exp(-((v - self.target_speed_m_s) / self.speed_tolerance_m_s) ** 2)
            act = self._act
            effort = -self._we * float(np.dot(act, act)) / M.N_MUSCLES
        alive = self._wa if walking else 0.0
        action_cost = -self._wc * float(np.dot(a, a)) / self._n_act
        fall = 0.0 if walking else -self._wfall
        reward = forward + alive + effort + action_cost + fall
        terminated = not walking
        if not diverged:
            self._hip_x = float(self._x[_X_HIP])
        hip_x = self._hip_x
        t = sim.time
        dist = com_x - self._com_x0
        info = {
            "reward_forward": forward, "reward_alive": alive, "reward_effort": effort,
            "reward_action": action_cost, "reward_fall": fall,
            "time_s": t, "x_position": com_x, "x_position_hip": hip_x,
            "x_velocity": v, "distance_m": dist, "mean_speed_mps": dist / t if t > 0 else 0.0,
            "hip_height_m": float(obs[0]), "trunk_pitch_rad": float(obs[1]), "status": status,
            "fell": status == "fell", "diverged": diverged,
        }
        if terminated or (self.gait_info_every and self._steps % self.gait_info_every == 0):
            info.update(self.gait_measures())
        if self.render_mode == "human":
            self.render()
        # truncation is left to the TimeLimit wrapper added by gym.make
        return obs, reward, terminated, False, info

    def _observe(self) -> np.ndarray:
        """The clipped float32 observation of the current simulator state (see the class docstring)."""
        x, o = self._x, self._obs
        o[_OX_DST] = x[_OX_SRC]
        o[_OD_DST] = self._D[_OD_SRC]
        o[0] -= M.ground_height(x[_X_HIP], self.sim.P)
        pr = x[_XPHI[0]]
        pl = x[_XPHI[1]]
        o[_O_PHASE] = math.sin(pr)
        o[_O_PHASE + 1] = math.cos(pr)
        o[_O_PHASE + 2] = math.sin(pl)
        o[_O_PHASE + 3] = math.cos(pl)
        np.multiply(o, self._obs_scale, out=o)  # GRF in body weights, the rest unscaled
        # clip into the bounds; fmax/fmin also map a NaN to the lower bound, so the result is always in the space
        np.fmin(np.fmax(o, self._obs_lo, out=o), self._obs_hi, out=o)
        obs = o.astype(np.float32)
        self._last_obs = obs
        return obs

    def _schedule_config(self, options: Mapping[str, Any] | None) -> Config:
        """The config of the next episode: the base config with the requested (or random) schedule."""
        opts = dict(options or {})
        valid = (*_SCHEDULE, "overrides")
        unknown = sorted(set(opts) - set(valid))
        if unknown:
            raise ValueError(f"reset options: unknown key(s) {', '.join(unknown)}; valid keys are {', '.join(valid)}")
        if "push" not in opts and self.push_randomization:
            opts["push"] = {k: float(self.np_random.uniform(lo, hi)) for k, (lo, hi) in self.push_randomization.items()}
        changes: dict[tuple[str, str], Any] = {}
        for name, (section, fields) in _SCHEDULE.items():
            spec = opts.get(name)
            if spec is None:
                continue
            if not isinstance(spec, Mapping):
                raise ValueError(f"reset options[{name!r}] must be a mapping with keys {', '.join(fields)}")
            bad = sorted(set(spec) - set(fields))
            if bad:
                raise ValueError(f"reset options[{name!r}]: unknown key(s) {', '.join(bad)}; "
                                 f"valid keys are {', '.join(fields)}")
            for k, v in spec.items():
                changes[(section, k)] = v
        for dotted, v in (opts.get("overrides") or {}).items():
            keys = str(dotted).split(".")
            if len(keys) != 3 or keys[0] != "scenario" or keys[1] not in _OVERRIDE_SECTIONS:
                raise ValueError(f"reset options['overrides']: {dotted!r} is not allowed; use keys under "
                                 + ", ".join(f"scenario.{s}" for s in _OVERRIDE_SECTIONS))
            changes[(keys[1], keys[2])] = v
        if not changes:
            return self.config
        data = copy.deepcopy(self._scenario_dict)
        for (section, k), v in changes.items():
            if k not in data[section]:
                raise ValueError(f"reset options: unknown key scenario.{section}.{k}; "
                                 f"valid keys are {', '.join(data[section])}")
            data[section][k] = v
        try:
            scenario = build_dataclass(Scenario, data, "scenario")  # the config loader's strict checks
        except ConfigError as exc:
            raise ValueError(f"reset options: {exc}") from None
        return dataclasses.replace(self.config, scenario=scenario)

    # ==================================================================== measures
    def gait_measures(self) -> dict[str, float | int]:
        """Gait measures of the current episode from its event log: :func:`cpgwalk.measures.gait_summary`
        (keys :data:`cpgwalk.measures.GAIT_KEYS`: ``time_walked_s``, ``distance_m``, ``mean_speed_mps`` (COM),
        ``gait_cycle_s``, ``gait_cycle_std_s``, ``stance_fraction``, ``n_cycles``, ``steps_right``,
        ``steps_left``); NaN where undefined (e.g. fewer than two heel contacts of a foot).
        """
        from ..measures import gait_summary

        sim = self.sim
        com_x = float(self._D[_D_COM_X])
        dist = com_x - self._com_x0 if math.isfinite(com_x) else math.nan
        return gait_summary(Trajectory.from_events(sim.events(), sim.status, sim.time, 0.0), dist)

    # ==================================================================== rendering
    def render(self):
        if self.render_mode is None:
            gym.logger.warn("render() called without a render_mode; pass render_mode='rgb_array' or 'human' "
                            "to gym.make")
            return None
        return self._renderer.render(self.sim)

    @property
    def human_figure(self):
        """The matplotlib figure of ``render_mode="human"`` (None before the first frame)."""
        return self._renderer.figure if self.render_mode == "human" else None

    def close(self) -> None:
        self._renderer.close()

    # ==================================================================== pickling (full state)
    def __setstate__(self, state: dict) -> None:
        self.__dict__.update(state)
        self._make_views()  # views do not survive pickling as views

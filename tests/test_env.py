"""Contracts of the Gymnasium environment ``cpgwalk/CPGWalk-v0`` (cpgwalk.envs)."""

from __future__ import annotations

import math
import os
import pickle
import warnings

import gymnasium as gym
import numpy as np
import pytest

import cpgwalk  # noqa: F401  (registers the env)
from cpgwalk import Simulator
from cpgwalk.core import layout as L
from cpgwalk.envs import OBS_NAMES, CPGWalkEnv
from cpgwalk.envs.walk import DEFAULT_CONFIG as TUNED_CONFIG

# The tests below pin the paper's baseline config (its episodes end in a fall within ~1 s, which keeps them
# fast and exercises termination); the env's default is the tuned walking gait (test at the end).
DEFAULT_CONFIG = TUNED_CONFIG.parent / "paper.yaml"
RL_SKIP = "needs the [rl] extra (stable-baselines3, torch; pip install -e \".[rl]\"), not installed"

ENV_ID = "cpgwalk/CPGWalk-v0"
MODES = [
    ("residual", "nonzero"),
    ("weights", "nonzero"),
    ("weights", "all"),
    ("posture_gains", "nonzero"),
    ("residual+posture_gains", "nonzero"),
    ("weights+posture_gains+residual", "nonzero"),
]
MODE_IDS = [f"{m}-{w}" for m, w in MODES]
REWARD_TERMS = ("forward", "alive", "effort", "action", "fall")


def make(**kw) -> gym.Env:
    return gym.make(ENV_ID, **{"config": DEFAULT_CONFIG, **kw})


def rollout(env: gym.Env, actions: np.ndarray, seed: int | None = 0, options: dict | None = None):
    """Observations, rewards and infos of one episode driven by ``actions`` (stops at its end)."""
    obs, info = env.reset(seed=seed, options=options)
    out = [(obs, 0.0, info)]
    for a in actions:
        obs, r, term, trunc, info = env.step(a)
        out.append((obs, r, info))
        if term or trunc:
            break
    return out


# --------------------------------------------------------------------------------- registration, checkers
def test_registered_with_string_entry_point_and_time_limit():
    spec = gym.spec(ENV_ID)
    assert spec.entry_point == "cpgwalk.envs.walk:CPGWalkEnv"
    assert spec.max_episode_steps == 1000
    env = make()
    assert isinstance(env, gym.wrappers.TimeLimit)
    assert isinstance(env.unwrapped, CPGWalkEnv)
    assert env.unwrapped.dt == pytest.approx(100 * 1e-4)
    assert env.metadata["render_fps"] == 100
    env.close()


HEAVY = ("gymnasium", "cma", "stable_baselines3", "torch", "dask")


def test_core_does_not_import_gymnasium(import_probe):
    """The model works with gymnasium, cma, sb3, torch and dask unimportable, and loads none of them."""
    core = ["cpgwalk", "cpgwalk.sim", "cpgwalk.measures", "cpgwalk.config", "cpgwalk.params", "cpgwalk.sim.batch",
            "cpgwalk.sim.simulator"]
    mods = import_probe(core, blocked=HEAVY)
    assert not {m for m in mods if m.split(".")[0] in HEAVY}
    assert "cpgwalk.envs" not in mods


def test_import_cpgwalk_registers_the_env_but_loads_nothing_of_it(import_probe):
    """Only gymnasium's registry loads with ``import cpgwalk``; the env module loads on ``gym.make``."""
    mods = import_probe(["cpgwalk"])
    assert "gymnasium.envs.registration" in mods
    assert not {m for m in mods if m.startswith("cpgwalk.")} - {"cpgwalk.config", "cpgwalk.shipped"}
    assert not {"numba", "cma", "dask", "torch", "stable_baselines3"} & mods


def test_env_and_vec_worker_do_not_import_sb3_or_torch(import_probe):
    """The env package and the worker of ``BatchedSubprocVecEnv`` run with stable-baselines3 and PyTorch
    unimportable (a worker process starts without them); only ``cpgwalk.envs.batched_vec_env`` needs SB3."""
    mods = import_probe(["cpgwalk.envs", "cpgwalk.envs.vec_worker"], blocked=("stable_baselines3", "torch"))
    assert "cpgwalk.envs.vec_worker" in mods and "cpgwalk.envs.batched_vec_env" not in mods


def test_import_config_is_lean(import_probe):
    """``import cpgwalk.config`` compiles and imports nothing heavy (issue 13)."""
    mods = import_probe(["cpgwalk.config"])
    assert not {"numba", "cma", "dask", "torch", "stable_baselines3", "matplotlib", "scipy"} & mods
    assert "cpgwalk.sim.simulator" not in mods and "cpgwalk.core.integrator" not in mods


def test_the_probe_sees_an_import():
    """The probe can fail: importing the env module shows up, and a blocked dependency makes the import fail."""
    from conftest import loaded_modules

    assert "cpgwalk.envs.walk" in loaded_modules(["cpgwalk.envs.walk"])
    with pytest.raises(AssertionError, match="blocked by the test"):
        loaded_modules(["cpgwalk.envs.walk"], blocked=("gymnasium",))


@pytest.mark.parametrize("mode,weight_set", MODES, ids=MODE_IDS)
def test_gymnasium_check_env_passes_without_warnings(mode, weight_set):
    from gymnasium.utils.env_checker import check_env

    env = make(action_mode=mode, weight_set=weight_set)
    with warnings.catch_warnings(record=True) as rec:
        warnings.simplefilter("always")
        check_env(env.unwrapped)  # also makes the env in every render mode (human: off-screen when headless)
    assert [str(w.message) for w in rec] == []
    env.close()


@pytest.mark.rl
@pytest.mark.parametrize("mode,weight_set", MODES, ids=MODE_IDS)
def test_sb3_check_env_passes(mode, weight_set):
    pytest.importorskip("stable_baselines3", reason=RL_SKIP)
    from stable_baselines3.common.env_checker import check_env

    env = make(action_mode=mode, weight_set=weight_set)
    with warnings.catch_warnings(record=True) as rec:
        warnings.simplefilter("always")
        check_env(env.unwrapped, warn=True)
    assert [str(w.message) for w in rec] == []


@pytest.mark.parametrize("mode,weight_set", MODES, ids=MODE_IDS)
def test_action_space_sizes(mode, weight_set):
    env = make(action_mode=mode, weight_set=weight_set).unwrapped
    sizes = {"residual": 18, "posture_gains": 8, "weights": 12 if weight_set == "nonzero" else 45}
    assert env.action_space.shape == (sum(sizes[c] for c in mode.split("+")),)
    assert list(env.action_slices) == [c for c in ("weights", "posture_gains", "residual") if c in mode]
    assert env.observation_space.shape == (len(OBS_NAMES),) == (47,)


# --------------------------------------------------------------------------------- exactness and determinism
@pytest.mark.parametrize("mode,frame_skip", [("residual", 100), ("residual", 37), ("weights+posture_gains", 100)])
def test_zero_action_reproduces_the_simulator(mode, frame_skip):
    """Zero action: the env's q at every control step equals Simulator.step(frame_skip) bit for bit."""
    env = make(action_mode=mode, frame_skip=frame_skip, reset_noise_scale=0.0)
    sim = Simulator.from_config(DEFAULT_CONFIG)
    sim.reset()
    env.reset(seed=123)
    u = env.unwrapped
    assert np.array_equal(u.sim.q, sim.q)
    zero = np.zeros(env.action_space.shape, np.float32)
    n = 0
    while True:
        _, _, term, trunc, info = env.step(zero)
        status = sim.step(frame_skip)
        n += 1
        assert np.array_equal(u.sim.q, sim.q), f"q differs at control step {n}"
        assert np.array_equal(u.sim.state.x, sim.state.x)
        assert u.sim.time == sim.time
        assert info["status"] == status
        if term or trunc:
            break
    assert term == (status != "walking")
    assert n > 10


def test_seeded_determinism_same_seed_same_actions():
    actions = np.random.default_rng(7).uniform(-1, 1, (40, 26)).astype(np.float32)
    a = rollout(make(action_mode="residual+posture_gains"), actions, seed=42)
    b = rollout(make(action_mode="residual+posture_gains"), actions, seed=42)
    assert len(a) == len(b)
    for (oa, ra, ia), (ob, rb, ib) in zip(a, b, strict=True):
        assert np.array_equal(oa, ob)
        assert ra == rb
        assert ia.keys() == ib.keys()
    c = rollout(make(action_mode="residual+posture_gains"), actions, seed=43)
    assert not np.array_equal(a[0][0], c[0][0]), "reset noise must depend on the seed"


def test_reset_noise_off_gives_the_configured_start():
    env = make(reset_noise_scale=0.0)
    o1, _ = env.reset(seed=1)
    o2, _ = env.reset(seed=2)
    assert np.array_equal(o1, o2)
    sim = Simulator.from_config(DEFAULT_CONFIG)
    assert np.array_equal(env.unwrapped.sim.state.x, sim.state.x)


def test_pickle_round_trip_continues_identically():
    env = make(action_mode="residual+posture_gains").unwrapped
    env.reset(seed=5)
    rng = np.random.default_rng(0)
    for _ in range(5):
        env.step(rng.uniform(-1, 1, 26).astype(np.float32))
    clone = pickle.loads(pickle.dumps(env))
    assert clone.sim.state.x is not env.sim.state.x
    for _ in range(10):
        a = rng.uniform(-1, 1, 26).astype(np.float32)
        o1, r1, t1, _, i1 = env.step(a)
        o2, r2, t2, _, i2 = clone.step(a)
        assert np.array_equal(o1, o2) and r1 == r2 and t1 == t2
        if t1:
            break
    # the clone resets with its own copy of the generator, like the original
    assert np.array_equal(env.reset()[0], clone.reset()[0])


# --------------------------------------------------------------------------------- spaces, reward, info
@pytest.mark.parametrize("mode", ["residual", "weights+posture_gains+residual"])
def test_observations_stay_inside_the_space_over_random_episodes(mode):
    env = make(action_mode=mode, push_randomization={"force_N": (-150.0, 150.0), "start_s": (0.1, 0.4),
                                                      "duration_s": (0.1, 0.1)})
    env.action_space.seed(3)
    for ep in range(3):
        obs, _ = env.reset(seed=ep)
        assert env.observation_space.contains(obs)
        for _ in range(300):
            obs, r, term, trunc, info = env.step(env.action_space.sample())
            assert env.observation_space.contains(obs), dict(zip(OBS_NAMES, obs, strict=True))
            assert obs.dtype == np.float32 and np.isfinite(obs).all()
            assert isinstance(r, float) and math.isfinite(r)
            if term or trunc:
                break
        assert term, "the paper model falls within ~1 s on the substitute body; falls must terminate"


def test_reward_is_the_sum_of_the_info_terms():
    env = make(action_mode="residual+posture_gains", reward_weights={"fall": 5.0, "effort": 0.3})
    env.reset(seed=0)
    env.action_space.seed(0)
    seen_fall = False
    for _ in range(200):
        _, r, term, trunc, info = env.step(env.action_space.sample())
        terms = [info[f"reward_{k}"] for k in REWARD_TERMS]
        assert r == pytest.approx(sum(terms), rel=1e-12, abs=1e-12)
        assert all(isinstance(t, float) for t in terms)
        if term:
            assert info["reward_fall"] == -5.0 and info["reward_alive"] == 0.0
            seen_fall = True
            break
        assert info["reward_alive"] == 1.0 and info["reward_fall"] == 0.0
    assert seen_fall


def test_reward_terms_follow_their_definitions():
    env = make(reward_weights={"forward": 2.0, "effort": 0.5, "action": 0.25}, reset_noise_scale=0.0)
    env.reset(seed=0)
    u = env.unwrapped
    x0 = float(u.sim.com[0])
    a = np.full(18, 0.5, np.float32)
    _, _, _, _, info = env.step(a)
    v = (float(u.sim.com[0]) - x0) / u.dt
    assert info["x_velocity"] == pytest.approx(v)
    assert info["reward_forward"] == pytest.approx(2.0 * v)
    assert info["reward_effort"] == pytest.approx(-0.5 * np.mean(u.sim.activation ** 2))
    assert info["reward_action"] == pytest.approx(-0.25 * 0.25)
    tracking = make(target_speed_m_s=1.2, speed_tolerance_m_s=0.3, reset_noise_scale=0.0)
    tracking.reset(seed=0)
    _, _, _, _, ti = tracking.step(a)
    assert ti["reward_forward"] == pytest.approx(math.exp(-((ti["x_velocity"] - 1.2) / 0.3) ** 2))


def test_termination_on_fall_carries_gait_measures():
    env = make(fall_criterion={"hip_height_m": 0.6, "pitch_rad": 0.8})
    env.reset(seed=0)
    zero = np.zeros(18, np.float32)
    for _ in range(1000):
        _, r, term, trunc, info = env.step(zero)
        if term:
            break
    assert term and not trunc and info["fell"] and not info["diverged"] and info["status"] == "fell"
    for key in ("gait_cycle_s", "stance_fraction", "n_cycles", "steps_right", "steps_left", "time_walked_s"):
        assert key in info
    assert info["time_walked_s"] == pytest.approx(info["time_s"])
    assert set(env.unwrapped.gait_measures()) >= {"gait_cycle_s", "distance_m"}


def test_gait_info_every_n_steps():
    env = make(gait_info_every=3)
    env.reset(seed=0)
    zero = np.zeros(18, np.float32)
    has = [("gait_cycle_s" in env.step(zero)[4]) for _ in range(6)]
    assert has == [False, False, True, False, False, True]


def test_truncation_by_time_limit():
    env = make(max_episode_steps=5)
    env.reset(seed=0)
    for _ in range(5):
        _, _, term, trunc, _ = env.step(np.zeros(18, np.float32))
    assert trunc and not term


def test_divergence_terminates_with_a_flag_and_no_nan():
    env = make(reward_weights={"fall": 3.0})
    obs0, _ = env.reset(seed=0)
    obs1, *_ = env.step(np.zeros(18, np.float32))
    env.unwrapped.sim.state.x[L.X_QD + 2] = np.nan  # a numerical blow-up inside the simulator state
    obs, r, term, trunc, info = env.step(np.zeros(18, np.float32))
    assert term and info["diverged"] and info["status"] == "diverged" and not info["fell"]
    assert math.isfinite(r) and r == pytest.approx(-3.0)
    assert np.array_equal(obs, obs1) and env.observation_space.contains(obs)
    assert all(math.isfinite(info[k]) for k in ("x_position", "x_velocity", "distance_m", "x_position_hip"))


def test_nonfinite_action_raises():
    for mode in ("residual", "weights", "posture_gains"):
        env = make(action_mode=mode)
        env.reset(seed=0)
        bad = np.zeros(env.action_space.shape, np.float32)
        bad[0] = np.nan
        with pytest.raises(ValueError):
            env.step(bad)
    with pytest.raises(ValueError, match="shape"):
        env.step(np.zeros(3, np.float32))


def test_residual_acts_from_the_first_integration_step():
    """The simulator refreshes the command at each call: u includes the residual during the very first step."""
    zero = np.zeros(18, np.float32)
    push = zero.copy()
    push[3] = 1.0  # right BFS
    a, b = make(frame_skip=1, reset_noise_scale=0.0), make(frame_skip=1, reset_noise_scale=0.0)
    a.reset(seed=0)
    b.reset(seed=0)
    a.step(zero)
    b.step(push)
    ia = L.X_DACT + 3
    assert b.unwrapped.sim.state.x[ia] > a.unwrapped.sim.state.x[ia]  # activation rate of that muscle rose
    assert b.unwrapped.sim.command["u"][3] == pytest.approx(min(1.0, a.unwrapped.sim.command["u"][3] + 0.2))


def test_actions_are_clipped_and_held():
    env = make(action_mode="weights+posture_gains", weight_scale=0.5, posture_scale=0.5).unwrapped
    env.reset(seed=0)
    a = np.zeros(env.action_space.shape, np.float32)
    a[0] = 5.0  # clipped to 1: w_IL,3 = 1.04 + 0.5
    a[12 + 3] = -1.0  # K_trunk_GM = 2.0 - 0.5 * 2.0
    env.step(a)
    assert env.sim.weights[0, 2] == pytest.approx(1.04 + 0.5)
    assert env.sim.posture_gains()["K_trunk_GM"] == pytest.approx(1.0)
    env.reset(seed=0)  # the config's values come back
    assert env.sim.weights[0, 2] == pytest.approx(1.04)
    assert env.sim.posture_gains()["K_trunk_GM"] == pytest.approx(2.0)


# --------------------------------------------------------------------------------- kwargs and reset options
def test_phase_reset_and_config_kwargs():
    env = make(phase_reset="none", config_overrides={"nervous.K_phi": 2.0}).unwrapped
    assert env.config.nervous.phase_reset.mode == "none" and env.config.nervous.K_phi == 2.0
    with pytest.raises(ValueError, match="action_mode"):
        CPGWalkEnv(action_mode="torques")
    with pytest.raises(ValueError, match="reward_weights"):
        CPGWalkEnv(reward_weights={"speed": 1.0})
    with pytest.raises(ValueError, match="frame_skip"):
        CPGWalkEnv(frame_skip=0)
    with pytest.raises(ValueError, match="both"):
        CPGWalkEnv(phase_reset="off", config_overrides={"nervous.phase_reset.mode": "both"})
    with pytest.raises(ValueError, match="fall_criterion"):
        CPGWalkEnv(fall_criterion={"height": 0.5})
    with pytest.raises(ValueError, match="push_randomization"):
        CPGWalkEnv(push_randomization={"impulse": (0, 1)})


def test_reset_options_schedule_applies_to_one_episode():
    env = make(reset_noise_scale=0.0)
    zero = np.zeros(18, np.float32)
    push = {"push": {"force_N": 300.0, "start_s": 0.1, "duration_s": 0.1}}
    base = rollout(env, [zero] * 30, options=None)
    pushed = rollout(env, [zero] * 30, options=push)
    assert pushed[0][2]["schedule"]["push"]["force_N"] == 300.0
    assert env.unwrapped.sim.config.scenario.push.force_N == 300.0
    assert np.array_equal(base[9][0], pushed[9][0])  # identical before the push (t = 0.09 s < 0.1 s)
    assert not np.array_equal(base[25][0], pushed[25][0])
    again = rollout(env, [zero] * 30)
    assert again[0][2]["schedule"]["push"]["force_N"] == 0.0
    assert np.array_equal(base[-1][0], again[-1][0])
    _, info = env.reset(options={"slope": {"slope_deg": 3.0, "slope_start_m": 0.5}, "mass": {"delta_kg": 10.0},
                                 "overrides": {"scenario.fall.pitch_rad": 1.0}})
    sc = env.unwrapped.sim.config.scenario
    assert (sc.ground.slope_deg, sc.mass.delta_kg, sc.fall.pitch_rad) == (3.0, 10.0, 1.0)
    assert info["schedule"]["mass"]["delta_kg"] == 10.0
    with pytest.raises(ValueError, match="unknown key"):
        env.reset(options={"wind": {}})
    with pytest.raises(ValueError, match="valid keys"):
        env.reset(options={"push": {"impulse_Ns": 5}})
    with pytest.raises(ValueError, match="allowed range"):
        env.reset(options={"push": {"force_N": 1e7}})
    with pytest.raises(ValueError, match="not allowed"):
        env.reset(options={"overrides": {"nervous.K_phi": 3.0}})


def test_push_randomization_is_seeded_and_in_range():
    rng = {"force_N": (-80.0, 80.0), "start_s": (0.2, 0.5)}
    env = make(push_randomization=rng)
    pushes = [env.reset(seed=s)[1]["schedule"]["push"] for s in (0, 1, 0)]
    assert pushes[0] == pushes[2] and pushes[0] != pushes[1]
    for p in pushes:
        assert -80 <= p["force_N"] <= 80 and 0.2 <= p["start_s"] <= 0.5 and p["duration_s"] == 0.0
    explicit = env.reset(seed=0, options={"push": {"force_N": 10.0}})[1]["schedule"]["push"]
    assert explicit["force_N"] == 10.0


# --------------------------------------------------------------------------------- rendering, video, docs
def test_render_rgb_array():
    env = make(render_mode="rgb_array")
    env.reset(seed=0)
    frame = env.render()
    assert frame.shape == (360, 480, 3) and frame.dtype == np.uint8
    assert frame.min() < 128  # something is drawn


@pytest.mark.skipif(bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")),
                    reason="checks the documented headless behaviour")
def test_render_human_headless_draws_off_screen():
    env = make(render_mode="human")
    env.reset(seed=0)
    assert env.render() is None
    env.step(np.zeros(18, np.float32))
    assert env.unwrapped.human_figure is not None
    env.close()


def test_video_helper_writes_a_gif(tmp_path):
    from PIL import Image

    from cpgwalk.envs.video import save_episode_video

    env = make(render_mode="rgb_array", width=160, height=120)
    out = save_episode_video(env, tmp_path / "ep.gif", seed=0, max_steps=12, fps=50)
    assert out["length"] == 12 and out["n_frames"] == 7 and out["fps"] == 50
    with Image.open(tmp_path / "ep.gif") as im:
        assert im.n_frames == 7 and im.size == (160, 120)
    with pytest.raises(ValueError, match="rgb_array"):
        save_episode_video(make(), tmp_path / "x.gif", max_steps=1)


def test_docstring_documents_every_observation_and_kwarg():
    import inspect

    doc = CPGWalkEnv.__doc__
    for section in ("## Description", "## Action Space", "## Observation Space", "## Rewards",
                    "## Starting State", "## Episode End", "## Arguments", "## Version History"):
        assert section in doc
    for name in OBS_NAMES:
        base = name.replace("_r", "").replace("_l", "") if name.startswith("act_") else name
        assert base.split("_")[0] in doc
    for name in ("hip_height", "trunk_pitch_rate", "sin_phi_r", "contact_l", "com_vx", "grf_y_l"):
        assert f"`{name}`" in doc
    for p in inspect.signature(CPGWalkEnv.__init__).parameters:
        if p != "self":
            assert f"`{p}`" in doc, p
    for term in REWARD_TERMS:
        assert f"*{term}*" in doc


# --------------------------------------------------------------------------------- RL smoke test
@pytest.mark.rl
def test_ppo_runs_a_few_hundred_steps(tmp_path):
    pytest.importorskip("stable_baselines3", reason=RL_SKIP)
    from stable_baselines3 import PPO
    from stable_baselines3.common.env_util import make_vec_env

    venv = make_vec_env(ENV_ID, n_envs=2, seed=0, env_kwargs={"push_randomization": {"force_N": (-50.0, 50.0),
                                                                                      "start_s": (0.1, 0.4),
                                                                                      "duration_s": (0.1, 0.1)}})
    model = PPO("MlpPolicy", venv, n_steps=64, batch_size=64, n_epochs=1, seed=0, device="cpu", verbose=0)
    model.learn(total_timesteps=256)
    assert model.num_timesteps >= 256
    model.save(tmp_path / "ppo")
    loaded = PPO.load(tmp_path / "ppo", device="cpu")
    obs = venv.reset()
    a1, _ = model.predict(obs, deterministic=True)
    a2, _ = loaded.predict(obs, deterministic=True)
    assert np.array_equal(a1, a2)
    venv.close()


def test_default_config_is_the_tuned_gait_and_walks_with_zero_action():
    env = gym.make(ENV_ID, action_mode="residual", reset_noise_scale=0.0)
    assert TUNED_CONFIG.name == "tuned.yaml"
    assert env.unwrapped.config.name == "tuned"
    env.reset(seed=0)
    zero = np.zeros(env.action_space.shape, np.float32)
    for _ in range(200):  # 2 s at the default 10 ms control period
        _, _, terminated, truncated, info = env.step(zero)
        assert not terminated and not truncated
    assert env.unwrapped.sim.time == pytest.approx(2.0)


# ------------------------------------------------------------------ docstring true to the code (issue 13)
def _table(doc: str, header_start: str) -> list[list[str]]:
    """The rows (cells stripped) of the Markdown table whose header line starts with ``header_start``."""
    lines = doc.splitlines()
    i = next(k for k, ln in enumerate(lines) if ln.strip().startswith(header_start))
    rows = []
    for ln in lines[i + 2:]:
        if not ln.strip().startswith("|"):
            break
        rows.append([c.strip() for c in ln.strip().strip("|").split("|")])
    return rows


def _num(text: str) -> float:
    return {"pi": math.pi, "-pi": -math.pi}.get(text, None) or float(text)


def test_docstring_tables_are_the_actual_spaces_and_defaults():
    """The class docstring's tables and default claims, read against the code and the shipped configs."""
    import inspect

    from cpgwalk import ENV_MAX_EPISODE_STEPS
    from cpgwalk.config import load_config
    from cpgwalk.envs.walk import DEFAULT_REWARD_WEIGHTS
    from cpgwalk.params import PARAM_BY_NAME, paper_k_phi

    doc = CPGWalkEnv.__doc__
    # observation table: every index once, bounds equal to the Box
    env = CPGWalkEnv(DEFAULT_CONFIG)
    lo, hi = env.observation_space.low, env.observation_space.high
    seen = []
    for num, _, mn, mx, _ in _table(doc, "| Num   | Observation"):
        a, _, b = num.partition("-")
        idx = range(int(a), int(b or a) + 1)
        seen += list(idx)
        for i in idx:
            assert lo[i] == np.float32(_num(mn)) and hi[i] == np.float32(_num(mx)), (i, mn, mx)
    assert seen == list(range(env.observation_space.shape[0]))
    # action sizes
    assert "**`\"residual\"`** (n = 18)" in doc and CPGWalkEnv(DEFAULT_CONFIG).action_space.shape == (18,)
    assert "**`\"posture_gains\"`** (n = 8)" in doc
    assert CPGWalkEnv(DEFAULT_CONFIG, action_mode="posture_gains").action_space.shape == (8,)
    # the weights table: the paper config's non-zero weights, their paper values and order
    rows = _table(doc, "| Num | Action (`weight_set=\"nonzero\"`, paper config)")
    wenv = CPGWalkEnv(DEFAULT_CONFIG, action_mode="weights")
    assert wenv.action_space.shape == (len(rows),) and "the paper's 12 (n = 12" in doc
    from cpgwalk.config import MUSCLES

    for k, (num, action, *_rest) in enumerate(rows):
        m, i = action.split("$w_{")[1].split("}$")[0].split(",")
        assert int(num) == k and wenv._w_index[k] == 5 * MUSCLES.index(m) + int(i) - 1
        assert float(action.split("(")[1].split(")")[0].replace("paper ", "")) == PARAM_BY_NAME[
            f"weights.{m}[{int(i) - 1}]"].paper
    # the default config: its reset mode and its non-zero weights as the docstring says
    tuned = load_config(TUNED_CONFIG)
    assert f"`phase_reset.mode: {tuned.nervous.phase_reset.mode}`" in doc
    n_tuned = CPGWalkEnv(action_mode="weights").action_space.shape[0]
    assert f"in the\n    default `configs/tuned.yaml` all {n_tuned} are non-zero (n = {n_tuned})" in doc
    # paper K_phi of footnote (1), reward weights, truncation
    k = paper_k_phi()
    assert (f'pairs "off" with K_phi = {k["off"]:.1f}, "contact"\n    with {k["contact"]:.1f} and "both" with '
            f'{k["both"]:.1f}') in doc
    weights = ", ".join(f"{t}={v:g}" for t, v in DEFAULT_REWARD_WEIGHTS.items())
    assert f"Default weights: `{weights}`" in doc
    assert f"{ENV_MAX_EPISODE_STEPS} control steps by default" in doc
    # the Arguments table: each simple default as in the signature
    sig = inspect.signature(CPGWalkEnv.__init__).parameters
    for name, _, default, *_ in _table(doc, "| Parameter"):
        for n, d in zip([x.strip("` ") for x in name.split(",")], [x.strip("` ") for x in default.split(",")],
                        strict=True):
            want = sig[n].default
            if isinstance(want, (int, float, str)) and not isinstance(want, bool) or want is None:
                if d in ("Rewards",):
                    continue
                assert d == (repr(want).replace("'", '"') if isinstance(want, str) else str(want)) or \
                    _num(d) == want, (n, d, want)

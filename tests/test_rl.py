"""Residual RL example (``examples/ppo_residual.py``): evaluation interface, committed policies, learning.

Marked ``rl``; the module is skipped (with the reason) when stable-baselines3 is not installed.
"""

from __future__ import annotations

import importlib.util
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

pytestmark = pytest.mark.rl
pytest.importorskip("stable_baselines3", reason="needs the [rl] extra (stable-baselines3, torch; "
                                                "pip install -e \".[rl]\"), not installed")

ROOT = Path(__file__).resolve().parents[1]
SCRIPT = ROOT / "examples" / "ppo_residual.py"
DOCS = ROOT / "docs" / "rl"
COMMITTED = [DOCS / "ppo" / "policy.zip", DOCS / "sac" / "policy.zip"]


def _module():
    spec = importlib.util.spec_from_file_location("ppo_residual_example", SCRIPT)
    mod = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = mod  # dataclasses look their module up there
    spec.loader.exec_module(mod)
    return mod


def _run(*args, timeout=120):
    return subprocess.run([sys.executable, str(SCRIPT), *map(str, args)], capture_output=True, text=True,
                          timeout=timeout, cwd=ROOT)


# --------------------------------------------------------------------------------- statistics
def test_wilson_interval_known_values():
    ex = _module()
    lo, hi = ex.wilson(8, 10)  # textbook value: 0.490 .. 0.943
    assert lo == pytest.approx(0.4902, abs=1e-3) and hi == pytest.approx(0.9433, abs=1e-3)
    assert ex.wilson(0, 50)[0] == 0.0 and 0.05 < ex.wilson(0, 50)[1] < 0.08
    assert ex.wilson(50, 50)[1] == 1.0
    lo, hi = ex.newcombe_diff(30, 50, 10, 50)
    assert lo < 0.4 < hi and lo > 0.0


def test_heldout_pushes_are_reproducible_and_in_the_training_range():
    ex = _module()
    task = ex.Task.load(ex.HYPERPARAMS / "task.yml")
    a, b = task.heldout(3, 40), task.heldout(3, 40)
    assert a == b and a != task.heldout(4, 40)
    forces = np.array([e["push"]["force_N"] for e in a])
    assert (np.abs(forces) >= task.force_N[0]).all() and (np.abs(forces) <= task.force_N[1]).all()
    assert (forces > 0).any() and (forces < 0).any()  # both directions
    starts = [e["push"]["start_s"] for e in a]
    assert min(starts) >= task.start_s[0] and max(starts) <= task.start_s[1]


# --------------------------------------------------------------------------------- committed policies
@pytest.mark.parametrize("policy", COMMITTED, ids=["ppo", "sac"])
def test_committed_policy_loads_and_acts(policy):
    if not policy.exists():
        pytest.fail(f"{policy} is not committed")
    ex = _module()
    pol = ex.LoadedPolicy(policy)
    assert pol.obs_rms is not None and pol.obs_rms.mean.shape == (47,)
    env = pol.task.make_env()
    obs, _ = env.reset(seed=0, options={"push": {"force_N": 100.0, "start_s": 1.0, "duration_s": 0.1}})
    actions = []
    for _ in range(50):
        a = pol(obs)
        assert a.shape == (18,) and np.isfinite(a).all() and (np.abs(a) <= 1.0).all()
        actions.append(a)
        obs, _, term, trunc, _ = env.step(a)
        assert not term
    assert np.ptp(np.array(actions), axis=0).max() > 0  # a state-dependent policy, not a constant
    env.close()
    meta = json.loads((policy.parent / "run.json").read_text())
    assert meta["timesteps"] > 10_000 and meta["train_wall_s"] > 0


def test_committed_results_report_enough_heldout_episodes():
    res = json.loads((DOCS / "results.json").read_text())
    for algo in ("ppo", "sac"):
        r = res[algo]
        assert r["episodes"] >= 50
        for side in ("policy", "baseline"):
            lo, hi = r[side]["success_ci95"]
            assert lo <= r[side]["success_rate"] <= hi


# --------------------------------------------------------------------------------- evaluation command
def test_evaluate_command_writes_the_json(tmp_path):
    out = tmp_path / "eval.json"
    p = _run("evaluate", "--policy", COMMITTED[0], "--episodes", 2, "--seed", 7, "--json", out, "--workers", 1)
    assert p.returncode == 0, p.stderr
    res = json.loads(out.read_text())
    assert res["episodes"] == 2 and res["seed"] == 7 and len(res["pushes"]) == 2
    for side in ("policy", "baseline"):
        r = res[side]
        assert set(r) >= {"success_rate", "return_mean", "return_std", "success_ci95"}
        assert 0.0 <= r["success_rate"] <= 1.0 and np.isfinite(r["return_mean"])
        lo, hi = r["success_ci95"]
        assert 0.0 <= lo <= r["success_rate"] <= hi <= 1.0
    ex = _module()
    expected = ex.Task.from_dict(res["task"]).heldout(7, 2)
    for e, got in zip(expected, res["pushes"], strict=True):
        assert got["force_N"] == e["push"]["force_N"] and got["reset_seed"] == e["reset_seed"]
    # the same pushes again give the same numbers (deterministic policy and env)
    out2 = tmp_path / "eval2.json"
    assert _run("evaluate", "--policy", COMMITTED[0], "--episodes", 2, "--seed", 7, "--json", out2,
                "--workers", 2).returncode == 0
    res2 = json.loads(out2.read_text())
    assert res2["policy"]["return_mean"] == res["policy"]["return_mean"]
    assert res2["baseline"]["return_mean"] == res["baseline"]["return_mean"]


@pytest.mark.parametrize("args,msg", [
    (["--policy", "missing.zip", "--episodes", "2", "--seed", "0"], "not found"),
    (["--policy", str(COMMITTED[0]), "--episodes", "0", "--seed", "0"], "--episodes"),
])
def test_evaluate_bad_input_is_one_line_exit_2(tmp_path, args, msg):
    p = _run("evaluate", *args, "--json", tmp_path / "x.json")
    assert p.returncode == 2
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error:") and msg in lines[0]
    assert not (tmp_path / "x.json").exists()


# --------------------------------------------------------------------------------- learning
# pinned to a gait (the default of session 11) so that what is tested is the training, not the default's return
TINY_TASK = """\
env_kwargs: {config: tuned_cocontraction, action_mode: residual, reset_noise_scale: 0.0, reward_weights: {action: 2.0}}
episode_seconds: 1.0
push: {force_N: [0.0, 0.0], start_s: [0.5, 0.5], duration_s: [0.1, 0.1]}
curriculum: {start_level: 1.0, ramp_fraction: 0.0}
validation: {episodes: 2, every_steps: 100000000, seed: 5}
"""


def test_short_training_improves_over_its_initial_policy(tmp_path):
    """4096 PPO steps from a deliberately untidy initial policy (default PyTorch init, not orthogonal with a
    0.01 gain, so its mean residual is not zero) must raise the deterministic return on fixed episodes."""
    task = tmp_path / "task.yml"
    task.write_text(TINY_TASK)
    out = tmp_path / "run"
    p = _run("train", "--algo", "ppo", "--out", out, "--task", task, "--timesteps", 4096, "--n-envs", 2,
             "--vec", "dummy", "--seed", 0, "--set", "n_steps=256", "--set", "batch_size=128",
             "--set", "learning_rate=0.001",
             "--set", "policy_kwargs={ortho_init: false, log_std_init: -1.0, net_arch: [32, 32]}", timeout=170)
    assert p.returncode == 0, p.stderr[-2000:]
    meta = json.loads((out / "run.json").read_text())
    first, last = meta["validation"][0], meta["validation"][-1]
    assert first["timesteps"] <= 2 and last["timesteps"] >= 4096
    assert last["return_mean"] > first["return_mean"] + 1.0, (first, last)
    assert (out / "policy.zip").exists() and (out / "vecnormalize.pkl").exists()
    assert (out / "learning_curve.png").stat().st_size > 10_000


# --------------------------------------------------------------------------------- batched vectorised env
def _short_env():
    """The residual env with 25-step episodes (and random actions that sometimes fell it): resets happen often."""
    import gymnasium as gym

    import cpgwalk  # noqa: F401  (registers the env)

    return gym.make("cpgwalk/CPGWalk-v0", action_mode="residual", max_episode_steps=25)


def _rollout(venv, steps: int):
    venv.seed(11)
    venv.set_options([{}, {"push": {"force_N": 80.0, "start_s": 0.1, "duration_s": 0.1}}, {}, {}, {}])
    out = [("reset", venv.reset(), [dict(i) for i in venv.reset_infos])]
    rng = np.random.default_rng(0)
    for _ in range(steps):
        act = rng.uniform(-1.0, 1.0, (venv.num_envs, *venv.action_space.shape)).astype(np.float32)
        obs, rew, done, infos = venv.step(act)
        out.append((obs, rew, done, infos, [dict(i) for i in venv.reset_infos]))
    return out


def test_batched_vec_env_equals_dummy_vec_env_bit_for_bit():
    """5 envs in 2 workers (groups of 3 and 2), 200 steps with auto-resets: the same arrays, dtypes, infos
    (terminal observations included) and reset infos as DummyVecEnv over the same env functions and seeds."""
    from stable_baselines3.common.vec_env import DummyVecEnv

    from cpgwalk.envs.batched_vec_env import BatchedSubprocVecEnv

    venv = BatchedSubprocVecEnv([_short_env] * 5, n_workers=2)
    try:
        assert venv.groups == [(0, 3), (3, 5)] and venv.n_workers == 2 and venv.num_envs == 5
        got = _rollout(venv, 200)
    finally:
        venv.close()
    ref_venv = DummyVecEnv([_short_env] * 5)
    ref = _rollout(ref_venv, 200)
    ref_venv.close()
    assert got[0][1].dtype == ref[0][1].dtype and np.array_equal(got[0][1], ref[0][1])
    assert got[0][2] == ref[0][2]
    resets = 0
    for (obs, rew, done, infos, rinfos), (obs0, rew0, done0, infos0, rinfos0) in zip(got[1:], ref[1:], strict=True):
        for a, b in ((obs, obs0), (rew, rew0), (done, done0)):
            assert a.dtype == b.dtype and a.shape == b.shape and a.tobytes() == b.tobytes()
        assert len(infos) == len(infos0) == 5
        for i, i0 in zip(infos, infos0, strict=True):
            assert i.keys() == i0.keys()
            for k in i:
                if isinstance(i[k], np.ndarray):
                    assert i[k].tobytes() == i0[k].tobytes(), k
                else:
                    assert i[k] == i0[k], k
        assert rinfos == rinfos0
        resets += int(done.sum())
    assert resets >= 30  # 25-step episodes or earlier falls: every env was reset several times


def test_batched_vec_env_attributes_methods_and_close():
    from gymnasium.wrappers import TimeLimit
    from stable_baselines3.common.monitor import Monitor

    from cpgwalk.envs.batched_vec_env import BatchedSubprocVecEnv

    venv = BatchedSubprocVecEnv([_short_env] * 3, n_workers=2)
    procs = list(venv.processes)
    assert all(p.is_alive() for p in procs) and len(procs) == 2
    # across workers, in the order asked for (groups (0, 2) and (2, 3))
    assert venv.get_attr("dt") == [0.01] * 3
    venv.set_attr("tag", "x", indices=[2])
    venv.set_attr("tag", "y", indices=[0, 1])
    assert venv.get_attr("tag", indices=[2, 0, 1]) == ["x", "y", "y"]
    assert venv.env_method("get_wrapper_attr", "tag", indices=[1, 2]) == ["y", "x"]
    assert venv.env_is_wrapped(TimeLimit) == [True] * 3 and venv.env_is_wrapped(Monitor, indices=2) == [False]
    assert venv.has_attr("dt") and not venv.has_attr("no_such_attribute")
    with pytest.raises(AttributeError, match="no_such_attribute"):  # raised in the worker, re-raised here
        venv.get_attr("no_such_attribute", indices=[2])
    venv.seed(0)
    assert venv.reset().shape == (3, *venv.observation_space.shape)  # the workers still serve
    venv.close()
    venv.close()  # a second close does nothing
    assert venv.closed and not any(p.is_alive() for p in procs)


@pytest.mark.parametrize("n_workers", [0, 4, 1.5])
def test_batched_vec_env_bad_worker_count_is_one_clear_error(n_workers):
    from cpgwalk.envs.batched_vec_env import BatchedSubprocVecEnv

    with pytest.raises(ValueError) as err:
        BatchedSubprocVecEnv([_short_env] * 3, n_workers=n_workers)
    msg = str(err.value)
    assert "\n" not in msg and msg.startswith("n_workers must be an integer from 1 to the number of envs (3)")


@pytest.mark.parametrize("extra,msg", [
    (["--n-envs", "2", "--workers", "3"], "error: --workers must be from 1 to the number of envs (2), got 3"),
    (["--n-envs", "2", "--workers", "0"], "error: --workers must be from 1 to the number of envs (2), got 0"),
    (["--n-envs", "2", "--vec", "subproc", "--workers", "2"], "error: --workers applies to --vec batched only"),
])
def test_train_bad_workers_is_one_line_exit_2(tmp_path, capsys, extra, msg):
    ex = _module()
    task = tmp_path / "task.yml"
    task.write_text(TINY_TASK)
    assert ex.main(["train", "--algo", "ppo", "--out", str(tmp_path / "run"), "--task", str(task), *extra]) == 2
    lines = capsys.readouterr().err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(msg), lines
    assert not (tmp_path / "run").exists()


def test_train_records_the_batched_vec_env(tmp_path):
    """``train --vec batched --workers 2`` on 4 envs trains and records its vec env and workers in run.json."""
    task = tmp_path / "task.yml"
    task.write_text(TINY_TASK)
    out = tmp_path / "run"
    p = _run("train", "--algo", "ppo", "--out", out, "--task", task, "--timesteps", 128, "--n-envs", 4,
             "--vec", "batched", "--workers", 2, "--set", "n_steps=32", "--set", "batch_size=64",
             "--set", "n_epochs=1", "--set", "policy_kwargs={net_arch: [16]}", timeout=170)
    assert p.returncode == 0, p.stderr[-2000:]
    assert "4 BatchedSubprocVecEnv envs in 2 worker processes" in p.stderr
    meta = json.loads((out / "run.json").read_text())
    assert meta["vec_env"] == "BatchedSubprocVecEnv" and meta["vec_workers"] == 2 and meta["n_envs"] == 4
    assert meta["timesteps"] >= 128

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
TINY_TASK = """\
env_kwargs: {action_mode: residual, reset_noise_scale: 0.0, reward_weights: {action: 2.0}}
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

"""Gait measures take the core's events as they are (one debounce, the config's) and there is one gait summary
(issue 13)."""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pytest

from cpgwalk import Simulator
from cpgwalk.measures import GAIT_KEYS, gait_cycles, gait_summary, steps, summarize
from cpgwalk.sim.model import EV_CONTACT, EV_OFF
from cpgwalk.sim.trajectory import Trajectory

REPO = Path(__file__).resolve().parents[1]


def _events(rows) -> Trajectory:
    return Trajectory.from_events(np.array(rows, float).reshape(-1, 4), "walking", 3.0, 0.0)


def test_steps_are_the_core_events_without_a_second_debounce():
    """A 0.05 s swing that the core logged (its debounce, the config's min_swing_s, allowed it) is a step."""
    tr = _events([(0.0, 0, EV_CONTACT, 0), (0.6, 0, EV_OFF, 0), (0.65, 0, EV_CONTACT, 0), (1.2, 0, EV_OFF, 0),
                  (1.6, 0, EV_CONTACT, 0), (0.3, 1, EV_CONTACT, 0), (0.7, 1, 2, 0)])
    c, o = steps(tr, 0)
    assert c.tolist() == [0.0, 0.65, 1.6] and o.tolist() == [0.6, 1.2]
    assert steps(tr, 1)[0].tolist() == [0.3] and len(steps(tr, 1)[1]) == 0  # reset events (kind 2) are not steps
    gc = gait_cycles(tr)
    assert gc["cycle_s"] == pytest.approx([0.65, 0.95]) and gc["stance_fraction"] == pytest.approx([0.6 / 0.65,
                                                                                                     0.55 / 0.95])


def test_the_debounce_is_the_configs():
    """The counted steps follow nervous.phase_reset.min_swing_s (it used to be re-applied as a fixed 0.1 s)."""
    counts = {}
    for ms in (0.0, 0.1):
        tr = Simulator.from_config("paper", {"nervous.phase_reset.min_swing_s": ms,
                                             "nervous.phase_reset.min_stance_s": ms}).rollout(1.5)
        e = tr.events
        assert len(steps(tr, 0)[0]) == int(np.sum((e[:, 1] == 0) & (e[:, 2] == EV_CONTACT)))
        counts[ms] = len(steps(tr, 0)[0]) + len(steps(tr, 1)[0])
    assert counts[0.0] > counts[0.1]  # the paper model's first steps brush the ground: raw events count more


def test_one_gait_summary():
    """summarize and the env's gait measures are gait_summary (same keys, same numbers)."""
    gym = pytest.importorskip("gymnasium")
    import cpgwalk  # noqa: F401

    sim = Simulator.from_config("tuned")
    tr = sim.rollout(3.0)
    s = summarize(tr)
    g = gait_summary(tr, float(tr.com[-1, 0] - tr.com[0, 0]))
    assert set(GAIT_KEYS) <= set(s) and all(s[k] == g[k] or (math.isnan(s[k]) and math.isnan(g[k]))
                                            for k in GAIT_KEYS)
    env = gym.make("cpgwalk/CPGWalk-v0", reset_noise_scale=0.0)
    env.reset(seed=0)
    for _ in range(300):
        env.step(np.zeros(env.action_space.shape, np.float32))
    gm = env.unwrapped.gait_measures()
    env.close()
    assert tuple(gm) == GAIT_KEYS
    assert gm["steps_right"] == g["steps_right"] and gm["gait_cycle_s"] == pytest.approx(g["gait_cycle_s"])


def test_no_second_debounce_in_the_clients():
    """min_swing_s is a config field (nervous.phase_reset) read by the core only; no client re-applies a debounce
    constant (measures, plots, experiments, tuner settings and the tune YAMLs had a fixed 0.1)."""
    allowed = {"cpgwalk/config.py", "cpgwalk/params.py", "cpgwalk/measures.py", "cpgwalk/experiments/neutral.py",
               "cpgwalk/experiments/protocol.py"}
    hits = []
    files = [*(REPO / "cpgwalk").rglob("*.py"), *(REPO / "optimize").rglob("*.py"),
             *(REPO / "configs").glob("tune*.yaml")]
    for f in files:
        rel = f.relative_to(REPO).as_posix()
        if rel.startswith("cpgwalk/core/") or rel in allowed or rel.startswith("configs/tuned"):
            continue
        if re.search(r"min_swing", f.read_text()):
            hits.append(rel)
    assert hits == []
    assert "cfg.nervous.phase_reset.min_swing_s" in (REPO / "cpgwalk/experiments/neutral.py").read_text()


def test_heel_height_is_the_leg_geometry():
    """Hand calculation: with every joint at 0 the leg hangs straight, so the heel sole point (-0.06, -0.07) m in
    the foot frame lies thigh + shank + 0.07 m below the hip; dorsiflexing the ankle by a rotates that point by a
    about the ankle. On a slope the height is taken above the ground under the heel."""
    import math

    import numpy as np

    from cpgwalk import load_config
    from cpgwalk.measures import heel_height
    from cpgwalk.params import build_params

    cfg = load_config("tuned_resets")
    seg = cfg.body.segments
    P = build_params(cfg)
    q = np.zeros(9)
    q[1] = 1.0
    ankle_y = 1.0 - seg.thigh.length_m - seg.shank.length_m
    assert heel_height(q, P) == pytest.approx(ankle_y - 0.07, abs=1e-12)
    a = 0.3
    q[5] = a
    assert heel_height(q, P) == pytest.approx(ankle_y - 0.06 * math.sin(a) - 0.07 * math.cos(a), abs=1e-12)
    up = build_params(load_config("tuned_resets", {"scenario.ground.slope_start_m": -10.0,
                                                   "scenario.ground.slope_deg": 5.0}))
    assert heel_height(q, up) < heel_height(q, P)  # the ground rises under the heel


def test_heel_midstance_of_a_forefoot_walker_and_the_tuning_term():
    """The shipped forefoot gait keeps its heel off the ground in mid-stance (README: 73-77 mm), and the tuner's
    ``heel`` term is (h / tol)^2 of the same measure."""
    from cpgwalk import load_config
    from cpgwalk.measures import heel_midstance
    from cpgwalk.params import build_params
    from optimize.objective import gait_measures, term_values
    from optimize.settings import load_settings

    cfg = load_config("tuned_resets", {"integrator.dt_s": 2.5e-4})
    traj = Simulator(cfg).rollout(6.0)
    h = heel_midstance(traj, build_params(cfg), 2.0)
    assert 0.05 < h < 0.1
    assert math.isnan(heel_midstance(traj, build_params(cfg), 10.0))  # no full stride after 10 s
    obj = load_settings(None, overrides={"objective.transient_s": 2.0, "objective.seconds": 6.0,
                                         "objective.terms.heel": {"weight": 5.0, "tol": 0.02}}).objective
    m = gait_measures(traj, obj, cfg)
    assert m["heel_midstance_m"] == pytest.approx(h)
    assert term_values("walking", m, [], obj)["heel"] == pytest.approx(min(25.0, (h / 0.02) ** 2))
    off = load_settings(None, overrides={"objective.transient_s": 2.0, "objective.seconds": 6.0}).objective
    assert term_values("walking", gait_measures(traj, off, cfg), [], off)["heel"] == 0.0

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


def test_knee_stop_share_and_torque_by_hand():
    """The knee-stop measure against a hand calculation of the paper's range-of-motion law (Sect. 2.1: k = 2000
    N m/rad, c = 300 N m s/rad beyond -0.1 rad, pushing back only), on five recorded samples."""
    import dataclasses

    from cpgwalk import load_config
    from cpgwalk.measures import knee_stop
    from cpgwalk.sim import model as L

    cfg = load_config("tuned_resets")
    assert cfg.body.joints.knee_range_rad[1] == -0.1
    assert cfg.body.joints.knee_limit_stiffness_Nm_per_rad == 2000.0
    assert cfg.body.joints.knee_limit_damping_Nms_per_rad == 300.0
    base = Trajectory.from_buffer(np.zeros((5, L.RECORD_COLUMNS)), np.zeros((0, 4)), "walking", 0.5, 0.0)
    knee = [-0.08, -0.09, -0.09, -0.30, -0.05]   # rad
    rate = [0.0, 0.5, -1.0, 0.0, 0.0]             # rad/s
    fy = [700.0, 700.0, 700.0, 700.0, 0.0]        # N: the last sample is swing
    q, qd, grf = np.zeros((5, 9)), np.zeros((5, 9)), np.zeros((5, 2, 2))
    q[:, 4], qd[:, 4], grf[:, 0, 1] = knee, rate, fy
    tr = dataclasses.replace(base, t=np.arange(5) * 0.1, q=q, qd=qd, grf=grf)
    # by hand: -2000 * 0.02 = -40; -2000 * 0.01 - 300 * 0.5 = -170; -20 + 300 = +280 -> 0 (pushes back only);
    # off the stop: 0; the swing sample is not stance
    m = knee_stop(tr, cfg)
    assert m["stance_fraction_on_stop"] == pytest.approx(3 / 4)
    assert m["stance_stop_torque_Nm"] == pytest.approx((-40.0 - 170.0) / 4)
    assert math.isnan(knee_stop(tr, cfg, t_from=1.0)["stance_fraction_on_stop"])
    left = knee_stop(tr, cfg, leg=1)  # the left foot never touches the ground here
    assert math.isnan(left["stance_stop_torque_Nm"])
    q2, qd2, grf2 = q.copy(), qd.copy(), grf.copy()
    q2[:, 7], qd2[:, 7], grf2[:, 1, 1] = [-0.07] * 5, [0.0] * 5, [0.0, 0.0, 0.0, 700.0, 700.0]  # the left knee
    left = knee_stop(dataclasses.replace(tr, q=q2, qd=qd2, grf=grf2), cfg, leg=1)
    assert left["stance_fraction_on_stop"] == 1.0 and left["stance_stop_torque_Nm"] == pytest.approx(-60.0)


def test_knee_limit_torque_is_the_kernels_law_by_hand():
    """cpgwalk.sim.model.knee_limit_torque (the kernel's own range-of-motion law, which knee_stop uses) against a
    hand calculation at both ends of tuned_resets' knee range (-2.8 .. -0.1 rad, k = 2000 N m/rad, c = 300
    N m s/rad), and one clear line for arrays of two shapes."""
    from cpgwalk import load_config
    from cpgwalk.params import build_params
    from cpgwalk.sim.model import knee_limit_torque

    cfg = load_config("tuned_resets")
    lo, hi = cfg.body.joints.knee_range_rad
    assert (lo, hi) == (-2.8, -0.1)
    theta = np.array([-0.5, -0.08, -0.09, -0.09, lo - 0.01, lo - 0.01])
    omega = np.array([3.0, 0.0, 0.5, -1.0, 0.0, 1.0])
    # by hand: inside the range 0; -2000 * 0.02 = -40; -2000 * 0.01 - 300 * 0.5 = -170; -20 + 300 -> 0 (it only
    # pushes back); below the lower limit +2000 * 0.01 = +20; +20 - 300 -> 0
    want = [0.0, -40.0, -170.0, 0.0, 20.0, 0.0]
    np.testing.assert_allclose(knee_limit_torque(theta, omega, build_params(cfg)), want, rtol=1e-12, atol=1e-9)
    with pytest.raises(ValueError, match=r"theta and omega must be \(n,\) arrays of one shape, got \(6,\) and \(5,\)"):
        knee_limit_torque(theta, omega[:5], build_params(cfg))


def test_index_at_is_the_first_sample_at_or_after_each_time():
    """Trajectory.index_at, the one "sample at time t" of the measures, plots, figures and viewer: at a sample;
    1e-12 s before one (that sample); 1e-12 s after one (a rounding error: still that sample) but 1e-6 s after
    it the next; between samples the next; before the start and after the end clipped; a scalar gives a
    scalar."""
    tr = _times_only(np.arange(5) * 0.1)
    times = np.array([0.2, 0.3 - 1e-12, 0.2 + 1e-12, 0.2 + 1e-6, 0.25, -1.0, 9.0])
    assert tr.index_at(times).tolist() == [2, 3, 2, 3, 3, 0, 4]
    assert int(tr.index_at(0.1)) == 1 and np.ndim(tr.index_at(0.1)) == 0


def _times_only(t: np.ndarray) -> Trajectory:
    """A recorded trajectory whose only content is its sample times ``t`` [s]."""
    import dataclasses

    from cpgwalk.sim import model as L

    base = Trajectory.from_buffer(np.zeros((len(t), L.RECORD_COLUMNS)), np.zeros((0, 4)), "walking", 0.5, 0.0)
    return dataclasses.replace(base, t=t)


def test_mean_drive_sq_by_hand_and_the_tuning_term():
    """The drive measure is the mean over samples of sum_m max(0, Mov_m + Pos_m)^2 (the eq. 3 input before its
    clip to 1), by hand on two samples, and the tuner's ``drive`` term is (D - target) / tol of it, capped."""
    import dataclasses

    from cpgwalk.measures import mean_drive_sq
    from cpgwalk.sim import model as L
    from optimize.objective import term_values
    from optimize.settings import load_settings

    base = Trajectory.from_buffer(np.zeros((2, L.RECORD_COLUMNS)), np.zeros((0, 4)), "walking", 0.1, 0.0)
    mov, pos = np.zeros((2, 18)), np.zeros((2, 18))
    mov[0, 0], pos[0, 0] = 1.4, 0.1      # saturated input 1.5: counts 2.25, where a would be clipped to 1
    mov[0, 4], pos[0, 4] = 0.2, -0.5     # negative input: 0
    mov[1, 9], pos[1, 17] = 0.5, 0.3     # two muscles of the left leg: 0.25 + 0.09
    tr = dataclasses.replace(base, t=np.array([0.0, 0.05]), mov=mov, pos=pos)
    assert mean_drive_sq(tr) == pytest.approx((2.25 + 0.25 + 0.09) / 2)
    assert math.isnan(mean_drive_sq(Trajectory.from_events(np.zeros((0, 4)), "walking", 0.0, 0.0)))
    drive = {"weight": 1.0, "target": 0.5, "tol": 0.25}
    obj = load_settings(None, overrides={"objective.terms.drive": drive}).objective
    m = {"time_walked_s": 10.0, "distance_m": 14.0, "speed_mps": 1.4, "gait_cycle_s": 1.0, "pitch_rms_rad": 0.0,
         "effort": 1.0, "rms_hip_rad": 0.0, "rms_knee_rad": 0.0, "rms_ankle_rad": 0.0, "reset_jump_rad": 0.0,
         "drive": mean_drive_sq(tr)}
    assert term_values("walking", m, [], obj)["drive"] == pytest.approx((1.295 - 0.5) / 0.25)
    assert term_values("walking", {**m, "drive": 0.4}, [], obj)["drive"] == 0.0
    assert term_values("walking", {**m, "drive": math.nan}, [], obj)["drive"] == obj.terms.drive.cap

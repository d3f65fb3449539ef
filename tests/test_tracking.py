"""Muscle-length tracking (paper Sect. 2.4, step 1 scaffold) against hand calculations from Winter's table.

The reference angles are read here straight from ``cpgwalk/data/winter_appendixA_normalized_1pct.csv`` (through
:func:`cpgwalk.reference.winter_cycle`), not through the parameter vector, and the tracking activation is
computed by hand from the documented formula:

    track_m = max(0, -kp sum_j r_mj (theta_j - theta_ref_j) - kd sum_j r_mj (omega_j - omega dtheta_ref_j/dphi))
    a_eff = clip(a + track_m, 0, 1)

with a stance leg's hip error replaced by -(theta_trunk - theta_trunk_ref) and its rate by -dtheta_trunk/dt.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from cpgwalk import Simulator, load_config
from cpgwalk.config import MUSCLES, ConfigError
from cpgwalk.core import layout as L
from cpgwalk.core.muscles import muscle_forces_ws
from cpgwalk.reference import winter_cycle

ROOT = Path(__file__).resolve().parents[1]
PAPER = ROOT / "configs" / "paper.yaml"
TUNED = ROOT / "configs" / "tuned.yaml"
KP, KD = 120.0, 6.0


def _state(phase_r: float, phase_l: float, act: float) -> np.ndarray:
    x = np.zeros(L.NX)
    x[L.X_Q + 1] = 1.0
    x[L.X_Q + 2] = 0.05  # trunk leaning back
    x[L.X_QD + 2] = -0.3
    x[L.X_Q + 3:L.X_Q + 9] = (0.2, -0.8, 0.1, -0.3, -0.3, -0.2)
    x[L.X_QD + 3:L.X_QD + 9] = (1.0, -2.0, 0.5, -0.7, 1.5, -1.2)
    x[L.X_PHI] = phase_r
    x[L.X_PHI + 1] = phase_l
    x[L.X_ACT:L.X_ACT + L.NMUS] = act
    return x


def _hand_reference(pct: int, omega: float) -> tuple[np.ndarray, np.ndarray]:
    """Winter's angles at a whole percent of the cycle and their rates (central difference over +-1 %)."""
    w = winter_cycle("appendixA")
    ang = np.array([w[j][pct] for j in ("hip", "knee", "ankle")])
    lo, hi = (pct - 1) % 100, (pct + 1) % 100
    d = np.array([(w[j][hi] - w[j][lo]) for j in ("hip", "knee", "ankle")]) / (2 * 2 * math.pi / 100)
    return ang, omega * d


def _forces(x: np.ndarray, P: np.ndarray, stance: tuple[float, float] = (0.0, 0.0)):
    force, tau, W, D = np.zeros(L.NMUS), np.zeros(L.NQ), np.zeros((4, 54)), np.zeros(L.ND)
    D[L.D_CONTACT], D[L.D_CONTACT + 1] = stance
    muscle_forces_ws(x, P, force, tau, W, D)
    return force, W[0, :L.NMUS].copy()


@pytest.fixture(scope="module")
def tracked():
    return Simulator(load_config(PAPER, {"nervous.tracking.kp_per_m": KP, "nervous.tracking.kd_s_per_m": KD}))


def test_tracking_activation_matches_the_hand_formula_in_swing(tracked):
    cfg = tracked.config
    x = _state(0.30 * 2 * math.pi, 0.80 * 2 * math.pi, act=0.1)
    _, track = _forces(x, tracked.P)
    for leg, pct in ((0, 30), (1, 80)):
        ref, dref = _hand_reference(pct, cfg.nervous.omega_rad_s)
        ang = x[L.X_Q + 3 + 3 * leg:L.X_Q + 6 + 3 * leg]
        rate = x[L.X_QD + 3 + 3 * leg:L.X_QD + 6 + 3 * leg]
        for i, name in enumerate(MUSCLES):
            r = np.array(cfg.body.muscles.get(name).moment_arm_m)
            expected = max(0.0, -KP * r @ (ang - ref) - KD * r @ (rate - dref))
            assert track[9 * leg + i] == pytest.approx(expected, rel=1e-9, abs=1e-12), (leg, name)
    assert (track > 0).sum() >= 4  # the state is far from Winter's: several muscles are recruited


def test_tracking_activation_in_stance_holds_the_trunk(tracked):
    """In stance the hip term tracks the trunk pitch reference: trunk 0.05 rad back (reference -0.012) and
    rotating forward at 0.3 rad/s."""
    cfg = tracked.config
    x = _state(0.30 * 2 * math.pi, 0.80 * 2 * math.pi, act=0.0)
    _, track = _forces(x, tracked.P, stance=(1.0, 0.0))
    ref, dref = _hand_reference(30, cfg.nervous.omega_rad_s)
    ang, rate = x[L.X_Q + 3:L.X_Q + 6].copy(), x[L.X_QD + 3:L.X_QD + 6].copy()
    e = ang - ref
    f = rate - dref
    e[0] = -(0.05 - cfg.nervous.posture.theta_trunk_ref_rad)
    f[0] = 0.3  # -(dtheta_trunk) with dtheta_trunk = -0.3 rad/s
    for i, name in enumerate(MUSCLES):
        r = np.array(cfg.body.muscles.get(name).moment_arm_m)
        assert track[i] == pytest.approx(max(0.0, -KP * r @ e - KD * r @ f), rel=1e-9, abs=1e-12), name
    # trunk leaning back -> the hip "too extended" -> IL (hip flexor) recruited, GM (extensor) not
    assert track[MUSCLES.index("IL")] > 0.0 and track[MUSCLES.index("GM")] == 0.0


def test_tracking_adds_to_the_activation_of_eq1_and_clips_at_one(tracked):
    x = _state(0.30 * 2 * math.pi, 0.80 * 2 * math.pi, act=0.95)
    force_on, track = _forces(x, tracked.P)
    P_off = tracked.P.copy()
    P_off[L.P_TRACK_KP] = P_off[L.P_TRACK_KD] = 0.0
    for m in range(L.NMUS):
        a_eff = min(1.0, 0.95 + track[m])
        x_eff = x.copy()
        x_eff[L.X_ACT:L.X_ACT + L.NMUS] = a_eff
        force_ref, _ = _forces(x_eff, P_off)
        assert force_on[m] == pytest.approx(force_ref[m], rel=1e-12, abs=1e-9), m


def test_zero_gain_ignores_the_reference_bit_for_bit():
    """Gains 0 (the default): the reference table is never read, so the rollout is bit for bit the same with a
    garbage table; a small gain changes it."""
    cfg = load_config(TUNED, {"integrator.dt_s": 2.5e-4})
    assert cfg.nervous.tracking.kp_per_m == 0.0 and cfg.nervous.tracking.kd_s_per_m == 0.0
    a = Simulator(cfg)
    b = Simulator(cfg)
    b.P[L.P_TRACK_REF:L.P_TRACK_REF + 3 * L.NTRACK] = 1e3
    b.P[L.P_TRACK_DREF:L.P_TRACK_DREF + 3 * L.NTRACK] = -1e3
    ta, tb = a.rollout(1.0), b.rollout(1.0)
    assert np.array_equal(ta.q, tb.q) and np.array_equal(ta.act, tb.act)
    assert not ta.track.any()
    c = Simulator(load_config(TUNED, {"integrator.dt_s": 2.5e-4, "nervous.tracking.kp_per_m": 5.0}))
    tc = c.rollout(1.0)
    assert tc.track.any() and not np.array_equal(ta.q, tc.q)


def test_tracking_pulls_the_joints_towards_winter():
    """With the CPG silent (all w_mi = 0), tracking makes the joints follow Winter's cycle over the first
    half-second (the walk then falls, see the README: the tracking step alone does not walk on our body)."""
    zero = {f"nervous.weights.{m}": [0.0] * 5 for m in MUSCLES}
    base = {**zero, "nervous.phase_reset.mode": "none", "integrator.dt_s": 2.5e-4}
    err = {}
    for kp in (0.0, 150.0):
        t = Simulator(load_config(PAPER, {**base, "nervous.tracking.kp_per_m": kp,
                                          "nervous.tracking.kd_s_per_m": kp / 20})).rollout(0.4)
        w = winter_cycle("appendixA")
        pct = np.mod(t.phi[:, 0] / (2 * math.pi) * 100.0, 100.0)
        err[kp] = np.sqrt(np.mean([(t.joint(j, 0) - np.interp(pct, w["pct"], w[j])) ** 2
                                   for j in ("hip", "knee", "ankle")]))
    assert err[150.0] < 0.5 * err[0.0], err


def test_negative_gain_is_refused_with_the_key():
    with pytest.raises(ConfigError, match=r"nervous\.tracking\.kp_per_m = -1\.0"):
        load_config(PAPER, {"nervous.tracking.kp_per_m": -1.0})


# ------------------------------------------------------------------ objective terms of the human-gait stage
def _events_traj(events, targets):
    from cpgwalk.sim.trajectory import Trajectory

    n = 3
    z = np.zeros((n, 18))
    return Trajectory(t=np.arange(n) * 1.0, q=np.zeros((n, 9)), qd=np.zeros((n, 9)), phi=np.zeros((n, 2)), act=z,
                      force=z, mov=z, pos=z, grf=np.zeros((n, 2, 2)), com=np.zeros((n, 4)),
                      events=np.asarray(events, float).reshape(-1, 4), status="walking", end_time=2.0,
                      meta={"reset_targets_rad": targets})


def test_reset_jumps_by_hand_including_the_wrap():
    from cpgwalk.experiments.neutral import reset_jumps

    ev = [(0.5, 0, L.EV_RESET_OFF, 3.0),  # off: 3.0 -> 3.1, jump +0.1
          (0.6, 1, L.EV_CONTACT, 1.0),  # not a reset
          (1.2, 1, L.EV_RESET_CONTACT, 6.2),  # contact: 6.2 -> 0.05, jump +0.05 + (2 pi - 6.2) = +0.1332
          (1.9, 0, L.EV_RESET_CONTACT, 0.3)]  # 0.3 -> 0.05: -0.25
    tr = _events_traj(ev, (3.1, 0.05))
    j = reset_jumps(tr, 3.1, 0.05)
    assert j["off"]["mean_abs_rad"] == pytest.approx(0.1, abs=1e-12)
    assert j["mean_abs_rad"] == pytest.approx((0.1 + 0.05 + 2 * math.pi - 6.2 + 0.25) / 3, abs=1e-12)
    assert reset_jumps(tr, 3.1, 0.05, t_from=1.0)["contact"]["mean_rad"] == pytest.approx(
        (0.05 + 2 * math.pi - 6.2 - 0.25) / 2, abs=1e-12)
    assert reset_jumps(tr, 3.0, 0.3)["off"]["mean_abs_rad"] == pytest.approx(0.0, abs=1e-12)


def test_kinematics_and_neutrality_terms_by_hand():
    from optimize.objective import term_values
    from optimize.settings import load_settings

    obj = load_settings(None, {"objective.terms.kinematics": {"weight": 1.0, "tol": 0.1},
                               "objective.terms.reset_neutrality": {"weight": 1.0, "tol": 0.05}}).objective
    m = {"time_walked_s": obj.seconds, "distance_m": 10.0, "speed_mps": 1.4, "gait_cycle_s": 1.0,
         "pitch_rms_rad": 0.0, "effort": 1.0, "rms_hip_rad": 0.1, "rms_knee_rad": 0.2, "rms_ankle_rad": 0.15,
         "reset_jump_rad": 0.1}
    t = term_values("walking", m, [], obj)
    assert t["kinematics"] == pytest.approx((0.15 / 0.1) ** 2)  # mean RMS 0.15 rad, tol 0.1 rad
    assert t["reset_neutrality"] == pytest.approx((0.1 / 0.05) ** 2)  # tol 0.05 rad
    assert term_values("walking", {**m, "rms_knee_rad": math.nan}, [], obj)["kinematics"] == \
        obj.terms.kinematics.cap
    ankle2 = load_settings(None, {"objective.terms.kinematics": {"weight": 1.0, "tol": 0.1},
                                  "objective.kinematics_joints": {"ankle": 2.0}}).objective
    m3 = {**m, "rms_ankle_rad": 0.3}
    assert term_values("walking", m3, [], obj)["kinematics"] == pytest.approx((0.2 / 0.1) ** 2)  # plain mean
    assert term_values("walking", m3, [], ankle2)["kinematics"] == pytest.approx(
        ((0.1 + 0.2 + 2 * 0.3) / 4 / 0.1) ** 2)  # the ankle counted twice


def test_stance_off_tracks_only_the_swing_leg():
    sim = Simulator(load_config(PAPER, {"nervous.tracking.kp_per_m": KP, "nervous.tracking.kd_s_per_m": KD,
                                        "nervous.tracking.stance": "off"}))
    x = _state(0.30 * 2 * math.pi, 0.80 * 2 * math.pi, act=0.0)
    _, track_swing = _forces(x, sim.P)
    _, track = _forces(x, sim.P, stance=(1.0, 0.0))
    assert not track[:9].any() and track_swing[:9].any()
    assert np.array_equal(track[9:], track_swing[9:])  # the left leg swings in both

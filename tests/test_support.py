"""The body-weight support of the step-1 scaffold (``nervous.tracking.support``, our choice) against physics.

Independent references:

* statics: a body hanging in the lift without ground comes to rest at ``y_hip = h - M g / k_y`` (the lift then
  carries exactly one body weight; hand calculation from the config's masses);
* momentum balance: without ground, the whole body's linear momentum changes only by gravity and the support
  forces, ``d(M v_com)/dt = (F_x, F_y - M g)``, whatever the internal forces (Newton's third law);
* gains 0 (the default) leave every rollout bit for bit unchanged, whatever the other support values.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from cpgwalk import Simulator, load_config
from cpgwalk.config import ConfigError
from cpgwalk.core import layout as L
from cpgwalk.measures import support_load
from cpgwalk.params import total_mass

ROOT = Path(__file__).resolve().parents[1]
PAPER = ROOT / "configs" / "paper.yaml"
STIFF = ROOT / "configs" / "tuned_stiff.yaml"  # the stiff gait, the default up to session 8
S = "nervous.tracking.support."


def _flying(over: dict) -> Simulator:
    """A passive body (no muscles, no CPG) without ground, with the fall check off, hanging in the support."""
    sim = Simulator(load_config(PAPER, {"nervous.phase_reset.mode": "none", **over}))
    P = sim.P
    P[L.P_MUSCLE_ON] = 0.0
    P[L.P_MOV_ON] = 0.0
    P[L.P_CONTACT_ON] = 0.0
    P[L.P_FALL_HIP_H] = -1e9
    P[L.P_FALL_PITCH] = 1e9
    return sim


def test_hanging_body_rests_where_the_lift_carries_one_body_weight():
    ky, h = 2.0e4, 1.2
    over = {S + "stiffness_y_N_m": ky, S + "damping_y_N_s_m": 2.0e3, S + "height_m": h,
            S + "damping_x_N_s_m": 500.0, S + "speed_m_s": 0.0,
            S + "stiffness_pitch_N_m_rad": 500.0, S + "damping_pitch_N_m_s_rad": 100.0}
    sim = _flying(over)
    traj = sim.rollout(6.0)
    cfg = sim.config
    w = total_mass(cfg) * cfg.body.gravity_m_s2  # 75 kg * 9.81 m/s^2
    assert traj.status == "walking"
    assert traj.q[-1, 1] == pytest.approx(h - w / ky, abs=2e-4)  # 1.2 - 735.75 / 2e4 = 1.16321 m
    assert abs(traj.qd[-1, 0]) < 2e-2 and abs(traj.qd[-1, 1]) < 2e-2  # the legs still swing a little
    load = support_load(traj, cfg, t_from=5.0)
    assert load["fy_bw"] == pytest.approx(1.0, abs=5e-3)


def test_momentum_changes_only_by_gravity_and_the_support_forces():
    over = {S + "stiffness_y_N_m": 8.0e3, S + "damping_y_N_s_m": 300.0, S + "height_m": 1.1,
            S + "damping_x_N_s_m": 400.0, S + "speed_m_s": 1.3,
            S + "stiffness_pitch_N_m_rad": 200.0, S + "damping_pitch_N_m_s_rad": 20.0,
            "integrator.record_dt_s": 1e-4}
    sim = _flying(over)
    traj = sim.rollout(1.0)
    cfg = sim.config
    su = cfg.nervous.tracking.support
    m = total_mass(cfg)
    g = cfg.body.gravity_m_s2
    fx = -su.damping_x_N_s_m * (traj.qd[:, 0] - su.speed_m_s)
    fy = np.maximum(0.0, su.stiffness_y_N_m * (su.height_m - traj.q[:, 1]) - su.damping_y_N_s_m * traj.qd[:, 1])
    assert fy.max() > 0.5 * m * g and np.abs(fx).max() > 50.0  # both forces act
    t = traj.t
    impulse_x = np.trapezoid(fx, t)
    impulse_y = np.trapezoid(fy - m * g, t)
    vcom = traj.com[:, 2:4]
    assert m * (vcom[-1, 0] - vcom[0, 0]) == pytest.approx(impulse_x, rel=2e-3, abs=0.05)
    assert m * (vcom[-1, 1] - vcom[0, 1]) == pytest.approx(impulse_y, rel=2e-3, abs=0.05)


def test_zero_gains_leave_the_rollout_bit_for_bit_unchanged():
    a = Simulator(load_config(STIFF)).rollout(0.6)
    b = Simulator(load_config(STIFF, {S + "speed_m_s": 3.0, S + "height_m": 2.5})).rollout(0.6)
    assert np.array_equal(a.q, b.q) and np.array_equal(a.act, b.act) and np.array_equal(a.grf, b.grf)
    load = support_load(a, load_config(STIFF))
    assert load["total_bw"] == 0.0


def test_support_carries_a_walk_that_falls_without_it():
    """The scaffold does what it is for: the stiff gait with RF's late-swing pulses cut falls alone, and walks
    in the harness."""
    rf = {"nervous.weights.RF": [0.015046, 0.047519, 1.269227, 0.176289, 0.064262],
          "nervous.phase_reset.mode": "none", "integrator.dt_s": 2.5e-4}
    alone = Simulator(load_config(STIFF, rf)).rollout(6.0)
    harness = {S + "damping_x_N_s_m": 300.0, S + "speed_m_s": 1.4, S + "stiffness_y_N_m": 1.0e4,
               S + "damping_y_N_s_m": 1.0e3, S + "height_m": 0.92, S + "stiffness_pitch_N_m_rad": 300.0,
               S + "damping_pitch_N_m_s_rad": 30.0}
    held = Simulator(load_config(STIFF, {**rf, **harness})).rollout(6.0)
    assert alone.status == "fell" and held.status == "walking"
    load = support_load(held, load_config(STIFF, {**rf, **harness}), t_from=2.0)
    assert math.isfinite(load["total_bw"]) and load["total_bw"] > 0.0


@pytest.mark.parametrize("key", ["damping_x_N_s_m", "stiffness_y_N_m", "stiffness_pitch_N_m_rad"])
def test_negative_support_gain_is_refused_with_the_key(key):
    with pytest.raises(ConfigError, match=key):
        load_config(PAPER, {S + key: -1.0})


HARNESS = {S + "damping_x_N_s_m": 300.0, S + "speed_m_s": 1.4, S + "stiffness_y_N_m": 1.0e4,
           S + "damping_y_N_s_m": 1.0e3, S + "height_m": 0.92, S + "stiffness_pitch_N_m_rad": 300.0,
           S + "damping_pitch_N_m_s_rad": 30.0}


def test_assist_term_by_hand():
    from optimize.objective import term_values
    from optimize.settings import load_settings

    obj = load_settings(None, {"objective.terms.assist": {"weight": 1.0, "tol": 0.05}}).objective
    m = {"time_walked_s": obj.seconds, "distance_m": 10.0, "speed_mps": 1.4, "gait_cycle_s": 1.0,
         "pitch_rms_rad": 0.0, "effort": 1.0, "rms_hip_rad": 0.1, "rms_knee_rad": 0.2, "rms_ankle_rad": 0.15,
         "reset_jump_rad": 0.0, "assist_bw": 0.1}
    assert term_values("walking", m, [], obj)["assist"] == pytest.approx((0.1 / 0.05) ** 2)
    assert term_values("walking", {**m, "assist_bw": 0.0}, [], obj)["assist"] == 0.0


def test_unassisted_weight_mixes_the_supported_and_the_free_walk_linearly():
    """cost(w) = (1 - w) cost(with the harness) + w cost(without it), each evaluated on its own."""
    import dataclasses

    from optimize.objective import EvalJob, evaluate, without_support
    from optimize.settings import load_settings

    rf = {"nervous.weights.RF": [0.015046, 0.047519, 1.269227, 0.176289, 0.064262],
          "nervous.phase_reset.mode": "none", "integrator.dt_s": 2.5e-4}
    cfg = load_config(STIFF, {**rf, **HARNESS})
    obj = load_settings(None, {"objective.seconds": 5.0, "objective.transient_s": 1.0,
                               "objective.terms.assist": {"weight": 10.0, "tol": 0.05},
                               "objective.terms.kinematics": {"weight": 5.0, "tol": 0.1}}).objective
    held = evaluate(EvalJob(cfg, obj))
    alone = evaluate(EvalJob(without_support(cfg), obj))
    assert held["status"] == "walking" and alone["status"] == "fell"
    assert without_support(cfg).nervous.tracking.support.stiffness_y_N_m == 0.0
    mixed = evaluate(EvalJob(cfg, dataclasses.replace(obj, unassisted_weight=0.25)))
    assert mixed["cost"] == pytest.approx(0.75 * held["cost"] + 0.25 * alone["cost"], rel=1e-12)
    assert mixed["measures"]["time_walked_s"] == alone["measures"]["time_walked_s"] < 5.0
    assert held["measures"]["assist_bw"] > 0.0 and alone["measures"]["assist_bw"] == 0.0

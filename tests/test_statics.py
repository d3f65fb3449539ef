"""Static optimisation (:mod:`cpgwalk.sim.statics`) against hand calculations, linear algebra and the recorded
gait.

* The activation-to-tension map it reads from the kernel is eq. 1 computed here by hand from the body preset.
* Without active bounds, the least-norm activation of ``A a = b`` is ``A^T (A A^T)^-1 b`` (linear algebra).
* A recorded gait's own activations produce its moments, so the least effort can never exceed the gait's.
* Winter's moments are scaled by mass times leg length, computed here from the preset and the markers.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from docs_scripts import docs_module

from cpgwalk import Simulator, load_config
from cpgwalk.config import MUSCLES
from cpgwalk.reference import WINTER_APPENDIX_A_MASS_KG, winter_cycle, winter_leg_length_m, winter_moments
from cpgwalk.sim.statics import (
    joint_passive_torques,
    moment_arms,
    muscle_force_map,
    static_optimization,
    trajectory_effort_floor,
    winter_demand,
    winter_effort_floor,
)

NEUTRAL = (0.0, -0.52, 0.0)  # paper Sect. 2.2


@pytest.fixture(scope="module")
def paper():
    cfg = load_config("paper")
    return cfg, Simulator(cfg).P


def _posture():
    q, qd = np.zeros(9), np.zeros(9)
    q[3:9] = (0.3, -0.9, 0.15, -0.2, -0.3, -0.1)
    qd[3:9] = (2.0, -3.0, -1.5, -1.0, 4.0, 2.5)
    return q, qd


def test_force_map_is_eq1_by_hand(paper):
    cfg, P = paper
    q, qd = _posture()
    gain, passive = muscle_force_map(P, q, qd)
    mus = cfg.body.muscles
    for leg in range(2):
        th, om = q[3 + 3 * leg:6 + 3 * leg], qd[3 + 3 * leg:6 + 3 * leg]
        for m, name in enumerate(MUSCLES):
            p = mus.get(name)
            r = np.array(p.moment_arm_m)
            lbar = p.l_opt_m  # length_model: fibre
            L_ = lbar - float(r @ (th - NEUTRAL))
            Ld = -float(r @ om)
            xi, eta = L_ / lbar, Ld / (p.v_max_lopt_per_s * p.l_opt_m)
            k = 0.32 + 0.71 * math.exp(-1.112 * (xi - 1.0)) * math.sin(3.722 * (xi - 0.656))
            h = 1.0 + math.tanh(3.0 * eta)
            f_pas = p.c_pd_Ns_per_m * Ld + p.k_pe_N * (math.exp(15.0 * (L_ - lbar)) - 1.0)
            i = 9 * leg + m
            assert gain[0, i] == pytest.approx(p.f_max_N * k * h, rel=1e-9), name
            assert passive[0, i] == pytest.approx(f_pas, rel=1e-9, abs=1e-9), name


def test_joint_torques_are_viscosity_and_limits_by_hand(paper):
    cfg, P = paper
    j = cfg.body.joints
    q, qd = _posture()
    q[4] = -0.05  # right knee 0.05 rad beyond its -0.1 stop, extending at -3 rad/s (stop pushes back)
    tau = joint_passive_torques(P, q, qd)[0]
    b = (j.viscosity_Nms_per_rad.hip, j.viscosity_Nms_per_rad.knee, j.viscosity_Nms_per_rad.ankle)
    stop = min(0.0, -j.knee_limit_stiffness_Nm_per_rad * (q[4] - j.knee_range_rad[1])
               - j.knee_limit_damping_Nms_per_rad * qd[4])
    want = [-b[0] * qd[3], -b[1] * qd[4] + stop, -b[2] * qd[5], -b[0] * qd[6], -b[1] * qd[7], -b[2] * qd[8]]
    np.testing.assert_allclose(tau, want, rtol=1e-12)


def test_least_norm_solution_without_active_bounds():
    rng = np.random.default_rng(3)
    arms = rng.uniform(0.01, 0.05, (9, 3))
    gain = rng.uniform(500.0, 3000.0, (1, 9))
    passive = rng.uniform(-20.0, 20.0, (1, 9))
    A = arms.T * gain[0]
    a_star = A.T @ rng.uniform(1e-5, 2e-5, 3)  # in A's row space, so the least-norm solution of A a = A a_star
    assert np.all((a_star > 0.0) & (a_star < 1.0))  # the bounds are inactive
    moments = (A @ a_star + arms.T @ passive[0])[None, :]
    a, res = static_optimization(gain, passive, arms, moments, moment_weight=1e8)
    np.testing.assert_allclose(a[0], a_star, atol=1e-6)
    assert np.abs(res).max() < 1e-4


def test_an_unreachable_moment_saturates_and_reports_the_shortfall():
    arms = np.array([[0.05, 0.0, 0.0], [-0.05, 0.0, 0.0]])  # a flexor and an extensor of one joint
    gain = np.array([[1000.0, 1000.0]])
    passive = np.zeros((1, 2))
    a, res = static_optimization(gain, passive, arms, np.array([[80.0, 0.0, 0.0]]))  # the flexor makes 50 at most
    assert a[0, 0] == pytest.approx(1.0)
    assert a[0, 1] == pytest.approx(0.0, abs=1e-9)
    assert res[0, 0] == pytest.approx(50.0 - 80.0, abs=0.05)  # short by 30 N m (less 1/w of the effort term)


def test_bad_shapes_and_weights_are_one_clear_error():
    arms = np.zeros((9, 3))
    with pytest.raises(ValueError, match="shapes"):
        static_optimization(np.ones((2, 9)), np.ones((2, 9)), arms, np.ones((3, 3)))
    with pytest.raises(ValueError, match="moment_weight"):
        static_optimization(np.ones((1, 9)), np.ones((1, 9)), arms, np.ones((1, 3)), moment_weight=0.0)
    with pytest.raises(ValueError, match=r"parameter vector of shape"):
        muscle_force_map(np.zeros(10), np.zeros((2, 9)), np.zeros((2, 9)))
    with pytest.raises(ValueError, match="source must be"):
        winter_demand(Simulator(load_config("paper")).P, source="winter")


@pytest.fixture(scope="module")
def walk():
    cfg = load_config("tuned_heel", {"nervous.phase_reset.mode": "both"})
    sim = Simulator(cfg)
    traj = sim.rollout(3.0)
    sel = np.where(traj.t >= 2.0)[0][::10]
    return sim.P, traj, sel


def test_the_recorded_gait_is_feasible_and_its_floor_below_it(walk):
    P, traj, sel = walk
    f = trajectory_effort_floor(P, traj.q[sel], traj.qd[sel], traj.force[sel])
    gain, passive = muscle_force_map(P, traj.q[sel], traj.qd[sel])
    np.testing.assert_allclose(gain * traj.act[sel] + passive, traj.force[sel], rtol=1e-9, atol=1e-6)
    arms = moment_arms(P)
    made = np.concatenate([(gain[:, :9] * f["a"][:, :9] + passive[:, :9]) @ arms,
                           (gain[:, 9:] * f["a"][:, 9:] + passive[:, 9:]) @ arms], axis=1)
    np.testing.assert_allclose(made, f["moments"], atol=1e-3)
    actual = (traj.act[sel] ** 2).sum(axis=1)
    assert np.all(f["effort"] <= actual + 1e-6)
    assert f["effort"].mean() < 0.8 * actual.mean()  # tuned_heel co-contracts (measured: 1.75 against 5.0)


def test_winter_demand_scaling_and_clip_by_hand(paper):
    cfg, P = paper
    s = cfg.body.segments
    mass = s.hat.mass_kg + 2 * (s.thigh.mass_kg + s.shank.mass_kg + s.foot.mass_kg)
    want = mass * (s.thigh.length_m + s.shank.length_m) / (WINTER_APPENDIX_A_MASS_KG * winter_leg_length_m())
    d = winter_demand(P)
    assert d["scale"] == pytest.approx(want, rel=1e-12)
    assert d["scale"] == pytest.approx(75.0 * 0.8838 / (56.7 * 0.7351), rel=1e-3)
    m = winter_moments()
    np.testing.assert_allclose(d["moments"][0], [m["hip"][0] * want, m["knee"][0] * want, m["ankle"][0] * want])
    assert d["q"][:, 4].max() <= cfg.body.joints.knee_range_rad[1]
    assert 0.15 < d["clipped"] < 0.25  # Winter's knee passes -0.1 rad at 0-4, 37-42, 92-100 %
    w = winter_cycle("appendixA")  # the left leg is Winter's cycle half a cycle on: at 10 % it is at 60 %
    assert d["q"][10, 6] == pytest.approx(np.interp(60.0, w["pct"], w["hip"]))
    assert d["q"][10, 8] == pytest.approx(np.interp(60.0, w["pct"], w["ankle"]))


def test_winter_push_off_is_beyond_this_body(paper):
    cfg, P = paper
    r = winter_effort_floor(P)
    short = np.abs(r["residual"][:, 2]) > 0.5
    assert short.any() and np.all((r["pct"][short] > 45) & (r["pct"][short] < 62))  # push-off only
    assert np.abs(r["residual"][:, :2]).max() < 1e-3  # hip and knee are within reach
    fast = winter_effort_floor(Simulator(load_config(
        "paper", {f"body.muscles.{m}.v_max_lopt_per_s": 20.0 for m in MUSCLES})).P)
    assert np.abs(fast["residual"]).max() < 1e-3  # with v_max doubled the push-off is within reach
    assert 0.0 < r["effort"] < 2.0
    # the shipped derived preset doubles SO's and GC's alone: that is enough (its header's reason)
    pf = winter_effort_floor(Simulator(load_config(
        "paper", {"body": "body/winter_h0918_vmax20"})).P)
    assert np.abs(pf["residual"]).max() < 1e-3 and pf["effort"] < r["effort"]


def test_the_docs_script_runs_and_names_the_push_off(capsys):
    import importlib.util
    from pathlib import Path

    path = Path(__file__).resolve().parents[1] / "docs" / "gait" / "effort_floor.py"
    spec = importlib.util.spec_from_file_location("effort_floor", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    assert mod.main(["tuned_cocontraction", "--seconds", "2.5"]) == 0  # a gait on the v_max 10 body
    out = capsys.readouterr().out
    assert "as configured                 appendixA" in out and "48-58 %" in out
    assert mod.main(["no_such_config"]) == 2


def test_the_pulse_fit_script_recovers_a_pattern_made_of_its_own_pulses():
    """docs/gait/pulse_fit_winter.py: a profile built from the pulses (eq. 5-6 after eq. 2) with known weights is
    fitted exactly at its own shift (r2 = 1) and not at another."""
    from optimize.pulses import filtered_pulses

    mod = docs_module("pulse_fit_winter")
    cfg = load_config("tuned")
    pu, rho, om = cfg.nervous.pulses, cfg.body.muscles.rho_rad_s, cfg.nervous.omega_rad_s
    s, w = np.asarray(pu.start_rad), np.asarray(pu.width_rad)
    W = np.random.default_rng(0).uniform(0.0, 1.0, (9, 5))
    d = 2 * np.pi * 10 / mod.N_SHIFTS  # a shift on the script's grid
    A = W @ filtered_pulses(np.mod(s - d, 2 * np.pi), w, 100, rho, om)
    assert mod.shifted_r2(A, s, w, rho, om, d) == pytest.approx(1.0, abs=1e-9)
    assert mod.shifted_r2(A, s, w, rho, om, d + np.pi) < 0.99
    r2, shift = mod.best_shift(A, s, w, rho, om)
    assert r2 == pytest.approx(1.0, abs=1e-9) and shift == pytest.approx(d)


def test_the_param_region_script_walks_tiny_steps_like_the_gait_and_refuses_bad_options(capsys):
    """docs/gait/param_region.py: steps of 1e-7 per coordinate are the gait itself for a short walk, so every
    direction walks in both modes as the unstepped gait does; a tenth of the range falls in every direction
    (the gait's region is narrower than 5e-3, README); bad options and configs give one line and exit 2."""
    mod = docs_module("param_region")
    args = ["tuned", "--directions", "2", "--seconds", "4", "--start-at", "2", "--workers", "1"]
    assert mod.main([*args, "--radii", "1e-7", "0.1"]) == 0
    out = capsys.readouterr().out
    assert "unstepped: none walking 4.0 s, both walking 4.0 s" in out
    rows = {ln.split()[0]: ln for ln in out.splitlines() if ln.strip().startswith(("1e-07", "1e-01"))}
    assert rows["1e-07"].split()[1:7] == ["2", "/", "2", "2", "/", "2"], rows
    assert rows["1e-01"].split()[1:3] == ["0", "/"] and "2 / 2" not in rows["1e-01"], rows
    assert mod.main([*args, "--radii", "1.5"]) == 2
    assert mod.main(["no_such_config", "--workers", "1"]) == 2
    assert "param_region: error:" in capsys.readouterr().err

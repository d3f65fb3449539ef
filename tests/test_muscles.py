"""Muscle model (paper Sect. 2.2, eq. 1-2) against hand calculations.

The expected values are computed here from the paper's formulas and the numbers of the body preset
(configs/body/winter_h0918.yaml, read through the config, not through the parameter vector), with the
documented constant-moment-arm geometry: L = Lbar - sum_j r_j (theta_j - theta_j^neutral), neutral angles
(0, -0.52, 0) rad (paper Sect. 2.2), Lbar = l_opt for ``length_model: fibre``.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from cpgwalk import Simulator
from cpgwalk.config import MUSCLES, load_config
from cpgwalk.core import layout as L
from cpgwalk.core.muscles import joint_torques, muscle_forces
from cpgwalk.params import build_params

PAPER = Path(__file__).resolve().parents[1] / "configs" / "paper.yaml"
NEUTRAL = (0.0, -0.52, 0.0)  # paper Sect. 2.2


def k_hand(xi):
    return 0.32 + 0.71 * math.exp(-1.112 * (xi - 1.0)) * math.sin(3.722 * (xi - 0.656))


def h_hand(eta):
    return 1.0 + math.tanh(3.0 * eta)


# ------------------------------------------------------------------------------------- eq. 1 curves
def _kernel_k_h(xi: float, eta: float) -> float:
    """k(xi) h(eta) as the kernel evaluates it (``muscle_forces``, the code every rollout runs): the right IL
    with F_max = 1, full activation, no passive terms, one hip moment arm, set to the length L = xi Lbar and the
    lengthening rate dL/dt = eta v_max."""
    P = build_params(load_config(PAPER))
    r, lbar, vmax = 0.05, 0.1, 1.2
    P[L.P_FMAX] = 1.0
    P[L.P_CPD] = P[L.P_KPE] = 0.0
    P[L.P_R:L.P_R + 3] = (r, 0.0, 0.0)
    P[L.P_L0], P[L.P_VMAX] = lbar, vmax
    P[L.P_NEUTRAL:L.P_NEUTRAL + 3] = 0.0
    P[L.P_TRACK_KP] = P[L.P_TRACK_KD] = 0.0
    x = np.zeros(L.NX)
    x[L.X_Q + 1] = 1.0
    x[L.X_Q + 3] = (1.0 - xi) * lbar / r  # L = Lbar - r theta
    x[L.X_QD + 3] = -eta * vmax / r  # dL/dt = -r omega
    x[L.X_ACT] = 1.0
    force, tau = np.zeros(L.NMUS), np.zeros(L.NQ)
    muscle_forces(x, P, force, tau)
    return float(force[0])


def test_force_length_at_optimal_length_by_hand():
    # k(1) = 0.32 + 0.71 * exp(0) * sin(3.722 * 0.344) = 0.32 + 0.71 * sin(1.280368)
    #      = 0.32 + 0.71 * 0.958121 = 1.000266
    assert 3.722 * 0.344 == pytest.approx(1.280368, abs=1e-12)
    assert _kernel_k_h(1.0, 0.0) == pytest.approx(0.32 + 0.71 * math.sin(3.722 * 0.344), rel=1e-12)
    assert _kernel_k_h(1.0, 0.0) == pytest.approx(1.000266, abs=1e-6)
    # k(0.656) = 0.32 exactly (the sine vanishes)
    assert _kernel_k_h(0.656, 0.0) == pytest.approx(0.32, abs=1e-12)
    # the paper: "k is negative when xi is less than 0.58"
    assert _kernel_k_h(0.575, 0.0) < 0.0 < _kernel_k_h(0.585, 0.0)
    for xi in (0.6, 0.8, 1.2, 1.5):
        assert _kernel_k_h(xi, 0.0) == pytest.approx(k_hand(xi), rel=1e-12)


def test_force_velocity_limits_by_hand():
    k1 = k_hand(1.0)
    assert _kernel_k_h(1.0, 0.0) / k1 == pytest.approx(1.0, abs=1e-14)
    assert _kernel_k_h(1.0, 0.1) / k1 == pytest.approx(1.0 + math.tanh(0.3), rel=1e-12)  # 1.2913126
    assert _kernel_k_h(1.0, 0.1) / k1 == pytest.approx(1.2913126, abs=1e-7)
    assert _kernel_k_h(1.0, -0.1) / k1 == pytest.approx(2.0 - 1.2913126, abs=1e-7)
    for eta in (-10.0, -1e3):  # fast shortening: no force
        v = _kernel_k_h(1.0, eta)
        assert math.isfinite(v) and 0.0 <= v < 1e-20
    for eta in (10.0, 1e3):  # fast lengthening: twice the isometric force
        v = _kernel_k_h(1.0, eta) / k1
        assert math.isfinite(v) and v == pytest.approx(2.0, abs=1e-14)
    for eta in (-0.3, 0.05, 0.4):
        assert _kernel_k_h(0.9, eta) == pytest.approx(k_hand(0.9) * h_hand(eta), rel=1e-12)


# ------------------------------------------------------------------------------------- muscle forces
def _state(angles_r, rates_r, angles_l, rates_l, act=0.0):
    x = np.zeros(L.NX)
    x[L.X_Q + 1] = 1.0
    x[L.X_Q + 3:L.X_Q + 6] = angles_r
    x[L.X_Q + 6:L.X_Q + 9] = angles_l
    x[L.X_QD + 3:L.X_QD + 6] = rates_r
    x[L.X_QD + 6:L.X_QD + 9] = rates_l
    x[L.X_ACT:L.X_ACT + L.NMUS] = act
    return x


ANG_R, RATE_R = (0.2, -0.8, 0.1), (1.0, -2.0, 0.5)
ANG_L, RATE_L = (-0.3, -0.3, -0.2), (-0.7, 1.5, -1.2)


def _hand_length(m, angles):
    return m.l_opt_m - sum(r * (a - n) for r, a, n in zip(m.moment_arm_m, angles, NEUTRAL, strict=True))


def _hand_rate(m, rates):
    return -sum(r * w for r, w in zip(m.moment_arm_m, rates, strict=True))


def test_passive_forces_by_hand():
    """a = 0: F = c_PD dL/dt + k_PE (exp(15 (L - Lbar)) - 1), L in metres (passive_length_unit: m)."""
    sim = Simulator.from_config(PAPER)
    mus = sim.config.body.muscles
    assert mus.length_model == "fibre" and mus.passive_length_unit == "m"
    x = _state(ANG_R, RATE_R, ANG_L, RATE_L, act=0.0)
    force = np.zeros(L.NMUS)
    tau = np.zeros(L.NQ)
    muscle_forces(x, sim.P, force, tau)
    for leg, (ang, rate) in enumerate(((ANG_R, RATE_R), (ANG_L, RATE_L))):
        for i, name in enumerate(MUSCLES):
            m = mus.get(name)
            dl = _hand_length(m, ang) - m.l_opt_m
            ld = _hand_rate(m, rate)
            expected = m.c_pd_Ns_per_m * ld + m.k_pe_N * (math.exp(15.0 * dl) - 1.0)
            assert force[9 * leg + i] == pytest.approx(expected, rel=1e-12, abs=1e-12), (leg, name)
    # one fully written-out example: RF of the right leg, r = (0.0417, 0.0471, 0) m, c_PD = 102.5 N s/m,
    # k_PE = 11.69 N. L - Lbar = -(0.0417 * 0.2 + 0.0471 * (-0.8 + 0.52)) = 0.004848 m,
    # dL/dt = -(0.0417 * 1.0 + 0.0471 * (-2.0)) = 0.0525 m/s,
    # F = 102.5 * 0.0525 + 11.69 * (exp(0.07272) - 1) = 5.38125 + 11.69 * 0.075430 = 6.2630 N
    rf = 9 * 0 + MUSCLES.index("RF")
    assert force[rf] == pytest.approx(102.5 * 0.0525 + 11.69 * (math.exp(15 * 0.004848) - 1), rel=1e-9)
    assert force[rf] == pytest.approx(6.2630, abs=1e-4)


def test_active_force_by_hand():
    """a = 0.4: F = Fmax k(L/Lbar) h(dL/dt / v_max) a + F_PD + F_PE, v_max = v_max_lopt_per_s * l_opt."""
    sim = Simulator.from_config(PAPER)
    mus = sim.config.body.muscles
    x = _state(ANG_R, RATE_R, ANG_L, RATE_L, act=0.4)
    force = np.zeros(L.NMUS)
    muscle_forces(x, sim.P, force, np.zeros(L.NQ))
    for leg, (ang, rate) in enumerate(((ANG_R, RATE_R), (ANG_L, RATE_L))):
        for i, name in enumerate(MUSCLES):
            m = mus.get(name)
            length = _hand_length(m, ang)
            ld = _hand_rate(m, rate)
            vmax = m.v_max_lopt_per_s * m.l_opt_m
            expected = (m.f_max_N * k_hand(length / m.l_opt_m) * h_hand(ld / vmax) * 0.4
                        + m.c_pd_Ns_per_m * ld + m.k_pe_N * (math.exp(15.0 * (length - m.l_opt_m)) - 1.0))
            assert force[9 * leg + i] == pytest.approx(expected, rel=1e-10), (leg, name)


def test_mtu_and_normalized_options_by_hand():
    """length_model mtu: Lbar = l_mtu_neutral; passive_length_unit normalized: exp(15 (L - Lbar) / Lbar)."""
    sim = Simulator.from_config(PAPER, overrides={"body.muscles.length_model": "mtu",
                                                  "body.muscles.passive_length_unit": "normalized"})
    mus = sim.config.body.muscles
    x = _state(ANG_R, RATE_R, ANG_L, RATE_L, act=0.0)
    force = np.zeros(L.NMUS)
    muscle_forces(x, sim.P, force, np.zeros(L.NQ))
    for i, name in enumerate(MUSCLES):
        m = mus.get(name)
        lbar = m.l_mtu_neutral_m
        length = lbar - sum(r * (a - n) for r, a, n in zip(m.moment_arm_m, ANG_R, NEUTRAL, strict=True))
        expected = m.c_pd_Ns_per_m * _hand_rate(m, RATE_R) + m.k_pe_N * (math.exp(15.0 * (length - lbar) / lbar)
                                                                        - 1.0)
        assert force[i] == pytest.approx(expected, rel=1e-12, abs=1e-12), name


def _lengths_from_code(P, angles_r, angles_l):
    """Muscle lengths as the code sees them, recovered from its passive elastic force (a = 0, no rates,
    c_PD = 0): F = k_PE (exp(b (L - Lbar)) - 1)  =>  L - Lbar = log(1 + F / k_PE) / b."""
    x = _state(angles_r, (0, 0, 0), angles_l, (0, 0, 0), act=0.0)
    force = np.zeros(L.NMUS)
    muscle_forces(x, P, force, np.zeros(L.NQ))
    kpe = np.tile(P[L.P_KPE:L.P_KPE + 9], 2)
    b = np.tile(P[L.P_PE_EXP:L.P_PE_EXP + 9], 2)
    return np.log1p(force / kpe) / b


def test_joint_torque_is_virtual_work_of_muscle_length():
    """tau_j = -sum_m F_m dL_m/dtheta_j, with dL/dtheta from central differences of the code's own
    muscle lengths; and F_PD = c_PD dL/dt with dL/dt the finite-difference rate of the same lengths."""
    sim = Simulator.from_config(PAPER)
    P0 = sim.P.copy()
    P0[L.P_CPD:L.P_CPD + 9] = 0.0
    base_r, base_l = np.array(ANG_R), np.array(ANG_L)
    h = 1e-6
    dLdth = np.zeros((L.NMUS, L.NQ))
    for j in range(3):
        e = np.zeros(3)
        e[j] = h
        dr = (_lengths_from_code(P0, base_r + e, base_l) - _lengths_from_code(P0, base_r - e, base_l)) / (2 * h)
        dl = (_lengths_from_code(P0, base_r, base_l + e) - _lengths_from_code(P0, base_r, base_l - e)) / (2 * h)
        dLdth[:, 3 + j] = dr
        dLdth[:, 6 + j] = dl
    # the finite differences see each leg's muscles move with that leg only
    assert np.allclose(dLdth[:9, 6:], 0.0, atol=1e-9) and np.allclose(dLdth[9:, 3:6], 0.0, atol=1e-9)
    # a general state: activations, rates, all terms of eq. 1
    x = _state(ANG_R, RATE_R, ANG_L, RATE_L, act=0.0)
    x[L.X_ACT:L.X_ACT + L.NMUS] = np.linspace(0.05, 0.95, L.NMUS)
    force = np.zeros(L.NMUS)
    tau = np.zeros(L.NQ)
    muscle_forces(x, sim.P, force, tau)
    expected = -(force @ dLdth)
    assert np.abs(tau[3:]).max() > 10.0
    np.testing.assert_allclose(tau, expected, rtol=1e-6, atol=1e-6)
    assert np.all(tau[:3] == 0.0)  # muscles exert no generalised force on x, y, trunk directly
    # damping element: F_PD = c_PD dL/dt with dL/dt = dL/dtheta . dtheta/dt
    P1 = sim.P.copy()
    P1[L.P_KPE:L.P_KPE + 9] = 0.0
    x0 = _state(ANG_R, RATE_R, ANG_L, RATE_L, act=0.0)
    f_pd = np.zeros(L.NMUS)
    muscle_forces(x0, P1, f_pd, np.zeros(L.NQ))
    ldot = dLdth @ x0[L.X_QD:L.X_QD + L.NQ]
    c_pd = np.tile(sim.P[L.P_CPD:L.P_CPD + 9], 2)
    np.testing.assert_allclose(f_pd, c_pd * ldot, rtol=1e-6, atol=1e-9)


def test_joint_viscosity_and_limit_torques_by_hand():
    """Sect. 2.1: tau = -b w inside the range; beyond a limit add -k (theta - limit) - c w (pushing back)."""
    sim = Simulator.from_config(PAPER)
    P = sim.P
    x = _state((0.3, -0.5, 0.2), (1.0, -2.0, 3.0), (0.0, -0.05, 0.64), (0.5, 0.4, 0.1))
    tau = np.zeros(L.NQ)
    joint_torques(x, P, tau)
    assert tau[3] == pytest.approx(-1.09 * 1.0)
    assert tau[4] == pytest.approx(-3.17 * -2.0)
    assert tau[5] == pytest.approx(-0.943 * 3.0)
    assert tau[6] == pytest.approx(-1.09 * 0.5)
    # left knee at -0.05 rad, 0.05 beyond the -0.1 limit, extending at 0.4 rad/s:
    # -3.17 * 0.4 - 2.0e3 * 0.05 - 3.0e2 * 0.4 = -1.268 - 100 - 120
    assert tau[7] == pytest.approx(-3.17 * 0.4 - 2.0e3 * 0.05 - 3.0e2 * 0.4)
    # left ankle at 0.64 rad, 0.10 beyond 0.54: -0.943 * 0.1 - 2.0e2 * 0.1 - 30 * 0.1
    assert tau[8] == pytest.approx(-0.943 * 0.1 - 2.0e2 * 0.1 - 30.0 * 0.1)


# ------------------------------------------------------------------------------- activation filter
def _step_response(t, rho=30.0):
    """Unit step response of rho^2 / (s + rho)^2 (eq. 2) from rest."""
    return 1.0 - (1.0 + rho * t) * np.exp(-rho * t)


def _frozen_filter_sim() -> Simulator:
    """Body irrelevant (no muscles, ground or gravity, no fall check), CPG and posture control off."""
    sim = Simulator.from_config(PAPER)
    P = sim.P
    P[L.P_MUSCLE_ON] = 0.0
    P[L.P_CONTACT_ON] = 0.0
    P[L.P_MOV_ON] = 0.0
    P[L.P_TRUNK_ON] = 0.0
    P[L.P_COM_ON] = 0.0
    P[L.P_G] = 0.0
    P[L.P_FALL_HIP_H] = -1e9
    assert P[L.P_RHO] == 30.0  # paper eq. 2
    x = _state((0, -0.5, 0), (0, 0, 0), (0, -0.5, 0), (0, 0, 0), act=0.0)
    sim.reset(sim.make_state(x))
    assert np.all(sim.activation == 0.0)
    return sim


CHECK_STEPS = (50, 100, 333, 1000, 2000)


def test_activation_filter_step_response_of_the_integrator():
    """The filter itself (eq. 2, integrated by RK4 at 0.1 ms): the command u = 1 is put into the state's
    current command (D_U) before the first step and kept there by a residual of +1."""
    sim = _frozen_filter_sim()
    sim.state.D[L.D_U:L.D_U + L.NMUS] = 1.0
    ones = np.ones(L.NMUS)
    done = 0
    for k in CHECK_STEPS:
        sim.step(k - done, residual=ones)
        done = k
        np.testing.assert_allclose(sim.activation, _step_response(k * sim.dt), atol=1e-6,
                                   err_msg=f"after {k} steps")
    # and the rate state is the derivative of the step response: rho^2 t exp(-rho t)
    t = done * sim.dt
    np.testing.assert_allclose(sim.state.x[L.X_DACT:L.X_DACT + L.NMUS], 900.0 * t * np.exp(-30.0 * t), atol=1e-5)


def test_activation_filter_step_response_through_sim_step():
    """Simulator.step with a residual of +1 on every muscle (u = clip(Mov + Pos + residual) = 1 with the CPG
    and posture control off) from a = 0: a(t) = 1 - (1 + rho t) exp(-rho t), t from the start of the call.

    ``Simulator.step`` documents the residual as "a constant residual muscle input" over the n steps."""
    sim = _frozen_filter_sim()
    ones = np.ones(L.NMUS)
    done = 0
    for k in CHECK_STEPS:
        sim.step(k - done, residual=ones)
        done = k
        np.testing.assert_allclose(sim.command["u"], 1.0)
        np.testing.assert_allclose(sim.activation, _step_response(k * sim.dt), atol=1e-6,
                                   err_msg=f"after {k} steps")

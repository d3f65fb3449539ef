"""Nervous system (paper Sect. 2.3, eq. 4-10) against hand calculations and analytic solutions.

All paper numbers are typed in here from the paper text (Appendix A), not read from the config.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from cpgwalk import Simulator
from cpgwalk.config import MUSCLES
from cpgwalk.core import layout as L
from cpgwalk.core.neural import movement, phase_rates, posture, pulse

ROOT = Path(__file__).resolve().parents[1]
PAPER = ROOT / "configs" / "paper.yaml"
TWO_PI = 2.0 * math.pi

# Appendix A.1 of the paper
STARTS = (6.10, 1.45, 2.53, 3.48, 5.35)
WIDTHS = (0.70, 0.90, 0.90, 1.07, 0.96)
W_PAPER = {  # the 12 non-zero weights w_m,i (pulse i = 1..5)
    ("VA", 1): 0.42, ("TA", 1): 0.56, ("SO", 2): 1.26, ("GC", 2): 0.87, ("IL", 3): 1.04, ("BFS", 3): 1.09,
    ("RF", 3): 0.20, ("VA", 4): 0.17, ("TA", 4): 0.21, ("GM", 5): 0.61, ("BFS", 5): 0.20, ("BFL", 5): 0.20,
}
# Appendix A.3
THETA_REF, V_REF = -0.012, 1.4
K_TR = {"IL": -1.0, "GM": 2.0}
D_TR = {"IL": -0.2, "GM": 0.4}
K_COM = {"TA": -0.4, "SO": 0.12}


# ---------------------------------------------------------------------------------------- eq. 5
@pytest.mark.parametrize("i", range(5))
def test_pulse_starts_and_stops_at_the_right_phase(i):
    s, w = STARTS[i], WIDTHS[i]
    end = (s + w) % TWO_PI
    eps = 1e-9
    assert pulse(s, s, w) == 1.0  # starts at phi = start (inclusive)
    assert pulse((s - eps) % TWO_PI, s, w) == 0.0
    assert pulse((s + eps) % TWO_PI, s, w) == 1.0
    assert pulse((s + 0.5 * w) % TWO_PI, s, w) == 1.0
    assert pulse((end - eps) % TWO_PI, s, w) == 1.0
    assert pulse((end + eps) % TWO_PI, s, w) == 0.0  # stops at start + width (exclusive)
    # over a fine grid, the pulse is on for exactly width / 2 pi of the cycle
    grid = np.arange(0.0, TWO_PI, 1e-3)
    on = np.array([pulse(p, s, w) for p in grid])
    assert on.sum() * 1e-3 == pytest.approx(w, abs=2e-3)


def test_pulse_1_wraps_around_zero():
    """Pulse 1 starts at 6.10 rad and lasts 0.70 rad: on over [6.10, 2 pi) and [0, 6.80 - 2 pi = 0.5168)."""
    s, w = 6.10, 0.70
    end = 6.80 - TWO_PI
    assert end == pytest.approx(0.516815, abs=1e-6)
    for phi, expected in ((6.09, 0.0), (6.10, 1.0), (6.20, 1.0), (TWO_PI - 1e-12, 1.0), (0.0, 1.0), (0.3, 1.0),
                          (end - 1e-9, 1.0), (end + 1e-9, 0.0), (0.6, 0.0), (3.0, 0.0)):
        assert pulse(phi, s, w) == expected, phi


def _mov_by_hand(phi: float) -> dict[str, float]:
    """Eq. 6 with the paper's weights and pulse timings."""
    out = {m: 0.0 for m in MUSCLES}
    for i in range(5):
        d = (phi - STARTS[i]) % TWO_PI
        if d < WIDTHS[i]:
            for (m, k), w in W_PAPER.items():
                if k == i + 1:
                    out[m] += w
    return out


# phases picked by hand: in pulses 1 and 5 (both wrap past 2 pi), 1 only, 2, none (gap 3.43-3.48), 3, 4,
# none (gap 4.55-5.35), 5, 1 + 5 overlapping before 2 pi
HAND = {
    0.01: {"VA": 0.42, "TA": 0.56, "GM": 0.61, "BFS": 0.20, "BFL": 0.20},  # pulse 5 ends at 6.31 - 2 pi = 0.027
    0.30: {"VA": 0.42, "TA": 0.56},
    2.00: {"SO": 1.26, "GC": 0.87},
    3.00: {"IL": 1.04, "BFS": 1.09, "RF": 0.20},
    3.45: {},
    4.00: {"VA": 0.17, "TA": 0.21},
    5.00: {},
    5.50: {"GM": 0.61, "BFS": 0.20, "BFL": 0.20},
    6.20: {"VA": 0.42, "TA": 0.56, "GM": 0.61, "BFS": 0.20, "BFL": 0.20},
}


@pytest.mark.parametrize("phi", sorted(HAND))
def test_movement_is_weighted_sum_of_pulses(phi):
    sim = Simulator.from_config(PAPER)
    expected = {m: HAND[phi].get(m, 0.0) for m in MUSCLES}
    assert expected == pytest.approx(_mov_by_hand(phi), abs=1e-15)  # the table above is eq. 6
    for leg in (0, 1):
        mov = np.full(L.NMUS, -7.0)
        movement(phi, sim.P, leg, mov)
        got = {m: mov[9 * leg + i] for i, m in enumerate(MUSCLES)}
        assert got == pytest.approx(expected, abs=1e-12)
        other = mov[9 * (1 - leg):9 * (2 - leg)]
        assert np.all(other == -7.0)  # the other leg's entries are untouched


def test_movement_off_switch():
    sim = Simulator.from_config(PAPER)
    sim.P[L.P_MOV_ON] = 0.0
    mov = np.ones(L.NMUS)
    movement(3.0, sim.P, 0, mov)
    assert np.all(mov[:9] == 0.0)


# ---------------------------------------------------------------------------------------- eq. 4
def test_phase_rates_by_hand():
    sim = Simulator.from_config(PAPER)
    K, w = 1.7, TWO_PI
    pr, pl = 1.0, 2.5
    dr, dl = phase_rates(pr, pl, sim.P)
    assert dr == pytest.approx(w - K * math.sin(pr - pl - math.pi), rel=1e-14)
    assert dl == pytest.approx(w - K * math.sin(pl - pr - math.pi), rel=1e-14)
    # anti-phase is an equilibrium of the coupling: both run at omega
    assert phase_rates(0.3, 0.3 + math.pi, sim.P) == pytest.approx((w, w), abs=1e-12)


def _oscillator_sim(K: float, phi_r: float, phi_l: float) -> Simulator:
    """Only the oscillators matter: no resets, no ground, no muscles, no gravity, no fall check."""
    sim = Simulator.from_config(PAPER, overrides={"nervous.phase_reset.mode": "none", "nervous.K_phi": K})
    P = sim.P
    P[L.P_CONTACT_ON] = 0.0
    P[L.P_MUSCLE_ON] = 0.0
    P[L.P_G] = 0.0
    P[L.P_FALL_HIP_H] = -1e9
    x = np.zeros(L.NX)
    x[L.X_Q + 1] = 1.0
    x[L.X_Q + 4] = x[L.X_Q + 7] = -0.5
    x[L.X_PHI] = phi_r
    x[L.X_PHI + 1] = phi_l
    sim.reset(sim.make_state(x))
    return sim


def _wrapdiff(a, b):
    """a - b wrapped into (-pi, pi]."""
    return np.angle(np.exp(1j * (np.asarray(a) - np.asarray(b))))


def test_coupled_oscillators_converge_to_antiphase_like_the_analytic_solution():
    """delta = phi_r - phi_l obeys d delta/dt = -K sin(delta - pi) + K sin(-delta - pi) = 2 K sin(delta),
    solved by tan(delta/2) = tan(delta0/2) exp(2 K t); the sum phi_r + phi_l grows at exactly 2 omega."""
    K, d0 = 1.7, 0.5
    sim = _oscillator_sim(K, 1.0 + d0, 1.0)
    traj = sim.rollout(2.0)
    t = traj.t - traj.t[0]
    delta = np.mod(traj.phi[:, 0] - traj.phi[:, 1], TWO_PI)
    analytic = 2.0 * np.arctan(math.tan(d0 / 2) * np.exp(2 * K * t))
    np.testing.assert_allclose(delta, analytic, atol=1e-9)
    assert abs(delta[-1] - math.pi) < 0.01  # anti-phase reached (pi - delta(2 s) = 0.0087)
    total = traj.phi[:, 0] + traj.phi[:, 1]
    np.testing.assert_allclose(_wrapdiff(total, 2.0 + d0 + 2 * TWO_PI * t), 0.0, atol=1e-9)
    # phases are kept in [0, 2 pi)
    assert np.all((traj.phi >= 0.0) & (traj.phi < TWO_PI))


def test_uncoupled_oscillators_keep_their_phase_difference():
    sim = _oscillator_sim(0.0, 1.5, 1.0)
    traj = sim.rollout(2.0)
    t = traj.t - traj.t[0]
    np.testing.assert_allclose(_wrapdiff(traj.phi[:, 0], traj.phi[:, 1]), 0.5, atol=1e-9)
    np.testing.assert_allclose(_wrapdiff(traj.phi[:, 0], 1.5 + TWO_PI * t), 0.0, atol=1e-9)


# ---------------------------------------------------------------------------------------- eq. 7
def _walker(mode: str = "both") -> Simulator:
    """The paper model from its configured initial state, with the fall check off so that it keeps making
    contact events (walking, stumbling or lying down, the CPG keeps moving the legs)."""
    sim = Simulator.from_config(PAPER, overrides={"nervous.phase_reset.mode": mode})
    sim.P[L.P_FALL_HIP_H] = -1e9
    sim.P[L.P_FALL_PITCH] = 1e9
    return sim


def _steps(times, dt):
    return np.rint(np.asarray(times) / dt).astype(np.int64)


@pytest.mark.parametrize("mode", ["both", "contact", "off", "none"])
def test_phase_reset_happens_exactly_tau_tactile_after_the_event(mode):
    sim = _walker(mode)
    dt = sim.dt
    n_tac = 500  # 50 ms / 0.1 ms (paper Sect. 2.3.2)
    traj = sim.rollout(1.5)
    assert traj.status != "diverged"
    ev = traj.events
    end = traj.end_time
    for kind, reset_kind, enabled in (("contact", "reset_contact", mode in ("both", "contact")),
                                      ("off", "reset_off", mode in ("both", "off"))):
        for leg in (0, 1):
            t_ev = traj.event_times(kind, leg)
            t_rs = traj.event_times(reset_kind, leg)
            if not enabled:
                assert len(t_rs) == 0
                continue
            due = t_ev[t_ev + 0.05 <= end + 1e-12]
            # every event is followed by its reset exactly 500 steps later, and there are no other resets
            np.testing.assert_array_equal(_steps(t_rs, dt), _steps(due, dt) + n_tac)
            np.testing.assert_allclose(t_rs - due, 0.05, rtol=0, atol=1e-12)
    n_contacts = sum(len(traj.event_times("contact", leg)) for leg in (0, 1))
    n_offs = sum(len(traj.event_times("off", leg)) for leg in (0, 1))
    assert n_contacts >= 2 and n_offs >= 2  # the test is not vacuous
    assert np.all(np.diff(ev[:, 0]) >= 0)  # the log is in time order


def test_phase_after_reset_equals_phi_contact_and_phi_off():
    """Re-run to the exact step of each reset and read the phase: phi_contact = 0.31, phi_off = 3.55 rad."""
    sim = _walker("both")
    x0 = sim.get_state()
    traj = sim.rollout(2.0)
    dt = sim.dt
    checks = []
    for kind, value in (("reset_contact", 0.31), ("reset_off", 3.55)):
        for leg in (0, 1):
            for t in traj.event_times(kind, leg)[:2]:
                checks.append((int(round(t / dt)), leg, value))
    assert len({c[2] for c in checks}) == 2  # both kinds occur
    checks.sort()
    sim.reset(x0)
    done = 0
    for n, leg, value in checks:
        sim.step(n - done)
        done = n
        assert sim.phi[leg] == value  # exactly, by eq. 7


# ---------------------------------------------------------------------------------------- eq. 8-10
def test_posture_commands_by_hand():
    sim = Simulator.from_config(PAPER)
    th, dth, v = 0.05, -0.3, 1.1
    pos = np.full(L.NMUS, 9.0)
    posture(th, dth, v, 100.0, 0.0, sim.P, pos)  # right leg standing, left leg in swing
    il, gm, ta, so = (MUSCLES.index(m) for m in ("IL", "GM", "TA", "SO"))
    # eq. 8: -K (theta - theta_ref) - D dtheta; eq. 9: -K (v - v_ref)
    k_il, d_il, k_ta = -1.0, -0.2, -0.4
    assert pos[il] == pytest.approx(-k_il * (0.05 + 0.012) - d_il * (-0.3))  # = 0.062 - 0.06 = 0.002
    assert pos[il] == pytest.approx(0.002)
    assert pos[gm] == pytest.approx(-2.0 * 0.062 - 0.4 * (-0.3))  # = -0.004
    assert pos[ta] == pytest.approx(-k_ta * (1.1 - 1.4))  # = -0.12
    assert pos[so] == pytest.approx(-0.12 * (1.1 - 1.4))  # = 0.036
    others = [i for i in range(9) if i not in (il, gm, ta, so)]
    assert np.all(pos[others] == 0.0)
    assert np.all(pos[9:] == 0.0)  # swing leg (GRF = 0): no posture command
    posture(th, dth, v, 0.0, 50.0, sim.P, pos)
    assert np.all(pos[:9] == 0.0) and pos[9 + il] == pytest.approx(0.002)


def _standing(vx0: float = 0.0, w0: float = 0.0) -> Simulator:
    """Both feet flat and loaded, joints held by the diagnostic servo; CPG and muscles off (the posture
    command is still computed and delayed). Same posture as tests/test_dynamics.py::standing_sim."""
    sim = Simulator.from_config(PAPER)
    cfg = sim.config
    P = sim.P
    P[L.P_MUSCLE_ON] = 0.0
    P[L.P_MOV_ON] = 0.0
    s = cfg.body.segments
    hip, knee, ankle = 0.05, -0.2, 0.15
    q = np.array([0.0, 0.0, 0.0, hip, knee, ankle, hip, knee, ankle])
    q[1] = (s.thigh.length_m * math.cos(hip) + s.shank.length_m * math.cos(hip + knee)
            - cfg.body.contact.heel_m[1] - 75.0 * 9.81 / (8 * cfg.body.contact.k_vertical_N_per_m))
    P[L.P_SERVO_KP] = 2.0e4
    P[L.P_SERVO_KD] = 50.0
    P[L.P_SERVO_REF:L.P_SERVO_REF + 6] = q[3:]
    x = np.zeros(L.NX)
    x[L.X_Q:L.X_Q + L.NQ] = q
    x[L.X_QD] = vx0
    x[L.X_QD + 2] = w0
    x[L.X_PHI:L.X_PHI + 2] = (0.0, math.pi)
    sim.reset(sim.make_state(x))
    return sim


def _tru_com_by_hand(theta, dtheta, v, grf_y, gains) -> np.ndarray:
    out = np.zeros(L.NMUS)
    for leg in (0, 1):
        if grf_y[leg] > 0.0:
            for m in ("IL", "GM"):
                out[9 * leg + MUSCLES.index(m)] = -gains["K_trunk_" + m] * (theta - gains["theta_trunk_ref_rad"]) \
                    - gains["D_trunk_" + m] * dtheta
            for m in ("TA", "SO"):
                out[9 * leg + MUSCLES.index(m)] = -gains["K_com_" + m] * (v - gains["v_com_ref_m_s"])
    return out


def test_posture_output_is_the_command_of_exactly_800_steps_earlier():
    """Eq. 10: Pos(t) = (Tru + COM)(t - 80 ms). The undelayed command is computed here by hand from the
    state after every step (trunk pitch and rate, COM velocity, GRF) and compared with sim.command['pos']."""
    sim = _standing(vx0=0.03, w0=0.05)  # a small sway, so that the command changes from step to step
    gains = sim.posture_gains()
    assert gains == pytest.approx({"theta_trunk_ref_rad": THETA_REF, "v_com_ref_m_s": V_REF,
                                   "K_trunk_IL": K_TR["IL"], "K_trunk_GM": K_TR["GM"], "D_trunk_IL": D_TR["IL"],
                                   "D_trunk_GM": D_TR["GM"], "K_com_TA": K_COM["TA"], "K_com_SO": K_COM["SO"]})
    n_pos = 800  # 80 ms / 0.1 ms (paper Sect. 2.3.3)
    n = 1700
    hand = np.zeros((n + 1, L.NMUS))
    got = np.zeros((n + 1, L.NMUS))
    for k in range(n + 1):
        if k:
            assert sim.step(1) == "walking"
        assert np.all(sim.grf[:, 1] > 0.0)  # both legs standing throughout
        hand[k] = _tru_com_by_hand(sim.q[2], sim.qd[2], sim.com[2], sim.grf[:, 1], gains)
        got[k] = sim.command["pos"]
    # before 80 ms have passed, the delay line holds the initial command (constant history)
    np.testing.assert_allclose(got[:n_pos + 1], np.broadcast_to(hand[0], (n_pos + 1, L.NMUS)), atol=1e-12)
    np.testing.assert_allclose(got[n_pos:], hand[:n + 1 - n_pos], atol=1e-12)
    # and the signal varies enough that a delay of 799 or 801 steps would be detected
    assert np.abs(hand[1:] - hand[:-1]).max(axis=1).min() > 1e-9
    assert np.abs(got[n_pos:] - hand[1:n + 2 - n_pos]).max() > 1e-8


def test_posture_reference_change_reaches_pos_exactly_800_steps_later():
    """Change the trunk pitch reference at a step boundary t0: Pos changes 80 ms later, i.e. 800 steps of
    0.1 ms later and not after 799 (eq. 10: Pos(t) = Tru(t - 80 ms), with the reference switched at t0 so that
    Tru(t0) already uses the new value). Expected values are computed by hand from the states at t0 - dt and t0.
    """
    sim = _standing()
    assert sim.step(1999) == "walking"  # settle
    old = sim.posture_gains()
    s_prev = (sim.q[2], sim.qd[2], sim.com[2], sim.grf[:, 1].copy())  # state at t0 - dt
    sim.step(1)
    s_0 = (sim.q[2], sim.qd[2], sim.com[2], sim.grf[:, 1].copy())  # state at t0 (the step boundary)
    assert np.all(s_0[3] > 0.0) and np.all(s_prev[3] > 0.0)
    sim.set_posture_gains(theta_trunk_ref_rad=0.2)
    new = dict(old, theta_trunk_ref_rad=0.2)
    il, gm = MUSCLES.index("IL"), MUSCLES.index("GM")
    sim.step(799)
    at799 = sim.command["pos"].copy()
    sim.step(1)
    at800 = sim.command["pos"].copy()
    np.testing.assert_allclose(at799, _tru_com_by_hand(*s_prev, old), atol=1e-12)
    expected800 = _tru_com_by_hand(*s_0, new)
    stale800 = _tru_com_by_hand(*s_0, old)
    # the new reference moves IL by -K_IL (0.2 + 0.012) = -0.212 and GM by +0.424
    assert expected800[il] - stale800[il] == pytest.approx(-0.212)
    assert expected800[gm] - stale800[gm] == pytest.approx(0.424)
    np.testing.assert_allclose(
        at800, expected800, atol=1e-12,
        err_msg=f"after 800 steps Pos still equals the old-reference command: "
                f"{np.allclose(at800, stale800, atol=1e-12)}")


def _reference_events(t, in_contact, min_swing, min_stance):
    """Foot-contact events by hand from the raw contact signal: a change is an event when the foot has held its
    previous event state for at least min_swing (before a contact) or min_stance (before a foot-off)."""
    state, since, out = in_contact[0], t[0], []
    for k in range(1, len(t)):
        if in_contact[k] != in_contact[k - 1] and in_contact[k] != state:
            if t[k] - since >= (min_swing if in_contact[k] else min_stance) - 1e-9:
                out.append((round(t[k], 6), "contact" if in_contact[k] else "off"))
                state, since = in_contact[k], t[k]
    return out


def test_foot_contact_events_ignore_short_touches_and_lifts():
    """The stiff gait (tuned_stiff) brushes the ground with the toe after foot-off; those touches are not events."""
    sim = Simulator.from_config(ROOT / "configs" / "tuned_stiff.yaml",
                                overrides={"nervous.phase_reset.mode": "none", "integrator.record_dt_s": 1e-4})
    traj = sim.rollout(4.0)
    pr = sim.config.nervous.phase_reset
    n_short = 0
    for leg in (0, 1):
        raw = traj.grf[:, leg, 1] > 0.0
        n_changes = int(np.sum(raw[1:] != raw[:-1]))
        want = _reference_events(traj.t, raw, pr.min_swing_s, pr.min_stance_s)
        got = sorted((round(t, 6), kind) for kind in ("contact", "off") for t in traj.event_times(kind, leg))
        assert got == want
        n_short += n_changes - len(got)
        kinds = [k for _, k in got]
        assert all(a != b for a, b in zip(kinds[:-1], kinds[1:], strict=True))  # events alternate contact / off
    assert n_short > 0  # the gait does make short touches, so the debounce is exercised

"""Skeletal dynamics (paper Sect. 2.1) checked against independent references.

References used here, none of them taken from the code under test:

* conservation of energy of the passive, undamped skeleton, and the power balance dE/dt = -sum b_j w_j^2
  when only the joint viscosity of Sect. 2.1 dissipates;
* a forward kinematics written in this file from the segment parameters of the config (not from
  ``cpgwalk.core``), differentiated by finite differences, giving the link velocities, the kinetic energy
  sum 1/2 m v^2 + 1/2 I w^2 and the mass matrix sum m J^T J + I j^T j;
* statics: a body standing still carries its weight M g (M and g from the config);
* Newton's second law for the whole body: free fall gives COM acceleration -g, horizontal momentum is
  conserved, and a push F held for T seconds changes the momentum by F T.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from cpgwalk import Simulator
from cpgwalk.core import layout as L
from cpgwalk.core.dynamics import com_state, energy, foot_points, link_frames, mass_matrix

PAPER = Path(__file__).resolve().parents[1] / "configs" / "paper.yaml"


# ------------------------------------------------------------------------------------------- helpers
def make_sim() -> Simulator:
    return Simulator.from_config(PAPER)


def no_fall_check(P: np.ndarray) -> None:
    """Disable the fall criterion (a free-flying body would otherwise be stopped as 'fell')."""
    P[L.P_FALL_HIP_H] = -1e9
    P[L.P_FALL_PITCH] = 1e9


def passive(P: np.ndarray, viscosity: bool = False, limits: bool = False, contact: bool = False) -> None:
    """No muscles, no CPG, optionally no joint viscosity / range-of-motion torques / ground."""
    P[L.P_MUSCLE_ON] = 0.0
    P[L.P_MOV_ON] = 0.0
    P[L.P_CONTACT_ON] = 1.0 if contact else 0.0
    if not viscosity:
        P[L.P_BJ:L.P_BJ + 3] = 0.0
    if not limits:
        for k in (L.P_KNEE_LK, L.P_KNEE_LC, L.P_ANK_LK, L.P_ANK_LC):
            P[k] = 0.0
    no_fall_check(P)


def random_state(rng: np.random.Generator, hip_y: float = 1.0, rate: float = 3.0) -> np.ndarray:
    x = np.zeros(L.NX)
    x[L.X_Q:L.X_Q + L.NQ] = rng.uniform(-0.9, 0.9, L.NQ)
    x[L.X_Q + 1] = hip_y
    x[L.X_QD:L.X_QD + L.NQ] = rng.uniform(-rate, rate, L.NQ)
    x[L.X_PHI:L.X_PHI + 2] = (0.3, 3.4)
    return x


def total_energy(sim: Simulator) -> float:
    ke, pe = energy(sim.state.x, sim.P, sim.time)
    return ke + pe


# ------------------------------------------------------- independent forward kinematics (not cpgwalk.core)
def _rot(a: float, v) -> np.ndarray:
    """Anticlockwise rotation of the 2-vector v by a."""
    c, s = math.cos(a), math.sin(a)
    return np.array([c * v[0] - s * v[1], s * v[0] + c * v[1]])


def own_fk(q: np.ndarray, cfg) -> dict:
    """Landmarks of the 7-link model from the config's segment table, written from the paper's conventions
    (Sect. 2.1: all joint angles zero when standing straight, trunk/thigh/shank in line and perpendicular to
    the sole; angles anticlockwise relative to the proximal link) and the config's documented frames (HAT
    and foot COM in the link frame, x forward / y up; thigh and shank COM on the link axis from the proximal
    joint). Nothing here comes from cpgwalk.core."""
    s = cfg.body.segments
    c = cfg.body.contact
    hip = np.array([q[0], q[1]])
    th0 = q[2]
    out = {"hip": hip, "hat_com": hip + _rot(th0, (s.hat.com_x_m, s.hat.com_y_m)), "legs": []}
    for leg in range(2):
        a1 = th0 + q[3 + 3 * leg]
        a2 = a1 + q[4 + 3 * leg]
        a3 = a2 + q[5 + 3 * leg]
        knee = hip + _rot(a1, (0.0, -s.thigh.length_m))
        ankle = knee + _rot(a2, (0.0, -s.shank.length_m))
        out["legs"].append({
            "knee": knee, "ankle": ankle,
            "thigh_com": hip + _rot(a1, (0.0, -s.thigh.com_m)),
            "shank_com": knee + _rot(a2, (0.0, -s.shank.com_m)),
            "foot_com": ankle + _rot(a3, (s.foot.com_x_m, s.foot.com_y_m)),
            "points": [ankle + _rot(a3, p) for p in (c.heel_m, c.heel_inner_m, c.toe_inner_m, c.toe_m)],
        })
    return out


def own_bodies(q: np.ndarray, cfg) -> list[tuple[float, float, np.ndarray, float]]:
    """(mass, inertia, COM position, absolute angle) of the 7 links. The absolute angles are read back from
    the geometry (directions of the link vectors), not summed from q."""
    s = cfg.body.segments
    f = own_fk(q, cfg)

    def ang(v) -> float:
        return math.atan2(v[1], v[0])

    hat_ref = ang((s.hat.com_x_m, s.hat.com_y_m))
    bodies = [(s.hat.mass_kg, s.hat.inertia_kgm2, f["hat_com"], ang(f["hat_com"] - f["hip"]) - hat_ref)]
    for lg in f["legs"]:
        heel, toe = lg["points"][0], lg["points"][3]
        bodies.append((s.thigh.mass_kg, s.thigh.inertia_kgm2, lg["thigh_com"], ang(lg["knee"] - f["hip"])))
        bodies.append((s.shank.mass_kg, s.shank.inertia_kgm2, lg["shank_com"], ang(lg["ankle"] - lg["knee"])))
        bodies.append((s.foot.mass_kg, s.foot.inertia_kgm2, lg["foot_com"], ang(toe - heel)))
    return bodies


def _wrap(a: float) -> float:
    return math.atan2(math.sin(a), math.cos(a))


def own_link_velocities(q, qd, cfg, h=1e-6):
    """Central finite differences of own_bodies along qd: [(m, I, v (2,), w)]."""
    bp = own_bodies(q + h * qd, cfg)
    bm = own_bodies(q - h * qd, cfg)
    return [(m, inertia, (p1 - p0) / (2 * h), _wrap(a1 - a0) / (2 * h))
            for (m, inertia, p1, a1), (_, _, p0, a0) in zip(bp, bm, strict=True)]


def own_mass_matrix(q, cfg, h=1e-6) -> np.ndarray:
    """sum_i m_i J_i^T J_i + I_i j_i^T j_i with J, j by central differences of own_bodies."""
    n = L.NQ
    J = np.zeros((7, 2, n))
    j = np.zeros((7, n))
    for k in range(n):
        e = np.zeros(n)
        e[k] = h
        bp = own_bodies(q + e, cfg)
        bm = own_bodies(q - e, cfg)
        for i, ((_, _, p1, a1), (_, _, p0, a0)) in enumerate(zip(bp, bm, strict=True)):
            J[i, :, k] = (p1 - p0) / (2 * h)
            j[i, k] = _wrap(a1 - a0) / (2 * h)
    bodies = own_bodies(q, cfg)
    M = np.zeros((n, n))
    for i, (m, inertia, _, _) in enumerate(bodies):
        M += m * J[i].T @ J[i] + inertia * np.outer(j[i], j[i])
    return M


def total_mass(cfg) -> float:
    s = cfg.body.segments
    return s.hat.mass_kg + 2 * (s.thigh.mass_kg + s.shank.mass_kg + s.foot.mass_kg)


# ---------------------------------------------------------------------------------------------- tests
def test_passive_undamped_skeleton_conserves_energy():
    """No damping, muscles or contact: E = T + V is constant over 1 s at dt = 0.1 ms (RK4)."""
    sim = make_sim()
    assert sim.dt == pytest.approx(1e-4)
    passive(sim.P)
    rng = np.random.default_rng(20100373)
    sim.reset(sim.make_state(random_state(rng)))
    e0 = total_energy(sim)
    ke0, _ = energy(sim.state.x, sim.P, 0.0)
    assert ke0 > 10.0  # a non-trivial motion: tens of joules of kinetic energy
    es = []
    for _ in range(100):
        assert sim.step(100) == "walking"
        es.append(total_energy(sim))
    assert sim.time == pytest.approx(1.0)
    drift = np.max(np.abs(np.array(es) - e0)) / abs(e0)
    assert drift < 1e-6, drift
    # the state really moved (the test would be vacuous for a body at rest)
    assert abs(sim.q[1] - 1.0) > 1.0


def test_joint_viscosity_dissipates_exactly_sum_b_w2():
    """Only the joint viscosity of Sect. 2.1 acts: E(0) - E(T) = int sum_j b_j w_j^2 dt (power balance)."""
    sim = make_sim()
    passive(sim.P, viscosity=True)
    b = np.array([1.09, 3.17, 0.943] * 2)  # hip, knee, ankle [N m s/rad], paper Sect. 2.1 (by hand)
    rng = np.random.default_rng(7)
    sim.reset(sim.make_state(random_state(rng, rate=4.0)))
    power = [float(np.sum(b * sim.qd[3:9] ** 2))]
    e = [total_energy(sim)]
    for _ in range(3000):
        sim.step(1)
        power.append(float(np.sum(b * sim.qd[3:9] ** 2)))
        e.append(total_energy(sim))
    e = np.array(e)
    dissipated = np.trapezoid(power, dx=sim.dt) if hasattr(np, "trapezoid") else np.trapz(power, dx=sim.dt)
    assert dissipated > 1.0  # joules: the check is not trivial
    assert np.all(np.diff(e) <= 1e-9)  # never gains energy
    assert e[0] - e[-1] == pytest.approx(dissipated, rel=1e-5)


@pytest.mark.parametrize("seed", [0, 1, 2, 3, 4])
def test_mass_matrix_spd_and_kinetic_energy_matches_independent_links(seed):
    """M is symmetric positive definite, and 1/2 qd^T M qd equals sum 1/2 m v^2 + 1/2 I w^2 with the link
    velocities from finite differences of the independent forward kinematics above (own_fk, built from the
    config's segment table only). Also the whole matrix equals sum m J^T J + I j^T j from that kinematics."""
    sim = make_sim()
    cfg = sim.config
    rng = np.random.default_rng(seed)
    x = random_state(rng)
    x[L.X_Q + 3:L.X_Q + 9] = rng.uniform(-1.5, 1.5, 6)  # also far from the standing posture
    q = x[L.X_Q:L.X_Q + L.NQ].copy()
    qd = x[L.X_QD:L.X_QD + L.NQ].copy()
    M = mass_matrix(x, sim.P)
    assert np.array_equal(M, M.T)
    w = np.linalg.eigvalsh(M)
    assert w.min() > 0.0
    assert np.all(np.isfinite(M))
    ke_code = 0.5 * qd @ M @ qd
    ke_links = sum(0.5 * m * v @ v + 0.5 * inertia * om ** 2
                   for m, inertia, v, om in own_link_velocities(q, qd, cfg))
    assert ke_code > 1.0
    assert ke_code == pytest.approx(ke_links, rel=1e-8)
    assert energy(x, sim.P, 0.0)[0] == pytest.approx(ke_links, rel=1e-8)
    M_own = own_mass_matrix(q, cfg)
    np.testing.assert_allclose(M, M_own, rtol=1e-7, atol=1e-7 * np.abs(M_own).max())
    # hand check of one entry: M[x, x] = M[y, y] = total mass (75 kg for the Winter preset)
    assert M[0, 0] == pytest.approx(total_mass(cfg), rel=1e-14)
    assert M[1, 1] == pytest.approx(75.0, rel=1e-14)


def test_kinematic_helpers_agree_with_independent_forward_kinematics():
    """link_frames, foot_points (positions and velocities) and com_state against own_fk."""
    sim = make_sim()
    cfg = sim.config
    rng = np.random.default_rng(11)
    for _ in range(3):
        x = random_state(rng)
        q = x[:L.NQ]
        qd = x[L.X_QD:L.X_QD + L.NQ]
        f = own_fk(q, cfg)
        fr = np.zeros((2, 13, 2))
        link_frames(q, sim.P, fr)
        pts = np.zeros((8, 4))
        foot_points(x, sim.P, pts)
        h = 1e-6
        fp, fm = own_fk(q + h * qd, cfg), own_fk(q - h * qd, cfg)
        for leg in range(2):
            lg = f["legs"][leg]
            np.testing.assert_allclose(fr[leg, 1], lg["knee"], atol=1e-12)
            np.testing.assert_allclose(fr[leg, 2], lg["ankle"], atol=1e-12)
            np.testing.assert_allclose(fr[leg, 7], lg["thigh_com"], atol=1e-12)
            np.testing.assert_allclose(fr[leg, 8], lg["shank_com"], atol=1e-12)
            np.testing.assert_allclose(fr[leg, 9], lg["foot_com"], atol=1e-12)
            np.testing.assert_allclose(fr[leg, 10], f["hat_com"], atol=1e-12)
            for k in range(4):
                np.testing.assert_allclose(fr[leg, 3 + k], lg["points"][k], atol=1e-12)
                np.testing.assert_allclose(pts[4 * leg + k, :2], lg["points"][k], atol=1e-12)
                v = (fp["legs"][leg]["points"][k] - fm["legs"][leg]["points"][k]) / (2 * h)
                np.testing.assert_allclose(pts[4 * leg + k, 2:], v, rtol=1e-7, atol=1e-8)
        bodies = own_bodies(q, cfg)
        mt = sum(b[0] for b in bodies)
        com = sum(b[0] * b[2] for b in bodies) / mt
        vel = sum(m * v for m, _, v, _ in own_link_velocities(q, qd, cfg)) / mt
        c = np.zeros(4)
        com_state(x, sim.P, 0.0, c)
        np.testing.assert_allclose(c[:2], com, atol=1e-12)
        np.testing.assert_allclose(c[2:], vel, rtol=1e-7, atol=1e-8)


def standing_sim(settle_steps: int = 15000) -> Simulator:
    """Both feet flat on flat ground, joints held by the diagnostic servo, muscles and CPG off.

    Posture hip 0.05, knee -0.2, ankle 0.15 rad (trunk upright): the foot's absolute angle
    0 + 0.05 - 0.2 + 0.15 = 0, so all 4 sole points (all at y = -0.07 in the foot frame) are level, and the
    whole-body COM lies (within 2 mm) over the middle of the sole. Note: with the COM 3-4 cm behind the
    middle of the sole (e.g. hip 0.1, knee -0.2, ankle 0.1) the model tips over backwards even with stiff
    joints: with the paper's soft vertical contact springs (2.5e4 N/m) the toe unloads before the tilt
    equilibrium is reached. That is physics (energy never increases in that run), not a defect.
    """
    sim = make_sim()
    cfg = sim.config
    P = sim.P
    P[L.P_MUSCLE_ON] = 0.0
    P[L.P_MOV_ON] = 0.0
    s = cfg.body.segments
    hip, knee, ankle = 0.05, -0.2, 0.15
    q = np.array([0.0, 0.0, 0.0, hip, knee, ankle, hip, knee, ankle])
    sole_y = cfg.body.contact.heel_m[1]
    assert all(p[1] == sole_y for p in (cfg.body.contact.heel_inner_m, cfg.body.contact.toe_inner_m,
                                         cfg.body.contact.toe_m))
    # hip height at which the level soles touch y = 0 (hand geometry), minus the static sink M g / (8 k_v)
    w = total_mass(cfg) * cfg.body.gravity_m_s2
    q[1] = (s.thigh.length_m * math.cos(hip) + s.shank.length_m * math.cos(hip + knee) - sole_y
            - w / (8 * cfg.body.contact.k_vertical_N_per_m))
    f = own_fk(q, cfg)
    for lg in f["legs"]:
        ys = [p[1] for p in lg["points"]]
        assert max(ys) - min(ys) < 1e-15
    bodies = own_bodies(q, cfg)
    com_x = sum(b[0] * b[2][0] for b in bodies) / sum(b[0] for b in bodies)
    sole_mid = np.mean([p[0] for p in f["legs"][0]["points"]])
    assert abs(com_x - sole_mid) < 0.002
    P[L.P_SERVO_KP] = 2.0e4
    P[L.P_SERVO_KD] = 50.0
    P[L.P_SERVO_REF:L.P_SERVO_REF + 6] = q[3:]
    x = np.zeros(L.NX)
    x[L.X_Q:L.X_Q + L.NQ] = q
    x[L.X_PHI:L.X_PHI + 2] = (0.0, math.pi)
    sim.reset(sim.make_state(x))
    if settle_steps:
        assert sim.step(settle_steps) == "walking"
    return sim


def test_standing_still_grf_equals_body_weight():
    sim = standing_sim(15000)  # 1.5 s
    cfg = sim.config
    weight = total_mass(cfg) * cfg.body.gravity_m_s2  # 75 kg * 9.81 m/s^2 = 735.75 N
    assert weight == pytest.approx(735.75)
    assert np.all(sim.grf[:, 1] > 0)
    assert sim.grf[:, 1].sum() == pytest.approx(weight, rel=5e-3)
    # standing still: both feet share the load (symmetric posture) and there is no net horizontal force
    assert sim.grf[0, 1] == pytest.approx(sim.grf[1, 1], rel=1e-9)
    assert abs(sim.grf[:, 0].sum()) < 0.005 * weight
    assert np.max(np.abs(sim.qd)) < 0.05
    assert sim.q[1] > 0.9  # still upright, not crouched or fallen


@pytest.mark.parametrize("muscles", [False, True])
def test_free_fall_com_accelerates_at_minus_g(muscles):
    """No ground: whatever the internal forces (joint viscosity, limits, and optionally the muscles driven
    by the CPG), the COM accelerates at exactly (0, -g) and the horizontal COM velocity is conserved."""
    sim = make_sim()
    P = sim.P
    passive(P, viscosity=True, limits=True)
    if muscles:
        P[L.P_MUSCLE_ON] = 1.0
        P[L.P_MOV_ON] = 1.0
    rng = np.random.default_rng(5 + muscles)
    x = random_state(rng, hip_y=2.0)
    x[L.X_Q + 4] = -0.6  # knees inside their range
    x[L.X_Q + 7] = -0.6
    x[L.X_QD] = 1.3  # hip moving forward
    sim.reset(sim.make_state(x))
    traj = sim.rollout(0.5)
    assert traj.status == "walking"
    g = 9.81
    t = traj.t - traj.t[0]
    com = traj.com
    # the internal motion is not trivial: joint angles change a lot
    assert np.ptp(traj.q[:, 3:9], axis=0).max() > 0.3
    np.testing.assert_allclose(com[:, 3], com[0, 3] - g * t, atol=1e-7)
    np.testing.assert_allclose(com[:, 2], com[0, 2], atol=1e-8)
    h = traj.t[1] - traj.t[0]
    ay = (com[2:, 1] - 2 * com[1:-1, 1] + com[:-2, 1]) / h ** 2
    ax = (com[2:, 0] - 2 * com[1:-1, 0] + com[:-2, 0]) / h ** 2
    np.testing.assert_allclose(ay, -g, atol=1e-4)
    np.testing.assert_allclose(ax, 0.0, atol=1e-4)
    # the COM position follows the parabola of a point mass
    np.testing.assert_allclose(com[:, 1], com[0, 1] + com[0, 3] * t - 0.5 * g * t ** 2, atol=1e-8)


def test_horizontal_push_changes_momentum_by_F_times_T():
    """Floating body (no contact, no gravity): a push of F = 50 N on the HAT for T = 0.2 s adds F T = 10 N s.

    The window starts and ends a quarter step after a step boundary, so no RK4 stage time lies on an edge;
    for a force that depends only on time the RK4 weights (1/6, 2/6, 2/6, 1/6) then add exactly F dt over
    every step the window covers, edges included (5/6 + 1/6), i.e. exactly F T.
    """
    sim = make_sim()
    P = sim.P
    passive(P, viscosity=True, limits=True)
    P[L.P_G] = 0.0
    F, T = 50.0, 0.2
    t0 = 100.25 * sim.dt
    P[L.P_PUSH_F] = F
    P[L.P_PUSH_T0] = t0
    P[L.P_PUSH_T1] = t0 + T
    mt = total_mass(sim.config)
    rng = np.random.default_rng(3)
    x = random_state(rng, rate=2.0)
    sim.reset(sim.make_state(x))
    p0 = mt * sim.com[2:].copy()
    sim.step(100)  # before the push
    np.testing.assert_allclose(mt * sim.com[2:], p0, atol=1e-9)
    sim.step(2000)  # through the push window (ends at step 2100.25)
    sim.step(900)  # after it
    p1 = mt * sim.com[2:].copy()
    assert p1[0] - p0[0] == pytest.approx(F * T, rel=1e-8)
    assert p1[1] - p0[1] == pytest.approx(0.0, abs=1e-8)
    sim.step(1000)
    np.testing.assert_allclose(mt * sim.com[2:], p1, atol=1e-9)  # conserved again after the push

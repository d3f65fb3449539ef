"""Hill-type muscles with constant moment arms (paper Sect. 2.2, eq. 1) and joint passive torques. numba.

Muscle ``m`` of a leg has constant moment arms ``r_mj`` about hip, knee and ankle (``r > 0``: the muscle
shortens as the joint angle grows). Its length and rate follow from the joint angles:

    L_m = Lbar_m - sum_j r_mj (theta_j - theta_j^neutral),     dL_m/dt = - sum_j r_mj dtheta_j/dt

so that at the neutral posture (hip 0, knee -0.52, ankle 0 rad) the muscle is at ``Lbar_m`` (Sect. 2.2). By
virtual work the joint torque of tension ``F_m`` is ``tau_j = r_mj F_m``.

Eq. 1:  F = Fmax k(xi) h(eta) a + c_PD dL/dt + k_PE (exp(b (L - Lbar)) - 1)
        k(xi) = 0.32 + 0.71 exp(-1.112 (xi - 1)) sin(3.722 (xi - 0.656)),  xi = L / Lbar
        h(eta) = 1 + tanh(3 eta),  eta = (dL/dt) / v_max   (lengthening > 0)
with ``b = 15`` per metre (``passive_length_unit: m``) or ``15 / Lbar`` (``normalized``).

Length tracking (paper Sect. 2.4, step 1: "muscle activation a_m by PD feedback control regarding muscle length
to follow the desired length"; step 2: the sum of that PD term and the filtered commands, the PD gains lowered
to zero). With gains ``kp`` [1/m], ``kd`` [s/m] the activation that drives eq. 1 is

    a_eff = clip(a + track, 0, 1),  track = max(0, kp (L - L_ref) + kd (dL/dt - dL_ref/dt))

where ``L_ref`` follows from Winter's joint angles ``theta_ref(phi)`` at the leg's own oscillator phase through
the same constant moment arms, and ``dL_ref/dt`` uses ``dtheta_ref/dphi * omega``. For a leg in stance the hip
reference is the angle that puts the trunk at its posture reference (Winter's trunk is upright): the hip error
becomes ``-(theta_trunk - theta_trunk_ref)`` and its rate ``-dtheta_trunk/dt`` (our choice: tracking the relative
hip angle leaves the whole body free to pitch about the stance foot, and the trunk fell within 0.7 s);
``nervous.tracking.stance: off`` tracks the swing leg only. With ``kp = kd = 0`` (the default) nothing of this
is evaluated and ``a_eff = a``.
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from .layout import (
    D_CONTACT,
    ND,
    NMUS_LEG,
    NTRACK,
    P_ANK_HI,
    P_ANK_LC,
    P_ANK_LK,
    P_ANK_LO,
    P_BJ,
    P_CPD,
    P_FMAX,
    P_KNEE_HI,
    P_KNEE_LC,
    P_KNEE_LK,
    P_KNEE_LO,
    P_KPE,
    P_L0,
    P_NEUTRAL,
    P_OMEGA,
    P_PE_EXP,
    P_R,
    P_SERVO_KD,
    P_SERVO_KP,
    P_SERVO_REF,
    P_THETA_REF,
    P_TRACK_DREF,
    P_TRACK_KD,
    P_TRACK_KP,
    P_TRACK_REF,
    P_TRACK_STANCE,
    P_VMAX,
    X_ACT,
    X_PHI,
    X_Q,
    X_QD,
)
from .vmath import vexp, vsin

JIT = dict(cache=True, nogil=True, fastmath={"contract"}, error_model="numpy")


@nb.njit(**JIT)
def _track_ref(phi, P, j):
    """Reference angle [rad] and rate [rad/s] of joint ``j`` (0 hip, 1 knee, 2 ankle) at phase ``phi`` (linear
    interpolation of the periodic table ``P_TRACK_REF`` of :mod:`.layout`)."""
    f = phi * (NTRACK / (2.0 * math.pi))
    k0 = int(math.floor(f))
    w = f - k0
    k0 = k0 % NTRACK
    k1 = (k0 + 1) % NTRACK
    th = (1.0 - w) * P[P_TRACK_REF + 3 * k0 + j] + w * P[P_TRACK_REF + 3 * k1 + j]
    dth = P[P_OMEGA] * ((1.0 - w) * P[P_TRACK_DREF + 3 * k0 + j] + w * P[P_TRACK_DREF + 3 * k1 + j])
    return th, dth


@nb.njit(**JIT)
def muscle_forces_ws(x, P, force, tau, W, D):
    """Tensions of all 18 muscles (eq. 1) and their joint torques, with scratch ``W`` (4, 54).

    On return ``W[0, :18]`` holds the tracking activation of each muscle (0 when tracking is off).

    Parameters
    ----------
    x : (NX,) state; P : (NP,) parameters
    force : (18,) out, N; right-leg muscles 0..8, left 9..17
    tau : (9,) generalised-force accumulator, N m (joint rows 3..8 are added to)
    W : (4, 54) scratch; the transcendental functions are evaluated lane-parallel (:mod:`.vmath`)
    D : (ND,) discrete state; only its contact flags are read, by the tracking term (stance hip)
    """
    ex = W[0]  # exp arguments: [0:18] force-length, [18:36] force-velocity, [36:54] passive elastic
    sn = W[2]  # sin arguments [0:18]; L [18:36]; dL/dt [36:54]
    for leg in range(2):
        jq = X_Q + 3 + 3 * leg
        jqd = X_QD + 3 + 3 * leg
        d0 = x[jq] - P[P_NEUTRAL]
        d1 = x[jq + 1] - P[P_NEUTRAL + 1]
        d2 = x[jq + 2] - P[P_NEUTRAL + 2]
        w0 = x[jqd]
        w1 = x[jqd + 1]
        w2 = x[jqd + 2]
        for m in range(NMUS_LEG):
            i = NMUS_LEG * leg + m
            r0 = P[P_R + 3 * m]
            r1 = P[P_R + 3 * m + 1]
            r2 = P[P_R + 3 * m + 2]
            lbar = P[P_L0 + m]
            L = lbar - (r0 * d0 + r1 * d1 + r2 * d2)  # constant moment arms (Sect. 2.2)
            Ld = -(r0 * w0 + r1 * w1 + r2 * w2)
            xi = L / lbar
            ex[i] = -1.112 * (xi - 1.0)  # k(xi), eq. 1
            sn[i] = 3.722 * (xi - 0.656)
            ex[18 + i] = -6.0 * (Ld / P[P_VMAX + m])  # h(eta) = 1 + tanh(3 eta) = 2 / (1 + exp(-6 eta))
            ex[36 + i] = P[P_PE_EXP + m] * (L - lbar)  # F_PE, eq. 1
            sn[18 + i] = L
            sn[36 + i] = Ld
    vexp(ex, W[1], 54)
    vsin(sn, W[3], 18)
    E = W[1]
    S = W[3]
    kp = P[P_TRACK_KP]
    kd = P[P_TRACK_KD]
    tracking = kp != 0.0 or kd != 0.0
    e0 = e1 = e2 = f0 = f1 = f2 = 0.0
    for leg in range(2):
        t0 = 0.0
        t1 = 0.0
        t2 = 0.0
        on = tracking and (D[D_CONTACT + leg] < 0.5 or P[P_TRACK_STANCE] > 0.5)
        if on:
            ph = x[X_PHI + leg]
            jq = X_Q + 3 + 3 * leg
            jqd = X_QD + 3 + 3 * leg
            if D[D_CONTACT + leg] > 0.5:  # stance: the hip muscles hold the trunk upright (Winter's trunk)
                e0 = -(x[X_Q + 2] - P[P_THETA_REF])
                f0 = -x[X_QD + 2]
            else:
                th, dth = _track_ref(ph, P, 0)
                e0 = x[jq] - th
                f0 = x[jqd] - dth
            th, dth = _track_ref(ph, P, 1)
            e1 = x[jq + 1] - th
            f1 = x[jqd + 1] - dth
            th, dth = _track_ref(ph, P, 2)
            e2 = x[jq + 2] - th
            f2 = x[jqd + 2] - dth
        for m in range(NMUS_LEG):
            i = NMUS_LEG * leg + m
            k = 0.32 + 0.71 * E[i] * S[i]
            h = 2.0 / (1.0 + E[18 + i])
            a = x[X_ACT + i]
            if on:  # L - L_ref = -sum_j r_mj (theta_j - theta_ref_j) (constant moment arms)
                r0 = P[P_R + 3 * m]
                r1 = P[P_R + 3 * m + 1]
                r2 = P[P_R + 3 * m + 2]
                tr = -kp * (r0 * e0 + r1 * e1 + r2 * e2) - kd * (r0 * f0 + r1 * f1 + r2 * f2)
                tr = tr if tr > 0.0 else 0.0
                a = a + tr
                a = a if a < 1.0 else 1.0
                a = a if a > 0.0 else 0.0
                W[0, i] = tr  # the exp arguments in W[0] are used up: it returns the tracking terms
            else:
                W[0, i] = 0.0
            F = P[P_FMAX + m] * k * h * a + P[P_CPD + m] * sn[36 + i] + P[P_KPE + m] * (E[36 + i] - 1.0)
            force[i] = F
            t0 += P[P_R + 3 * m] * F
            t1 += P[P_R + 3 * m + 1] * F
            t2 += P[P_R + 3 * m + 2] * F
        tau[3 + 3 * leg] += t0
        tau[4 + 3 * leg] += t1
        tau[5 + 3 * leg] += t2


@nb.njit(**JIT)
def muscle_forces(x, P, force, tau):
    """:func:`muscle_forces_ws` with its own scratch (convenience for tests and analysis)."""
    muscle_forces_ws(x, P, force, tau, np.empty((4, 54)), np.zeros(ND))


@nb.njit(**JIT)
def _limit(theta, omega, lo, hi, k, c):
    """Range-of-motion torque: a linear spring-damper acting only beyond [lo, hi] (Sect. 2.1).

    The torque is clipped so that it only pushes back towards the range (never pulls into the limit)."""
    if theta > hi:
        t = -k * (theta - hi) - c * omega
        return t if t < 0.0 else 0.0
    if theta < lo:
        t = -k * (theta - lo) - c * omega
        return t if t > 0.0 else 0.0
    return 0.0


@nb.njit(**JIT)
def limit_torques(theta, omega, lo, hi, k, c):
    """:func:`_limit` of each sample: ``theta``, ``omega`` (n,) [rad, rad/s] -> (n,) [N m] (for analysis)."""
    out = np.empty(theta.shape[0])
    for i in range(theta.shape[0]):
        out[i] = _limit(theta[i], omega[i], lo, hi, k, c)
    return out


@nb.njit(**JIT)
def joint_torques(x, P, tau):
    """Joint viscosity, knee/ankle limits and the (diagnostic, default-off) joint servo, added to ``tau``."""
    kp = P[P_SERVO_KP]
    kd = P[P_SERVO_KD]
    for leg in range(2):
        for j in range(3):
            i = 3 + 3 * leg + j
            th = x[X_Q + i]
            om = x[X_QD + i]
            t = -P[P_BJ + j] * om  # linear joint viscosity (Sect. 2.1)
            if j == 1:
                t += _limit(th, om, P[P_KNEE_LO], P[P_KNEE_HI], P[P_KNEE_LK], P[P_KNEE_LC])
            elif j == 2:
                t += _limit(th, om, P[P_ANK_LO], P[P_ANK_HI], P[P_ANK_LK], P[P_ANK_LC])
            if kp != 0.0 or kd != 0.0:
                t += kp * (P[P_SERVO_REF + 3 * leg + j] - th) - kd * om
            tau[i] += t

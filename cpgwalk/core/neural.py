"""Nervous system (paper Sect. 2.3): rhythm generator, pattern formation and posture control. numba.

* Rhythm generator, eq. 4: two phase oscillators with anti-phase coupling ``K_phi``.
* Pattern formation, eq. 5-6: five rectangular pulses of the leg's phase, weighted into 9 muscles.
* Posture control, eq. 8-9: PD on trunk pitch through IL and GM, P on COM velocity through TA and SO, each
  only for a standing leg (vertical GRF > 0). Its delay (eq. 10) and the phase resets (eq. 7) are applied by
  the integrator's end-of-step update (:mod:`cpgwalk.core.integrator`).
"""

from __future__ import annotations

import math

import numba as nb

from .layout import (
    M_GM,
    M_IL,
    M_SO,
    M_TA,
    NMUS_LEG,
    P_COM_ON,
    P_D_TR_GM,
    P_D_TR_IL,
    P_K_COM_SO,
    P_K_COM_TA,
    P_K_TR_GM,
    P_K_TR_IL,
    P_KPHI,
    P_MOV_ON,
    P_OMEGA,
    P_PSTART,
    P_PWIDTH,
    P_THETA_REF,
    P_TRUNK_ON,
    P_V_REF,
    P_W,
)

JIT = dict(cache=True, nogil=True, fastmath={"contract"}, error_model="numpy")
TWO_PI = 2.0 * math.pi


@nb.njit(**JIT)
def phase_rates(phi_r, phi_l, P):
    """Eq. 4: (dphi_right/dt, dphi_left/dt) in rad/s."""
    w = P[P_OMEGA]
    k = P[P_KPHI]
    return (w - k * math.sin(phi_r - phi_l - math.pi),
            w - k * math.sin(phi_l - phi_r - math.pi))


@nb.njit(**JIT)
def pulse(phi, start, width):
    """Eq. 5: 1 if ``start <= phi < start + width`` (mod 2 pi), else 0. ``phi``, ``start`` in [0, 2 pi)."""
    d = phi - start
    if d < 0.0:
        d += TWO_PI
    return 1.0 if d < width else 0.0


@nb.njit(**JIT)
def movement(phi, P, leg, mov):
    """Eq. 6: ``Mov_m = sum_i w_mi CPG_i(phi)`` for the 9 muscles of ``leg`` into ``mov`` (18)."""
    on = P[P_MOV_ON]
    for m in range(NMUS_LEG):
        mov[NMUS_LEG * leg + m] = 0.0
    if on == 0.0:
        return
    for i in range(5):
        if pulse(phi, P[P_PSTART + i], P[P_PWIDTH + i]) > 0.0:
            for m in range(NMUS_LEG):
                mov[NMUS_LEG * leg + m] += P[P_W + 5 * m + i]


@nb.njit(**JIT)
def posture(theta, dtheta, v_com, grf_y_r, grf_y_l, P, pos):
    """Eq. 8 + eq. 9, undelayed: ``Tru_m + COM_m`` for all 18 muscles into ``pos``.

    Parameters
    ----------
    theta, dtheta : trunk pitch [rad] and rate [rad/s]
    v_com : horizontal whole-body COM velocity [m/s]
    grf_y_r, grf_y_l : vertical GRF of each foot [N]; a leg is "standing" when its GRF > 0
    """
    for i in range(2 * NMUS_LEG):
        pos[i] = 0.0
    e_th = theta - P[P_THETA_REF]
    e_v = v_com - P[P_V_REF]
    for leg in range(2):
        g = grf_y_r if leg == 0 else grf_y_l
        if g > 0.0:
            base = NMUS_LEG * leg
            if P[P_TRUNK_ON] > 0.5:  # eq. 8
                pos[base + M_IL] += -P[P_K_TR_IL] * e_th - P[P_D_TR_IL] * dtheta
                pos[base + M_GM] += -P[P_K_TR_GM] * e_th - P[P_D_TR_GM] * dtheta
            if P[P_COM_ON] > 0.5:  # eq. 9
                pos[base + M_TA] += -P[P_K_COM_TA] * e_v
                pos[base + M_SO] += -P[P_K_COM_SO] * e_v

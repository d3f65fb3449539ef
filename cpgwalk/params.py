"""Compile a validated :class:`~cpgwalk.config.Config` into the flat parameter vector of the compiled core.

This is the only place where config fields are mapped to core indices (:mod:`cpgwalk.core.layout`). Derived
values (delays in steps, v_max in m/s, the passive exponent) are computed here, never stored in a config.
"""

from __future__ import annotations

import math

import numpy as np

from .config import MUSCLES, Config
from .core import layout as L


def reset_flags(mode: str) -> tuple[float, float]:
    """(reset at foot off, reset at foot contact) for a phase-reset mode (none | off | contact | both)."""
    return float(mode in ("off", "both")), float(mode in ("contact", "both"))


def delay_steps(seconds: float, dt: float) -> int:
    """A delay as a whole number of steps (validated by the config loader)."""
    return int(round(seconds / dt))


def build_params(cfg: Config) -> np.ndarray:
    """The (NP,) float64 parameter vector for ``cfg``."""
    P = np.zeros(L.NP)
    b = cfg.body
    s = b.segments
    dt = cfg.integrator.dt_s
    P[L.P_G] = b.gravity_m_s2
    P[L.P_DT] = dt
    P[L.P_M_HAT], P[L.P_I_HAT] = s.hat.mass_kg, s.hat.inertia_kgm2
    P[L.P_CHAT_X], P[L.P_CHAT_Y] = s.hat.com_x_m, s.hat.com_y_m
    P[L.P_M_TH], P[L.P_I_TH], P[L.P_L_TH], P[L.P_C_TH] = (s.thigh.mass_kg, s.thigh.inertia_kgm2,
                                                          s.thigh.length_m, s.thigh.com_m)
    P[L.P_M_SH], P[L.P_I_SH], P[L.P_L_SH], P[L.P_C_SH] = (s.shank.mass_kg, s.shank.inertia_kgm2,
                                                          s.shank.length_m, s.shank.com_m)
    P[L.P_M_FT], P[L.P_I_FT] = s.foot.mass_kg, s.foot.inertia_kgm2
    P[L.P_CFT_X], P[L.P_CFT_Y] = s.foot.com_x_m, s.foot.com_y_m
    c = b.contact
    for k, pt in enumerate((c.heel_m, c.heel_inner_m, c.toe_inner_m, c.toe_m)):
        P[L.P_PT_X + k], P[L.P_PT_Y + k] = pt
    P[L.P_KV], P[L.P_CV] = c.k_vertical_N_per_m, c.c_vertical_Ns_per_m
    P[L.P_KH], P[L.P_CH] = c.k_horizontal_N_per_m, c.c_horizontal_Ns_per_m
    P[L.P_MU] = c.friction_mu if math.isfinite(c.friction_mu) else 1e300
    g = cfg.scenario.ground
    P[L.P_SLOPE_X0] = g.slope_start_m
    P[L.P_SLOPE_TAN] = math.tan(math.radians(g.slope_deg))
    j = b.joints
    P[L.P_BJ:L.P_BJ + 3] = (j.viscosity_Nms_per_rad.hip, j.viscosity_Nms_per_rad.knee,
                            j.viscosity_Nms_per_rad.ankle)
    P[L.P_KNEE_LO], P[L.P_KNEE_HI] = j.knee_range_rad
    P[L.P_KNEE_LK], P[L.P_KNEE_LC] = j.knee_limit_stiffness_Nm_per_rad, j.knee_limit_damping_Nms_per_rad
    P[L.P_ANK_LO], P[L.P_ANK_HI] = j.ankle_range_rad
    P[L.P_ANK_LK], P[L.P_ANK_LC] = j.ankle_limit_stiffness_Nm_per_rad, j.ankle_limit_damping_Nms_per_rad
    P[L.P_NEUTRAL:L.P_NEUTRAL + 3] = (j.neutral_rad.hip, j.neutral_rad.knee, j.neutral_rad.ankle)
    mus = b.muscles
    for i, name in enumerate(MUSCLES):
        m = mus.get(name)
        lbar = m.l_opt_m if mus.length_model == "fibre" else m.l_mtu_neutral_m
        P[L.P_FMAX + i] = m.f_max_N
        P[L.P_L0 + i] = lbar
        P[L.P_VMAX + i] = m.v_max_lopt_per_s * m.l_opt_m
        P[L.P_CPD + i] = m.c_pd_Ns_per_m
        P[L.P_KPE + i] = m.k_pe_N
        P[L.P_PE_EXP + i] = 15.0 if mus.passive_length_unit == "m" else 15.0 / lbar
        P[L.P_R + 3 * i:L.P_R + 3 * i + 3] = m.moment_arm_m
    P[L.P_RHO] = mus.rho_rad_s
    nv = cfg.nervous
    P[L.P_OMEGA] = nv.omega_rad_s
    P[L.P_KPHI] = nv.k_phi  # the active phase-reset mode's K_phi (a number, or one entry of the per-mode mapping)
    P[L.P_PSTART:L.P_PSTART + 5] = nv.pulses.start_rad
    P[L.P_PWIDTH:L.P_PWIDTH + 5] = nv.pulses.width_rad
    for i, name in enumerate(MUSCLES):
        P[L.P_W + 5 * i:L.P_W + 5 * i + 5] = nv.weights[name]
    pr = nv.phase_reset
    P[L.P_PHI_OFF], P[L.P_PHI_CONTACT] = pr.phi_off_rad, pr.phi_contact_rad
    P[L.P_RESET_OFF], P[L.P_RESET_CONTACT] = reset_flags(pr.mode)
    P[L.P_N_TAC] = delay_steps(pr.tau_tactile_s, dt)
    P[L.P_TAC_MIN_SWING], P[L.P_TAC_MIN_STANCE] = pr.min_swing_s, pr.min_stance_s
    po = nv.posture
    P[L.P_THETA_REF], P[L.P_V_REF] = po.theta_trunk_ref_rad, po.v_com_ref_m_s
    P[L.P_K_TR_IL], P[L.P_K_TR_GM] = po.K_trunk_IL, po.K_trunk_GM
    P[L.P_D_TR_IL], P[L.P_D_TR_GM] = po.D_trunk_IL, po.D_trunk_GM
    P[L.P_K_COM_TA], P[L.P_K_COM_SO] = po.K_com_TA, po.K_com_SO
    P[L.P_N_POS] = delay_steps(po.delay_s, dt)
    P[L.P_TRUNK_ON] = float(po.trunk_enabled)
    P[L.P_COM_ON] = float(po.com_enabled)
    P[L.P_MOV_ON] = 1.0
    P[L.P_MUSCLE_ON] = 1.0
    P[L.P_CONTACT_ON] = 1.0
    sc = cfg.scenario
    P[L.P_PUSH_F] = sc.push.force_N
    P[L.P_PUSH_T0] = sc.push.start_s
    P[L.P_PUSH_T1] = sc.push.start_s + sc.push.duration_s
    P[L.P_MASS_DELTA], P[L.P_MASS_T] = sc.mass.delta_kg, sc.mass.time_s
    P[L.P_FALL_HIP_H], P[L.P_FALL_PITCH] = sc.fall.hip_height_m, sc.fall.pitch_rad
    tr = nv.tracking
    P[L.P_TRACK_KP], P[L.P_TRACK_KD] = tr.kp_per_m, tr.kd_s_per_m
    P[L.P_TRACK_STANCE] = 1.0 if tr.stance == "trunk" else 0.0
    su = tr.support
    P[L.P_SUP_DX], P[L.P_SUP_V] = su.damping_x_N_s_m, su.speed_m_s
    P[L.P_SUP_KY], P[L.P_SUP_DY], P[L.P_SUP_H] = su.stiffness_y_N_m, su.damping_y_N_s_m, su.height_m
    P[L.P_SUP_KTH], P[L.P_SUP_DTH] = su.stiffness_pitch_N_m_rad, su.damping_pitch_N_m_s_rad
    ref, dref = tracking_reference(tr.reference)
    P[L.P_TRACK_REF:L.P_TRACK_REF + 3 * L.NTRACK] = ref.ravel()
    P[L.P_TRACK_DREF:L.P_TRACK_DREF + 3 * L.NTRACK] = dref.ravel()
    return P


def tracking_reference(source: str = "appendixA") -> tuple[np.ndarray, np.ndarray]:
    """Winter's (hip, knee, ankle) cycle resampled at ``NTRACK`` phases ``2 pi k / NTRACK`` (Sect. 2.4).

    Returns
    -------
    (ref, dref) : (NTRACK, 3) angles [rad, Aoi signs] and their derivatives with respect to the phase [rad/rad]
        (periodic central differences; phase 0 = heel contact, 2 pi = one gait cycle).
    """
    from .reference import winter_cycle

    w = winter_cycle(source)
    pct = np.asarray(w["pct"], float)
    grid = np.arange(L.NTRACK) * (100.0 / L.NTRACK)
    ref = np.stack([np.interp(grid, pct, np.asarray(w[j], float)) for j in ("hip", "knee", "ankle")], axis=1)
    h = 2.0 * math.pi / L.NTRACK
    dref = (np.roll(ref, -1, axis=0) - np.roll(ref, 1, axis=0)) / (2.0 * h)
    return ref, dref


def total_mass(cfg: Config) -> float:
    """Body mass [kg] (without a scenario mass change)."""
    s = cfg.body.segments
    return s.hat.mass_kg + 2.0 * (s.thigh.mass_kg + s.shank.mass_kg + s.foot.mass_kg)

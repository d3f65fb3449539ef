"""Compile a validated :class:`~cpgwalk.config.Config` into the flat parameter vector of the compiled core, and
the registry of the 66 nervous-system parameters.

This is the only place where config fields are mapped to core indices (:mod:`cpgwalk.core.layout`). Derived
values (delays in steps, v_max in m/s, the passive exponent) are computed here, never stored in a config.

Parameter registry
------------------
:data:`NERVOUS_PARAMS` lists the 66 nervous-system parameters of the paper (Sect. 2.4, Appendix A) once, each as
a :class:`ParamInfo`: its name (the config key under ``nervous.``, list indices 0-based), kind, unit, allowed
range and periodicity (all from the field metadata of the config schema, :mod:`cpgwalk.config`), its index in
the kernel's parameter vector, and its paper value (:func:`paper_value`, read from ``configs/paper.yaml``, the
one copy of Appendix A). :func:`build_params` writes these entries by the registry; the Simulator's setters
(``set_weights``, ``set_posture_gains``), the tuner's parameter space (``optimize/space.py``), the env's action
tables and the experiments' paper K_phi (:func:`paper_k_phi`) are derived from it.
"""

from __future__ import annotations

import dataclasses
import functools
import math
import typing
from dataclasses import dataclass
from typing import Any

import numpy as np

from .config import MUSCLES, N_PULSES, RESET_MODES, Config, Nervous
from .core import layout as L


# ==================================================================================== parameter registry
@dataclass(frozen=True)
class ParamInfo:
    """One of the 66 nervous-system parameters (see the module docstring).

    Attributes
    ----------
    name : key under ``nervous.``, e.g. ``weights.SO[1]`` (the paper's w_SO,2), ``posture.K_com_TA``
    path : the same as keys, e.g. ``("weights", "SO", 1)``
    kind : group of parameters with the same meaning and unit (``K_phi``, ``pulse_start``, ``pulse_width``,
        ``weight``, ``reset_phase``, ``theta_ref``, ``v_ref``, ``K_trunk``, ``D_trunk``, ``K_com``)
    unit : SI unit ("" for the dimensionless weights)
    lo, hi, lo_open, hi_open : allowed range of the schema (None: unbounded)
    periodic : a phase (wrapped into [0, 2 pi))
    eq : equation of the paper (and appendix section)
    kernel : index into the kernel's parameter vector (``Simulator.P``)
    doc : meaning
    """

    name: str
    path: tuple[Any, ...]
    kind: str
    unit: str
    lo: float | None
    hi: float | None
    lo_open: bool
    hi_open: bool
    periodic: bool
    eq: str
    kernel: int
    doc: str

    def get(self, nervous: Nervous) -> float:
        """The value in a config's ``nervous`` section (K_phi: the active reset mode's)."""
        if self.kind == "K_phi":
            return nervous.k_phi
        node: Any = nervous
        for k in self.path:
            node = node[k] if isinstance(k, int) or isinstance(node, dict) else getattr(node, k)
        return float(node)

    @property
    def paper(self) -> float:
        """The paper's value (Appendix A, ``configs/paper.yaml``; K_phi: the paper's model, resets at both)."""
        return paper_value(self.name)


# kernel index of each scalar nervous-system parameter (the lists are laid out consecutively, see _catalogue)
_KERNEL: dict[tuple[str, ...], int] = {
    ("K_phi",): L.P_KPHI,
    ("phase_reset", "phi_off_rad"): L.P_PHI_OFF, ("phase_reset", "phi_contact_rad"): L.P_PHI_CONTACT,
    ("posture", "theta_trunk_ref_rad"): L.P_THETA_REF, ("posture", "v_com_ref_m_s"): L.P_V_REF,
    ("posture", "K_trunk_IL"): L.P_K_TR_IL, ("posture", "K_trunk_GM"): L.P_K_TR_GM,
    ("posture", "D_trunk_IL"): L.P_D_TR_IL, ("posture", "D_trunk_GM"): L.P_D_TR_GM,
    ("posture", "K_com_TA"): L.P_K_COM_TA, ("posture", "K_com_SO"): L.P_K_COM_SO,
}
_TUNED_POSTURE = ("theta_trunk_ref_rad", "v_com_ref_m_s", "K_trunk_IL", "K_trunk_GM", "D_trunk_IL", "D_trunk_GM",
                  "K_com_TA", "K_com_SO")
_TUNED_RESET = ("phi_off_rad", "phi_contact_rad")


def _field(cls: type, name: str) -> tuple[Any, dict]:
    f = {f.name: f for f in dataclasses.fields(cls)}[name]
    return typing.get_type_hints(cls)[name], dict(f.metadata)


def _info(name: str, path: tuple, meta: dict, kernel: int, item: bool = False) -> ParamInfo:
    if item:
        lo, hi, lo_open, hi_open = meta["item_range"]
    else:
        lo, hi, lo_open, hi_open = meta.get("lo"), meta.get("hi"), meta.get("lo_open", False), meta.get("hi_open",
                                                                                                          False)
    return ParamInfo(name=name, path=path, kind=meta["kind"], unit=meta.get("unit", ""),
                     lo=None if lo is None else float(lo), hi=None if hi is None else float(hi),
                     lo_open=bool(lo_open), hi_open=bool(hi_open), periodic=bool(meta.get("periodic", False)),
                     eq=meta.get("eq", ""), kernel=int(kernel), doc=meta.get("doc", ""))


def _catalogue() -> tuple[ParamInfo, ...]:
    from .config import PhaseReset, Posture, Pulses

    out = [_info("K_phi", ("K_phi",), _field(Nervous, "K_phi")[1], _KERNEL[("K_phi",)])]
    for key, base in (("start_rad", L.P_PSTART), ("width_rad", L.P_PWIDTH)):
        meta = _field(Pulses, key)[1]
        out += [_info(f"pulses.{key}[{i}]", ("pulses", key, i), meta, base + i, item=True) for i in range(N_PULSES)]
    meta = _field(Nervous, "weights")[1]
    out += [_info(f"weights.{m}[{i}]", ("weights", m, i), meta, L.P_W + N_PULSES * j + i, item=True)
            for j, m in enumerate(MUSCLES) for i in range(N_PULSES)]
    for section, cls, keys in (("phase_reset", PhaseReset, _TUNED_RESET), ("posture", Posture, _TUNED_POSTURE)):
        out += [_info(f"{section}.{k}", (section, k), _field(cls, k)[1], _KERNEL[(section, k)]) for k in keys]
    return tuple(out)


NERVOUS_PARAMS: tuple[ParamInfo, ...] = _catalogue()
"""The 66 nervous-system parameters in canonical order (K_phi, pulse starts, widths, weights, reset phases,
posture references and gains)."""
PARAM_BY_NAME: dict[str, ParamInfo] = {p.name: p for p in NERVOUS_PARAMS}
assert len(NERVOUS_PARAMS) == 66 and len(PARAM_BY_NAME) == 66


def params_of_kind(*kinds: str) -> tuple[ParamInfo, ...]:
    """The registry entries of the given kinds, in canonical order."""
    return tuple(p for p in NERVOUS_PARAMS if p.kind in kinds)


POSTURE_KERNEL: dict[str, int] = {p.path[1]: p.kernel for p in NERVOUS_PARAMS if p.path[0] == "posture"}
"""Posture parameter name (``K_trunk_IL``, ...) -> kernel index; the Simulator's posture setters use this."""
WEIGHTS_KERNEL: slice = slice(L.P_W, L.P_W + len(MUSCLES) * N_PULSES)
"""Kernel slice of the (9, 5) CPG weights w_mi, row-major [muscle (config.MUSCLES order), pulse]."""


@functools.lru_cache(maxsize=1)
def _paper_nervous() -> Nervous:
    from .config import load_config

    return load_config("paper").nervous


def paper_value(name: str) -> float:
    """The paper's (Appendix A) value of a registry parameter, from ``configs/paper.yaml``."""
    return PARAM_BY_NAME[name].get(_paper_nervous())


def paper_k_phi() -> dict[str, float]:
    """The paper's K_phi per phase-reset mode (App. A.1; ``none`` is our choice, see ``configs/paper.yaml``)."""
    return {m: _paper_nervous().k_phi_for(m) for m in RESET_MODES}


def paper_nonzero_weights() -> tuple[str, ...]:
    """Names of the weights w_mi the paper leaves non-zero (App. A.1: 12), pulse by pulse in muscle order."""
    w = [p for p in params_of_kind("weight") if p.paper > 0]
    return tuple(p.name for p in sorted(w, key=lambda p: (p.path[2], MUSCLES.index(p.path[1]))))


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
    for p in NERVOUS_PARAMS:  # K_phi of the active reset mode, pulses, weights, reset phases, posture (eq. 4-9)
        P[p.kernel] = p.get(nv)
    pr = nv.phase_reset
    P[L.P_RESET_OFF], P[L.P_RESET_CONTACT] = reset_flags(pr.mode)
    P[L.P_N_TAC] = delay_steps(pr.tau_tactile_s, dt)
    P[L.P_TAC_MIN_SWING], P[L.P_TAC_MIN_STANCE] = pr.min_swing_s, pr.min_stance_s
    po = nv.posture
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

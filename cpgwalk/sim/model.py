"""Named reads of the compiled model: what clients (env, plots, viewer, renderer, experiments, benchmarks) ask of
the kernel's state and parameter vectors, by name instead of by index.

Only :mod:`cpgwalk.core`, :mod:`cpgwalk.sim` and :mod:`cpgwalk.params` read :mod:`cpgwalk.core.layout` (an
import-linter contract in ``pyproject.toml``). A client holds a parameter vector ``P`` (``Simulator.P``) or a
:class:`~cpgwalk.sim.state.SimState` as an opaque value and passes it to the functions here.

Names
-----
``LEG_NAMES`` ("right", "left"), ``N_Q`` generalised coordinates, ``N_MUSCLES`` muscles (both legs; column
``N_MUSCLES_LEG * leg + config.MUSCLES.index(name)``), ``EVENT_KINDS`` and the event codes ``EV_CONTACT``,
``EV_OFF`` (column 2 of an event row, see :class:`~cpgwalk.sim.trajectory.Trajectory`), ``RECORD_COLUMNS`` (the
width of one recorded sample, for size checks before a run).

State slices
------------
``X_SLICES`` name the parts of the continuous state ``SimState.x`` (``q``, ``qd``, ``phi``, ``act``), ``D_SLICES``
those of the derived state ``SimState.D`` (``t``, ``contact``, ``com``, ``grf``). ``x_index(name)`` and
``d_index(name)`` give the same as index arrays, for gathers (the env's observation).
"""

from __future__ import annotations

import numpy as np

from ..core import layout as L
from ..core.contact import ground_height as _ground_height
from ..core.dynamics import link_frames as _link_frames
from ..core.muscles import limit_torques as _limit_torques

LEG_NAMES: tuple[str, ...] = L.LEG_NAMES
N_Q: int = L.NQ
N_MUSCLES: int = L.NMUS
N_MUSCLES_LEG: int = L.NMUS_LEG
EVENT_KINDS: tuple[str, ...] = L.EV_NAMES
EV_CONTACT: int = L.EV_CONTACT
EV_OFF: int = L.EV_OFF
RECORD_COLUMNS: int = L.NREC

X_SLICES: dict[str, slice] = {
    "q": slice(L.X_Q, L.X_Q + L.NQ), "qd": slice(L.X_QD, L.X_QD + L.NQ), "phi": slice(L.X_PHI, L.X_PHI + 2),
    "act": slice(L.X_ACT, L.X_ACT + L.NMUS),
}
D_SLICES: dict[str, slice] = {
    "t": slice(L.D_T, L.D_T + 1), "contact": slice(L.D_CONTACT, L.D_CONTACT + 2),
    "com": slice(L.D_COM, L.D_COM + 4), "grf": slice(L.D_GRF, L.D_GRF + 4),
}

FALL_CHECK_OFF = (-1.0e9, 1.0e9)
"""(hip height [m], |trunk pitch| [rad]) thresholds that never fire: the fall check switched off."""


def x_index(name: str) -> np.ndarray:
    """Indices into ``SimState.x`` of the part ``name`` (see ``X_SLICES``)."""
    s = X_SLICES[name]
    return np.arange(s.start, s.stop, dtype=np.intp)


def d_index(name: str) -> np.ndarray:
    """Indices into ``SimState.D`` of the part ``name`` (see ``D_SLICES``)."""
    s = D_SLICES[name]
    return np.arange(s.start, s.stop, dtype=np.intp)


def ground_height(x_m: float, P: np.ndarray) -> float:
    """Ground height [m] at horizontal position ``x_m`` (flat, then the configured slope)."""
    return float(_ground_height(float(x_m), P))


LANDMARKS = ("hip", "knee", "ankle", "heel", "heel_inner", "toe_inner", "toe", "thigh_com", "shank_com",
             "foot_com", "hat_com", "hat_top")
"""Names of the first 12 rows of :func:`landmarks`, in the kernel's order."""


def landmarks(q: np.ndarray, P: np.ndarray) -> np.ndarray:
    """(2, 13, 2) body landmarks [m] of posture ``q`` (9,): [leg, landmark, (x, y)] (:data:`LANDMARKS` order;
    the 13th row is kernel scratch)."""
    out = np.zeros((2, 13, 2))
    _link_frames(np.ascontiguousarray(q, dtype=float), P, out)
    return out


def knee_limit_torque(theta: np.ndarray, omega: np.ndarray, P: np.ndarray) -> np.ndarray:
    """The knee's range-of-motion torque [N m] at knee angles ``theta`` [rad] and rates ``omega`` [rad/s] (both
    (n,)), by the kernel's own law (Sect. 2.1: a spring-damper beyond the range that only pushes back into it)."""
    th = np.ascontiguousarray(theta, dtype=float)
    om = np.ascontiguousarray(omega, dtype=float)
    if th.shape != om.shape or th.ndim != 1:
        raise ValueError(f"theta and omega must be (n,) arrays of one shape, got {th.shape} and {om.shape}")
    return _limit_torques(th, om, P[L.P_KNEE_LO], P[L.P_KNEE_HI], P[L.P_KNEE_LK], P[L.P_KNEE_LC])


def body_weight_N(P: np.ndarray) -> float:
    """Body weight [N]: (HAT + 2 x (thigh + shank + foot)) mass times gravity."""
    m = P[L.P_M_HAT] + 2.0 * (P[L.P_M_TH] + P[L.P_M_SH] + P[L.P_M_FT])
    return float(m * P[L.P_G])


def posture_reference(P: np.ndarray) -> tuple[float, float]:
    """(trunk pitch reference [rad] (eq. 8), COM speed reference [m/s] (eq. 9)) in use."""
    return float(P[L.P_THETA_REF]), float(P[L.P_V_REF])


def slope_start_m(P: np.ndarray) -> float:
    """Horizontal position [m] where the ground changes to the configured slope."""
    return float(P[L.P_SLOPE_X0])


def set_fall_check(P: np.ndarray, on: bool, config_thresholds: tuple[float, float]) -> None:
    """Switch the fall criterion of ``P`` on (``config_thresholds``: hip height [m], pitch [rad]) or off."""
    hip, pitch = config_thresholds if on else FALL_CHECK_OFF
    P[L.P_FALL_HIP_H] = hip
    P[L.P_FALL_PITCH] = pitch

"""Initial states near steady walking, built from Winter's joint angles at right heel contact."""

from __future__ import annotations

import math

import numpy as np

from ..config import Config
from ..core import layout as L
from ..core.dynamics import com_state, foot_points
from ..core.neural import movement
from ..reference import winter_cycle

INITIAL_PENETRATION_M = 1.0e-3


def winter_heel_contact(cfg: Config, P: np.ndarray) -> np.ndarray:
    """Continuous state ``x`` (NX,) at right heel contact of Winter's Appendix A trial.

    * Joint angles: Winter App. A (``aoi_*`` columns, Aoi's signs) at 0 % of the cycle for the right leg and
      at 50 % for the left leg, clipped into the knee and ankle ranges of motion.
    * Joint rates: the periodic central difference of the same curves, for a gait cycle of
      ``2 pi / omega`` (1.0 s with the paper's omega).
    * Trunk pitch: ``scenario.initial_trunk_pitch_rad`` (default -0.012 rad, the paper's reference pitch, so
      that tuning the posture reference does not move the initial state); trunk rate 0.
    * Hip height such that the right heel just touches the ground (zero penetration). The left (trailing) ankle
      angle is then adjusted within its range so that the left toe also just touches (double support at
      heel contact); if it cannot reach, the angle closest to touching is used and the whole body is raised so
      that no point penetrates. Finally the body is lowered by ``INITIAL_PENETRATION_M`` (1 mm) so both feet
      start in contact (GRF > 0): the first left-foot event is then its foot-off, not a spurious touchdown
      that would phase-reset the trailing leg to phi_contact.
    * Forward velocity: the hip velocity is chosen so that the whole-body COM moves forward at
      ``scenario.initial_speed_m_s`` (1.4 m/s, Sect. 3.1); vertical 0.
    * Oscillators: phi_right = 0 (heel contact, App. A.1), phi_left = pi.
    * Activations: the movement command at these phases (clipped to [0, 1]), with zero rate.
    """
    ref = winter_cycle()
    cycle = 2.0 * math.pi / cfg.nervous.omega_rad_s
    x = np.zeros(L.NX)
    angles = np.stack([ref["hip"], ref["knee"], ref["ankle"]], axis=1)[:-1]  # drop the duplicate 100 %
    n = angles.shape[0]
    rates = (np.roll(angles, -1, axis=0) - np.roll(angles, 1, axis=0)) / (2.0 * cycle / n)
    j = cfg.body.joints
    lo = np.array([-np.inf, j.knee_range_rad[0], j.ankle_range_rad[0]])
    hi = np.array([np.inf, j.knee_range_rad[1], j.ankle_range_rad[1]])
    for leg, idx in ((0, 0), (1, n // 2)):
        x[L.X_Q + 3 + 3 * leg:L.X_Q + 6 + 3 * leg] = np.clip(angles[idx], lo, hi)
        x[L.X_QD + 3 + 3 * leg:L.X_QD + 6 + 3 * leg] = rates[idx]
    x[L.X_Q + 2] = cfg.scenario.initial_trunk_pitch_rad
    pts = np.zeros((2 * L.NPT, 4))
    heel, toe = 0, L.NPT - 1
    left = L.NPT  # first sole point of the left foot
    ankle_l = L.X_Q + 8

    def toe_gap(a: float) -> float:
        x[ankle_l] = a
        foot_points(x, P, pts)
        return pts[left + toe, 1] - pts[heel, 1]  # left toe height above the right heel

    grid = np.linspace(lo[2], hi[2], 301)
    gaps = np.array([toe_gap(a) for a in grid])
    sign = np.nonzero(np.diff(np.sign(gaps)))[0]
    if len(sign):
        from scipy.optimize import brentq
        a0 = float(grid[sign[0]])
        x[ankle_l] = brentq(toe_gap, a0, float(grid[sign[0] + 1]), xtol=1e-12)
    else:
        x[ankle_l] = float(grid[np.argmin(np.abs(gaps))])
    foot_points(x, P, pts)
    x[L.X_Q + 1] = -pts[heel, 1]
    foot_points(x, P, pts)
    x[L.X_Q + 1] -= min(0.0, pts[:, 1].min())  # nothing below the ground
    x[L.X_Q + 1] -= INITIAL_PENETRATION_M  # both feet start loaded, so neither logs a spurious touchdown
    com = np.zeros(4)
    com_state(x, P, 0.0, com)
    x[L.X_QD + 0] = cfg.scenario.initial_speed_m_s - com[2]
    x[L.X_PHI] = 0.0
    x[L.X_PHI + 1] = math.pi
    mov = np.zeros(L.NMUS)
    movement(0.0, P, 0, mov)
    movement(math.pi, P, 1, mov)
    x[L.X_ACT:L.X_ACT + L.NMUS] = np.clip(mov, 0.0, 1.0)
    return x

"""Initial states near steady walking, built from Winter's joint angles at right heel contact."""

from __future__ import annotations

import math

import numpy as np

from ..config import Config
from ..core import layout as L
from ..core.dynamics import foot_points
from ..core.neural import movement
from ..reference import winter_cycle


def winter_heel_contact(cfg: Config, P: np.ndarray) -> np.ndarray:
    """Continuous state ``x`` (NX,) at right heel contact of Winter's Appendix A trial.

    * Joint angles: Winter App. A (``aoi_*`` columns, Aoi's signs) at 0 % of the cycle for the right leg and
      at 50 % for the left leg, clipped into the knee and ankle ranges of motion.
    * Joint rates: the periodic central difference of the same curves, for a gait cycle of
      ``2 pi / omega`` (1.0 s with the paper's omega).
    * Trunk pitch: the posture reference ``theta_trunk_ref``; trunk rate 0.
    * Hip velocity: ``scenario.initial_speed_m_s`` forward, 0 vertical; hip height such that the lowest sole
      point just touches the ground.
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
    x[L.X_Q + 2] = cfg.nervous.posture.theta_trunk_ref_rad
    x[L.X_QD + 0] = cfg.scenario.initial_speed_m_s
    pts = np.zeros((2 * L.NPT, 4))
    foot_points(x, P, pts)
    x[L.X_Q + 1] = -pts[:, 1].min()
    x[L.X_PHI] = 0.0
    x[L.X_PHI + 1] = math.pi
    mov = np.zeros(L.NMUS)
    movement(0.0, P, 0, mov)
    movement(math.pi, P, 1, mov)
    x[L.X_ACT:L.X_ACT + L.NMUS] = np.clip(mov, 0.0, 1.0)
    return x

"""Static optimisation: the least muscle effort that produces given joint moments (an analysis of eq. 1).

At one posture and joint rate, the tension of muscle ``m`` (eq. 1) is affine in its activation,
``F_m = G_m a_m + F0_m`` with ``G_m = Fmax_m k(xi_m) h(eta_m)`` and the passive part ``F0_m = c_PD dL/dt + F_PE``,
and its torque about joint ``j`` is ``r_mj F_m`` (constant moment arms, Sect. 2.2). So the activations that give
a leg's net muscle moments ``M`` (3,) solve the linear system ``sum_m r_mj G_m a_m = M_j - sum_m r_mj F0_m`` with
``0 <= a_m <= 1``. Of all such activations, :func:`static_optimization` finds the one with the least
``sum_m a_m^2`` (the effort measure of :func:`cpgwalk.measures.summarize`, ``mean_activation_sq``), sample by
sample: the static optimisation of musculoskeletal biomechanics (e.g. Anderson & Pandy 2001, J. Biomech.
34:153-161, with the same squared-activation cost). It ignores the activation filter of eq. 2, so it is a lower
bound: any activation history that produces the same moments at the same kinematics costs at least as much.

``G`` and ``F0`` are read from the compiled kernel itself (:func:`muscle_force_map` calls the core's eq. 1 with the
activations at 0 and at 1), and the joints' own torques (viscosity and range-of-motion limits, Sect. 2.1) from
the core's joint law (:func:`joint_passive_torques`), so nothing of the model is written twice here.
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import lsq_linear

from ..core import layout as L
from ..core.muscles import joint_torques, muscle_forces

__all__ = ["moment_arms", "muscle_force_map", "joint_passive_torques", "static_optimization", "winter_demand",
           "winter_effort_floor", "trajectory_effort_floor"]


def _check_P(P: np.ndarray) -> np.ndarray:
    """``P`` as a float copy, or one clear error if it is not the model's parameter vector."""
    P = np.array(P, dtype=float)
    if P.shape != (L.NP,):
        raise ValueError(f"P must be the model's parameter vector of shape ({L.NP},) (Simulator.P), got {P.shape}")
    return P


def _passive_params(P: np.ndarray) -> np.ndarray:
    """A copy of ``P`` with the Sect. 2.4 tracking scaffold and the diagnostic joint servo off (their terms are
    not part of eq. 1 or of the joints' law)."""
    P = _check_P(P)
    P[L.P_TRACK_KP] = P[L.P_TRACK_KD] = 0.0
    P[L.P_SERVO_KP] = P[L.P_SERVO_KD] = 0.0
    return P


def _check_q(q: np.ndarray, qd: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    q = np.atleast_2d(np.asarray(q, dtype=float))
    qd = np.atleast_2d(np.asarray(qd, dtype=float))
    if q.shape != qd.shape or q.shape[1] != L.NQ:
        raise ValueError(f"q and qd must both have shape (n, {L.NQ}), got {q.shape} and {qd.shape}")
    return q, qd


def moment_arms(P: np.ndarray) -> np.ndarray:
    """(9, 3) constant moment arms ``r_mj`` [m] of one leg's muscles (rows in ``config.MUSCLES`` order; columns
    hip, knee, ankle; ``r > 0``: the muscle's tension increases the joint angle)."""
    return _check_P(P)[L.P_R:L.P_R + 3 * L.NMUS_LEG].reshape(L.NMUS_LEG, 3).copy()


def muscle_force_map(P: np.ndarray, q: np.ndarray, qd: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The affine map from activation to tension of all 18 muscles at each posture: ``F = gain * a + passive``.

    Parameters
    ----------
    P : (NP,) parameter vector (``Simulator.P``); tracking and the joint servo are ignored
    q, qd : (n, 9) generalised coordinates [m, rad] and rates (:class:`~cpgwalk.sim.trajectory.Trajectory`
        columns); only the six joint angles and rates matter

    Returns
    -------
    (gain, passive) : (n, 18) each, N per unit activation and N (right-leg muscles 0..8, left 9..17)
    """
    q, qd = _check_q(q, qd)
    Pp = _passive_params(P)
    n = len(q)
    gain, passive = np.empty((n, L.NMUS)), np.empty((n, L.NMUS))
    x = np.zeros(L.NX)
    f0, f1, tau = np.empty(L.NMUS), np.empty(L.NMUS), np.zeros(L.NQ)
    for i in range(n):
        x[L.X_Q:L.X_Q + L.NQ] = q[i]
        x[L.X_QD:L.X_QD + L.NQ] = qd[i]
        x[L.X_ACT:L.X_ACT + L.NMUS] = 0.0
        muscle_forces(x, Pp, f0, tau)
        x[L.X_ACT:L.X_ACT + L.NMUS] = 1.0
        muscle_forces(x, Pp, f1, tau)
        passive[i] = f0
        gain[i] = f1 - f0
    return gain, passive


def joint_passive_torques(P: np.ndarray, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
    """(n, 6) torques [N m] of the joints' own viscosity and range-of-motion limits (Sect. 2.1) on the joint
    coordinates (right hip, knee, ankle, then left), as the kernel applies them."""
    q, qd = _check_q(q, qd)
    Pp = _passive_params(P)
    out = np.empty((len(q), 6))
    x = np.zeros(L.NX)
    tau = np.zeros(L.NQ)
    for i in range(len(q)):
        x[L.X_Q:L.X_Q + L.NQ] = q[i]
        x[L.X_QD:L.X_QD + L.NQ] = qd[i]
        tau[:] = 0.0
        joint_torques(x, Pp, tau)
        out[i] = tau[3:9]
    return out


def static_optimization(gain: np.ndarray, passive: np.ndarray, arms: np.ndarray, moments: np.ndarray,
                        moment_weight: float = 1.0e4) -> tuple[np.ndarray, np.ndarray]:
    """Least ``sum_m a_m^2`` with ``0 <= a <= 1`` that gives one leg's net muscle moments, sample by sample.

    Solved as the bounded least-squares problem ``min ||a||^2 + w ||R^T (G a + F0) - M||^2`` (``w`` =
    ``moment_weight`` per N^2 m^2; :func:`scipy.optimize.lsq_linear`). Where the moments are within reach the
    moment residual is a small fraction of a N m (it shrinks as ``1 / w``); where they are not (a muscle would
    need ``a > 1``), the residual says by how much the leg falls short.

    Parameters
    ----------
    gain, passive : (n, 9) one leg's ``G`` [N] and ``F0`` [N] (:func:`muscle_force_map`)
    arms : (9, 3) moment arms [m] (:func:`moment_arms`)
    moments : (n, 3) net muscle moments [N m] to produce about hip, knee, ankle (joint-coordinate signs)
    moment_weight : float
        ``w`` [1 / (N m)^2], > 0

    Returns
    -------
    (a, residual) : (n, 9) activations and (n, 3) moment residuals ``produced - wanted`` [N m]
    """
    gain = np.atleast_2d(np.asarray(gain, dtype=float))
    passive = np.atleast_2d(np.asarray(passive, dtype=float))
    moments = np.atleast_2d(np.asarray(moments, dtype=float))
    arms = np.asarray(arms, dtype=float)
    nm = arms.shape[0]
    if (arms.shape != (nm, 3) or gain.shape[1] != nm or passive.shape != gain.shape
            or moments.shape != (len(gain), 3)):
        raise ValueError(f"shapes: gain and passive (n, {nm}), arms ({nm}, 3), moments (n, 3); got gain "
                         f"{gain.shape}, passive {passive.shape}, arms {arms.shape}, moments {moments.shape}")
    if not (np.isfinite(moment_weight) and moment_weight > 0.0):
        raise ValueError(f"moment_weight must be a positive number, got {moment_weight!r}")
    sw = np.sqrt(moment_weight)
    eye = np.eye(nm)
    a = np.empty_like(gain)
    res = np.empty_like(moments)
    for i in range(len(gain)):
        A = arms.T * gain[i]  # (3, nm): torque per unit activation
        b = moments[i] - arms.T @ passive[i]
        sol = lsq_linear(np.vstack([sw * A, eye]), np.concatenate([sw * b, np.zeros(nm)]), bounds=(0.0, 1.0),
                         method="bvls", tol=1e-12)
        a[i] = sol.x
        res[i] = A @ sol.x - b
    return a, res


def winter_demand(P: np.ndarray, n: int = 100, source: str = "appendixA") -> dict[str, np.ndarray]:
    """Winter's App. A walking cycle as this body would have to walk it: postures, rates and net joint moments.

    The right leg takes Winter's joint angles (``source``: App. A, or the 1991 normative means) at ``n`` equal
    steps of the cycle, the left leg the same half a cycle later. Where Winter's knee or ankle lies outside the
    paper's range (Sect. 2.1; Winter's knee extends to +0.05 rad, beyond the -0.1 rad stop, at 0-4 %, 37-42 % and
    92-100 % of App. A's cycle) it is clipped to the range (``clipped``: the share of samples), so that no stop
    torque enters the demand; the rates are periodic central differences over
    Winter's App. A cycle time (0.987 s, heel contact frame 28 to frame 97). The net moments are Table A.5's
    (:func:`cpgwalk.reference.winter_moments`, linearly interpolated between its nodes) scaled to this body by
    mass times leg length, ``(m L) / (m_W L_W)`` (our choice: the usual dimensionless moment ``M / (m g L)``
    kept equal; ``L`` thigh plus shank, :func:`cpgwalk.reference.winter_leg_length_m` for Winter's subject).

    Returns
    -------
    dict with ``pct`` (n,), ``q``, ``qd`` (n, 9) [rad, rad/s], ``moments`` (n, 3) net right-leg moments [N m],
    ``scale`` (the factor applied to Winter's moments), ``cycle_s``, ``clipped``
    """
    from ..reference import WINTER_APPENDIX_A_MASS_KG, winter_cycle, winter_leg_length_m, winter_moments

    if not (isinstance(n, int) and n >= 8):
        raise ValueError(f"n must be an integer >= 8, got {n!r}")
    if source not in ("appendixA", "normative"):
        raise ValueError(f"source must be 'appendixA' or 'normative', got {source!r}")
    P = _check_P(P)
    cycle_s = (97 - 28) / 69.9  # App. A: right heel contact at frames 28 and 97, 69.9 frames/s
    w = winter_cycle(source)
    pct = np.arange(n) * (100.0 / n)
    ang = np.stack([np.interp(pct, w["pct"], w[j]) for j in ("hip", "knee", "ankle")], axis=1)
    clipped = ang.copy()
    clipped[:, 1] = np.clip(ang[:, 1], P[L.P_KNEE_LO], P[L.P_KNEE_HI])
    clipped[:, 2] = np.clip(ang[:, 2], P[L.P_ANK_LO], P[L.P_ANK_HI])
    raw, ang = ang, clipped
    h = cycle_s / n
    rate = (np.roll(ang, -1, axis=0) - np.roll(ang, 1, axis=0)) / (2.0 * h)
    half = n // 2
    q, qd = np.zeros((n, L.NQ)), np.zeros((n, L.NQ))
    q[:, 3:6], qd[:, 3:6] = ang, rate
    q[:, 6:9], qd[:, 6:9] = np.roll(ang, -half, axis=0), np.roll(rate, -half, axis=0)
    mass = (P[L.P_M_HAT] + 2.0 * (P[L.P_M_TH] + P[L.P_M_SH] + P[L.P_M_FT]))
    scale = (mass * (P[L.P_L_TH] + P[L.P_L_SH])) / (WINTER_APPENDIX_A_MASS_KG * winter_leg_length_m())
    m = winter_moments()
    mom = np.stack([np.interp(pct, m["pct"], m[j]) for j in ("hip", "knee", "ankle")], axis=1) * scale
    return {"pct": pct, "q": q, "qd": qd, "moments": mom, "scale": float(scale), "cycle_s": cycle_s,
            "clipped": float(np.any(clipped != raw, axis=1).mean())}


def winter_effort_floor(P: np.ndarray, n: int = 100, source: str = "appendixA") -> dict[str, np.ndarray]:
    """The least effort with which this body's right leg produces Winter's net joint moments at Winter's
    kinematics (:func:`winter_demand`), sample by sample.

    The muscles supply the net moment less the joints' own torques (viscosity and limits, Sect. 2.1, at Winter's
    angles and rates): ``R^T F = M_net - tau_joint``.

    Returns
    -------
    dict with :func:`winter_demand`'s entries and ``a`` (n, 9) activations, ``residual`` (n, 3) [N m],
    ``joint_torque`` (n, 3) [N m] the joints' own torques, ``effort_leg`` (n,) ``sum_m a_m^2`` of the right leg,
    ``effort`` the cycle mean over both legs (2 x the leg's mean: the left leg walks the same cycle), comparable to
    ``mean_activation_sq``
    """
    d = winter_demand(P, n, source)
    gain, passive = muscle_force_map(P, d["q"], d["qd"])
    tj = joint_passive_torques(P, d["q"], d["qd"])[:, :3]
    a, res = static_optimization(gain[:, :L.NMUS_LEG], passive[:, :L.NMUS_LEG], moment_arms(P), d["moments"] - tj)
    leg = (a ** 2).sum(axis=1)
    return {**d, "a": a, "residual": res, "joint_torque": tj, "effort_leg": leg, "effort": float(2.0 * leg.mean())}


def trajectory_effort_floor(P: np.ndarray, q: np.ndarray, qd: np.ndarray, force: np.ndarray,
                            ) -> dict[str, np.ndarray]:
    """The least effort that produces a recorded gait's own net muscle moments at its own kinematics.

    Parameters
    ----------
    P : (NP,) parameter vector the gait ran with
    q, qd : (n, 9) recorded coordinates and rates; force : (n, 18) recorded tensions [N]
        (:class:`~cpgwalk.sim.trajectory.Trajectory` ``q``, ``qd``, ``force``)

    Returns
    -------
    dict with ``moments`` (n, 6) the gait's net muscle moments ``R^T F`` [N m] (right hip, knee, ankle, then
    left), ``a`` (n, 18) the least-effort activations, ``residual`` (n, 6) [N m], ``effort`` (n,) their
    ``sum_m a_m^2`` over the 18 muscles
    """
    q, qd = _check_q(q, qd)
    force = np.atleast_2d(np.asarray(force, dtype=float))
    if force.shape != (len(q), L.NMUS):
        raise ValueError(f"force must have shape ({len(q)}, {L.NMUS}), got {force.shape}")
    arms = moment_arms(P)
    gain, passive = muscle_force_map(P, q, qd)
    nl = L.NMUS_LEG
    mom = np.concatenate([force[:, :nl] @ arms, force[:, nl:] @ arms], axis=1)
    parts = [static_optimization(gain[:, k * nl:(k + 1) * nl], passive[:, k * nl:(k + 1) * nl], arms,
                                 mom[:, 3 * k:3 * k + 3]) for k in range(2)]
    a = np.concatenate([parts[0][0], parts[1][0]], axis=1)
    res = np.concatenate([parts[0][1], parts[1][1]], axis=1)
    return {"moments": mom, "a": a, "residual": res, "effort": (a ** 2).sum(axis=1)}

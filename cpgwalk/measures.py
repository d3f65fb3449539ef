"""Gait measures of a trajectory, as named terms (used by the CLI summary, the env, the tuner and the
experiments).

Definitions
-----------
* time walked: from the start of the trajectory to its end (a fall or divergence ends it).
* distance: forward displacement of the whole-body COM over the trajectory [m].
* heel contact / foot off: the core's gait events (the foot's vertical GRF becoming positive / zero), the same
  events that trigger phase resetting. They are debounced once, in the core, by the config's
  ``nervous.phase_reset.min_swing_s`` / ``min_stance_s`` (a contact is an event only after the foot was off the
  ground that long, a foot-off only after it was on the ground that long); the measures take them as they are.
* gait cycle: time between successive heel contacts of the same foot, both feet pooled [s].
* stance fraction: for each cycle, the time until its foot-off, divided by the cycle.

:func:`gait_summary` is the one gait summary (the run summary :func:`summarize`, the env's
``gait_measures`` and its ``info`` are built from it); :func:`gait_cycles` gives the cycles it averages.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from .sim import model as L
from .sim.trajectory import Trajectory

if TYPE_CHECKING:
    from .config import Config


def steps(traj: Trajectory, leg: int) -> tuple[np.ndarray, np.ndarray]:
    """(heel-contact times, foot-off times) [s] of one foot (0 right, 1 left): the core's gait events."""
    e = traj.events
    if len(e) == 0:
        return np.zeros(0), np.zeros(0)
    mine = e[:, 1] == leg
    return e[mine & (e[:, 2] == L.EV_CONTACT), 0].copy(), e[mine & (e[:, 2] == L.EV_OFF), 0].copy()


def gait_cycles(traj: Trajectory, t_from: float = 0.0) -> dict[str, np.ndarray]:
    """Per-cycle durations and stance fractions of both feet for cycles starting at or after ``t_from``."""
    cyc, stance = [], []
    for leg in (0, 1):
        c, o = steps(traj, leg)
        for a, b in zip(c[:-1], c[1:], strict=True):
            if a < t_from:
                continue
            cyc.append(b - a)
            off = o[(o > a) & (o < b)]
            if len(off):
                stance.append((off[0] - a) / (b - a))
    return {"cycle_s": np.asarray(cyc), "stance_fraction": np.asarray(stance)}


def step_times(traj: Trajectory, t_from: float = -math.inf) -> dict[str, float]:
    """Mean step time of each leg from ``t_from`` [s] on, and their asymmetry (session 19's measure).

    A leg's step time is the time from the other leg's heel contact to its own (contacts from the core's event
    log, :func:`steps`). ``step_asymmetry`` is ``|T_R - T_L| / mean(T_R, T_L)``, a common gait symmetry index
    (e.g. Patterson et al. 2010): 0 for a symmetric gait, 0.07 when one leg's steps are 7 % longer.

    Returns
    -------
    dict
        ``step_right_s``, ``step_left_s`` [s] and ``step_asymmetry`` [-] (NaN where a leg has no step).
    """
    c = [np.asarray(steps(traj, leg)[0]) for leg in (0, 1)]
    c = [x[x >= t_from] for x in c]
    times = sorted([(float(t), 0) for t in c[0]] + [(float(t), 1) for t in c[1]])
    step: dict[int, list[float]] = {0: [], 1: []}
    for (t0, l0), (t1, l1) in zip(times[:-1], times[1:], strict=True):
        if l0 != l1:
            step[l1].append(t1 - t0)
    r, left = (float(np.mean(step[k])) if step[k] else math.nan for k in (0, 1))
    both = not (math.isnan(r) or math.isnan(left))
    return {"step_right_s": r, "step_left_s": left,
            "step_asymmetry": abs(r - left) / (0.5 * (r + left)) if both else math.nan}


def exact_mean(a) -> float:
    """Mean with an exactly rounded sum (``math.fsum``): unlike ``np.mean`` its last bits do not depend on the
    array's memory alignment, so results are bit-identical in every process (serial, pool, dask)."""
    a = np.asarray(a, dtype=float).ravel()
    return math.fsum(a) / len(a) if len(a) else math.nan


def exact_std(a) -> float:
    """Population standard deviation from :func:`exact_mean` (alignment-independent, see there)."""
    a = np.asarray(a, dtype=float).ravel()
    if not len(a):
        return math.nan
    m = exact_mean(a)
    return math.sqrt(math.fsum((a - m) ** 2) / len(a))


def _mean(a: np.ndarray) -> float:
    return exact_mean(a) if len(a) else math.nan


def _std(a: np.ndarray) -> float:
    return exact_std(a) if len(a) > 1 else math.nan


GAIT_KEYS: tuple[str, ...] = ("time_walked_s", "distance_m", "mean_speed_mps", "gait_cycle_s", "gait_cycle_std_s",
                              "stance_fraction", "n_cycles", "steps_right", "steps_left")
"""Keys of :func:`gait_summary` (NaN where undefined)."""


def gait_summary(traj: Trajectory, distance_m: float, transient_s: float = 0.0) -> dict:
    """The gait measures of a run from its events (``traj`` may hold no samples, see
    :meth:`~cpgwalk.sim.trajectory.Trajectory.from_events`) and its COM distance [m]: the :data:`GAIT_KEYS`.

    Cycle-based measures use cycles starting at or after ``start + transient_s``."""
    t0 = traj.start_time
    dur = traj.end_time - t0
    gc = gait_cycles(traj, t0 + transient_s)
    return {
        "time_walked_s": float(dur),
        "distance_m": float(distance_m),
        "mean_speed_mps": distance_m / dur if dur > 0 else math.nan,
        "gait_cycle_s": _mean(gc["cycle_s"]),
        "gait_cycle_std_s": _std(gc["cycle_s"]),
        "stance_fraction": _mean(gc["stance_fraction"]),
        "n_cycles": int(len(gc["cycle_s"])),
        "steps_right": int(len(steps(traj, 0)[0])),
        "steps_left": int(len(steps(traj, 1)[0])),
    }


def summarize(traj: Trajectory, transient_s: float = 0.0) -> dict:
    """The run summary written to ``summary.json``.

    Keys: status, the :data:`GAIT_KEYS` of :func:`gait_summary` (time_walked_s, distance_m, mean_speed_mps,
    gait_cycle_s, gait_cycle_std_s, stance_fraction, n_cycles, steps_right, steps_left), trunk_pitch_max_abs_rad,
    trunk_pitch_mean_rad, com_speed_std_mps, mean_activation_sq (effort). NaN (JSON null) where undefined.
    Cycle-based measures use cycles starting at or after ``start + transient_s``.
    """
    t0 = traj.start_time
    dist = float(traj.com[-1, 0] - traj.com[0, 0]) if len(traj.t) else 0.0
    late = traj.t >= t0 + transient_s
    g = gait_summary(traj, dist, transient_s)
    out = {"status": traj.status, **{k: g[k] for k in GAIT_KEYS[:7]},
           "trunk_pitch_max_abs_rad": float(np.max(np.abs(traj.trunk_pitch))) if len(traj.t) else math.nan,
           "trunk_pitch_mean_rad": exact_mean(traj.trunk_pitch[late]) if late.any() else math.nan,
           "com_speed_std_mps": exact_std(traj.com_vx[late]) if late.any() else math.nan,
           "mean_activation_sq": (math.fsum((traj.act ** 2).ravel()) / len(traj.t)) if len(traj.t) else math.nan,
           "steps_right": g["steps_right"], "steps_left": g["steps_left"]}
    return out


def posture_share(traj: Trajectory, muscles: tuple[str, ...] = ("IL", "GM", "TA", "SO"), leg: int = 0,
                  t_from: float | None = None) -> dict[str, float]:
    """Eq. 11: int |Pos_m| / int (|Mov_m| + |Pos_m|) over one gait cycle of ``leg`` (the last full one
    starting at or after ``t_from``; default: the last full cycle)."""
    from .config import MUSCLES

    c, _ = steps(traj, leg)
    if len(c) < 2:
        return {m: math.nan for m in muscles}
    starts = c[:-1] if t_from is None else c[:-1][c[:-1] >= t_from]
    if len(starts) == 0:
        return {m: math.nan for m in muscles}
    a = starts[-1] if t_from is None else starts[0]
    b = c[np.searchsorted(c, a) + 1]
    sel = (traj.t >= a) & (traj.t < b)
    out = {}
    for m in muscles:
        i = L.N_MUSCLES_LEG * leg + MUSCLES.index(m)
        pos = math.fsum(np.abs(traj.pos[sel, i]))
        mov = math.fsum(np.abs(traj.mov[sel, i]))
        out[m] = float(pos / (pos + mov)) if pos + mov > 0 else math.nan
    return out


def swing_knee_peaks(traj: Trajectory, leg: int = 0, t_from: float = 0.0) -> np.ndarray:
    """Peak swing knee flexion of each full gait cycle of ``leg`` (0 right, 1 left) that starts at or after
    ``t_from``: the most negative knee angle between the cycle's first foot off and its next heel contact.

    Returns
    -------
    (n,) rad (flexion is negative); empty without a full cycle with a foot off
    """
    c, o = steps(traj, leg)
    c = c[c >= t_from]
    knee = traj.joint("knee", leg)
    peaks = []
    for a, b in zip(c[:-1], c[1:], strict=True):
        off = o[(o > a) & (o < b)]
        if len(off):
            peaks.append(float(knee[(traj.t >= off[0]) & (traj.t < b)].min()))
    return np.asarray(peaks)


def support_load(traj: Trajectory, cfg, t_from: float = 0.0) -> dict[str, float]:
    """How much the step-1 body-weight support (``nervous.tracking.support``, our scaffold) carried.

    The same forces as the kernel (``cpgwalk.core.dynamics.support_force``), from the recorded hip state.

    Parameters
    ----------
    traj : Trajectory
    cfg : Config
        The config the trajectory was run with (its support gains and body mass).
    t_from : float
        Start of the averaging window [s].

    Returns
    -------
    dict
        ``fx_bw`` mean |F_x|, ``fy_bw`` mean lift F_y (both in body weights), ``torque_bw_m`` mean |pitch
        torque| / (m g) [m], ``total_bw`` their sum; 0 when the support is off, NaN with no sample after ``t_from``.
    """
    from .params import total_mass

    su = cfg.nervous.tracking.support
    sel = traj.t >= t_from
    if not sel.any():
        return {"fx_bw": math.nan, "fy_bw": math.nan, "torque_bw_m": math.nan, "total_bw": math.nan}
    q, qd = traj.q[sel], traj.qd[sel]
    fx = -su.damping_x_N_s_m * (qd[:, 0] - su.speed_m_s)
    fy = np.maximum(0.0, su.stiffness_y_N_m * (su.height_m - q[:, 1]) - su.damping_y_N_s_m * qd[:, 1])
    tq = (-su.stiffness_pitch_N_m_rad * (q[:, 2] - cfg.nervous.posture.theta_trunk_ref_rad)
          - su.damping_pitch_N_m_s_rad * qd[:, 2])
    w = total_mass(cfg) * cfg.body.gravity_m_s2
    out = {"fx_bw": float(np.mean(np.abs(fx))) / w, "fy_bw": float(np.mean(fy)) / w,
           "torque_bw_m": float(np.mean(np.abs(tq))) / w}
    out["total_bw"] = out["fx_bw"] + out["fy_bw"] + out["torque_bw_m"]
    return out


HEEL = L.LANDMARKS.index("heel")
"""Row of the heel sole point in :func:`cpgwalk.sim.model.landmarks`."""


def heel_height(q: np.ndarray, P: np.ndarray, leg: int = 0) -> float:
    """Height [m] of ``leg``'s heel sole point above the ground under it, for one posture ``q`` (9,)."""
    x, y = L.landmarks(q, P)[leg, HEEL]
    return float(y - L.ground_height(x, P))


SOLE_POINTS = tuple(L.LANDMARKS.index(n) for n in ("heel", "heel_inner", "toe_inner", "toe"))
"""Rows of the four sole points of a foot in :func:`cpgwalk.sim.model.landmarks`."""


def playback_stride(q: np.ndarray, P: np.ndarray) -> float:
    """How far the hip moves forward over a sequence of postures if the lowest sole point never slips.

    A kinematic playback (our analysis tool, not the paper's): from posture ``k`` to ``k + 1`` the body is
    carried by whichever of the 8 sole points lies lowest below the hip at ``k``, and the hip advances by minus
    that point's forward displacement relative to the hip. This is exact for a rigid sole rolling without
    slipping on level ground on the point that carries the body; the model's spring-damper contact slips a little
    (``tests/test_hip_reference.py``: within 0.5 % of a simulated walk's advance). For joint angles that keep
    both feet level in double support; otherwise the result depends on which foot is the lower one.

    Parameters
    ----------
    q : (n, 9) postures (the generalised coordinates, ``cpgwalk.core.layout.Q_NAMES`` order; the hip position,
        columns 0-1, is ignored).
        Only the thigh angles from the vertical (trunk + hip), the knees and the ankles matter.
    P : (NP,) the kernel parameter vector (:func:`cpgwalk.params.build_params`), for the body's geometry.

    Returns
    -------
    float [m]: the hip's forward travel from posture 0 to posture n - 1.
    """
    q = np.array(q, float)
    if q.ndim != 2 or q.shape[1] != 9 or len(q) < 2 or not np.isfinite(q).all():
        raise ValueError(f"playback_stride needs (n >= 2, 9) finite postures, got shape {q.shape}")
    q[:, :2] = 0.0
    pts = np.array([L.landmarks(qk, P)[:, list(SOLE_POINTS)].reshape(-1, 2) for qk in q])
    support = np.argmin(pts[:-1, :, 1], axis=1)
    k = np.arange(len(q) - 1)
    return float(-np.sum(pts[k + 1, support, 0] - pts[k, support, 0]))


def heel_midstance(traj: Trajectory, P: np.ndarray, t_from: float = 0.0, leg: int = 0,
                   window: tuple[float, float] = (0.15, 0.35), samples: int = 5) -> float:
    """Mean height [m] of ``leg``'s heel above the ground in mid-stance: at ``samples`` evenly spaced instants
    over ``window`` (fractions of the stride from heel contact; 15-35 %, where Winter's foot is flat, so about 0
    for a heel-toe walker) of every full stride that starts at or after ``t_from``. NaN without a full stride.

    Parameters
    ----------
    traj : Trajectory
    P : (NP,) the kernel parameter vector of the config the trajectory was run with (:func:`build_params`)
    """
    c, _ = steps(traj, leg)
    c = c[c >= t_from]
    h = [heel_height(traj.q[int(traj.index_at(a + f * (b - a)))], P, leg)
         for a, b in zip(c[:-1], c[1:], strict=True) for f in np.linspace(window[0], window[1], samples)]
    return float(np.mean(h)) if h else math.nan


def knee_stop(traj: Trajectory, cfg: Config, t_from: float = 0.0, leg: int = 0) -> dict[str, float]:
    """How much of ``leg``'s stance the knee spends pressed into its extension stop, and the torque the stop
    carries there (the paper's range-of-motion spring-damper, Sect. 2.1: beyond the knee's upper limit a torque
    ``-k (theta - hi) - c omega``, only ever pushing back into the range; computed by the kernel's own law,
    :func:`cpgwalk.sim.model.knee_limit_torque`).

    Stance is where the foot's vertical GRF is positive; the averages are over the recorded stance samples at or
    after ``t_from`` (the record step, ``integrator.record_dt_s``).

    Parameters
    ----------
    traj : Trajectory
    cfg : Config
        The config the trajectory was run with (its knee range and limit stiffness / damping).
    t_from : float
        Start of the averaging window [s].
    leg : int
        0 right, 1 left.

    Returns
    -------
    dict
        ``stance_fraction_on_stop`` (share of stance samples with the knee beyond its upper limit, 0-1) and
        ``stance_stop_torque_Nm`` (mean limit torque over all stance samples [N m]; negative flexes the knee,
        i.e. the stop holds an extending load), NaN with no stance sample after ``t_from``.
    """
    from .params import build_params
    from .sim.model import knee_limit_torque

    sel = (traj.t >= t_from) & (traj.grf[:, leg, 1] > 0.0)
    if not sel.any():
        return {"stance_fraction_on_stop": math.nan, "stance_stop_torque_Nm": math.nan}
    th = traj.q[sel, 4 + 3 * leg]
    on = th > cfg.body.joints.knee_range_rad[1]
    tau = knee_limit_torque(th, traj.qd[sel, 4 + 3 * leg], build_params(cfg))
    return {"stance_fraction_on_stop": float(on.mean()), "stance_stop_torque_Nm": float(tau.mean())}


def mean_drive_sq(traj: Trajectory) -> float:
    """Mean over the recorded samples of ``sum_m max(0, Mov_m + Pos_m)^2`` over the 18 muscles: the motoneuron
    input of eq. 3 *before* its clip to [0, 1] (the residual input of the env is not recorded and not included).

    Where the input of a muscle exceeds 1 the clip hides its weights: lowering them changes neither the gait nor
    the effort (:func:`summarize`'s ``mean_activation_sq``), so an optimiser sees no slope there. This measure
    keeps falling as they fall. It is at least the effort of the same samples when the activation follows the
    input (eq. 2 filters it), and equal to the sum of squared inputs where no input is saturated.

    Returns
    -------
    float
        dimensionless; NaN without samples
    """
    if not len(traj.t):
        return math.nan
    u = np.maximum(0.0, traj.mov + traj.pos)
    return math.fsum((u ** 2).ravel()) / len(traj.t)

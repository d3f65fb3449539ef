"""Neutral phase resets (paper Sect. 2.4, Appendix A.2): the reset-phase calibration and the phase-jump check.

Calibration (:func:`calibrate_reset`)
-------------------------------------
Moved here from ``optimize/calibrate.py`` (which re-exports it) so that the experiments can use it without
importing the tuner.

The paper chooses phi^Off and phi^Contact "so that the phase values just before resetting by delayed
tactile sensory information are identical to these parameters during steady walking", which "results in the
same steady walking both with and without phase resetting". So:

1. walk *without* phase resetting (``phase_reset.mode: none``) for ``seconds``;
2. for both legs, take each foot-off and foot-contact time t of the steady part (after ``transient_s``;
   events are debounced as in :func:`cpgwalk.measures.steps`) and read that leg's oscillator phase at
   ``t + tau_tactile`` -- the moment the reset would act;
3. phi^Off and phi^Contact are the circular means of these phases; their spread (circular standard
   deviation and largest deviation) says how steady the gait was.

The paper writes ``phi_left(t_right^Off + tau)`` for the right leg's events; we read each leg's own phase at
its own events, which is what eq. 7 resets (we take the paper's index as a typo).

The phase is read from the recorded trajectory by linear interpolation of the unwrapped phase (without resets
it is smooth; its rate is about 2 pi rad/s, so with 1 ms records the interpolation error is far below 1e-3
rad).

Phase-jump check (:func:`reset_jumps`)
--------------------------------------
A reset is *neutral* when it leaves the steady gait unchanged: the phase just before the reset (stored in the
event log, ``Trajectory.reset_phases``) already equals the phase it is reset to. The jump of one reset is the
wrapped difference ``wrap(phi_target - phi_before)`` in [-pi, pi) [rad]; a mode's resets are flagged as not
neutral when the mean |jump| exceeds :data:`NEUTRAL_JUMP_RAD` (0.05 rad, the issue's threshold, our choice).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..config import Config, ConfigError, replace

TWO_PI = 2.0 * math.pi
LEGS = ("right", "left")


def phase_at(t: np.ndarray, phi: np.ndarray, times: np.ndarray) -> np.ndarray:
    """Phase in [0, 2 pi) at ``times`` from samples ``phi(t)`` of a phase without jumps (wrapped at 2 pi)."""
    return np.mod(np.interp(times, t, np.unwrap(phi)), TWO_PI)


def circular_stats(a: np.ndarray) -> tuple[float, float, float]:
    """(circular mean in [0, 2 pi), circular standard deviation, largest |deviation| from the mean) [rad]."""
    z = np.exp(1j * np.asarray(a, dtype=float))
    m = z.mean()
    mean = float(np.mod(np.angle(m), TWO_PI))
    r = min(1.0, abs(m))
    std = math.sqrt(max(0.0, -2.0 * math.log(r))) if r > 0 else math.inf
    dev = np.angle(z * np.exp(-1j * mean))
    return mean, std, float(np.max(np.abs(dev))) if len(dev) else math.nan


@dataclass
class ResetCalibration:
    """The calibrated reset phases and how steady the gait that gave them was."""

    phi_off_rad: float
    phi_contact_rad: float
    stats: dict = field(default_factory=dict)  # kind -> {n, std_rad, max_dev_rad, right_rad, left_rad}
    status: str = "walking"
    end_time_s: float = 0.0
    window_s: tuple[float, float] = (0.0, 0.0)
    events: list[tuple[str, int, float, float]] = field(default_factory=list)  # (kind, leg, t_event, phase)

    def report(self) -> str:
        lines = [f"walk without phase reset: {self.status}, {self.end_time_s:.2f} s; events used from "
                 f"{self.window_s[0]:.2f} to {self.window_s[1]:.2f} s"]
        for kind, val in (("off", self.phi_off_rad), ("contact", self.phi_contact_rad)):
            s = self.stats[kind]
            lines.append(f"  phi_{kind:<7} = {val:.4f} rad  (circular mean of {s['n']} events; circular std "
                         f"{s['std_rad']:.4f} rad, max |dev| {s['max_dev_rad']:.4f} rad; right "
                         f"{s['right_rad']:.4f}, left {s['left_rad']:.4f})")
        return "\n".join(lines)


def calibrate_reset(cfg: Config, seconds: float, transient_s: float = 3.0, fall_margin_s: float = 1.0,
                    min_events: int = 2) -> ResetCalibration:
    """Measure phi^Off and phi^Contact on a walk of ``cfg`` without phase resetting (see the module docstring).

    Parameters
    ----------
    cfg : Config
        The config to calibrate (its ``phase_reset.mode`` is set to ``none`` for the measurement).
    seconds : float
        Length of the walk [s].
    transient_s : float
        Events before this time are not steady and are skipped [s].
    fall_margin_s : float
        If the walk falls, events in the last ``fall_margin_s`` before the fall are skipped too [s].
    min_events : int
        At least this many events of each kind (both legs pooled) are needed.

    Raises
    ------
    ConfigError
        Too few steady events (the walk fell early or never stepped).
    """
    from ..sim.simulator import Simulator

    walk_cfg = replace(cfg, **{"nervous.phase_reset.mode": "none"})
    traj = Simulator(walk_cfg).rollout(seconds)
    return calibration_from(traj, cfg, transient_s, fall_margin_s, min_events)


def _event_phases(traj, cfg: Config, t_lo: float, t_hi: float) -> dict[str, dict[int, tuple]]:
    """``{kind: {leg: (event times, phases)}}``: each leg's oscillator phase at its own foot-contact and foot-off
    events + tau_tactile, for events at or after ``t_lo`` whose reset time is at or before ``t_hi`` [s], read from
    the recorded phase; a foot-off counts once its swing is confirmed (the walk went on for ``min_swing_s``)."""
    from ..measures import steps

    pr = cfg.nervous.phase_reset
    out: dict[str, dict[int, tuple]] = {"contact": {}, "off": {}}
    for leg in (0, 1):
        contacts, offs = steps(traj, leg)
        offs = offs[traj.end_time - offs >= cfg.nervous.phase_reset.min_swing_s]
        for kind, times in (("contact", contacts), ("off", offs)):
            sel = times[(times >= t_lo) & (times + pr.tau_tactile_s <= t_hi)]
            out[kind][leg] = (sel, phase_at(traj.t, traj.phi[:, leg], sel + pr.tau_tactile_s))
    return out


def calibration_from(traj, cfg: Config, transient_s: float = 3.0, fall_margin_s: float = 1.0,
                     min_events: int = 2) -> ResetCalibration:
    """:func:`calibrate_reset` on an existing walk ``traj`` of ``cfg`` without phase resetting.

    A foot-off is used once its swing is confirmed: the walk went on for the config's ``min_swing_s`` after it
    (a foot-off in the last ``min_swing_s`` of the walk may be the start of a stumble, not of a swing)."""
    t_hi = traj.end_time - (fall_margin_s if traj.status != "walking" else 0.0)
    t_lo = traj.start_time + transient_s
    read = _event_phases(traj, cfg, t_lo, t_hi)
    phases = {kind: {leg: ph for leg, (_, ph) in legs.items()} for kind, legs in read.items()}
    events = sorted(((kind, leg, float(t), float(ph)) for leg in (0, 1) for kind in ("contact", "off")
                     for t, ph in zip(*read[kind][leg], strict=True)), key=lambda e: e[2])
    stats: dict[str, dict] = {}
    means: dict[str, float] = {}
    for kind in ("off", "contact"):
        pooled = np.concatenate([phases[kind][0], phases[kind][1]])
        if len(pooled) < min_events:
            raise ConfigError(
                f"calibrate-reset: only {len(pooled)} steady foot-{kind} events between {t_lo:.2f} and "
                f"{t_hi:.2f} s (the walk without reset: {traj.status} at {traj.end_time:.2f} s); need "
                f"{min_events}. Walk longer (--seconds), shorten --transient, or tune the gait first")
        mean, std, dev = circular_stats(pooled)
        means[kind] = mean
        stats[kind] = {"n": int(len(pooled)), "std_rad": std, "max_dev_rad": dev,
                       **{f"{LEGS[leg]}_rad": (circular_stats(phases[kind][leg])[0] if len(phases[kind][leg])
                                               else math.nan) for leg in (0, 1)}}
    return ResetCalibration(phi_off_rad=means["off"], phi_contact_rad=means["contact"], stats=stats,
                            status=traj.status, end_time_s=traj.end_time, window_s=(t_lo, t_hi), events=events)


def calibrated_config(cfg: Config, cal: ResetCalibration, mode: str | None = None) -> Config:
    """``cfg`` with the calibrated reset phases and ``mode`` (default: cfg's own, or ``both`` if it is none)."""
    mode = mode or (cfg.nervous.phase_reset.mode if cfg.nervous.phase_reset.mode != "none" else "both")
    return replace(cfg, **{"nervous.phase_reset.phi_off_rad": cal.phi_off_rad,
                           "nervous.phase_reset.phi_contact_rad": cal.phi_contact_rad,
                           "nervous.phase_reset.mode": mode})


NEUTRAL_JUMP_RAD = 0.05
"""Mean |phase jump| above which the resets of a mode are not neutral [rad] (issue 15; our choice)."""


def wrap_angle(a: np.ndarray | float) -> np.ndarray | float:
    """Angle(s) wrapped into [-pi, pi) [rad]."""
    return np.mod(np.asarray(a, dtype=float) + math.pi, TWO_PI) - math.pi


def reset_jumps(traj, phi_off_rad: float, phi_contact_rad: float, t_from: float = -math.inf,
                t_to: float = math.inf) -> dict:
    """Phase jumps of the resets logged in ``traj`` between ``t_from`` and ``t_to`` [s].

    Parameters
    ----------
    traj : :class:`~cpgwalk.sim.trajectory.Trajectory` (its reset events carry the phase just before the reset)
    phi_off_rad, phi_contact_rad : the phases the resets set (the config's ``phase_reset``) [rad]

    Returns
    -------
    dict with, for ``off`` and ``contact``: ``n`` resets, ``mean_abs_rad`` and ``mean_rad`` (signed, + = the reset
    moves the phase forward) of the jumps; and pooled over both kinds: ``n``, ``mean_abs_rad`` (NaN when there is
    no reset, e.g. mode none) and ``max_abs_rad``.
    """
    out: dict = {}
    pooled = []
    for kind, target in (("off", phi_off_rad), ("contact", phi_contact_rad)):
        jumps = []
        for leg in (0, 1):
            t, ph = traj.reset_phases(kind, leg)
            sel = (t >= t_from) & (t <= t_to)
            jumps.append(wrap_angle(target - ph[sel]))
        j = np.concatenate(jumps) if jumps else np.zeros(0)
        pooled.append(j)
        out[kind] = {"n": int(len(j)), "mean_abs_rad": float(np.mean(np.abs(j))) if len(j) else math.nan,
                     "mean_rad": float(np.mean(j)) if len(j) else math.nan}
    allj = np.concatenate(pooled)
    out.update(n=int(len(allj)), mean_abs_rad=float(np.mean(np.abs(allj))) if len(allj) else math.nan,
               max_abs_rad=float(np.max(np.abs(allj))) if len(allj) else math.nan)
    return out


def phase_spread(traj, cfg: Config, t_from: float = -math.inf) -> dict:
    """How repeatable each leg oscillator's phase is at its foot events: what App. A.2's neutral resets need.

    A reset to a fixed phase is neutral only if the phase it replaces is the same at every step. For each kind
    (``off``, ``contact``), the phases of both legs at ``event + tau_tactile`` after ``t_from`` are pooled and
    their circular standard deviation is taken (:func:`circular_stats`). For a kind that the run resets
    (``phase_reset.mode`` ``both`` or that kind), the phases are the event log's phases just before each reset
    (:meth:`~cpgwalk.sim.trajectory.Trajectory.reset_phases`); otherwise they are read from the recorded phase as in
    :func:`calibration_from` (foot-offs confirmed by ``min_swing_s`` of swing).

    Returns
    -------
    dict
        ``off``, ``contact``: circular std [rad] (NaN with fewer than 2 events); ``max``: the larger of the two
        (NaN if either is NaN); ``n_off``, ``n_contact``: the event counts.
    """
    pr = cfg.nervous.phase_reset
    read = _event_phases(traj, cfg, t_from, traj.end_time)
    out: dict = {}
    for kind in ("off", "contact"):
        parts = []
        for leg in (0, 1):
            if pr.mode in (kind, "both"):
                t, ph = traj.reset_phases(kind, leg)
                parts.append(ph[t >= t_from + pr.tau_tactile_s])
            else:
                parts.append(read[kind][leg][1])
        pooled = np.concatenate(parts)
        out[f"n_{kind}"] = int(len(pooled))
        out[kind] = circular_stats(pooled)[1] if len(pooled) >= 2 else math.nan
    out["max"] = max(out["off"], out["contact"]) if not (math.isnan(out["off"]) or math.isnan(out["contact"])) \
        else math.nan
    return out


def leg_asymmetry(traj, cfg: Config, t_from: float = -math.inf) -> dict:
    """How differently the two legs walk (session 19): what one pair phi^Off, phi^Contact (App. A.2) cannot absorb.

    For each kind (``off``, ``contact``), the right leg's circular mean oscillator phase at its own events
    + tau_tactile minus the left leg's (as :func:`calibration_from` reads them, from ``t_from`` on), wrapped to
    [-pi, pi) [rad]. In a left-right symmetric gait both are about 0. A reset sets both legs to the same phase,
    so with a difference ``d`` no phase pair can be neutral for both legs: the least mean |jump| it can give is
    about ``|d| / 2``. Also the step times and their asymmetry (:func:`cpgwalk.measures.step_times`).

    Returns
    -------
    dict
        ``off_rad``, ``contact_rad``, ``step_right_s``, ``step_left_s``, ``step_asymmetry`` (NaN where an event
        is missing).
    """
    from ..measures import step_times

    read = _event_phases(traj, cfg, t_from, traj.end_time)
    out: dict = {}
    for kind in ("off", "contact"):
        ph = [read[kind][leg][1] for leg in (0, 1)]
        if min(len(p) for p in ph) == 0:
            out[f"{kind}_rad"] = math.nan
            continue
        m = [circular_stats(p)[0] for p in ph]
        out[f"{kind}_rad"] = float(wrap_angle(m[0] - m[1]))
    out.update(step_times(traj, t_from))
    return out


def reset_free_state(cfg: Config, seconds: float):
    """The simulator state after ``seconds`` [s] of ``cfg``'s walk without phase resetting, from its initial state.

    A steady start: saved (``SimState.save``) and given as ``scenario.initial_state``, a gait starts in its own
    reset-free cycle instead of Winter's pose (``docs/gait/symmetry.py``, ``docs/gait/param_region.py``;
    ``configs/tuned_compass_start.npz`` is the default's at 6 s). Only the mode changes: K_phi stays the config's.
    """
    from ..sim.simulator import Simulator

    sim = Simulator(replace(cfg, **{"nervous.phase_reset.mode": "none"}))
    sim.rollout(seconds)
    return sim.get_state()


def walk_with_resets_on(cfg: Config, seconds: float, resets_on_s: float = 0.0):
    """Roll ``cfg`` out for ``seconds`` [s], its phase resets switched on only after ``resets_on_s`` [s].

    Until ``resets_on_s`` the model walks without phase resetting (same K_phi, the mode's); then the config's
    own mode takes over from that state. This is the robustness protocol's ``resets_on_s``
    (:class:`cpgwalk.experiments.protocol.Protocol`) for a plain rollout, used by the tuner
    (``objective.resets_on_s``) and ``optimize.verify --resets-on``: every mode starts from the reset-free
    gait, as App. A.2's calibration assumes ("during steady walking"). Our choice, not the paper's, which does
    not say how its runs start. ``resets_on_s`` 0 (or mode none) is a plain rollout.

    Returns
    -------
    Trajectory
        The whole walk (both parts joined); its ``meta`` is that of the part with resets.
    """
    from ..sim.simulator import Simulator
    from .protocol import reset_free, rollout_resets_on

    if resets_on_s <= 0 or cfg.nervous.phase_reset.mode == "none":
        return Simulator(cfg).rollout(seconds)
    sim = Simulator(reset_free(cfg))
    return rollout_resets_on(sim, cfg, seconds, int(round(min(resets_on_s, seconds) / sim.dt)))

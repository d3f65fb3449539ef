"""The tuning objective: named, weighted cost terms of one rollout (plus optional push rollouts).

``cost = sum_k weight_k * value_k`` over the terms below; every value lies in ``[0, cap_k]``, so the cost is
always finite. An undefined measure (NaN: no gait cycle, nothing after the transient) costs ``cap``.

============ ======================================================================= ===========
term         value                                                                   range
============ ======================================================================= ===========
survive      ``1 - t_walked / T``: the part of the rollout not walked                [0, 1]
fall         1 if the run fell or diverged, else 0                                  {0, 1}
progress     ``1 - min(1, max(0, d / (target T)))``, d = forward COM distance [m]:   [0, 1]
             the part of the distance a ``target`` m/s walk would cover not covered
speed        ``((v - target) / tol)^2``, v = mean forward COM velocity after the     [0, cap]
             transient [m/s]
cycle        ``((T_cycle - target) / tol)^2``, mean gait cycle after the transient   [0, cap]
             [s] (:func:`cpgwalk.measures.summarize`)
pitch        ``(rms(theta_trunk - target) / tol)^2`` after the transient [rad]      [0, cap]
effort       ``(E - target) / tol`` (0 below target), E = mean over time of          [0, cap]
             ``sum_m a_m^2`` (18 muscles)
robustness   mean over the push set of ``1 - t_walked / T_push``; each push run      [0, 1]
             is the same rollout with ``scenario.push`` set (paper Sect. 3.3.1)
kinematics   ``(e / tol)^2``, e = mean over hip, knee, ankle of the RMS error of the   [0, cap]
             (weighted by ``objective.kinematics_joints``, all 1 by default)
             right leg's mean gait cycle after the transient against Winter App. A
             (:func:`cpgwalk.plots.rms_vs_winter`) [rad]; with ``objective.kinematics_legs:
             both`` each joint's RMS is the mean of the two legs' (session 19)
reset_       ``(j / tol)^2``, j = mean |phase jump| of the resets after the          [0, cap]
neutrality   transient (the phase reset to minus the phase just before, wrapped;
             :func:`cpgwalk.experiments.neutral.reset_jumps`) [rad]; 0 without
             resets. Neutral resets (App. A.2) give about 0
assist       ``(A / tol)^2``, A = mean load of the step-1 body-weight support after the     [0, cap]
             transient (``nervous.tracking.support``; :func:`cpgwalk.measures.support_load`,
             ``total_bw``) [body weights]; 0 when the support is off
phase_       ``(s / tol)^2``, s = the larger circular standard deviation of the oscillator  [0, cap]
spread       phase at foot-off + tau and at foot-contact + tau after the transient (both
             legs pooled; :func:`cpgwalk.experiments.neutral.phase_spread`) [rad]: a phase
             that repeats from step to step is what neutral resets (App. A.2) need
heel         ``(h / tol)^2``, h = mean height of the right heel above the ground at 15-35 %  [0, cap]
             of the strides after the transient (:func:`cpgwalk.measures.heel_midstance`)
             [m]: Winter's foot is flat in mid-stance, a forefoot walker's heel is up
drive        ``(D - target) / tol`` (0 below target), D = mean over time of ``sum_m``       [0, cap]
             ``max(0, Mov_m + Pos_m)^2``, the input of eq. 3 before its clip to 1
             (:func:`cpgwalk.measures.mean_drive_sq`): where a muscle's input is
             saturated, the effort term cannot see its weights, this one can
============ ======================================================================= ===========

With ``objective.resets_on_s`` every rollout with resets walks without them until that time and then switches
them on (:func:`cpgwalk.experiments.neutral.walk_with_resets_on`).

With ``objective.calibrate_resets`` (and ``also_mode: none``) each candidate is first walked without resets,
its reset phases are calibrated from that walk (App. A.2, :func:`optimize.calibrate.calibration_from`), and the
run with resets uses them: the candidate is judged with neutral resets. With ``objective.phase_offsets`` each
calibrated mode is walked again with both reset phases shifted by each offset
(:func:`cpgwalk.experiments.window.shifted`), and those runs' term values are averaged in: a candidate whose
resetting gait exists only in a narrow window of reset phases (``cpgwalk reset-window``) costs more.

A run that fell gets ``survive + fall`` (weighted) and, with ``fallen_terms: cap``, every gait term at its
cap (and ``robustness`` 1 if it is used): any fallen run costs more than any run that walked the whole
``T``, and fallen runs are ranked by the time they survived, which gives CMA-ES a gradient. Push runs are
only made for runs that survived the unperturbed rollout.

:func:`evaluate` is a pure function of its :class:`EvalJob` (config + objective settings), so results are
identical serially, in a process pool or on dask. This module must not import cma (workers never need it).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from cpgwalk.config import Config, ConfigError

from .settings import ObjectiveSettings

TERM_NAMES: tuple[str, ...] = ("survive", "fall", "progress", "speed", "cycle", "pitch", "effort", "robustness",
                               "kinematics", "reset_neutrality", "assist", "phase_spread", "heel", "drive")
GAIT_TERMS: tuple[str, ...] = ("speed", "cycle", "pitch", "effort", "kinematics", "reset_neutrality", "assist",
                               "phase_spread", "heel", "drive")
MEASURE_NAMES: tuple[str, ...] = ("time_walked_s", "distance_m", "speed_mps", "gait_cycle_s", "n_cycles",
                                  "stance_fraction", "pitch_rms_rad", "effort", "rms_hip_rad", "rms_knee_rad",
                                  "rms_ankle_rad", "knee_min_rad", "reset_jump_rad", "phi_off_rad", "phi_contact_rad",
                                  "assist_bw", "push_survived", "phase_spread_rad", "heel_midstance_m", "drive")


@dataclass(frozen=True)
class EvalJob:
    """One evaluation: a complete config, the objective, and a tag ``(generation, index)`` for bookkeeping."""

    config: Config
    objective: ObjectiveSettings
    tag: tuple[int, int] = (0, 0)


def check_objective(obj: ObjectiveSettings) -> None:
    """Cross-field checks of the objective settings (each push must end inside its rollout)."""
    t_push = obj.push_seconds or obj.seconds
    if obj.terms.robustness.weight > 0 and not obj.pushes:
        raise ConfigError("objective.terms.robustness.weight > 0 needs at least one push in objective.pushes")
    for name, p in (obj.pushes.items() if uses_pushes(obj) else ()):
        if p.start_s + p.duration_s >= t_push:
            raise ConfigError(f"objective.pushes.{name}: ends at {p.start_s + p.duration_s} s, not inside the "
                              f"push rollout of {t_push} s (objective.push_seconds or objective.seconds)")
    if obj.transient_s >= obj.seconds:
        raise ConfigError(f"objective.transient_s = {obj.transient_s}: must be < objective.seconds = {obj.seconds}")
    if obj.resets_on_s >= obj.seconds:
        raise ConfigError(f"objective.resets_on_s = {obj.resets_on_s}: must be < objective.seconds = {obj.seconds}")


# ------------------------------------------------------------------------------------------- terms
def _sq(value: float, target: float, tol: float, cap: float) -> float:
    if not math.isfinite(value):
        return cap
    return min(cap, ((value - target) / tol) ** 2)


def gait_measures(traj: Any, obj: ObjectiveSettings, cfg: Config | None = None) -> dict[str, float]:
    """Measures of one rollout used by the terms (NaN where undefined); ``cfg`` (the rollout's config) is
    needed for the support load (``assist_bw``, 0 without it)."""
    from cpgwalk.experiments.neutral import phase_spread, reset_jumps
    from cpgwalk.measures import exact_mean, heel_midstance, mean_drive_sq, summarize, support_load
    from cpgwalk.params import build_params
    from cpgwalk.plots import leg_cycles, mean_joint_cycle, rms_vs_winter

    s = summarize(traj, transient_s=obj.transient_s)
    late = traj.t >= traj.start_time + obj.transient_s
    speed = exact_mean(traj.com_vx[late]) if late.any() else math.nan
    pitch = traj.trunk_pitch[late] - obj.terms.pitch.target
    legs = (0, 1) if obj.kinematics_legs == "both" else (0,)
    per_leg = []
    for leg in legs:
        cyc = leg_cycles(traj, obj.transient_s, leg, fallback=False)
        per_leg.append(rms_vs_winter(mean_joint_cycle(traj, leg=leg, cycles=cyc)) if cyc.n
                       else {j: math.nan for j in ("hip", "knee", "ankle")})
    rms = {j: sum(r[j] for r in per_leg) / len(per_leg) for j in ("hip", "knee", "ankle")}
    jumps = reset_jumps(traj, *traj.meta["reset_targets_rad"], t_from=traj.start_time + obj.transient_s)
    return {
        "time_walked_s": s["time_walked_s"],
        "distance_m": s["distance_m"],
        "speed_mps": speed,
        "gait_cycle_s": s["gait_cycle_s"],
        "n_cycles": float(s["n_cycles"]),
        "stance_fraction": s["stance_fraction"],
        "pitch_rms_rad": math.sqrt(exact_mean(pitch ** 2)) if late.any() else math.nan,
        "effort": s["mean_activation_sq"],
        "rms_hip_rad": rms["hip"],
        "rms_knee_rad": rms["knee"],
        "rms_ankle_rad": rms["ankle"],
        "knee_min_rad": float(np.min(traj.q[late, 4])) if late.any() else math.nan,
        "reset_jump_rad": jumps["mean_abs_rad"] if jumps["n"] else 0.0,
        "phi_off_rad": math.nan,
        "phi_contact_rad": math.nan,
        "assist_bw": (support_load(traj, cfg, traj.start_time + obj.transient_s)["total_bw"]
                      if cfg is not None else 0.0),
        "phase_spread_rad": (phase_spread(traj, cfg, traj.start_time + obj.transient_s)["max"]
                             if cfg is not None and obj.terms.phase_spread.weight > 0 else math.nan),
        "heel_midstance_m": (heel_midstance(traj, build_params(cfg), traj.start_time + obj.transient_s)
                             if cfg is not None and obj.terms.heel.weight > 0 else math.nan),
        "drive": mean_drive_sq(traj),
    }


def _joint_mean(m: dict[str, float], w: Any) -> float:
    """The weighted mean of the hip, knee and ankle RMS errors (``objective.kinematics_joints``) [rad]."""
    total = w.hip + w.knee + w.ankle
    if total <= 0.0:
        return 0.0
    return (w.hip * m["rms_hip_rad"] + w.knee * m["rms_knee_rad"] + w.ankle * m["rms_ankle_rad"]) / total


def term_values(status: str, m: dict[str, float], push_times: list[float], obj: ObjectiveSettings) -> dict:
    """The value of every term (before weighting) from the measures of a run."""
    t = obj.terms
    fell = status != "walking"
    out = {
        "survive": min(1.0, max(0.0, 1.0 - m["time_walked_s"] / obj.seconds)) if math.isfinite(
            m["time_walked_s"]) else 1.0,
        "fall": 1.0 if fell else 0.0,
        "progress": (min(1.0, max(0.0, 1.0 - m["distance_m"] / (t.progress.target * obj.seconds)))
                     if math.isfinite(m["distance_m"]) else 1.0),
        "speed": _sq(m["speed_mps"], t.speed.target, t.speed.tol, t.speed.cap),
        "cycle": _sq(m["gait_cycle_s"], t.cycle.target, t.cycle.tol, t.cycle.cap),
        "pitch": _sq(m["pitch_rms_rad"], 0.0, t.pitch.tol, t.pitch.cap),
        "effort": (min(t.effort.cap, max(0.0, (m["effort"] - t.effort.target) / t.effort.tol))
                   if math.isfinite(m["effort"]) else t.effort.cap),
        "robustness": 0.0,
        "kinematics": _sq(_joint_mean(m, obj.kinematics_joints), 0.0, t.kinematics.tol, t.kinematics.cap),
        "reset_neutrality": _sq(m["reset_jump_rad"], 0.0, t.reset_neutrality.tol, t.reset_neutrality.cap),
        "assist": _sq(m.get("assist_bw", 0.0), 0.0, t.assist.tol, t.assist.cap),
        "phase_spread": (_sq(m.get("phase_spread_rad", math.nan), 0.0, t.phase_spread.tol, t.phase_spread.cap)
                         if t.phase_spread.weight > 0 else 0.0),
        "heel": (_sq(m.get("heel_midstance_m", math.nan), 0.0, t.heel.tol, t.heel.cap) if t.heel.weight > 0 else 0.0),
        "drive": (min(t.drive.cap, max(0.0, (m.get("drive", math.nan) - t.drive.target) / t.drive.tol))
                  if math.isfinite(m.get("drive", math.nan)) else t.drive.cap),
    }
    if fell and obj.fallen_terms == "cap":
        for k in GAIT_TERMS:
            out[k] = getattr(t, k).cap
    if uses_pushes(obj):
        if fell:
            out["robustness"] = 1.0
        else:
            t_push = obj.push_seconds or obj.seconds
            out["robustness"] = float(np.mean([min(1.0, max(0.0, 1.0 - tp / t_push)) for tp in push_times]))
    return out


def uses_pushes(obj: ObjectiveSettings) -> bool:
    """Whether the robustness term is active (weight > 0 and a non-empty push set)."""
    return obj.terms.robustness.weight > 0 and bool(obj.pushes)


def total_cost(terms: dict[str, float], obj: ObjectiveSettings) -> float:
    """``sum_k weight_k * terms[k]`` (terms with weight 0 do not count)."""
    return float(sum(getattr(obj.terms, k).weight * terms[k] for k in TERM_NAMES
                     if getattr(obj.terms, k).weight > 0))


def worst_terms(obj: ObjectiveSettings) -> dict[str, float]:
    """The largest value of every term (used for failed evaluations)."""
    t = obj.terms
    return {"survive": 1.0, "fall": 1.0, "progress": 1.0, **{k: getattr(t, k).cap for k in GAIT_TERMS},
            "robustness": 1.0}


def penalty_result(obj: ObjectiveSettings, tag: tuple[int, int], status: str, error: str) -> dict:
    """The result of an evaluation that could not be made: every term at its worst (finite) value."""
    terms = worst_terms(obj)
    return {"tag": tuple(tag), "cost": total_cost(terms, obj), "status": status, "error": error,
            "terms": terms, "measures": {k: math.nan for k in MEASURE_NAMES}}


# -------------------------------------------------------------------------------------- evaluation
def _rollout(cfg: Config, seconds: float, resets_on_s: float = 0.0) -> Any:
    from cpgwalk.experiments.neutral import walk_with_resets_on

    return walk_with_resets_on(cfg, seconds, resets_on_s)


def _push_config(cfg: Config, push: Any) -> Config:
    return dataclasses.replace(cfg, scenario=dataclasses.replace(cfg.scenario, push=push))


def evaluate(job: EvalJob) -> dict:
    """Evaluate one parameter set; with ``objective.also_mode`` also under that phase-reset mode, averaged.

    The term values of the two runs are averaged (so the cost is the mean cost), the status is the first
    non-walking status, and the measures are those of the run in the config's own mode with
    ``time_walked_s`` the shorter of the two.
    """
    obj = job.objective
    if obj.unassisted_weight > 0 and job.config.nervous.tracking.support.active:
        return _evaluate_with_unassisted(job)
    if obj.calibrate_resets and obj.also_mode == "none" and job.config.nervous.phase_reset.mode != "none":
        return _evaluate_calibrated(job)
    first = _evaluate_one(job)
    if not obj.also_mode or first["status"] == "error":
        return first
    nv = job.config.nervous
    cfg2 = dataclasses.replace(job.config, nervous=dataclasses.replace(
        nv, phase_reset=dataclasses.replace(nv.phase_reset, mode=obj.also_mode)))
    second = _evaluate_one(EvalJob(cfg2, obj, job.tag))
    return _combine(job, first, second)


def without_support(cfg: Config) -> Config:
    """``cfg`` with every gain of the step-1 support (``nervous.tracking.support``) set to 0."""
    nv = cfg.nervous
    return dataclasses.replace(cfg, nervous=dataclasses.replace(
        nv, tracking=dataclasses.replace(nv.tracking, support=nv.tracking.support.off())))


def _evaluate_with_unassisted(job: EvalJob) -> dict:
    """``objective.unassisted_weight``: the candidate with its support, then without; the term values are
    averaged with weights ``1 - w`` and ``w``. Status and measures are those of the supported run, with
    ``time_walked_s`` the unassisted run's (how long the pattern walks alone)."""
    obj = job.objective
    w = obj.unassisted_weight
    inner = dataclasses.replace(obj, unassisted_weight=0.0)
    held = evaluate(EvalJob(job.config, inner, job.tag))
    if held["status"] == "error":
        return held
    alone = evaluate(EvalJob(without_support(job.config), inner, job.tag))
    if alone["status"] == "error":
        return alone
    terms = {k: (1.0 - w) * held["terms"][k] + w * alone["terms"][k] for k in held["terms"]}
    m = dict(held["measures"])
    m["time_walked_s"] = alone["measures"]["time_walked_s"]
    return {"tag": tuple(job.tag), "cost": total_cost(terms, obj), "status": held["status"], "error": "",
            "terms": terms, "measures": m}


def _evaluate_calibrated(job: EvalJob) -> dict:
    """``also_mode: none`` with ``calibrate_resets``: walk without resets, calibrate phi_off / phi_contact from
    that walk (App. A.2), then walk in the config's mode (or every mode of ``objective.calibrated_modes``) with
    the calibrated phases; the term values of all runs are averaged. The measures are those of the first reset
    mode, with ``time_walked_s`` the shortest of all runs and ``reset_jump_rad`` the largest mean jump of the
    reset modes; the calibrated phases are returned as ``phi_off_rad`` / ``phi_contact_rad`` (NaN if the walk gave
    too few steady events, in which case the config's own phases are used)."""
    from .calibrate import calibrated_config, calibration_from

    obj = job.objective
    nv = job.config.nervous
    cfg_none = dataclasses.replace(job.config, nervous=dataclasses.replace(
        nv, phase_reset=dataclasses.replace(nv.phase_reset, mode="none")))
    holder: dict = {}
    free = _evaluate_one(EvalJob(cfg_none, obj, job.tag), keep=holder)
    if free["status"] == "error":
        return free
    cal = None
    try:
        cal = calibration_from(holder["traj"], job.config, transient_s=obj.transient_s)
    except ConfigError:
        pass
    from cpgwalk.experiments.window import shifted

    runs, shifted_runs = [], []
    for mode in (obj.calibrated_modes or (nv.phase_reset.mode,)):
        cfg = calibrated_config(job.config, cal, mode) if cal else dataclasses.replace(
            job.config, nervous=dataclasses.replace(nv, phase_reset=dataclasses.replace(nv.phase_reset, mode=mode)))
        r = _evaluate_one(EvalJob(cfg, obj, job.tag))
        if r["status"] == "error":
            return r
        runs.append(r)
        for d in obj.phase_offsets:  # the same mode with both reset phases shifted (cpgwalk.experiments.window)
            r = _evaluate_one(EvalJob(shifted(cfg, "pattern", d), obj, job.tag))
            if r["status"] == "error":
                return r
            shifted_runs.append(r)
    out = _combine_runs(job, [*runs, free, *shifted_runs])
    out["measures"]["reset_jump_rad"] = max(r["measures"]["reset_jump_rad"] for r in runs)
    out["measures"]["phi_off_rad"] = cal.phi_off_rad if cal else math.nan
    out["measures"]["phi_contact_rad"] = cal.phi_contact_rad if cal else math.nan
    return out


def _combine_runs(job: EvalJob, runs: list[dict]) -> dict:
    """Average the term values of several runs of one candidate: the status is the first non-walking one, the
    measures those of the first run with ``time_walked_s`` the shortest."""
    obj = job.objective
    terms = {k: math.fsum(r["terms"][k] for r in runs) / len(runs) for k in runs[0]["terms"]}
    status = next((r["status"] for r in runs if r["status"] != "walking"), "walking")
    m = dict(runs[0]["measures"])
    m["time_walked_s"] = min(r["measures"]["time_walked_s"] for r in runs)
    return {"tag": tuple(job.tag), "cost": total_cost(terms, obj), "status": status, "error": "",
            "terms": terms, "measures": m}


def _combine(job: EvalJob, first: dict, second: dict) -> dict:
    """Average the term values of two runs of one candidate (see :func:`evaluate`)."""
    if second["status"] == "error":
        return second
    return _combine_runs(job, [first, second])


def _evaluate_one(job: EvalJob, keep: dict | None = None) -> dict:
    """Evaluate one parameter set: the unperturbed rollout, then (if it survived) the push rollouts.

    Returns
    -------
    dict
        ``tag``, ``cost`` (finite), ``status`` (walking | fell | diverged | error), ``error`` (str),
        ``terms`` {term: value}, ``measures`` {name: value} (see ``MEASURE_NAMES``).

    Notes
    -----
    An exception raised by the simulator is a property of the parameters (deterministic), so it is turned
    into the penalty result with status ``error``; only failures outside this function (a dead worker) are
    retried by :mod:`optimize.executors`.
    """
    obj = job.objective
    try:
        traj = _rollout(job.config, obj.seconds, obj.resets_on_s)
        if keep is not None:
            keep["traj"] = traj
        m = gait_measures(traj, obj, job.config)
        status = traj.status
        push_times: list[float] = []
        if status == "walking" and uses_pushes(obj):
            t_push = obj.push_seconds or obj.seconds
            for p in obj.pushes.values():
                pt = _rollout(_push_config(job.config, p), t_push, obj.resets_on_s)
                push_times.append(pt.end_time - pt.start_time)
        m["push_survived"] = float(sum(tp >= (obj.push_seconds or obj.seconds) - 1e-9 for tp in push_times)) \
            if push_times else math.nan
    except Exception as exc:  # noqa: BLE001 - see Notes
        return penalty_result(obj, job.tag, "error", f"{type(exc).__name__}: {exc}")
    terms = term_values(status, m, push_times, obj)
    return {"tag": tuple(job.tag), "cost": total_cost(terms, obj), "status": status, "error": "",
            "terms": terms, "measures": m}

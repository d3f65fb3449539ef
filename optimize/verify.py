"""Re-check a tuning run's best candidates at the reference integration step, in every phase-reset mode.

``python -m optimize.verify RUN_DIR [--top 12] [--seconds 60] [--dt 1e-4] [--modes none both] [--write FILE]``

Tuning runs at a coarse step and for a short rollout (e.g. 0.25 ms, 20 s). A shipped gait must hold for longer
at the reference 0.1 ms step, so this tool takes the ``--top`` lowest-cost evaluations of the run (from
``evals.csv``, walking ones only), rebuilds each one's config from the run's base config and parameter space,
and rolls it out for ``--seconds`` in each of ``--modes`` on a process pool. A candidate passes when every mode
walks the whole time with mean speed, gait cycle and trunk pitch inside the acceptance box (the tuning issue's
criteria, below). The table is printed in cost order; ``--write`` saves the first passing candidate (lowest
tuning cost) as a config, with phase_reset.mode set to the first of ``--modes``.

With ``--calibrate`` (for runs tuned with ``objective.calibrate_resets``, whose reset phases are derived, not
tuned) each candidate's phi_off / phi_contact are first calibrated at the check's step on its own reset-free
walk (App. A.2), every mode then walks with them, and a candidate also has to keep the mean |phase jump| of
every reset mode at or below ``--max-jump`` (0.05 rad, the protocol's neutrality threshold). Each candidate
walks reset-free once (:func:`calibrated_checks`); its phases then serve every mode.
"""

from __future__ import annotations

import argparse
import csv
import math
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from cpgwalk.config import Config, ConfigError, dump_config, load_config, replace
from cpgwalk.experiments.neutral import (
    NEUTRAL_JUMP_RAD,
    calibrated_config,
    calibration_from,
    reset_jumps,
    walk_with_resets_on,
)
from cpgwalk.sim.batch import RolloutJob, rollout_batch

from .settings import load_settings
from .space import ParamSpace


@dataclass(frozen=True)
class Box:
    """Acceptance box of a shipped gait (tuning issue, "Must show")."""

    speed_mps: tuple[float, float] = (1.2, 1.6)
    cycle_s: tuple[float, float] = (0.9, 1.1)
    pitch_max_abs_rad: float = 0.2
    reset_jump_max_rad: float = float("inf")
    step_asymmetry_max: float = float("inf")  # session 20: |T_R - T_L| / mean over the walk's later half

    def failures(self, s: dict, seconds: float) -> list[str]:
        """What ``s`` (a :func:`cpgwalk.measures.summarize` dict) misses; empty if it passes."""
        out = []
        if s["status"] != "walking" or s["time_walked_s"] < seconds - 1e-9:
            out.append(f"{s['status']} at {s['time_walked_s']:.2f} s")
        v, c, p = s["mean_speed_mps"], s["gait_cycle_s"], s["trunk_pitch_max_abs_rad"]
        if not (self.speed_mps[0] <= v <= self.speed_mps[1]):
            out.append(f"speed {v:.3f} m/s")
        if not (isinstance(c, float) and self.cycle_s[0] <= c <= self.cycle_s[1]):
            out.append(f"cycle {c:.3f} s")
        if not (p <= self.pitch_max_abs_rad):
            out.append(f"|pitch| {p:.3f} rad")
        j = s.get("reset_jump_rad", 0.0)
        if not (j <= self.reset_jump_max_rad):
            out.append(f"reset jump {j:.3f} rad")
        a = s.get("step_asymmetry", math.nan)
        if math.isfinite(self.step_asymmetry_max) and not (a <= self.step_asymmetry_max):
            out.append(f"step asymmetry {a:.3f}")
        return out


def calibrated_job(args: tuple[Config, str, float, float, float]) -> dict:
    """Calibrate ``cfg``'s reset phases on its reset-free walk of ``seconds`` (App. A.2), then walk ``seconds``
    in ``mode`` with them: ``{"summary": ..., "config": calibrated config, "free": the reset-free walk's
    summary}`` (summary gains ``reset_jump_rad``, the mean |phase jump| after the 3 s transient, or after
    ``resets_on_s`` if later, and for a walk that did not fall ``rms_hip_rad``, ``rms_knee_rad``,
    ``rms_ankle_rad`` against Winter App. A).

    ``args`` is ``(cfg, mode, seconds, transient_s, resets_on_s)``; with ``resets_on_s`` > 0 the walk in ``mode``
    switches its resets on only at that time (:func:`cpgwalk.experiments.neutral.walk_with_resets_on`)."""
    cfg, mode, seconds, transient, resets_on = args
    res = calibrated_walks(cfg, (mode,), seconds, transient, resets_on)
    return {"summary": res["summaries"][mode], "config": res["configs"][mode], "free": res["free"]}


def calibrated_walks(cfg: Config, modes: tuple[str, ...], seconds: float, transient: float,
                     resets_on: float, workers: int | None = 1) -> dict:
    """:func:`calibrated_job` for several ``modes`` on one reset-free walk (it is walked once, the phases
    calibrated on it once): ``{"free": summary, "summaries": {mode: summary}, "configs": {mode: config}}``.
    Mode ``none``'s summary is the reset-free walk's (with its RMS); ``free`` is that walk's summary without
    the RMS unless ``none`` is among ``modes``.

    ``workers`` other than 1 (None: :func:`cpgwalk.sim.batch.map_jobs`'s default): after the reset-free walk
    (in this process), the walks of the resetting modes run on a process pool, with the same results as
    ``workers=1``."""
    from cpgwalk.measures import summarize
    from cpgwalk.sim.batch import map_jobs

    free, cal, error = _free_walk(cfg, seconds, transient)
    if cal is None:
        bad = {**summarize(free), "status": "uncalibrated", "time_walked_s": 0.0, "error": error}
        return {"summaries": {m: dict(bad) for m in modes}, "configs": dict.fromkeys(modes, cfg),
                "free": _free_summary(free, transient)}
    resetting = [m for m in modes if m != "none"]
    walked = dict(zip(resetting, map_jobs(_mode_walk_job, [(cfg, cal, m, seconds, transient, resets_on)
                                                           for m in resetting], workers=workers), strict=True))
    if "none" in modes:
        walked["none"] = (_measured(free, transient, cal, resets_on), calibrated_config(cfg, cal, "none"))
    summaries = {m: walked[m][0] for m in modes}
    configs = {m: walked[m][1] for m in modes}
    return {"summaries": summaries, "configs": configs,
            "free": summaries["none"] if "none" in summaries else _free_summary(free, transient)}


def _free_summary(free, transient: float) -> dict:
    """The reset-free walk's summary when mode none is not among the modes: without the RMS, with the step
    asymmetry (as :func:`_measured`'s)."""
    from cpgwalk.measures import step_times, summarize

    s = summarize(free, transient_s=transient)
    s["step_asymmetry"] = step_times(free, symmetry_from(free, transient, 0.0))["step_asymmetry"]
    return s


def calibrated_checks(cfgs: list[Config], modes: tuple[str, ...], seconds: float, transient: float,
                      resets_on: float, workers: int | None = None, progress: bool = False) -> list[dict]:
    """:func:`calibrated_walks` of each of ``cfgs`` (the candidates of ``optimize.verify --calibrate``), in order.

    Several candidates run one to a pool job (each walks reset-free once, then its resetting modes); a single
    candidate runs its resetting modes on the pool instead. Either way the results are those of
    :func:`calibrated_job` for every (candidate, mode), with one reset-free walk per candidate instead of one per
    (candidate, mode)."""
    from cpgwalk.sim.batch import map_jobs

    if len(cfgs) == 1:
        return [calibrated_walks(cfgs[0], modes, seconds, transient, resets_on, workers=workers)]
    return map_jobs(_calibrated_walks_job, [(c, modes, seconds, transient, resets_on) for c in cfgs],
                    workers=workers, progress=progress, desc="calibrate + walk")


def _calibrated_walks_job(args: tuple) -> dict:
    """One candidate of :func:`calibrated_checks`: ``(cfg, modes, seconds, transient, resets_on)`` ->
    :func:`calibrated_walks` in this process (it is a pool job itself)."""
    cfg, modes, seconds, transient, resets_on = args
    return calibrated_walks(cfg, modes, seconds, transient, resets_on, workers=1)


def _free_walk(cfg: Config, seconds: float, transient: float):
    """``cfg``'s reset-free walk of ``seconds`` and the reset phases calibrated on it (App. A.2): (trajectory,
    calibration or None, why not)."""
    from cpgwalk.sim.simulator import Simulator

    free = Simulator(replace(cfg, **{"nervous.phase_reset.mode": "none"})).rollout(seconds)
    try:
        return free, calibration_from(free, cfg, transient_s=transient), None
    except ConfigError as exc:
        return free, None, str(exc)


def _measured(traj, transient: float, cal, resets_on: float) -> dict:
    """The summary of one walk of :func:`calibrated_walks`: :func:`cpgwalk.measures.summarize` after
    ``transient`` [s], for a walk that did not fall the RMS of hip, knee, ankle against Winter App. A (the
    status table's measure), the mean |phase jump| at the calibrated phases (``reset_jump_rad``) and the step
    asymmetry from :func:`symmetry_from` on (``step_asymmetry``, :func:`cpgwalk.measures.step_times`)."""
    from cpgwalk.measures import step_times, summarize

    s = summarize(traj, transient_s=transient)
    if traj.status == "walking":
        from cpgwalk.plots import mean_joint_cycle, rms_vs_winter

        s.update({f"rms_{j}_rad": v for j, v in rms_vs_winter(mean_joint_cycle(traj, transient)).items()})
    j = reset_jumps(traj, cal.phi_off_rad, cal.phi_contact_rad, t_from=max(transient, resets_on))
    s["reset_jump_rad"] = j["mean_abs_rad"] if j["n"] else 0.0
    s["step_asymmetry"] = step_times(traj, symmetry_from(traj, transient, resets_on))["step_asymmetry"]
    return s


def symmetry_from(traj, transient: float, resets_on: float) -> float:
    """Where :func:`_measured` starts its step asymmetry [s]: the later half of the walk, and not before the
    transient or the resets' switch-on. Our choice: a limp grows out of a symmetric start over some cycles
    (``docs/gait/symmetry.txt``), so the first half would hide part of it."""
    return max(transient, resets_on, 0.5 * (traj.start_time + traj.end_time))


def _mode_walk_job(args: tuple) -> tuple[dict, Config]:
    """One resetting mode of :func:`calibrated_walks`: ``(cfg, calibration, mode, seconds, transient,
    resets_on)`` -> (summary, the calibrated config in ``mode``)."""
    cfg, cal, mode, seconds, transient, resets_on = args
    cc = calibrated_config(cfg, cal, mode)
    return _measured(walk_with_resets_on(cc, seconds, resets_on), transient, cal, resets_on), cc


def candidates(run: Path, top: int, walking_only: bool = True,
               unassisted: bool = False) -> list[tuple[int, int, float, Config]]:
    """The ``top`` lowest-cost evaluations of ``run`` (walking ones only unless ``walking_only`` is False) as
    (generation, index, cost, config); duplicates of the same parameter values are skipped. ``unassisted``:
    the configs without the step-1 support, and "walking" means that the run without it walked the whole
    rollout (the ``time_walked_s`` an ``objective.unassisted_weight`` evaluation records)."""
    from .objective import without_support

    base = load_config(run / "config.yaml")
    settings = load_settings(run / "tune.yaml")
    space = ParamSpace.from_settings(settings.space, base)
    T = settings.objective.seconds

    def walked(r: dict) -> bool:
        if unassisted:
            return r["status"] == "walking" and float(r["m_time_walked_s"]) >= T - 1e-9
        return r["status"] == "walking"

    with open(run / "evals.csv", newline="") as fh:
        rows = [r for r in csv.DictReader(fh) if (walked(r) or not walking_only) and r["failed"] == "0"]
    rows.sort(key=lambda r: (float(r["cost"]), int(r["generation"]), int(r["index"])))
    out, seen = [], set()
    for r in rows:
        values = np.array([float(r[n]) for n in space.names])
        key = tuple(np.round(values, 12))
        if key in seen:
            continue
        seen.add(key)
        cfg = space.decode(space.to_unit(values))
        out.append((int(r["generation"]), int(r["index"]), float(r["cost"]),
                    without_support(cfg) if unassisted else cfg))
        if len(out) == top:
            break
    return out


CONFIRM_COLUMNS = ["rank_fast", "generation", "index", "cost_fast", "status_fast", "cost_reference",
                   "status_reference", "rank_reference", "time_walked_s", "speed_mps", "gait_cycle_s",
                   "pitch_rms_rad", "dt_fast_s", "dt_reference_s"]
"""Columns of ``confirm.csv`` (the 0.1 ms confirmation of a ``cpgwalk tune --fast`` run)."""


def confirm_fast(tuner, pool, eval_fn, top: int = 8) -> dict:
    """The automatic confirmation of a ``cpgwalk tune --fast`` run at the reference step (0.1 ms).

    The ``top`` lowest-cost evaluations of the search (at ``integrator.fast_dt_s``) are evaluated again, with the
    same objective, at :data:`cpgwalk.fast.REFERENCE_DT_S`. Both costs are recorded (``confirm.csv``, one row per
    candidate, and ``run.json["confirmation"]``); the candidate with the lowest cost at the reference step is
    written as ``best.yaml`` at the reference step (``best.json`` gets the confirmation), and the search's own
    best is kept as ``best_fast.yaml`` at the fast step.

    Parameters
    ----------
    tuner : :class:`optimize.runner.Tuner` of the finished search
    pool : the :class:`optimize.executors.EvalPool` it ran on
    eval_fn : the evaluation function (``optimize.objective.evaluate``)
    top : number of candidates to re-evaluate

    Returns
    -------
    dict
        The confirmation record (also in ``run.json``), with a one-line ``summary``.
    """
    import json
    import shutil

    from cpgwalk.fast import REFERENCE_DT_S
    from cpgwalk.io import json_safe, write_json

    from .objective import EvalJob

    folder = tuner.folder
    cands = candidates(folder.path, top, walking_only=False)
    dt_fast = tuner.base.integrator.dt_s
    obj = tuner.settings.objective
    jobs = [EvalJob(replace(cfg, **{"integrator.dt_s": REFERENCE_DT_S}), obj, (g, k)) for g, k, _, cfg in cands]
    outs = pool.map(eval_fn, jobs) if jobs else []
    fast_status = {}
    with open(folder.evals, newline="") as fh:
        for r in csv.DictReader(fh):
            fast_status[(int(r["generation"]), int(r["index"]))] = r["status"]
    rows = []
    for rank, ((g, k, cost, _), o) in enumerate(zip(cands, outs, strict=True)):
        v = o.value or {"cost": float("inf"), "status": "failed", "measures": {}}
        m = v.get("measures", {})
        rows.append({"rank_fast": rank, "generation": g, "index": k, "cost_fast": cost,
                     "status_fast": fast_status.get((g, k), ""), "cost_reference": float(v["cost"]),
                     "status_reference": v["status"], "time_walked_s": m.get("time_walked_s"),
                     "speed_mps": m.get("speed_mps"), "gait_cycle_s": m.get("gait_cycle_s"),
                     "pitch_rms_rad": m.get("pitch_rms_rad"), "dt_fast_s": dt_fast,
                     "dt_reference_s": REFERENCE_DT_S})
    order = sorted(range(len(rows)), key=lambda i: (rows[i]["cost_reference"], i))
    for r_ref, i in enumerate(order):
        rows[i]["rank_reference"] = r_ref
    folder.write_table(folder.path / "confirm.csv", CONFIRM_COLUMNS, rows)
    rec: dict = {"reference_dt_s": REFERENCE_DT_S, "dt_fast_s": dt_fast, "top": top, "n": len(rows),
                 "candidates": rows}
    if rows:
        i = order[0]
        best, (g, k, _, cfg) = rows[i], cands[i]
        rel = abs(best["cost_reference"] - best["cost_fast"]) / max(abs(best["cost_fast"]), 1e-12)
        rec.update(chosen={"generation": g, "index": k, "rank_fast": i, "cost_fast": best["cost_fast"],
                           "cost_reference": best["cost_reference"], "status_reference": best["status_reference"],
                           "rel_cost_change": rel},
                   fast_best_is_reference_best=i == 0,
                   summary=(f"confirmed at {REFERENCE_DT_S:g} s: candidate {g}/{k} (rank {i} of the search at "
                            f"{dt_fast:g} s) has the lowest cost, {best['cost_reference']:.6g} at the reference "
                            f"step vs {best['cost_fast']:.6g} at the fast step ({best['status_reference']}); "
                            f"best.yaml is written at {REFERENCE_DT_S:g} s"))
        if folder.best_yaml.exists():
            shutil.copyfile(folder.best_yaml, folder.path / "best_fast.yaml")
        ref_cfg = replace(cfg, **{"integrator.dt_s": REFERENCE_DT_S})
        import dataclasses

        from .records import tuned_name

        ref_cfg = dataclasses.replace(ref_cfg, name=tuned_name(tuner.base.name))
        dump_config(ref_cfg, folder.best_yaml, header="\n".join([
            f"cpgwalk tune --fast: best parameters of run {folder.path}, confirmed at the reference step",
            f"command: {' '.join(tuner.request.command) or '(python API)'}",
            f"searched at dt = {dt_fast:g} s (integrator.fast_dt_s); the {len(rows)} lowest-cost candidates "
            f"re-evaluated at dt = {REFERENCE_DT_S:g} s (confirm.csv)",
            f"chosen: generation {g}, evaluation {k} (rank {i} at the fast step): cost {best['cost_reference']:.6g} "
            f"at {REFERENCE_DT_S:g} s, {best['cost_fast']:.6g} at {dt_fast:g} s ({best['status_reference']})",
            "the search's own best at the fast step: best_fast.yaml"]))
        info = {}
        if folder.best_json.exists():
            try:
                info = json.loads(folder.best_json.read_text())
            except json.JSONDecodeError:
                info = {}
        info["confirmation"] = rec
        write_json(folder.best_json, info)
    else:
        rec["summary"] = "nothing to confirm (no finished evaluation)"
    tuner.meta["confirmation"] = json_safe({k: v for k, v in rec.items() if k != "candidates"})
    folder.write_meta(tuner.meta)
    return rec


def with_mode(cfg: Config, mode: str, dt: float) -> Config:
    return replace(cfg, **{"nervous.phase_reset.mode": mode, "integrator.dt_s": dt})


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m optimize.verify", description=__doc__.split("\n\n")[0])
    ap.add_argument("run", type=Path, help="tuning run folder (with config.yaml, tune.yaml, evals.csv)")
    ap.add_argument("--top", type=int, default=12, help="candidates to check, lowest tuning cost first")
    ap.add_argument("--seconds", type=float, default=60.0)
    ap.add_argument("--dt", type=float, default=1e-4, help="integration step of the check [s]")
    ap.add_argument("--modes", nargs="+", default=["none", "both"], choices=["none", "off", "contact", "both"])
    ap.add_argument("--workers", type=int, default=None)
    ap.add_argument("--write", type=Path, default=None, help="save the first passing candidate here (YAML)")
    ap.add_argument("--calibrate", action="store_true",
                    help="calibrate each candidate's reset phases at the check's step first (App. A.2)")
    ap.add_argument("--speed", type=float, nargs=2, default=(1.2, 1.6), metavar=("LO", "HI"),
                    help="accepted mean speed [m/s] (1.2 1.6)")
    ap.add_argument("--pitch", type=float, default=Box.pitch_max_abs_rad, metavar="RAD",
                    help="largest accepted |trunk pitch| [rad] (0.2)")
    ap.add_argument("--max-jump", type=float, default=NEUTRAL_JUMP_RAD,
                    help="with --calibrate: largest mean |phase jump| of a reset mode [rad] (0.05)")
    ap.add_argument("--resets-on", type=float, default=0.0, metavar="S",
                    help="with --calibrate: every reset mode walks without resets until S seconds, then switches them "
                         "on (the robustness protocol's resets_on_s; 0: resets from the start)")
    ap.add_argument("--first", action="store_true",
                    help="check one candidate at a time, lowest tuning cost first, and stop at the first that "
                         "passes: the same candidate is written as without it, the table ends there")
    ap.add_argument("--unassisted", action="store_true",
                    help="check each candidate with the step-1 support (nervous.tracking.support) removed, "
                         "ranked by the evaluations that walked without it (objective.unassisted_weight runs)")
    a = ap.parse_args(argv)
    if a.resets_on and not a.calibrate:
        print("error: --resets-on needs --calibrate", file=sys.stderr)
        return 2
    if not 0.0 <= a.resets_on < a.seconds:
        print(f"error: --resets-on {a.resets_on:g}: allowed range is [0, --seconds = {a.seconds:g}) s", file=sys.stderr)
        return 2
    try:
        cands = candidates(a.run, a.top, unassisted=a.unassisted)
        if not cands:
            raise ConfigError(f"{a.run}/evals.csv: no walking evaluation to check")
        all_jobs = [RolloutJob(with_mode(cfg, m, a.dt), a.seconds, tag=(i, m))
                    for i, (_, _, _, cfg) in enumerate(cands) for m in a.modes]
    except (ConfigError, OSError, KeyError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    res: dict = {}
    calibrated: dict = {}

    def check(jobs: list) -> None:
        """Walk ``jobs`` (every mode of some candidates) into ``res`` (and ``calibrated``)."""
        if a.calibrate:  # one reset-free walk per candidate, its phases calibrated once for every mode
            config_of = {j.tag[0]: j.config for j in jobs}
            modes = tuple(dict.fromkeys(j.tag[1] for j in jobs))
            out = calibrated_checks([with_mode(c, "none", a.dt) for c in config_of.values()], modes, a.seconds,
                                    3.0, a.resets_on, workers=a.workers, progress=True)
            for i, o in zip(config_of, out, strict=True):
                res.update({(i, m): o["summaries"][m] for m in modes})
                calibrated.update({(i, m): o["configs"][m] for m in modes})
        else:
            res.update({r["tag"]: r["summary"] for r in rollout_batch(jobs, workers=a.workers, progress=True)})

    if a.calibrate:
        box = Box(speed_mps=tuple(a.speed), pitch_max_abs_rad=a.pitch, reset_jump_max_rad=a.max_jump)
    else:
        box = Box(speed_mps=tuple(a.speed), pitch_max_abs_rad=a.pitch)
    if not a.first:
        check(all_jobs)
    chosen = None
    print(f"{'gen':>4} {'idx':>3} {'cost':>8}  " + "  ".join(f"{m:>28}" for m in a.modes) + "  verdict")
    for i, (g, k, cost, cfg) in enumerate(cands):
        if a.first:
            if chosen is not None:
                break
            check([j for j in all_jobs if j.tag[0] == i])
        cells, fails = [], []
        for m in a.modes:
            s = res[(i, m)]
            cells.append(f"{s['time_walked_s']:5.1f}s {s['mean_speed_mps']:5.3f}m/s {s['gait_cycle_s']:5.3f}s "
                         f"{s['trunk_pitch_max_abs_rad']:4.2f}"
                         + (f" j{s.get('reset_jump_rad', 0.0):.3f}" if a.calibrate else ""))
            fails += [f"{m}: {f}" for f in box.failures(s, a.seconds)]
        print(f"{g:>4} {k:>3} {cost:8.2f}  " + "  ".join(f"{c:>28}" for c in cells) + "  "
              + ("PASS" if not fails else "; ".join(fails)))
        if not fails and chosen is None:
            chosen = (g, k, cost, calibrated.get((i, a.modes[0]), cfg))
    if chosen is None:
        print(f"no candidate passes in all of {a.modes} for {a.seconds:g} s at dt = {a.dt:g} s")
        return 1
    g, k, cost, cfg = chosen
    print(f"first passing candidate: generation {g}, index {k}, tuning cost {cost:.4g}")
    if a.write:
        dump_config(with_mode(cfg, a.modes[0], a.dt), a.write,
                    header=f"{a.run}: evaluation {g}/{k} (tuning cost {cost:.6g}), verified by python -m "
                           f"optimize.verify at dt = {a.dt:g} s for {a.seconds:g} s in modes {' '.join(a.modes)}")
        print(f"wrote {a.write}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

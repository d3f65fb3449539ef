"""Fit a gait's steady cycle to Winter's, by Levenberg-Marquardt: ``python -m optimize.fit CFG --out DIR``.

Why: CMA-ES (``cpgwalk tune``) sees one number per walk. Around our gaits most of its samples fall (2-11 of 24
walked per generation in the session-13 probe from the default), so it learns slowly in 64 dimensions. But a
walking gait's mean cycle is a smooth function of the nervous-system parameters, and the difference between it
and Winter's cycle (606 numbers, not one) says which way to move. So this tool fits the cycle by damped
Gauss-Newton steps (Levenberg-Marquardt, with a trust radius) on a finite-difference Jacobian. It is our tool,
in place of the paper's trial and error (Sect. 2.4), like the tuner; nothing in it is from the paper.

1. **Residuals.** The gait walks ``--seconds`` (12 s) without phase resetting at ``--dt`` (0.1 ms) from its
   initial state. Over its complete cycles after ``--transient`` (4 s), each leg's mean hip, knee and ankle
   angle on Winter's 1 % grid minus Winter App. A (:func:`cpgwalk.plots.rms_vs_winter`'s reference), divided by
   sqrt(2 x 101) and weighted by ``--joints``; so ``sum(r**2)`` is the mean over the two legs of
   ``sum_j w_j^2 RMS_j^2``. Both legs count, so an asymmetric gait costs more (App. A.2's one phi_off and one
   phi_contact cannot be neutral for two legs that differ). Then four more:
   ``w_speed (v - v*)``, ``w_cycle (T - T*)``, ``w_effort sum_m a_m^2`` and ``w_pitch mean(theta_trunk)``, all
   over the same window. With ``--hip-reference symmetric_trunk`` (session 21; default winter) the hip's
   residual is taken against Winter's thigh minus the even part of his trunk line
   (:func:`cpgwalk.reference.winter_segments`): the hip a left-right symmetric body can have, where App. A's
   hip carries a right-side trunk swing (``docs/gait/hip_floor.py``); the logged RMS stays App. A's. With
   ``--w-symmetry`` above 0 (session 19; default 0, the vector is then as before) two
   more: ``w_symmetry`` times the right-minus-left oscillator phase at foot contact and at foot-off
   (:func:`cpgwalk.experiments.neutral.leg_asymmetry`), so that a gait that limps costs more. Their default
   weights are our choices. With ``--residual-mode both`` the residual walk has phase resetting (mode both, the
   shipped mode) at the current iterate's calibrated phases, from the initial state, so the fit sees the gait
   that is shipped and judged; the current cost is then re-measured after each accepted step, whose phases the
   check recalibrated.
2. **Jacobian.** Forward differences of step ``--h`` (0.004) in the tuner's normalised space (the ``space`` of
   ``--tune-config``, :class:`optimize.space.ParamSpace`: the same parameters and bounds as ``cpgwalk tune``).
   A column whose walk falls is left 0: that parameter does not move in this iteration.
3. **Steps.** The bounded damped least-squares step ``min |J d + r|^2 + mu |d|^2`` with ``|d_i| <= radius`` and
   ``u + d`` in [0, 1] (:func:`scipy.optimize.lsq_linear`, BVLS), for the trust radius times each of
   ``--fractions`` (1, 1/2, 1/4, 1/8).
4. **Check.** A step counts only if its gait walks ``--check-seconds`` (30 s) without resets and, with its
   reset phases calibrated on that walk (App. A.2, :func:`optimize.verify.calibrated_walks`), in each of
   ``--check-modes`` (default both; ``off contact both`` walks every reset mode, as the final check does) with
   the resets switched on at ``--resets-on`` (8 s; 0: from the initial state), all inside the box
   (``--speed``, cycle 0.9-1.1 s, ``--pitch``, the mean |phase jump| ``--max-jump``, and with
   ``--max-asymmetry`` (session 20; default inf, no bound) the step asymmetry ``|T_R - T_L| / mean`` of every
   walk over its later half, :func:`optimize.verify.symmetry_from`). The residual walk alone does not see a gait
   that falls after 20 s, whose reset map drifts, or that limps in a mode it does not walk.
5. **Accept.** The lowest cost among the steps that pass, if it is lower than the current one. The radius then
   grows by 1.5 (the full step won, up to ``--max-radius``) or becomes the winner's; when no step passes it
   shrinks by 4, with the same Jacobian. The run stops after ``--iterations`` or when the radius falls below
   ``--min-radius``.
With ``--method compass`` (session 19) steps 2, 3 and 5 are replaced by a compass search, one parameter at a
time (:mod:`optimize.compass`): every iteration walks each parameter's move of +-its step (starting at
``--radius``) in the residual walk, then applies the moves that lowered the cost, best first, each checked as in
step 4 and kept when it passes and still lowers the cost (at most ``--moves`` per iteration); the steps of the
parameters that did not move shrink. ``--h``, ``--damping``, ``--fractions`` and ``--max-radius`` are unused there.

6. **Final check.** As :mod:`optimize.cocontraction`'s: the accepted gaits, the last first, walk
   ``--final-seconds`` (60 s) at ``--final-dt`` (0.1 ms) in ``--final-modes`` (all four) from the initial state,
   phases calibrated; the first that passes is written to ``--write`` and ``DIR/best.yaml``.

Nothing here is random, so a run is deterministic, serial or parallel. ``DIR`` holds ``iterations.jsonl``
(one line per iteration), ``iter_NNN.yaml`` (each accepted gait, ``iter_000.yaml`` the start), ``state.json``
(where the run is, and the search's wall time over all its sessions) and ``run.json`` (command, wall time of the
search and the last final check, the final check). The same command again continues
where it stopped; other options or another start config give one line and change nothing.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

from cpgwalk.config import RESETTING_MODES, Config, ConfigError, dump_config, load_config, replace
from cpgwalk.io import atomic_write_text, json_safe
from cpgwalk.validate import check_file_in_folder

from .records import config_hash, write_result
from .verify import Box

JOINTS = ("hip", "knee", "ankle")
RESIDUAL_MODES = ("none", "both")  # reset modes of the residual walk (both: the shipped mode)
METHODS = ("lm", "compass")  # the search: Levenberg-Marquardt steps, or one coordinate at a time (optimize.compass)
HIP_REFERENCES = ("winter", "symmetric_trunk")  # the hip residual's reference (session 21; docs/gait/hip_floor.txt)
GROW, SHRINK = 1.5, 4.0  # trust-radius factors after a full step / after no passing step (our choices)


@dataclass(frozen=True)
class FitSettings:
    """The options of a fit (module docstring; the CLI's flags, same names). Units: s, rad, m/s."""

    seconds: float = 12.0
    transient: float = 4.0
    dt: float = 1.0e-4
    joints: dict = field(default_factory=lambda: {"hip": 1.0, "knee": 1.0, "ankle": 1.0})
    speed_target: float = 1.4
    w_speed: float = 2.0  # rad per m/s
    cycle_target: float = 1.0
    w_cycle: float = 1.0  # rad per s
    w_effort: float = 0.02  # rad per unit of sum a^2
    w_pitch: float = 0.5  # rad per rad
    w_symmetry: float = 0.0  # rad per rad of right-minus-left phase at contact and foot-off (0: not in the vector)
    h: float = 0.004
    damping: float = 1.0e-3
    radius: float = 0.02
    min_radius: float = 2.0e-4
    max_radius: float = 0.05
    iterations: int = 20
    check_seconds: float = 30.0
    resets_on: float = 8.0
    speed: tuple = (1.3, 1.5)
    pitch: float = 0.3
    max_jump: float = 0.05
    fractions: tuple = (1.0, 0.5, 0.25, 0.125)  # of the radius, one candidate step each
    residual_mode: str = "none"  # reset mode of the residual walk: none, or both (the shipped mode)
    check_modes: tuple = ("both",)  # reset modes step 4's check walks, besides none (calibrated phases)
    method: str = "lm"  # lm: the steps 2-5 above; compass: one coordinate at a time (optimize.compass)
    moves: int = 12  # compass: at most this many accepted moves per iteration
    max_asymmetry: float = math.inf  # step 4's bound on each mode's step asymmetry (inf: none)
    hip_reference: str = "winter"  # the hip residual's reference: winter (App. A's hip), or symmetric_trunk

    def check(self) -> None:
        """Raise ``ConfigError`` naming the first bad option."""
        pos = {"--seconds": self.seconds, "--dt": self.dt, "--h": self.h, "--radius": self.radius,
               "--min-radius": self.min_radius, "--max-radius": self.max_radius,
               "--check-seconds": self.check_seconds}
        for flag, v in pos.items():
            if not (isinstance(v, (int, float)) and v > 0 and math.isfinite(v)):
                raise ConfigError(f"{flag} {v}: must be a positive number")
        if not 0.0 <= self.transient <= self.seconds - 3.0:
            raise ConfigError(f"--transient {self.transient}: must lie in [0, --seconds - 3] (three cycles to fit)")
        if self.dt > 1e-3:
            raise ConfigError(f"--dt {self.dt}: must lie in (0, 1e-3] s")
        if not self.h < 0.1:
            raise ConfigError(f"--h {self.h}: must be below 0.1 (a fraction of each parameter's range)")
        if not self.min_radius <= self.radius <= self.max_radius:
            raise ConfigError(f"--radius {self.radius}: must lie in [--min-radius, --max-radius] = "
                              f"[{self.min_radius}, {self.max_radius}]")
        for flag, v in (("--w-speed", self.w_speed), ("--w-cycle", self.w_cycle), ("--w-effort", self.w_effort),
                        ("--w-pitch", self.w_pitch), ("--w-symmetry", self.w_symmetry),
                        ("--damping", self.damping)):
            if not (v >= 0 and math.isfinite(v)):
                raise ConfigError(f"{flag} {v}: must be >= 0")
        bad = set(self.joints) - set(JOINTS)
        if bad or not all(v >= 0 and math.isfinite(v) for v in self.joints.values()) or not any(
                self.joints.values()):
            raise ConfigError(f"--joints {self.joints}: give hip, knee, ankle weights >= 0, not all 0")
        if not isinstance(self.iterations, int) or self.iterations < 1:
            raise ConfigError(f"--iterations {self.iterations}: must be at least 1")
        if not 0.0 <= self.resets_on < self.check_seconds - 3.0:
            raise ConfigError(f"--resets-on {self.resets_on}: must lie in [0, --check-seconds - 3) s (0: from the "
                              f"initial state, as the final check)")
        fr = self.fractions
        if not fr or not all(0.0 < f <= 1.0 for f in fr) or list(fr) != sorted(fr, reverse=True) or fr[0] != 1.0:
            raise ConfigError(f"--fractions {list(fr)}: give fractions of the radius in (0, 1], largest first, "
                              f"the first 1")
        if self.residual_mode not in RESIDUAL_MODES:
            raise ConfigError(f"--residual-mode {self.residual_mode!r}: expected {' or '.join(RESIDUAL_MODES)}")
        if not valid_check_modes(self.check_modes):
            raise ConfigError(f"--check-modes {' '.join(map(str, self.check_modes))}: give one or more of "
                              f"{', '.join(RESETTING_MODES)}, each once (the check always walks none)")
        if not 0.0 < self.speed[0] < self.speed[1]:
            raise ConfigError(f"--speed {self.speed[0]} {self.speed[1]}: expected 0 < LO < HI [m/s]")
        if not (isinstance(self.max_asymmetry, (int, float)) and self.max_asymmetry > 0):
            raise ConfigError(f"--max-asymmetry {self.max_asymmetry}: must be above 0 (inf: no bound)")
        if self.method not in METHODS:
            raise ConfigError(f"--method {self.method!r}: expected {' or '.join(METHODS)}")
        if not isinstance(self.moves, int) or isinstance(self.moves, bool) or self.moves < 1:
            raise ConfigError(f"--moves {self.moves}: must be a whole number, at least 1")
        if self.hip_reference not in HIP_REFERENCES:
            raise ConfigError(f"--hip-reference {self.hip_reference!r}: expected {' or '.join(HIP_REFERENCES)}")

    @property
    def box(self) -> Box:
        return Box(speed_mps=tuple(self.speed), pitch_max_abs_rad=self.pitch, reset_jump_max_rad=self.max_jump,
                   step_asymmetry_max=self.max_asymmetry)


def valid_check_modes(modes) -> bool:
    """Whether ``modes`` is a non-empty sequence of :data:`cpgwalk.config.RESETTING_MODES`, each once (the fit's
    ``check_modes``; also the stage files' check)."""
    return bool(modes) and all(m in RESETTING_MODES for m in modes) and len(set(modes)) == len(modes)


def residuals(cfg: Config, s: FitSettings) -> tuple[np.ndarray | None, dict]:
    """The residual vector of step 1 (``None`` when the walk falls or has under two cycles per leg) and
    ``{"status", "walked_s", "rms": {leg: {joint: rad}}, "speed_mps", "cycle_s", "effort", "pitch_rad"}``."""
    from cpgwalk.measures import exact_mean, gait_cycles
    from cpgwalk.plots import leg_cycles, mean_joint_cycle, rms_vs_winter, winter_difference
    from cpgwalk.reference import winter_segments
    from cpgwalk.sim.simulator import Simulator

    c = replace(cfg, **{"nervous.phase_reset.mode": s.residual_mode, "integrator.dt_s": s.dt})
    tr = Simulator(c).rollout(s.seconds)
    info: dict = {"status": tr.status, "walked_s": float(tr.end_time - tr.start_time)}
    if tr.status != "walking":
        return None, info
    parts, rms = [], {}
    hip_ref = winter_segments() if s.hip_reference == "symmetric_trunk" else None
    for leg, side in ((0, "right"), (1, "left")):
        cyc = leg_cycles(tr, s.transient, leg, fallback=False)
        if cyc.n < 2:
            info["status"] = f"{cyc.n} cycle(s) of the {side} leg after {s.transient:g} s"
            return None, info
        mc = mean_joint_cycle(tr, leg=leg, cycles=cyc)
        d = winter_difference(mc)
        if hip_ref is not None:
            d["hip"] = np.interp(hip_ref["pct"], mc["pct"], mc["hip"]) - hip_ref["hip_symmetric_trunk"]
        rms[side] = rms_vs_winter(mc)
        parts += [s.joints.get(j, 0.0) * d[j] / math.sqrt(2 * len(d[j])) for j in JOINTS]
    late = tr.t >= tr.start_time + s.transient
    t, x = tr.t[late], tr.com[late, 0]
    speed = float((x[-1] - x[0]) / (t[-1] - t[0]))
    cycle = exact_mean(gait_cycles(tr, tr.start_time + s.transient)["cycle_s"])
    effort = math.fsum((tr.act[late] ** 2).ravel()) / int(late.sum())
    pitch = exact_mean(tr.trunk_pitch[late])
    info.update(rms=rms, speed_mps=speed, cycle_s=cycle, effort=effort, pitch_rad=pitch)
    extra = [s.w_speed * (speed - s.speed_target), s.w_cycle * (cycle - s.cycle_target), s.w_effort * effort,
             s.w_pitch * pitch]
    if s.w_symmetry > 0.0:
        from cpgwalk.experiments.neutral import leg_asymmetry

        a = leg_asymmetry(tr, c, tr.start_time + s.transient)
        info["asymmetry_rad"] = {"contact": a["contact_rad"], "off": a["off_rad"]}
        if math.isnan(a["contact_rad"]) or math.isnan(a["off_rad"]):
            info["status"] = f"no foot events of both legs after {s.transient:g} s"
            return None, info
        extra += [s.w_symmetry * a["contact_rad"], s.w_symmetry * a["off_rad"]]
    return np.concatenate([*parts, np.array(extra)]), info


def cost_of(r) -> float:
    """``sum r^2`` of a residual vector (a :func:`candidate`'s ``r``), ``inf`` for a walk that fell (``None``)."""
    return math.inf if r is None else float(np.sum(np.asarray(r, dtype=float) ** 2))


def _rms_text(rms: dict) -> str:
    """``{leg: {joint: rad}}`` as the log lines write it: ``right h / k / a; left h / k / a``."""
    return "; ".join(f"{side} " + " / ".join(f"{rms[side][j]:.3f}" for j in JOINTS) for side in rms)


def _residual_job(args: tuple[Config, FitSettings]) -> tuple[list | None, dict]:
    r, info = residuals(*args)
    return (None if r is None else r.tolist()), info


def candidate(cfg: Config, s: FitSettings, workers: int | None = 1) -> dict:
    """Residuals, then step 4's check: ``{"r", "info", "passed", "fails", "config" (phases calibrated),
    "check": {mode: {"walked_s", "speed_mps", "jump_rad", "step_asymmetry"}}}``. ``workers`` other than 1: the
    check's resetting modes walk on a pool (the same results)."""
    from .verify import calibrated_walks

    r, info = residuals(cfg, s)
    out = {"r": None if r is None else r.tolist(), "info": info, "passed": False, "fails": [], "config": cfg,
           "check": {}}
    if r is None:
        out["fails"] = [f"residual walk: {info['status']}"]
        return out
    res = calibrated_walks(replace(cfg, **{"integrator.dt_s": s.dt}), tuple(s.check_modes), s.check_seconds, 3.0,
                           s.resets_on, workers=workers)
    box, fails = s.box, []
    for mode, summ in (("none", res["free"]), *res["summaries"].items()):
        f = box.failures(summ, s.check_seconds)
        fails += [f"{mode}: {x}" for x in f]
        out["check"][mode] = {"walked_s": summ["time_walked_s"], "speed_mps": summ["mean_speed_mps"],
                              "jump_rad": summ.get("reset_jump_rad"),
                              "step_asymmetry": summ.get("step_asymmetry")}
    pr = res["configs"][s.check_modes[0]].nervous.phase_reset
    out.update(passed=not fails, fails=fails, config=replace(cfg, **{
        "nervous.phase_reset.phi_off_rad": pr.phi_off_rad, "nervous.phase_reset.phi_contact_rad": pr.phi_contact_rad}))
    return out


def _candidate_job(args: tuple[Config, FitSettings]) -> dict:
    """:func:`candidate` on a pool worker (its check serial)."""
    return candidate(*args)


def jacobian(space, u: np.ndarray, r0: np.ndarray, s: FitSettings, workers: int | None) -> tuple[np.ndarray, int]:
    """Forward-difference Jacobian (len(r0), n) at ``u`` (step 2) and the number of columns left 0."""
    from cpgwalk.sim.batch import map_jobs

    steps = np.where(u + s.h <= 1.0, s.h, -s.h)
    us = [u + steps[i] * (np.arange(space.n) == i) for i in range(space.n)]
    res = map_jobs(_residual_job, [(space.decode(x), s) for x in us], workers=workers)
    J = np.zeros((len(r0), space.n))
    bad = 0
    for i, (ri, _) in enumerate(res):
        if ri is None:
            bad += 1
        else:
            J[:, i] = (np.asarray(ri) - r0) / steps[i]
    return J, bad


def lm_step(J: np.ndarray, r: np.ndarray, u: np.ndarray, radius: float, damping: float) -> np.ndarray:
    """Step 3: ``d`` minimising ``|J d + r|^2 + damping |d|^2`` with ``|d_i| <= radius`` and ``0 <= u + d <= 1``."""
    from scipy.optimize import lsq_linear

    n = J.shape[1]
    A = np.vstack([J, math.sqrt(damping) * np.eye(n)])
    b = np.concatenate([-r, np.zeros(n)])
    lo = np.minimum(np.maximum(-u, -radius), 0.0)
    hi = np.maximum(np.minimum(1.0 - u, radius), 0.0)
    return lsq_linear(A, b, bounds=(lo, hi + 1e-15), method="bvls").x


def _space(cfg: Config, tune_config: str):
    from .settings import load_settings
    from .space import ParamSpace

    return ParamSpace.from_settings(load_settings(tune_config).space, cfg)


def _load_state(out: Path) -> dict | None:
    p = out / "state.json"
    if not p.exists():
        return None
    try:
        st = json.loads(p.read_text())
        for key in ("iteration", "current", "cost", "radius", "files", "done", "args"):
            st[key]
    except (json.JSONDecodeError, KeyError, TypeError) as exc:
        raise ConfigError(f"{p}: not a fit state file ({exc!r}); remove the folder or pick another --out") from exc
    return st


def run(cfg: Config, out: Path, s: FitSettings, tune_config: str = "configs/tune_ankle.yaml",
        workers: int | None = None, log=print) -> list[Path]:
    """Steps 1-5 of the module docstring; returns the accepted gaits' files in order (resumes from ``out``)."""
    from cpgwalk.sim.batch import map_jobs

    s.check()
    args = json_safe({"start_config": config_hash(cfg), "tune_config": str(tune_config), **asdict(s)})
    out.mkdir(parents=True, exist_ok=True)
    st = _load_state(out)
    if st is not None:
        defaults = json_safe(asdict(FitSettings()))  # an option newer than the run's state file: its default
        for key, v in args.items():
            if st["args"].get(key, defaults.get(key)) != v:
                what = "another start config" if key == "start_config" else (
                    f"{key} = {st['args'].get(key, defaults.get(key))!r}, now {v!r}")
                raise ConfigError(f"{out / 'state.json'}: this run was started with {what}; resume with the same "
                                  f"config and options or pick another --out")
    log_path = out / "iterations.jsonl"
    t_session, wall_before = time.time(), (st or {}).get("wall_s", 0.0)

    def save(state: dict) -> None:  # state.json, with the search's wall time over all sessions
        state["wall_s"] = wall_before + time.time() - t_session
        atomic_write_text(out / "state.json", json.dumps(json_safe(state)))

    if st is None:
        first = _candidate_job((cfg, s))
        if not first["passed"]:
            raise ConfigError("fit: the start does not pass the check itself: " + "; ".join(first["fails"]))
        r0 = np.asarray(first["r"])
        dump_config(first["config"], out / "iter_000.yaml", "optimize.fit: the start, its reset phases calibrated")
        atomic_write_text(log_path, json.dumps(json_safe({"iteration": 0, "accepted": True, "cost": float(r0 @ r0),
                                                          "info": first["info"], "check": first["check"]})) + "\n")
        st = {"iteration": 0, "current": "iter_000.yaml", "cost": float(r0 @ r0), "radius": s.radius,
              "files": ["iter_000.yaml"], "done": False, "args": args}
        save(st)
    # lines of iterations a kill cut off before state.json recorded them are dropped (they are run again)
    rows = []
    for line in log_path.read_text().splitlines():
        try:
            if json.loads(line)["iteration"] <= st["iteration"]:
                rows.append(line)
        except (json.JSONDecodeError, KeyError, TypeError):
            pass
    atomic_write_text(log_path, "".join(x + "\n" for x in rows))
    J = None
    while not st["done"]:
        if st["iteration"] >= s.iterations or st["radius"] < s.min_radius:
            st["done"] = True
            break
        t0 = time.time()
        cur = load_config(out / st["current"])
        space = _space(cur, tune_config)
        u = np.clip(space.x0, 0.0, 1.0)
        if s.method == "compass":
            _compass_iteration(st, cur, space, u, s, out, tune_config, workers, log, t0)
            save(st)
            continue
        if J is None:
            r0, info0 = residuals(space.decode(u), s)
            if r0 is None:
                raise ConfigError(f"fit: {out / st['current']} no longer walks its residual walk ({info0['status']})")
            J, bad = jacobian(space, u, r0, s, workers)
            st["cost"] = float(r0 @ r0)  # the current file's own cost (in mode both its phases were recalibrated)
        else:
            bad = None  # the Jacobian of the iteration before (no step passed there)
        steps = [lm_step(J, r0, u, st["radius"] * f, s.damping) for f in s.fractions]
        res = map_jobs(_candidate_job, [(space.decode(u + d), s) for d in steps], workers=workers)
        best = None
        for f, d, c in zip(s.fractions, steps, res, strict=True):
            cost = cost_of(c["r"])
            c.update(fraction=f, cost=cost, predicted=float(np.sum((J @ d + r0) ** 2)), step_max=float(np.abs(d).max()))
            if c["passed"] and (best is None or cost < best["cost"]):
                best = c
        it = st["iteration"] + 1
        line = {"iteration": it, "cost_before": st["cost"], "radius": st["radius"], "zero_columns": bad,
                "candidates": [{k: c[k] for k in ("fraction", "step_max", "predicted", "cost", "passed", "fails")}
                               for c in res]}
        if best is not None and best["cost"] < st["cost"]:
            name = f"iter_{it:03d}.yaml"
            dump_config(best["config"], out / name, f"optimize.fit iteration {it}: cost {best['cost']:.6g} "
                        f"(was {st['cost']:.6g}), step {best['fraction']:g} of radius {st['radius']:g}")
            line.update(accepted=True, cost=best["cost"], info=best["info"], check=best["check"], file=name)
            grow = best["fraction"] == 1.0
            st.update(current=name, cost=best["cost"], files=[*st["files"], name],
                      radius=min(s.max_radius, st["radius"] * GROW) if grow else st["radius"] * best["fraction"])
            J = None
        else:
            line.update(accepted=False, cost=st["cost"])
            st["radius"] = st["radius"] / SHRINK
        st["iteration"] = it
        line["wall_s"] = time.time() - t0
        with open(log_path, "a") as fh:
            fh.write(json.dumps(json_safe(line)) + "\n")
        save(st)
        if line["accepted"]:
            inf = best["info"]
            log(f"iteration {it}: cost {st['cost']:.5f}, RMS hip / knee / ankle {_rms_text(inf['rms'])} rad, effort "
                f"{inf['effort']:.3f}, speed {inf['speed_mps']:.3f} m/s ({line['wall_s']:.0f} s)")
        else:
            log(f"iteration {it}: no step passed; radius now {st['radius']:.2g} ({line['wall_s']:.0f} s)")
    save(st)
    return [out / f for f in st["files"]]


def _compass_iteration(st: dict, cur: Config, space, u: np.ndarray, s: FitSettings, out: Path, tune_config: str,
                       workers: int | None, log, t0: float) -> None:
    """One iteration of ``--method compass`` (:mod:`optimize.compass`), recorded in ``st`` and the log."""
    from .compass import iteration

    r0, info0 = residuals(space.decode(u), s)
    if r0 is None:
        raise ConfigError(f"fit: {out / st['current']} no longer walks its residual walk ({info0['status']})")
    st["cost"] = float(r0 @ r0)  # the current file's own cost (in mode both its phases were recalibrated)
    steps = np.asarray(st.get("steps") or [s.radius] * space.n, dtype=float)
    new, cost, steps_after, part = iteration(cur, st["cost"], steps, s, lambda c: _space(c, tune_config), workers)
    it = st["iteration"] + 1
    line = {"iteration": it, "method": "compass", "cost_before": st["cost"], "step_max": float(steps.max()), **part}
    moved = [m["name"] for m in part["moves"] if m["accepted"]]
    if new is not None:
        name = f"iter_{it:03d}.yaml"
        dump_config(new, out / name, f"optimize.fit --method compass iteration {it}: cost {cost:.6g} (was "
                    f"{st['cost']:.6g}), moved {', '.join(moved)}")
        line.update(accepted=True, cost=cost, file=name)
        st.update(current=name, cost=cost, files=[*st["files"], name])
    else:
        line.update(accepted=False, cost=st["cost"])
    st.update(iteration=it, steps=steps_after.tolist(), radius=float(steps_after.max()))
    line["wall_s"] = time.time() - t0
    with open(out / "iterations.jsonl", "a") as fh:
        fh.write(json.dumps(json_safe(line)) + "\n")
    if new is not None:
        inf = part["info"]
        log(f"iteration {it}: cost {cost:.5f}, {len(moved)} of {part['improving']} improving moves accepted "
            f"({', '.join(moved)}); RMS hip / knee / ankle {_rms_text(inf['rms'])} rad, effort {inf['effort']:.3f}, "
            f"speed {inf['speed_mps']:.3f} m/s; largest step now {st['radius']:.3g} ({line['wall_s']:.0f} s)")
    else:
        log(f"iteration {it}: no move accepted ({part['improving']} of {part['scanned']} lowered the scan's cost); "
            f"largest step now {st['radius']:.3g} ({line['wall_s']:.0f} s)")


def main(argv: list[str] | None = None) -> int:
    d = FitSettings()
    ap = argparse.ArgumentParser(prog="python -m optimize.fit", description=__doc__.split("\n\n")[0])
    ap.add_argument("config", help="config file or shipped name (a walking gait)")
    ap.add_argument("--out", required=True, type=Path, help="run folder (created; an existing one is resumed)")
    ap.add_argument("--write", type=Path, help="write the last accepted gait that passes the final check here")
    ap.add_argument("--tune-config", default="configs/tune_ankle.yaml",
                    help="tuning config whose `space` gives the fitted parameters and their bounds")
    for name in ("seconds", "transient", "dt", "speed_target", "w_speed", "cycle_target", "w_cycle", "w_effort",
                 "w_pitch", "w_symmetry", "h", "damping", "radius", "min_radius", "max_radius", "check_seconds",
                 "resets_on",
                 "pitch", "max_jump", "max_asymmetry"):
        ap.add_argument("--" + name.replace("_", "-"), type=float, default=getattr(d, name))
    ap.add_argument("--iterations", type=int, default=d.iterations)
    ap.add_argument("--joints", type=float, nargs=3, default=[d.joints[j] for j in JOINTS],
                    metavar=("HIP", "KNEE", "ANKLE"), help="weights of the joints' residuals")
    ap.add_argument("--speed", type=float, nargs=2, default=list(d.speed), metavar=("LO", "HI"),
                    help="speed box of the checks [m/s]")
    ap.add_argument("--fractions", type=float, nargs="+", default=list(d.fractions),
                    help="candidate steps per iteration, as fractions of the trust radius, largest first (1 first)")
    ap.add_argument("--final-seconds", type=float, default=60.0)
    ap.add_argument("--final-dt", type=float, default=1.0e-4)
    ap.add_argument("--final-modes", nargs="+", default=["both", "none", "off", "contact"],
                    choices=("none", "off", "contact", "both"))
    ap.add_argument("--residual-mode", default=d.residual_mode, choices=RESIDUAL_MODES,
                    help="reset mode of the residual walk (both: the current iterate's calibrated phases, from t = 0)")
    ap.add_argument("--check-modes", nargs="+", default=list(d.check_modes),
                    help="reset modes step 4's check walks besides none: off, contact, both (default both)")
    ap.add_argument("--method", default=d.method, choices=METHODS,
                    help="lm: Levenberg-Marquardt steps of all parameters; compass: one parameter at a time, steps "
                         "starting at --radius (optimize.compass)")
    ap.add_argument("--moves", type=int, default=d.moves,
                    help="compass: at most this many accepted moves per iteration")
    ap.add_argument("--hip-reference", default=d.hip_reference, choices=HIP_REFERENCES,
                    help="the hip residual's reference: winter (App. A's hip angle, issue 14's), or "
                         "symmetric_trunk (Winter's thigh minus the even part of his trunk line, "
                         "cpgwalk.reference.winter_segments)")
    ap.add_argument("--workers", type=int, default=None)
    a = ap.parse_args(argv)
    try:
        s = FitSettings(**{k: getattr(a, k) for k in (
            "seconds", "transient", "dt", "speed_target", "w_speed", "cycle_target", "w_cycle", "w_effort",
            "w_pitch", "w_symmetry", "h", "damping", "radius", "min_radius", "max_radius", "iterations",
            "check_seconds",
            "resets_on", "pitch", "max_jump", "max_asymmetry")}, joints=dict(zip(JOINTS, a.joints, strict=True)),
            speed=tuple(a.speed), fractions=tuple(a.fractions), residual_mode=a.residual_mode,
            check_modes=tuple(a.check_modes), method=a.method, moves=a.moves, hip_reference=a.hip_reference)
        s.check()
        if not a.final_seconds > 3.0:
            raise ConfigError(f"--final-seconds {a.final_seconds}: must be above 3 s")
        if not 0.0 < a.final_dt <= 1e-3:
            raise ConfigError(f"--final-dt {a.final_dt}: must lie in (0, 1e-3] s")
        if a.out.exists() and not a.out.is_dir():
            raise ConfigError(f"--out {a.out}: exists and is not a folder")
        if a.write is not None:
            check_file_in_folder(a.write, "--write")
        if not Path(a.tune_config).is_file():
            raise ConfigError(f"--tune-config {a.tune_config}: no such file")
        cfg = load_config(a.config)
        _space(cfg, a.tune_config)  # a bad space is reported before any walk
        files = run(cfg, a.out, s, a.tune_config, a.workers, log=lambda m: print(m, flush=True))
        t0 = time.time()
        print(f"{len(files) - 1} accepted iterations; final check at {a.final_dt:g} s for {a.final_seconds:g} s",
              flush=True)
        from .cocontraction import final_check

        best, best_cfg, table = final_check(files, a.final_modes, a.final_seconds, a.final_dt, s.box, a.workers)
        wall = json.loads((a.out / "state.json").read_text())["wall_s"] + time.time() - t0  # search + final check
        atomic_write_text(a.out / "run.json", json.dumps(json_safe(
            {"command": " ".join(["python -m optimize.fit", *map(str, argv if argv is not None else sys.argv[1:])]),
             "config": str(a.config), "wall_s": wall, "accepted": len(files) - 1,
             "passed": best.name if best else None, "final_check": table}), indent=1))
        if best is None:
            print("error: no accepted gait passes the final check", file=sys.stderr)
            return 1
        how = ("" if s.method == "lm" else f" --method {s.method}") + (
            "" if s.hip_reference == "winter" else f" --hip-reference {s.hip_reference}")
        note = f"{a.config} fitted to Winter's cycle ({best.name} of python -m optimize.fit{how}, {wall / 60:.1f} min)"
        write_result(a.out, a.write, best_cfg, note, best.name)
    except (ConfigError, OSError, ValueError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

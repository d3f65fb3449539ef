"""Lower a gait's co-contraction step by step, keeping it walking: ``python -m optimize.cocontraction CFG --out DIR``.

Why: a walking CPG gait's joint moments can often be made with far less effort than the gait spends (the default:
sum of a^2 5.0, the least for its own moments 1.75; ``docs/gait/effort_floor.py``). The rest is co-contraction,
antagonists driven together by the pulses of eq. 5-6. A tuner's effort term found no way down (the walking
region around such a gait is narrow, README "Toward a human-like gait"), so this tool gives it a direction:

1. **Target.** The gait walks 12 s in its own reset mode at ``--dt``; from 2 s on, every
   2nd recorded sample, static optimisation (:func:`cpgwalk.sim.statics.trajectory_effort_floor`) finds the
   least-effort activations that produce its net joint moments at its kinematics. They are binned by each leg's
   oscillator phase (legs pooled, 100 bins); the posture input's share (the recorded ``Pos_m`` binned the same
   way and passed through the filter of eq. 2) is subtracted, negative values set to 0 (our choice), and the
   gait's own five pulses (eq. 5, kept) are fitted to the rest by non-negative least squares
   (:func:`optimize.pulses.nnls_weights` after :func:`optimize.pulses.filtered_pulses`): target weights ``W*``.
2. **Steps.** Muscle by muscle, in order of how far its weights are from ``W*`` (sum of |differences|), the
   muscle's five weights move a fraction ``lam`` of the way (``--steps``, largest first: 0.5, 0.25, 0.1, 0.05).
   A step is kept when the gait still passes the check: in every ``--modes`` (both, none) it walks
   ``--seconds`` (20 s) at ``--dt`` (0.25 ms) with its reset phases calibrated on its own reset-free walk
   (App. A.2; one reset-free walk, then the resetting modes in parallel, :func:`optimize.verify.calibrated_walks`)
   inside the acceptance box (``--speed``, ``--pitch``,
   the mean |phase jump| ``--max-jump``; cycle 0.9-1.1 s). A kept step keeps the calibrated phases.
3. **Rounds.** After every muscle had its turn the target is recomputed from the new gait; the tool stops
   after a round with no kept step, after a round that lowered the effort by less than ``--min-gain`` (0.005),
   or after ``--rounds``. A step is also refused if a joint's RMS against Winter App. A rises more than
   ``--rms-slack`` (0.01 rad) above the start's, so that the effort is not bought with the kinematics.
   With ``--phase-offsets`` (session 16; none by default) a step must also walk the whole ``--seconds`` in mode
   ``both`` with both reset phases shifted by each offset from the calibrated ones
   (:func:`cpgwalk.experiments.window.shifted`, shift ``pattern``), so that the resetting gait's reset-phase
   window (``cpgwalk reset-window``) stays at least that wide while the co-contraction falls.
4. **Final check.** The kept steps are checked again, the last first, for ``--final-seconds`` (60 s) at
   ``--final-dt`` (0.1 ms) in ``--final-modes`` (all four), each with its phases calibrated at that step; the
   first that passes is written to ``--write`` (a tuned gait's screen at 0.25 ms for 20 s does not see a reset
   map that drifts over a minute, README "A repeatable phase is not enough").

Nothing here is random, so a run is deterministic, serial or parallel. ``DIR`` holds ``steps.jsonl`` (one line
per kept step: round, muscle, lam, the check's measures), ``step_NNN.yaml`` (each kept gait), ``state.json``
(where the run is), ``run.json`` (arguments, wall time, the final check) and ``best.yaml`` (the gait that passed
the final check, as ``--write``). Running the same command again
continues where it stopped.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from cpgwalk.config import MUSCLES, Config, ConfigError, dump_config, load_config, replace
from cpgwalk.io import atomic_write_text, json_safe
from cpgwalk.validate import check_file_in_folder

from .pulses import activation_filter, filtered_pulses, nnls_weights, phase_profile
from .records import config_hash, write_result
from .verify import Box

T_FROM = 2.0  # s, our choice: after the start transient
STRIDE = 2  # every 2nd recorded sample enters the static optimisation (2 ms at the shipped record step)
N_BINS = 100


def weights_of(cfg: Config) -> np.ndarray:
    """(9, 5) CPG weights w_mi of eq. 6, rows in ``MUSCLES`` order."""
    return np.array([cfg.nervous.weights[m] for m in MUSCLES], dtype=float)


def with_weights(cfg: Config, W: np.ndarray) -> Config:
    """``cfg`` with the weights ``W`` (9, 5)."""
    return replace(cfg, **{f"nervous.weights.{m}": [float(v) for v in W[i]] for i, m in enumerate(MUSCLES)})


def floor_target(cfg: Config, seconds: float = 12.0) -> tuple[np.ndarray, dict]:
    """Target weights ``W*`` (9, 5) for ``cfg``'s own pulses from the least-effort activations of its gait
    (step 1 of the module docstring), and ``{"effort", "floor", "r2", "status"}`` of that walk."""
    from cpgwalk.sim.simulator import Simulator
    from cpgwalk.sim.statics import trajectory_effort_floor

    sim = Simulator(cfg)
    traj = sim.rollout(seconds)
    sel = np.where(traj.t >= T_FROM)[0][::STRIDE]
    if traj.status != "walking" or len(sel) < N_BINS:
        raise ConfigError(f"cocontraction: the gait does not walk its {seconds:g} s profile walk "
                          f"({traj.status} at {traj.end_time:.2f} s)")
    f = trajectory_effort_floor(sim.P, traj.q[sel], traj.qd[sel], traj.force[sel])
    phi = traj.phi[sel]
    target_a = phase_profile(phi, f["a"], N_BINS)
    pos = phase_profile(phi, traj.pos[sel], N_BINS)
    rho, omega = cfg.body.muscles.rho_rad_s, cfg.nervous.omega_rad_s
    pos_a = activation_filter(pos, rho, omega)
    T = np.maximum(0.0, target_a - pos_a)
    pu = cfg.nervous.pulses
    B = filtered_pulses(np.asarray(pu.start_rad), np.asarray(pu.width_rad), N_BINS, rho, omega)
    W, rss = nnls_weights(T, B)
    tss = float(np.sum(T ** 2))
    return W, {"effort": float(np.mean((traj.act[sel] ** 2).sum(axis=1))), "floor": float(f["effort"].mean()),
               "r2": 1.0 - rss / tss if tss > 0 else math.nan, "status": traj.status}


SHIFT_MODE = "both"
"""The reset mode of the ``--phase-offsets`` walks (as ``cpgwalk reset-window``'s default)."""


def check(cfg: Config, modes: list[str], seconds: float, dt: float, box: Box, workers: int | None,
          rms_max: dict[str, float] | None = None,
          phase_offsets: Sequence[float] = ()) -> tuple[bool, Config, dict]:
    """Does ``cfg`` pass ``box`` in every mode (phases calibrated once, :func:`optimize.verify.calibrated_walks`), with
    each joint's RMS against Winter App. A at most ``rms_max[joint]`` [rad] (no bound without it)?
    With ``phase_offsets`` [rad] it must also walk ``seconds`` in mode both with both calibrated reset phases
    shifted by each offset (walked only when everything else passed; no box on those walks: they test the
    reset-phase window, not neutral resets).
    Returns (passed, the config with the calibrated phases and ``cfg``'s own mode, ``{mode: measures}``, with
    ``"shifted"``: ``{offset: {"walked_s", "speed_mps", "fails"}}`` when the offsets were walked)."""
    from .verify import calibrated_walks

    c = replace(cfg, **{"integrator.dt_s": dt})
    res = calibrated_walks(c, tuple(modes), seconds, 3.0, 0.0, workers=workers)
    out, ok, cal = {}, True, None
    for m in modes:
        s = res["summaries"][m]
        fails = box.failures(s, seconds)
        for j, hi in (rms_max or {}).items():
            v = s.get(f"rms_{j}_rad", math.nan)
            if not v <= hi:
                fails.append(f"RMS {j} {v:.3f} rad")
        ok = ok and not fails
        out[m] = {"walked_s": s["time_walked_s"], "speed_mps": s["mean_speed_mps"], "cycle_s": s["gait_cycle_s"],
                  "pitch_rad": s["trunk_pitch_max_abs_rad"], "effort": s["mean_activation_sq"],
                  "rms": {j: s.get(f"rms_{j}_rad", math.nan) for j in ("hip", "knee", "ankle")},
                  "jump_rad": s.get("reset_jump_rad"), "fails": fails}
        if cal is None and m != "none":
            cal = res["configs"][m]
    pr = (cal or cfg).nervous.phase_reset
    kept = replace(cfg, **{"nervous.phase_reset.phi_off_rad": pr.phi_off_rad,
                           "nervous.phase_reset.phi_contact_rad": pr.phi_contact_rad})
    if ok and phase_offsets:
        shifted_ok, out["shifted"] = shifted_walks(kept, seconds, dt, phase_offsets, workers)
        ok = shifted_ok
    return ok, kept, out


def shifted_walks(cfg: Config, seconds: float, dt: float, offsets: Sequence[float],
                  workers: int | None) -> tuple[bool, dict]:
    """Walk ``cfg`` (its reset phases calibrated) ``seconds`` at ``dt`` in mode both with both reset phases
    shifted by each of ``offsets`` [rad]. Returns (all walked the whole time, ``{offset: {"walked_s",
    "speed_mps", "fails"}}``)."""
    from cpgwalk.experiments.window import shifted
    from cpgwalk.sim.batch import RolloutJob, map_jobs, run_job

    base = replace(cfg, **{"integrator.dt_s": dt, "nervous.phase_reset.mode": SHIFT_MODE})
    jobs = [RolloutJob(shifted(base, "pattern", float(d)), seconds, extra={"transient_s": 3.0}) for d in offsets]
    res, ok = {}, True
    for d, r in zip(offsets, map_jobs(run_job, jobs, workers=workers), strict=True):
        s = r["summary"]
        walked = s["status"] == "walking" and s["time_walked_s"] >= seconds - 1e-9
        fails = [] if walked else [f"phases {float(d):+g} rad: {s['status']} at {s['time_walked_s']:.2f} s"]
        ok = ok and walked
        res[f"{float(d):+g}"] = {"walked_s": s["time_walked_s"], "speed_mps": s.get("mean_speed_mps"), "fails": fails}
    return ok, res


def per_mode(meas: dict) -> dict:
    """The reset modes' entries of a :func:`check` result (without its ``"shifted"`` walks)."""
    return {m: v for m, v in meas.items() if m != "shifted"}


def fail_text(meas: dict) -> str:
    """Why a :func:`check` failed, one ``mode: reasons`` part per failing mode or shifted walk."""
    parts = [f"{m}: {', '.join(v['fails'])}" for m, v in per_mode(meas).items() if v["fails"]]
    parts += [f"{SHIFT_MODE}, {', '.join(v['fails'])}" for v in meas.get("shifted", {}).values() if v["fails"]]
    return "; ".join(parts)


def _load_state(out: Path) -> dict | None:
    p = out / "state.json"
    if not p.exists():
        return None
    try:
        st = json.loads(p.read_text())
        for key in ("round", "order", "pos", "target", "steps", "current", "done", "rms_max"):
            st[key]
    except (json.JSONDecodeError, KeyError, TypeError) as exc:
        raise ConfigError(f"{p}: not a cocontraction state file ({exc!r}); remove the folder or pick another "
                          f"--out") from exc
    return st


def run(cfg: Config, out: Path, steps: list[float], rounds: int, modes: list[str], seconds: float, dt: float,
        box: Box, workers: int | None, rms_slack: float = math.inf, min_gain: float = 0.005,
        profile_seconds: float = 12.0,
        phase_offsets: Sequence[float] = ()) -> tuple[list[Path], dict[str, float] | None]:
    """Steps 1-3 of the module docstring; returns the kept gaits' files in order (resumes from ``out``) and the
    RMS bounds the steps were held to.

    ``rms_slack`` [rad]: a step is kept only if each joint's RMS against Winter stays within the start's (its
    largest over ``modes``) plus this slack. ``min_gain``: the run stops when a round lowered the effort of the
    profile walk by less than this. ``phase_offsets`` [rad]: see :func:`check`."""
    args = {"start_config": config_hash(cfg), "steps": list(steps), "rounds": rounds, "modes": list(modes),
            "seconds": seconds, "dt": dt,
            "speed": list(box.speed_mps), "pitch": box.pitch_max_abs_rad, "max_jump": box.reset_jump_max_rad,
            "rms_slack": rms_slack if math.isfinite(rms_slack) else None, "min_gain": min_gain,
            "profile_seconds": profile_seconds}
    if phase_offsets:  # only then: a state file from before the option resumes as it was
        args["phase_offsets"] = [float(d) for d in phase_offsets]
    out.mkdir(parents=True, exist_ok=True)
    st = _load_state(out)
    args = json_safe(args)  # as state.json holds them (an infinite bound is null there)
    if st is not None:
        for key, v in args.items():
            if st.get("args", {}).get(key) != v:
                what = "another start config" if key == "start_config" else (
                    f"{key} = {st.get('args', {}).get(key)!r}, now {v!r}")
                raise ConfigError(f"{out / 'state.json'}: this run was started with {what}; resume with the same "
                                  f"config and options or pick another --out")
    if st is None:
        ok, start, meas = check(cfg, modes, seconds, dt, box, workers, phase_offsets=phase_offsets)
        if not ok:
            raise ConfigError("cocontraction: the start does not pass the check itself: " + fail_text(meas))
        rms_max = {j: max(v["rms"][j] for v in per_mode(meas).values()) + rms_slack for j in ("hip", "knee", "ankle")}
        dump_config(start, out / "step_000.yaml", "cocontraction: the start, its reset phases calibrated")
        with open(out / "steps.jsonl", "w") as fh:
            fh.write(json.dumps(json_safe({"step": 0, "round": 0, "muscle": None, "lam": 0.0,
                                           "file": "step_000.yaml", "check": meas})) + "\n")
        st = {"round": 0, "order": None, "pos": 0, "target": None, "steps": 0, "current": "step_000.yaml",
              "done": False, "rms_max": rms_max, "args": args}
        atomic_write_text(out / "state.json", json.dumps(json_safe(st)))
    rms_max = st.get("rms_max") if math.isfinite(rms_slack) else None
    log = out / "steps.jsonl"
    # a run stopped after a step's files were written but before state.json was: that step is taken again, so
    # its log line goes (state.json is the record of what was kept)
    rows = []
    for line in log.read_text().splitlines():
        try:
            if json.loads(line)["step"] <= st["steps"]:
                rows.append(line)
        except (json.JSONDecodeError, KeyError, TypeError):
            pass  # a line torn by a kill while it was appended: its step was not recorded as kept
    atomic_write_text(log, "".join(r + "\n" for r in rows))
    while not st["done"]:
        cur = load_config(out / st["current"])
        if st["order"] is None:
            if st["round"] >= rounds:
                st["done"] = True
                break
            W_star, info = floor_target(replace(cur, **{"integrator.dt_s": dt}), profile_seconds)
            last = st.get("round_effort")
            if last is not None and last - info["effort"] < min_gain:
                print(f"round {st['round'] + 1}: effort {info['effort']:.3f}, down by less than {min_gain:g} over "
                      f"the last round; stop", flush=True)
                st["done"] = True
                break
            st["round_effort"] = info["effort"]
            order = np.argsort(-np.abs(W_star - weights_of(cur)).sum(axis=1), kind="stable")
            st.update(order=[int(i) for i in order], pos=0, target=W_star.tolist(), kept_in_round=0)
            print(f"round {st['round'] + 1}: effort {info['effort']:.2f}, least for its moments {info['floor']:.2f}, "
                  f"target fit r2 {info['r2']:.3f}; muscles in order {[MUSCLES[i] for i in order]}", flush=True)
        if st["pos"] >= len(st["order"]):
            if st.get("kept_in_round", 0) == 0:
                st["done"] = True
            st.update(round=st["round"] + 1, order=None, pos=0, target=None)
            atomic_write_text(out / "state.json", json.dumps(json_safe(st)))
            continue
        m = st["order"][st["pos"]]
        W0, W_star = weights_of(cur), np.asarray(st["target"])
        meas = {}
        for lam in steps:
            W = W0.copy()
            W[m] = (1.0 - lam) * W0[m] + lam * W_star[m]
            ok, kept, meas = check(with_weights(cur, W), modes, seconds, dt, box, workers, rms_max, phase_offsets)
            if ok:
                st["steps"] += 1
                name = f"step_{st['steps']:03d}.yaml"
                dump_config(kept, out / name, f"cocontraction round {st['round'] + 1}: {MUSCLES[m]} moved "
                            f"{lam:g} of the way to its least-effort weights")
                with open(log, "a") as fh:
                    fh.write(json.dumps(json_safe({"step": st["steps"], "round": st["round"] + 1,
                                                   "muscle": MUSCLES[m], "lam": lam, "file": name,
                                                   "check": meas})) + "\n")
                st["current"] = name
                st["kept_in_round"] = st.get("kept_in_round", 0) + 1
                e = np.mean([v["effort"] for v in per_mode(meas).values()])
                print(f"  step {st['steps']}: {MUSCLES[m]} lam {lam:g}: effort {e:.2f}, speed "
                      + " / ".join(f"{v['speed_mps']:.3f}" for v in per_mode(meas).values()) + " m/s", flush=True)
                break
        else:
            print(f"  {MUSCLES[m]}: no step kept (at lam {steps[-1]:g}: " + fail_text(meas) + ")", flush=True)
        st["pos"] += 1
        atomic_write_text(out / "state.json", json.dumps(json_safe(st)))
    atomic_write_text(out / "state.json", json.dumps(json_safe(st)))
    return [out / f"step_{i:03d}.yaml" for i in range(st["steps"] + 1)], rms_max


def final_check(files: list[Path], modes: list[str], seconds: float, dt: float, box: Box,
                workers: int | None, rms_max: dict[str, float] | None = None, phase_offsets: Sequence[float] = ()
                ) -> tuple[Path | None, Config | None, list[dict]]:
    """Step 4: the last kept gait first, the first that passes (and its calibrated config), and the table."""
    table = []
    for f in reversed(files):
        cfg = load_config(f)
        ok, kept, meas = check(cfg, modes, seconds, dt, box, workers, rms_max, phase_offsets)
        table.append({"file": f.name, "passed": ok, "check": meas})
        print(f"  {f.name}: " + ("passes" if ok else fail_text(meas)), flush=True)
        if ok:
            return f, replace(kept, **{"integrator.dt_s": dt}), table
    return None, None, table


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m optimize.cocontraction", description=__doc__.split("\n\n")[0])
    ap.add_argument("config", help="config file or shipped name (a walking gait)")
    ap.add_argument("--out", required=True, type=Path, help="run folder (created; an existing one is resumed)")
    ap.add_argument("--write", type=Path, help="write the last kept step that passes the final check here (the "
                                                "steps are checked from the last back)")
    ap.add_argument("--steps", type=float, nargs="+", default=[0.5, 0.25, 0.1, 0.05],
                    help="fractions of the way to the target tried per muscle, largest first")
    ap.add_argument("--rounds", type=int, default=20, help="at most this many rounds")
    ap.add_argument("--min-gain", type=float, default=0.005,
                    help="stop when a round lowers the effort (sum of a^2) by less than this")
    ap.add_argument("--modes", nargs="+", default=["both", "none"], choices=("none", "off", "contact", "both"))
    ap.add_argument("--seconds", type=float, default=20.0, help="walk of each step's check [s]")
    ap.add_argument("--dt", type=float, default=2.5e-4, help="integration step of the steps' checks [s]")
    ap.add_argument("--speed", type=float, nargs=2, default=[1.3, 1.6], metavar=("LO", "HI"))
    ap.add_argument("--pitch", type=float, default=0.3, help="largest |trunk pitch| [rad]")
    ap.add_argument("--max-jump", type=float, default=0.05, help="largest mean |phase jump| [rad]")
    ap.add_argument("--rms-slack", type=float, default=0.01,
                    help="largest rise of each joint's RMS against Winter over the start's [rad] (inf: none)")
    ap.add_argument("--phase-offsets", type=float, nargs="+", default=[], metavar="RAD",
                    help="each step (and the final check) must also walk --seconds in mode both with both reset "
                         "phases shifted by each of these [rad] (default: none)")
    ap.add_argument("--final-seconds", type=float, default=60.0)
    ap.add_argument("--final-dt", type=float, default=1.0e-4)
    ap.add_argument("--final-modes", nargs="+", default=["both", "none", "off", "contact"],
                    choices=("none", "off", "contact", "both"))
    ap.add_argument("--workers", type=int, default=None)
    a = ap.parse_args(argv)
    try:
        if not a.steps or not all(0.0 < s <= 1.0 for s in a.steps):
            raise ConfigError(f"--steps {a.steps}: each must lie in (0, 1]")
        if a.steps != sorted(a.steps, reverse=True):
            raise ConfigError(f"--steps {a.steps}: give them largest first (the first that passes is kept)")
        if not 0.0 < a.speed[0] < a.speed[1]:
            raise ConfigError(f"--speed {a.speed[0]} {a.speed[1]}: expected 0 < LO < HI [m/s]")
        if a.rounds < 1:
            raise ConfigError(f"--rounds {a.rounds}: must be at least 1")
        for flag, v in (("--seconds", a.seconds), ("--final-seconds", a.final_seconds)):
            if not v > 3.0 + T_FROM:
                raise ConfigError(f"{flag} {v}: must be above {3.0 + T_FROM:g} s")
        for flag, v in (("--dt", a.dt), ("--final-dt", a.final_dt)):
            if not 0.0 < v <= 1e-3:
                raise ConfigError(f"{flag} {v}: must lie in (0, 1e-3] s")
        if a.out.exists() and not a.out.is_dir():
            raise ConfigError(f"--out {a.out}: exists and is not a folder")
        if a.write is not None:
            check_file_in_folder(a.write, "--write")
        cfg = load_config(a.config)
        box = Box(speed_mps=tuple(a.speed), pitch_max_abs_rad=a.pitch, reset_jump_max_rad=a.max_jump)
        t0 = time.time()
        prev = json.loads((a.out / "run.json").read_text()) if (a.out / "run.json").exists() else {}
        if not a.rms_slack >= 0.0:
            raise ConfigError(f"--rms-slack {a.rms_slack}: must be >= 0 (inf for no bound)")
        if not a.min_gain >= 0.0:
            raise ConfigError(f"--min-gain {a.min_gain}: must be >= 0")
        bad = [d for d in a.phase_offsets if not (math.isfinite(d) and d != 0.0 and abs(d) <= 0.5)]
        if bad:
            raise ConfigError(f"--phase-offsets {bad[0]}: each offset must be non-zero and within +-0.5 rad")
        files, rms_max = run(cfg, a.out, a.steps, a.rounds, a.modes, a.seconds, a.dt, box, a.workers, a.rms_slack,
                             a.min_gain, phase_offsets=a.phase_offsets)
        print(f"{len(files) - 1} kept steps; final check at {a.final_dt:g} s for {a.final_seconds:g} s", flush=True)
        fbox = Box(speed_mps=tuple(a.speed), pitch_max_abs_rad=a.pitch, reset_jump_max_rad=a.max_jump)
        best, best_cfg, table = final_check(files, a.final_modes, a.final_seconds, a.final_dt, fbox, a.workers,
                                            rms_max, a.phase_offsets)
        wall = prev.get("wall_s", 0.0) + time.time() - t0
        atomic_write_text(a.out / "run.json", json.dumps(json_safe(
            {"command": " ".join(["python -m optimize.cocontraction", *map(str, argv if argv is not None
                                                                            else sys.argv[1:])]),
             "config": str(a.config), "wall_s": wall, "kept_steps": len(files) - 1,
             "passed": best.name if best else None, "final_check": table}), indent=1))
        if best is None:
            print("error: no kept step passes the final check", file=sys.stderr)
            return 1
        note = (f"{a.config} with its co-contraction lowered ({best.name} of python -m optimize.cocontraction, "
                f"{wall / 60:.1f} min)")
        write_result(a.out, a.write, best_cfg, note, best.name)
    except (ConfigError, OSError, ValueError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

"""Fidelity of coarser integration steps against the paper's 0.1 ms (issue 9, "A fast integration mode").

For each integration step (default 0.1, 0.2, 0.25, 0.5 and 1 ms), each config (default ``configs/tuned_stiff.yaml``,
the default gait up to session 8, whose study is ``docs/fidelity/fidelity.json``) and each phase-reset mode (none,
off, contact, both):

* **real-time factor** (simulated s per wall s, one core): a ``--rtf-seconds`` rollout with the fall check off,
  in the config's own mode, repeated ``--repeats`` times with the steps interleaved inside each repeat, so the
  *speed-up* (factor / factor at 0.1 ms, median of the per-repeat ratios) is a side-by-side ratio (this
  machine's speed drifts by tens of percent from minute to minute);
* **gait measures** of a ``--gait-seconds`` walk from the configured initial state (as ``cpgwalk simulate``,
  cycles after a 1 s transient): status, time walked, mean speed [m/s], gait cycle [s], stance fraction and the
  hip / knee / ankle RMS against Winter's App. A cycle [rad], each as a relative error against 0.1 ms, plus the
  largest joint-angle deviation from the 0.1 ms run [rad];
* **Fig. 7 outcomes**: the push grid ``--grid`` (default ``coarse``: +-2..10 N s x 0..80 %, 50 cells per mode)
  run by the robustness experiments' own machinery (``cpgwalk robustness --experiment grid``: K_phi per mode,
  warm-up 5 s, window 10 s, nominal replicate only, no widening) at that step, with the config's own reset
  phases (``--reset-phases config``, the default here: with phases calibrated per App. A.2 the shipped gait's
  off and both modes do not walk at all at 0.1 ms, which would leave only mode none to compare); the agreement
  is the fraction of cells whose outcome (walked, fell late, fell early, fell before the push, diverged)
  equals the 0.1 ms outcome, over the modes that walk at 0.1 ms (a mode whose unperturbed walk fails at
  0.1 ms is reported as such and left out of the gate);
* **thresholds**: the trunk-mass, upslope and downslope thresholds of modes none and both
  (``--experiment thresholds``, coarse bisection ``--bisect``), agreeing when within one resolution step.

The **fast preset** is the largest step that passes both gates of the issue for every config: Fig. 7
agreement >= 97 % and every gait measure of every mode that walks at 0.1 ms within 1 % (and still walking).
The Fig. 7 gate has two readings, both reported: ``walked`` (the default, our choice: the same success, walked
or not, which is what every count of the experiments uses) and ``outcome`` (the same outcome class, so a fall
within 5 s must not become a later fall). On the shipped gait (2026-12) no step above 0.1 ms passes the
``outcome`` reading (0.2 ms: 96.7 %, 145 of 150 cells); the ``walked`` reading picks 0.25 ms.

Writes ``--json FILE`` and the plot of error against speed-up beside it (same name, ``.png``). The grid and
threshold cells are cached in ``--work DIR/<config>/dt_<step>/`` (a re-run reuses them; delete the folder for
a fresh run). One command reproduces the committed study (``docs/fidelity/``, its ``command``)::

    python bench/fidelity.py --json docs/fidelity/fidelity.json --config configs/tuned_stiff.yaml \
        --config configs/tuned_knee.yaml --workers 2 --work runs/fidelity6
"""

from __future__ import annotations

import argparse
import json
import math
import statistics
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from cpgwalk.config import RESET_MODES, ConfigError, load_config, replace  # noqa: E402
from cpgwalk.io import write_json  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
REF_DT = 1e-4
DEFAULT_STEPS = "1e-4,2e-4,2.5e-4,5e-4,1e-3"
DEFAULT_BISECT = "mass=0:20:0.5; upslope=0:3:0.1; downslope=0:3:0.1"
GRID_GATE = 0.97
"""Fig. 7 outcome agreement a fast step must reach (issue 9)."""
GAIT_GATE = 0.01
"""Largest relative error of a gait measure a fast step may have (issue 9)."""
GAIT_MEASURES = ("mean_speed_mps", "gait_cycle_s", "stance_fraction", "rms_hip_rad", "rms_knee_rad",
                 "rms_ankle_rad")


def _num(v: Any) -> float:
    """A JSON number back as float (``null`` -> NaN)."""
    return math.nan if v is None else float(v)


def _key(dt: float) -> str:
    return f"{dt:.6g}"


# ============================================================================================ jobs
def gait_job(job: tuple) -> dict[str, Any]:
    """One walk from the initial state (top level, for a process pool): summary, RMS vs Winter, joint angles.

    Parameters
    ----------
    job : (Config, seconds [s])
    """
    from cpgwalk.measures import summarize
    from cpgwalk.plots import leg_cycles, mean_joint_cycle, rms_vs_winter
    from cpgwalk.sim.simulator import Simulator

    cfg, seconds = job
    t0 = time.perf_counter()
    traj = Simulator(cfg).rollout(seconds)
    wall = time.perf_counter() - t0
    s = summarize(traj, transient_s=1.0)
    cyc = leg_cycles(traj, 1.0, 0)
    rms = rms_vs_winter(mean_joint_cycle(traj, cycles=cyc))
    return {"status": s["status"], "time_walked_s": s["time_walked_s"], "mean_speed_mps": s["mean_speed_mps"],
            "gait_cycle_s": s["gait_cycle_s"], "stance_fraction": s["stance_fraction"],
            "rms_hip_rad": rms["hip"], "rms_knee_rad": rms["knee"], "rms_ankle_rad": rms["ankle"],
            "trunk_pitch_max_abs_rad": s["trunk_pitch_max_abs_rad"], "n_cycles": s["n_cycles"],
            "wall_s": wall, "_t": traj.t, "_q": traj.q[:, 2:]}


def _timed(cfg, seconds: float) -> float:
    """Real-time factor of one rollout with the fall check off (every repeat runs the same steps)."""
    from cpgwalk.sim.simulator import Simulator

    sim = Simulator(cfg)
    sim.set_fall_check(False)
    t0 = time.perf_counter()
    sim.step_seconds(seconds)
    return sim.time / (time.perf_counter() - t0)


def measure_rtf(cfg, steps: list[float], seconds: float, repeats: int) -> dict[str, dict]:
    """Real-time factor per step, median of ``repeats``; steps interleaved inside each repeat."""
    cfgs = {dt: replace(cfg, **{"integrator.dt_s": dt}) for dt in steps}
    for dt in steps:  # warm: first call of each step size
        _timed(cfgs[dt], 0.05)
    runs: dict[float, list[float]] = {dt: [] for dt in steps}
    for _ in range(repeats):
        for dt in steps:
            runs[dt].append(_timed(cfgs[dt], seconds))
    ref = runs[steps[0]]
    return {_key(dt): {"rtf": statistics.median(r), "rtf_runs": r,
                       "speedup": statistics.median([a / b for a, b in zip(r, ref, strict=True)])}
            for dt, r in runs.items()}


# ========================================================================================= sections
def gait_section(cfg, steps: list[float], modes: list[str], seconds: float, workers: int) -> dict:
    """Gait measures per mode and step, with relative errors against the first (reference) step."""
    from cpgwalk.sim.batch import map_jobs

    jobs, where = [], []
    for m in modes:
        for dt in steps:
            jobs.append((replace(cfg, **{"nervous.phase_reset.mode": m, "integrator.dt_s": dt}), seconds))
            where.append((m, dt))
    res = dict(zip(where, map_jobs(gait_job, jobs, workers=workers), strict=True))
    out: dict[str, dict] = {}
    for m in modes:
        ref = res[(m, steps[0])]
        walks_ref = ref["status"] == "walking" and ref["time_walked_s"] >= seconds - 1e-6
        by_dt = {}
        for dt in steps:
            r = res[(m, dt)]
            d = {k: v for k, v in r.items() if not k.startswith("_")}
            n = min(len(r["_t"]), len(ref["_t"]))
            d["max_joint_dev_rad"] = float(np.max(np.abs(r["_q"][:n] - ref["_q"][:n]))) if n else math.nan
            d["max_joint_dev_over_s"] = float(r["_t"][n - 1]) if n else 0.0
            rel = {}
            for k in GAIT_MEASURES:
                a, b = d[k], ref[k]
                rel[k] = abs(a - b) / abs(b) if (b and math.isfinite(a) and math.isfinite(b)) else math.nan
            d["rel_err"] = rel
            finite = [v for v in rel.values() if math.isfinite(v)]
            d["rel_err_max"] = max(finite) if len(finite) == len(rel) else math.inf
            d["walks"] = r["status"] == "walking" and r["time_walked_s"] >= seconds - 1e-6
            by_dt[_key(dt)] = d
        out[m] = {"walks_at_reference": walks_ref, "steps": by_dt}
    return out


def experiments_section(path: str, steps: list[float], modes: list[str], grid: str, bisect: str, work: Path,
                        workers: int, reset_phases: str = "config") -> tuple[dict, dict]:
    """Fig. 7 grid outcomes and thresholds per step, through the robustness experiments (cached in ``work``)."""
    from cpgwalk.experiments.context import read_csv
    from cpgwalk.experiments.run import Settings, run_experiments

    grids, thresholds = {}, {}
    for dt in steps:
        out = work / f"dt_{_key(dt)}"
        s = Settings(modes=modes, grid=grid, seeds=1, widen="off", bisect=bisect, reset_phases=reset_phases,
                     overrides={"integrator.dt_s": dt}, workers=workers, figures=False, quiet=True)
        t0 = time.perf_counter()
        run_experiments([path], "grid", out, s)
        t1 = time.perf_counter()
        run_experiments([path], "thresholds", out, s)
        t2 = time.perf_counter()
        rows = read_csv(out / "grid" / "results.csv")
        gsum = json.loads((out / "grid" / "summary.json").read_text())
        label = next(iter(gsum["configs"]))
        cells = {f"{r['mode']}|{float(r['impulse_Ns']):g}|{float(r['timing_pct']):g}": r["outcome"] for r in rows}
        baseline_ok = {m: bool(gsum["configs"][label][m]["baseline"].get("ok", False))
                       if isinstance(gsum["configs"][label][m].get("baseline"), dict) else None for m in modes}
        grids[_key(dt)] = {"cells": cells, "baseline_walks": baseline_ok, "wall_s": t1 - t0,
                           "counts": {m: gsum["configs"][label][m]["counts"] for m in modes}}
        tsum = json.loads((out / "thresholds" / "summary.json").read_text())
        thr = {}
        for q, by_m in tsum["configs"][label].items():
            thr[q] = {m: {"threshold": d["threshold"], "censored": bool(d["censored"]),
                          "resolution": d["resolution"], "note": d["note"]} for m, d in by_m.items()}
        thresholds[_key(dt)] = {"values": thr, "wall_s": t2 - t1}
    ref = steps[0]
    walking = [m for m in modes if grids[_key(ref)]["baseline_walks"].get(m)]
    rc = grids[_key(ref)]["cells"]
    for dt in steps:
        g = grids[_key(dt)]
        per_mode = {}
        for m in modes:
            ks = [k for k in rc if k.startswith(m + "|")]
            same = sum(g["cells"].get(k) == rc[k] for k in ks)
            same_walk = sum((g["cells"].get(k) == "walked") == (rc[k] == "walked") for k in ks)
            per_mode[m] = {"cells": len(ks), "agree": same, "agree_walked_or_not": same_walk,
                           "differ": sorted(k.split("|", 1)[1] + f" {rc[k]}->{g['cells'].get(k)}"
                                            for k in ks if g["cells"].get(k) != rc[k])}
        n = sum(per_mode[m]["cells"] for m in walking)
        a = sum(per_mode[m]["agree"] for m in walking)
        nall = sum(v["cells"] for v in per_mode.values())
        aall = sum(v["agree"] for v in per_mode.values())
        w = sum(per_mode[m]["agree_walked_or_not"] for m in walking)
        g.update(per_mode=per_mode, walking_modes=walking, agreement=a / n if n else math.nan, cells_gated=n,
                 agreement_walked=w / n if n else math.nan,
                 agreement_all_modes=aall / nall if nall else math.nan)
    rt = thresholds[_key(ref)]["values"]
    for dt in steps:
        t = thresholds[_key(dt)]
        agree, total = 0, 0
        for q, by_m in t["values"].items():
            for m, d in by_m.items():
                r = rt[q][m]
                a, b = _num(d["threshold"]), _num(r["threshold"])
                ok = (math.isnan(a) and math.isnan(b)) or (abs(a - b) <= r["resolution"] + 1e-9)
                d["reference"] = b
                d["agrees"] = bool(ok)
                agree += ok
                total += 1
        t.update(agree=agree, total=total)
    return grids, thresholds


GATES = {"walked": ("agreement_walked", "Fig. 7 walked / not walked"),
         "outcome": ("agreement", "Fig. 7 outcome (walked, fell late, fell early, ...)")}
"""The two readings of the Fig. 7 gate: ``walked`` (a cell's success, what the experiments count: Fig. 7's
counts, Fig. 9, the tuner's robustness term) and ``outcome`` (the full outcome class, i.e. also whether a fall
came within 5 s or later)."""


def choose(results: dict, steps: list[float], gate: str = "walked") -> dict:
    """The largest step that passes both gates for every config (see the module docstring), for each reading
    of the Fig. 7 gate (:data:`GATES`); ``fast_dt_s`` is the one of ``gate``. ``per_config`` holds the largest
    passing step of each config alone (the value for that config's ``integrator.fast_dt_s``: each shipped gait
    carries the step its own study allows)."""
    out = {"gates": {"fig7_agreement_min": GRID_GATE, "gait_rel_err_max": GAIT_GATE}, "fig7_gate": gate,
           "by_gate": {}}
    for name in GATES:
        out["by_gate"][name] = _choose(results, steps, name)
        out["by_gate"][name]["per_config"] = {label: _choose({label: r}, steps, name)["fast_dt_s"]
                                              for label, r in results.items()}
    out["per_step"] = out["by_gate"][gate]["per_step"]
    out["fast_dt_s"] = out["by_gate"][gate]["fast_dt_s"]
    out["per_config"] = out["by_gate"][gate]["per_config"]
    return out


def _choose(results: dict, steps: list[float], gate: str) -> dict:
    field_, what = GATES[gate]
    verdicts = {}
    for dt in steps:
        reasons = []
        for label, r in results.items():
            g = r["grid"][_key(dt)]
            if not g[field_] >= GRID_GATE:
                reasons.append(f"{label}: {what} agreement {100 * g[field_]:.1f} % < {100 * GRID_GATE:g} %")
            for m, gm in r["gait"].items():
                if not gm["walks_at_reference"]:
                    continue
                d = gm["steps"][_key(dt)]
                if not d["walks"]:
                    reasons.append(f"{label}/{m}: {d['status']} after {d['time_walked_s']:.2f} s")
                elif not d["rel_err_max"] <= GAIT_GATE:
                    worst = max(d["rel_err"], key=lambda k: d["rel_err"][k])
                    reasons.append(f"{label}/{m}: {worst} off by {100 * d['rel_err'][worst]:.2f} %")
        verdicts[_key(dt)] = {"passes": not reasons, "reasons": reasons}
    passing = [dt for dt in steps if verdicts[_key(dt)]["passes"]]
    return {"per_step": verdicts, "fast_dt_s": max(passing) if passing else None}


# =============================================================================================== plot
def plot(results: dict, steps: list[float], chosen: float | None, path: Path,
         per_config: dict[str, float | None] | None = None) -> None:
    """Error against speed-up: largest gait-measure error [%] and Fig. 7 disagreement [%], per config (one
    colour per config; ``per_config``: each config's own fast step, named in the title)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from cpgwalk.plots import save_figure

    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for ci, (label, r) in enumerate(results.items()):
        colour = f"C{ci}"
        x = [r["rtf"][_key(dt)]["speedup"] for dt in steps]
        gait = []
        for dt in steps:
            errs = [gm["steps"][_key(dt)]["rel_err_max"] if gm["steps"][_key(dt)]["walks"] else math.inf
                    for gm in r["gait"].values() if gm["walks_at_reference"]]
            gait.append(100 * max(errs) if errs else math.nan)
        grid = [100 * (1 - r["grid"][_key(dt)]["agreement"]) for dt in steps]
        walked = [100 * (1 - r["grid"][_key(dt)]["agreement_walked"]) for dt in steps]
        axes[1].plot(x, walked, "s--", color=colour, alpha=0.6, label=f"{label}: walked / not walked")
        for ax, y, first, lab in ((axes[0], gait, 1, label), (axes[1], grid, 0, f"{label}: outcome class")):
            yplot = [min(v, 1e3) if math.isfinite(v) else 1e3 for v in y][first:]  # the reference has no error
            ax.plot(x[first:], yplot, "o-", color=colour, label=lab)
            for xi, yi, dt in zip(x[first:], yplot, steps[first:], strict=True):
                ax.annotate(f"{dt * 1e3:g} ms", (xi, yi), textcoords="offset points", xytext=(4, 4), fontsize=8)
    axes[0].axhline(100 * GAIT_GATE, color="r", ls="--", lw=1, label="gate 1 %")
    axes[0].set_yscale("log")
    axes[0].set_ylabel("largest gait-measure error vs 0.1 ms [%]\n(fall or > 1000 % drawn at 1000)")
    axes[1].axhline(100 * (1 - GRID_GATE), color="r", ls="--", lw=1, label="gate 3 %")
    axes[1].set_ylabel("Fig. 7 cells whose outcome differs from 0.1 ms [%]")
    axes[1].set_ylim(bottom=0)
    for ax in axes:
        ax.set_xscale("log")
        ax.set_xlabel("speed-up over 0.1 ms (single core, side by side)")
        ax.legend(fontsize=8)
        ax.grid(True, which="both", alpha=0.3)
    title = "integration step: error against speed-up" + (f"; fast step for all {chosen * 1e3:g} ms"
                                                           if chosen else "; no step passes both gates")
    if per_config:
        title += " (" + ", ".join(f"{k}: {v * 1e3:g} ms" if v else f"{k}: none"
                                  for k, v in per_config.items()) + ")"
    fig.suptitle(title)
    fig.tight_layout()
    save_figure(fig, path)
    plt.close(fig)


# =============================================================================================== main
def _fail(msg: str) -> int:
    print(f"fidelity: error: {msg}", file=sys.stderr)
    return 2


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--json", type=Path, required=True, metavar="FILE", help="output JSON (the plot beside it)")
    ap.add_argument("--config", action="append", default=None, metavar="CONFIG",
                    help="config(s) under test (repeatable; default configs/tuned_stiff.yaml)")
    ap.add_argument("--steps", default=DEFAULT_STEPS, metavar="LIST",
                    help=f"integration steps [s], the first is the reference (default {DEFAULT_STEPS})")
    ap.add_argument("--modes", default=",".join(RESET_MODES), metavar="LIST", help="phase-reset modes")
    ap.add_argument("--grid", default="coarse", metavar="SPEC", help="Fig. 7 grid (default coarse)")
    ap.add_argument("--bisect", default=DEFAULT_BISECT, metavar="SPEC",
                    help=f"threshold bisection (default '{DEFAULT_BISECT}')")
    ap.add_argument("--gait-seconds", type=float, default=20.0, metavar="S", help="walk for the gait measures")
    ap.add_argument("--rtf-seconds", type=float, default=10.0, metavar="S", help="rollout timed for the RTF")
    ap.add_argument("--repeats", type=int, default=5, metavar="N", help="repeats of the RTF timing")
    ap.add_argument("--workers", type=int, default=1, metavar="N", help="worker processes (default 1)")
    ap.add_argument("--work", type=Path, default=ROOT / "runs" / "fidelity", metavar="DIR",
                    help="cell caches of the experiments (default runs/fidelity)")
    ap.add_argument("--reset-phases", choices=("config", "calibrate"), default="config",
                    help="reset phases of the Fig. 7 and threshold runs (default config: the shipped gait's)")
    ap.add_argument("--fig7-gate", choices=tuple(GATES), default="walked",
                    help="reading of the Fig. 7 gate that picks fast_dt_s (default walked: a cell's success; "
                         "'outcome' also requires the same fall class); both are reported")
    ap.add_argument("--no-experiments", action="store_true", help="RTF and gait measures only (quick look)")
    a = ap.parse_args(argv)

    from cpgwalk.experiments.grid import GridSpec
    from cpgwalk.experiments.spec import SpecError, parse_values
    from cpgwalk.experiments.thresholds import parse_bisect

    configs = a.config or [str(ROOT / "configs" / "tuned_stiff.yaml")]
    try:
        steps = list(parse_values(a.steps, "--steps"))
        modes = [m.strip() for m in a.modes.split(",") if m.strip()]
        bad = [m for m in modes if m not in RESET_MODES]
        if bad or not modes:
            raise SpecError(f"--modes {a.modes!r}: allowed modes are {', '.join(RESET_MODES)}")
        GridSpec.parse(a.grid)
        parse_bisect(a.bisect)
        if a.workers < 1 or a.repeats < 1:
            raise SpecError("--workers and --repeats must be >= 1")
        if not (a.gait_seconds > 1.0 and a.rtf_seconds > 0):
            raise SpecError("--gait-seconds must be > 1 and --rtf-seconds > 0")
        if abs(steps[0] - REF_DT) > 1e-12:
            print(f"note: the reference step is {steps[0]:g} s (the paper's is {REF_DT:g} s)", file=sys.stderr)
        cfgs = {}
        for p in configs:
            for dt in steps:
                load_config(p, {"integrator.dt_s": dt})  # every step valid for every config (delays)
            c = load_config(p)
            label = c.name if c.name not in cfgs else Path(p).stem
            cfgs[label] = (p, c)
    except (SpecError, ConfigError, FileNotFoundError, ValueError) as exc:
        return _fail(str(exc))

    t_all = time.perf_counter()
    results: dict[str, Any] = {}
    for label, (p, cfg) in cfgs.items():
        r: dict[str, Any] = {"config": str(p), "mode_shipped": cfg.nervous.phase_reset.mode}
        t0 = time.perf_counter()
        print(f"[{label}] real-time factors ...", file=sys.stderr, flush=True)
        r["rtf"] = measure_rtf(cfg, steps, a.rtf_seconds, a.repeats)
        print(f"[{label}] gait measures ({a.gait_seconds:g} s walks) ...", file=sys.stderr, flush=True)
        r["gait"] = gait_section(cfg, steps, modes, a.gait_seconds, a.workers)
        if not a.no_experiments:
            print(f"[{label}] Fig. 7 grid and thresholds per step ...", file=sys.stderr, flush=True)
            r["grid"], r["thresholds"] = experiments_section(p, steps, modes, a.grid, a.bisect, a.work / label,
                                                             a.workers, a.reset_phases)
        r["wall_s"] = time.perf_counter() - t0
        results[label] = r
        for dt in steps:
            k = _key(dt)
            line = f"[{label}] dt {dt * 1e3:5g} ms: rtf {r['rtf'][k]['rtf']:7.1f} (x{r['rtf'][k]['speedup']:.2f})"
            errs = [gm["steps"][k]["rel_err_max"] for gm in r["gait"].values() if gm["walks_at_reference"]]
            line += f"  gait err max {100 * max(errs):.2f} %" if errs else ""
            if "grid" in r:
                line += (f"  Fig. 7 agreement {100 * r['grid'][k]['agreement']:.1f} % (walked or not "
                         f"{100 * r['grid'][k]['agreement_walked']:.1f} %)")
                line += f"  thresholds {r['thresholds'][k]['agree']}/{r['thresholds'][k]['total']}"
            print(line, file=sys.stderr)
    out: dict[str, Any] = {
        "command": "python bench/fidelity.py " + " ".join(argv if argv is not None else sys.argv[1:]),
        "steps_s": steps, "reference_dt_s": steps[0], "modes": modes, "grid": a.grid, "bisect": a.bisect,
        "reset_phases": a.reset_phases, "gait_seconds": a.gait_seconds, "rtf_seconds": a.rtf_seconds,
        "repeats": a.repeats, "workers": a.workers,
        "configs": results}
    if not a.no_experiments:
        out["choice"] = choose(results, steps, a.fig7_gate)
        print(f"fast step: {out['choice']['fast_dt_s']} s for all configs; per config: "
              + ", ".join(f"{k} {v} s" for k, v in out["choice"]["per_config"].items()), file=sys.stderr)
    out["wall_s"] = time.perf_counter() - t_all
    write_json(a.json, out)
    if not a.no_experiments:
        plot(results, steps, out["choice"]["fast_dt_s"], a.json.with_suffix(".png"), out["choice"]["per_config"])
    print(f"wrote {a.json} ({out['wall_s']:.0f} s)", file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

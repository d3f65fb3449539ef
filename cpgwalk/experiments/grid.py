"""Fig. 7: tolerance of perturbing forces, a grid of pushes (impulse x onset timing) per phase-reset mode.

Each cell branches from the baseline's heel contact (:mod:`~cpgwalk.experiments.protocol`), pushes the HAT
COM horizontally with ``impulse / push_duration_s`` for ``push_duration_s`` (0.1 s) starting ``timing`` % of the
steady gait cycle after the contact, and runs until ``window_s`` (10 s) after the push onset. Positive
impulses push forward, negative backward.

Outcomes (:func:`classify`, times after the push **onset**)
------------------------------------------------------------
============== ================================================================== ===========
outcome        meaning                                                            paper
============== ================================================================== ===========
walked         still walking ``window_s`` after the push                          white box
fell_late      fell after more than ``early_s`` and within ``window_s``            gray box
fell_early     fell within ``early_s`` (fall time <= ``early_s``)                 black box
fell_before    no push applied: the unperturbed walk failed first (the warm-up     --
_push          fell, or the model fell between the branching contact and the
               push onset)
diverged       the integration diverged after the push (a numerical failure,       --
               not a success; shown hatched)
============== ================================================================== ===========

A cell counts as *successful* only when it walked (the paper's white boxes, also counted in Fig. 9).

Protocol of issue 15 (fair between reset modes, with uncertainty)
-----------------------------------------------------------------
* each mode runs at its own K_phi (``K_phi`` and ``kphi_source`` columns) and, with ``--reset-phases
  calibrate``, with reset phases calibrated for the gait under test (App. A.2); the mean phase jump of each
  mode's resets is reported and a mode whose resets jump by more than 0.05 rad on average is flagged;
* every grid is repeated over seed replicates (:class:`~cpgwalk.experiments.protocol.Replicate`); the walked
  cells are pooled into a binomial interval (:mod:`~cpgwalk.experiments.stats`) and given per seed;
* the paper-like grid is kept, and with ``--widen auto`` the impulse range is scaled by ``factor`` until the
  best mode fails in at least ``target`` (a third) of its cells (nominal replicate); the widened grid is then
  run with every replicate and is the *main* grid of the comparison (``main`` column of ``counts.csv``).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from typing import Any, Sequence

from ..config import RESET_MODES, Config
from .cache import cell_key
from .context import ConfigEntry, Context, write_csv, write_summary
from .neutral import NEUTRAL_JUMP_RAD
from .protocol import Baseline, Protocol, Replicate, physics_dict, push_config, snap
from .spec import SpecError, parse_spec, parse_values
from .stats import count_interval, widen_impulses

__all__ = ["OUTCOMES", "OUTCOME_LABELS", "SUCCESS", "classify", "GridSpec", "PushCell", "PushJob",
           "run_push_cell", "run_grid_cells", "count_outcomes", "run_grid", "GRID_PRESETS", "RESULT_COLUMNS",
           "WidenSpec", "COUNT_COLUMNS"]

WALKED, FELL_LATE, FELL_EARLY, FELL_BEFORE_PUSH, DIVERGED = (
    "walked", "fell_late", "fell_early", "fell_before_push", "diverged")
OUTCOMES: tuple[str, ...] = (WALKED, FELL_LATE, FELL_EARLY, FELL_BEFORE_PUSH, DIVERGED)
SUCCESS = WALKED


def outcome_labels(window_s: float = 10.0, early_s: float = 5.0) -> dict[str, str]:
    """Display labels of the outcomes for a window."""
    return {WALKED: f"walked > {window_s:g} s", FELL_LATE: f"fell within {window_s:g} s",
            FELL_EARLY: f"fell within {early_s:g} s", FELL_BEFORE_PUSH: "fell before push",
            DIVERGED: "diverged (numerical)"}


OUTCOME_LABELS = outcome_labels()


def classify(status: str, end_time_s: float, t_push_s: float, window_s: float = 10.0, early_s: float = 5.0
             ) -> str:
    """The outcome of one pushed run (see the module docstring).

    Parameters
    ----------
    status : status at the end of the run (walking | fell | diverged)
    end_time_s : time the run ended [s] (the fall time if it fell)
    t_push_s : push onset [s]; NaN when no push could be applied (failed baseline)
    window_s, early_s : the observation window and the "fell early" limit [s] (paper: 10 and 5)

    Raises
    ------
    ValueError
        For an unknown status, or a run that is still walking but ended before the window did (incomplete).
    """
    if status not in ("walking", "fell", "diverged"):
        raise ValueError(f"status {status!r}: allowed values are walking, fell, diverged")
    if not math.isfinite(t_push_s) or end_time_s < t_push_s:
        if status == "walking" and math.isfinite(t_push_s):
            raise ValueError(f"run ended at {end_time_s} s, before the push at {t_push_s} s, still walking")
        return FELL_BEFORE_PUSH
    after = end_time_s - t_push_s
    if status == "walking":
        if after < window_s - 1e-9:
            raise ValueError(f"run walked only {after:.3f} s of the {window_s:g} s window: incomplete")
        return WALKED
    if status == "diverged":
        return DIVERGED
    return FELL_EARLY if after <= early_s + 1e-9 else FELL_LATE


# ============================================================================================== grid
GRID_PRESETS: dict[str, str] = {
    "paper": "impulse=-10:-1:1,1:10:1; timing=0:90:10",
    "fine": "impulse=-10:-1:1,1:10:1; timing=0:95:5",
    "coarse": "impulse=-10:-2:2,2:10:2; timing=0:80:20",
    "ci": "impulse=-6,6; timing=0,50",
    "tiny": "impulse=-5,5; timing=0",
}
"""Named grids: ``paper`` (default) is 2 directions x 10 impulses (1-10 Ns) x 10 timings (0-90 %)."""


@dataclass(frozen=True)
class PushCell:
    """One push: impulse [N s] (+ forward, - backward) at ``timing_pct`` % of the gait cycle after contact."""

    impulse_Ns: float
    timing_pct: float

    @property
    def direction(self) -> str:
        return "forward" if self.impulse_Ns > 0 else ("backward" if self.impulse_Ns < 0 else "none")


@dataclass(frozen=True)
class GridSpec:
    """The impulses and onset timings of a perturbation grid."""

    impulses_Ns: tuple[float, ...]
    timings_pct: tuple[float, ...]
    text: str = ""

    @classmethod
    def parse(cls, text: str, push_duration_s: float = 0.1, max_force_N: float = 5000.0) -> "GridSpec":
        """Parse a preset name (``paper``, ``fine``, ``ci``, ``tiny``) or ``impulse=LIST; timing=LIST``.

        Raises
        ------
        SpecError
            Naming the bad value and what is allowed (keys, timing in [0, 100) %, force within the config's
            +-5000 N limit).
        """
        text = str(text).strip()
        if text in GRID_PRESETS:
            spec_text = GRID_PRESETS[text]
        elif "=" not in text:
            raise SpecError(f"--grid {text!r}: not a preset ({', '.join(GRID_PRESETS)}) nor a spec like "
                            f"'impulse=-10:-1:1,1:10:1; timing=0:90:10'")
        else:
            spec_text = text
        parts = parse_spec(spec_text, ("impulse", "timing"), "--grid", required=("impulse", "timing"))
        imp = parse_values(parts["impulse"], "--grid impulse [N s]")
        tim = parse_values(parts["timing"], "--grid timing [% of gait cycle]")
        for t in tim:
            if not 0.0 <= t < 100.0:
                raise SpecError(f"--grid timing {t:g}: allowed range is [0, 100) % of the gait cycle")
        for i in imp:
            if abs(i) / push_duration_s > max_force_N:
                raise SpecError(f"--grid impulse {i:g} N s over {push_duration_s:g} s is {i / push_duration_s:g} N; "
                                f"allowed |force| <= {max_force_N:g} N (|impulse| <= "
                                f"{max_force_N * push_duration_s:g} N s)")
        return cls(tuple(sorted(imp)), tuple(sorted(tim)), text)

    def cells(self) -> list[PushCell]:
        return [PushCell(i, t) for i in self.impulses_Ns for t in self.timings_pct]

    def __len__(self) -> int:
        return len(self.impulses_Ns) * len(self.timings_pct)

    def describe(self) -> str:
        return (f"{len(self.impulses_Ns)} impulses ({_span(self.impulses_Ns)} N s) x {len(self.timings_pct)} "
                f"timings ({_span(self.timings_pct)} %) = {len(self)} cells")


def _span(v: Sequence[float]) -> str:
    return f"{min(v):g} .. {max(v):g}" if len(v) > 1 else f"{v[0]:g}"


# ============================================================================================= cells
@dataclass(frozen=True)
class PushJob:
    """Everything one push cell needs (picklable)."""

    config: Config  # the base config (mode, K_phi)
    baseline: Baseline  # light copy
    cell: PushCell
    protocol: Protocol
    replicate: Replicate | None = None  # None / index 0: nominal (no jitter)


def run_push_cell(job: PushJob) -> dict[str, Any]:
    """Job function: simulate one push cell and classify it (see the module docstring)."""
    b, p, c = job.baseline, job.protocol, job.cell
    imp, tim = job.replicate.jitter(c.impulse_Ns, c.timing_pct) if job.replicate is not None else (
        c.impulse_Ns, c.timing_pct)
    if not b.ok:
        return {"outcome": FELL_BEFORE_PUSH, "status": b.status, "t_push_s": None, "end_time_s": b.end_time_s,
                "fall_after_push_s": None, "force_N": imp / p.push_duration_s,
                "reason": f"baseline failed: {b.reason}", "impulse_actual_Ns": imp, "timing_actual_pct": tim}
    from .protocol import branch_simulator

    dt = job.config.integrator.dt_s
    t_push = snap(b.t_contact + tim / 100.0 * b.cycle_s, dt)
    cfg = push_config(job.config, t_push, imp, p.push_duration_s)
    sim = branch_simulator(cfg, b, p.fall_check)
    sim.step(int(round((t_push + p.window_s - sim.time) / dt)))
    status, end = sim.status, sim.time
    outcome = classify(status, end, t_push, p.window_s, p.early_s)
    reason = ""
    if outcome == FELL_BEFORE_PUSH:
        reason = f"{status} at t = {end:.3f} s, before the push onset"
    return {"outcome": outcome, "status": status, "t_push_s": t_push, "end_time_s": end,
            "fall_after_push_s": None if status == "walking" else end - t_push,
            "force_N": imp / p.push_duration_s, "reason": reason, "impulse_actual_Ns": imp, "timing_actual_pct": tim}


def push_key(ctx: Context, base: Config, cell: PushCell, replicate: Replicate | None = None) -> str:
    spec = dataclasses.asdict(cell)
    if replicate is not None and not replicate.nominal:
        spec["replicate"] = replicate.key()
    return cell_key("push", physics_dict(base), ctx.protocol.key(), spec)


RESULT_COLUMNS = ("config", "grid", "replicate", "mode", "K_phi", "impulse_Ns", "direction", "timing_pct",
                  "impulse_actual_Ns", "timing_actual_pct", "outcome", "success", "t_push_s", "fall_after_push_s",
                  "end_time_s", "status", "force_N", "reason", "cell_key")


def run_grid_cells(ctx: Context, groups: Sequence[tuple[dict, Config]], cells: Sequence[PushCell],
                   desc: str = "push cells", replicate: Replicate | None = None) -> list[dict]:
    """Run (or reuse) every cell of every group; one row per (group, cell) with the group's fields.

    Parameters
    ----------
    groups : (fields, base config) pairs; ``fields`` (e.g. config label, mode) are copied into each row
    cells : the push cells (nominal values)
    replicate : the seed replicate (default: nominal): its start-state noise and per-cell push jitter

    Returns
    -------
    Rows with :data:`RESULT_COLUMNS` (``outcome`` is None for a pending cell, see ``--max-cells``).
    """
    rep = replicate if replicate is not None and not replicate.nominal else None
    keys = [[push_key(ctx, base, c, rep) for c in cells] for _, base in groups]
    need = [gi for gi, ks in enumerate(keys) if any(k not in ctx.cache for k in ks)]
    bls = dict(zip(need, ctx.baselines([groups[gi][1] for gi in need], rep), strict=True)) if need else {}
    jobs, flat_keys, meta = [], [], []
    for gi, (fields, base) in enumerate(groups):
        for c, k in zip(cells, keys[gi], strict=True):
            jobs.append(PushJob(base, bls[gi].light(), c, ctx.protocol, rep) if gi in bls else None)
            flat_keys.append(k)
            meta.append((fields, base, c))
    results, stats = ctx.runner.map_cached(run_push_cell, jobs, flat_keys, ctx.cache, kind="push", desc=desc)
    ctx.log(f"{desc}: {stats.total} cells, {stats.cached} reused, {stats.computed} computed"
            + (f", {stats.pending} pending (cell budget reached)" if stats.pending else ""))
    rows = []
    for (fields, base, c), k, r in zip(meta, flat_keys, results, strict=True):
        row: dict[str, Any] = {"replicate": 0 if rep is None else rep.index, **fields, "K_phi": base.nervous.k_phi,
                               "impulse_Ns": c.impulse_Ns,
                               "direction": c.direction, "timing_pct": c.timing_pct, "cell_key": k[:16]}
        if r is not None:
            row.update(r)
            row["success"] = int(r["outcome"] == SUCCESS)
        else:
            row["outcome"] = None
        rows.append(row)
    return rows


def count_outcomes(rows: Sequence[dict]) -> dict[str, int]:
    """Counts of each outcome (plus ``pending`` and ``total``)."""
    out = {o: 0 for o in OUTCOMES}
    out["pending"] = 0
    for r in rows:
        o = r.get("outcome")
        if o is None:
            out["pending"] += 1
        else:
            out[o] += 1
    out["total"] = len(rows)
    return out


# ======================================================================================== experiment
@dataclass(frozen=True)
class WidenSpec:
    """The automatic widening of a saturated grid (``--widen``; see :func:`~cpgwalk.experiments.stats.widen_impulses`).

    ``target`` 1/3 is the issue's; ``factor`` 1.5 per round and at most ``max_rounds`` 8 are our choice.
    """

    enabled: bool = True
    target: float = 1.0 / 3.0
    factor: float = 1.5
    max_rounds: int = 8

    def __post_init__(self) -> None:
        if not 0.0 < self.target <= 1.0:
            raise SpecError(f"--widen-target {self.target!r}: allowed range is (0, 1] (fraction of failed cells)")
        if not 1.0 < self.factor <= 10.0:
            raise SpecError(f"--widen-factor {self.factor!r}: allowed range is (1, 10]")


COUNT_COLUMNS = ("config", "grid", "main", "impulse_max_Ns", "mode", "K_phi", "kphi_source", "phi_off_rad",
                 "phi_contact_rad", "reset_phases", "reset_jump_rad", "neutral", "seeds", "walked_pooled",
                 "cells_pooled", "walked_pct", "ci_lo_pct", "ci_hi_pct", "walked_per_seed", "trials_per_seed", *OUTCOMES,
                 "pending",
                 "total")


def _groups(ctx: Context, entries: Sequence[ConfigEntry], modes: Sequence[str]) -> list[tuple[dict, Config]]:
    return [({"config": e.label, "mode": m}, ctx.base(e, m)) for e in entries for m in modes]


def _walked(rows: Sequence[dict]) -> int:
    return sum(1 for r in rows if r.get("outcome") == SUCCESS)


def run_grid(ctx: Context, entries: Sequence[ConfigEntry], grid: GridSpec, modes: Sequence[str],
             replicates: Sequence[Replicate] | None = None, widen: WidenSpec | None = None,
             interval: str = "wilson") -> dict:
    """Fig. 7 for every config and mode, over seed replicates, on the paper-like grid and (``widen``) a widened
    one: ``grid/results.csv`` (one row per cell and replicate), ``grid/counts.csv`` (one row per config, grid
    and mode, with K_phi, reset phases, mean phase jump, the walked cells pooled over the replicates with their
    interval in %, the walked cells per replicate, and the outcome counts of replicate 0, the nominal grid),
    ``fig7_<config>.png`` and ``fig7_<config>_widened.png`` (nominal replicate).

    Returns
    -------
    The summary: per config the grids (``paper``, ``widened``) and the main one; per grid and mode the outcome
    counts of the nominal replicate, the pooled interval, the baseline measures and whether complete.
    """
    for m in modes:
        if m not in RESET_MODES:
            raise SpecError(f"mode {m!r}: allowed values are {', '.join(RESET_MODES)}")
    reps = list(replicates) if replicates else [Replicate()]
    folder = ctx.folder("grid")
    ctx.ensure_calibrations([(e, m, None) for e in entries for m in modes])
    groups = _groups(ctx, entries, modes)

    def run_on(g: GridSpec, name: str, rs: Sequence[Replicate]) -> list[dict]:
        # the summary's key for the base grid is "paper"; the progress bar names what was asked for
        shown = g.text if g.text in GRID_PRESETS else "custom"
        out = []
        for r in rs:
            tag = "" if r.nominal else f", seed replicate {r.index}"
            out += [{**row, "grid": name} for row in run_grid_cells(ctx, groups, g.cells(),
                                                                   f"Fig. 7 {shown} grid{tag}", r)]
        return out

    rows = run_on(grid, "paper", reps)
    grids: dict[str, dict[str, tuple[GridSpec, Any]]] = {e.label: {"paper": (grid, None)} for e in entries}
    if widen is not None and widen.enabled:
        for e in entries:
            def fail_fraction(imp: tuple[float, ...], e=e) -> tuple[float, str]:
                g = GridSpec(tuple(imp), grid.timings_pct, f"impulse x{imp[-1] / grid.impulses_Ns[-1]:g}")
                gr = [(f, b) for f, b in groups if f["config"] == e.label]
                rr = run_grid_cells(ctx, gr, g.cells(),
                                    f"widening ({e.label}, |impulse| <= {max(map(abs, imp)):g} N s)")
                if any(r.get("outcome") is None for r in rr):
                    return 1.0, "pending"  # budget: stop widening here
                walked = {m: _walked([r for r in rr if r["mode"] == m]) for m in modes}
                best = max(modes, key=lambda m: walked[m])
                return 1.0 - walked[best] / len(g), best

            w = widen_impulses(fail_fraction, grid.impulses_Ns, widen.target, widen.factor,
                               max_rounds=widen.max_rounds)
            if w.widened:
                fin = w.final
                g = GridSpec(fin.impulses, grid.timings_pct, f"paper impulses x{fin.scale:g}")
                grids[e.label]["widened"] = (g, w)
                sub = [gp for gp in groups if gp[0]["config"] == e.label]
                for r in reps:
                    tag = "" if r.nominal else f", seed replicate {r.index}"
                    rows += [{**row, "grid": "widened"} for row in run_grid_cells(
                        ctx, sub, g.cells(), f"Fig. 7 widened grid{tag}", r)]
            else:
                grids[e.label]["paper"] = (grid, w)
    write_csv(folder / "results.csv", rows, RESULT_COLUMNS)

    summary: dict[str, Any] = {"experiment": "grid", "grid": grid.describe(), "grid_spec": grid.text,
                               "impulses_Ns": list(grid.impulses_Ns), "timings_pct": list(grid.timings_pct),
                               "modes": list(modes), "window_s": ctx.protocol.window_s,
                               "early_s": ctx.protocol.early_s, "seeds": len(reps),
                               "seed": reps[0].seed, "noise": dataclasses.asdict(reps[0].noise),
                               "interval": interval, "widen": dataclasses.asdict(widen) if widen else None,
                               "neutral_jump_rad": NEUTRAL_JUMP_RAD, "configs": {}, "grids": {}}
    count_rows = []
    baselines = ctx.baselines([b for _, b in groups])
    for e in entries:
        main = "widened" if "widened" in grids[e.label] else "paper"
        summary["grids"][e.label] = {"main": main}
        for gname, (g, w) in grids[e.label].items():
            gsum: dict[str, Any] = {"grid": g.describe(), "impulses_Ns": list(g.impulses_Ns),
                                    "timings_pct": list(g.timings_pct), "main": gname == main}
            if w is not None:
                gsum["widening"] = {"steps": [{"scale": st.scale, "impulse_max_Ns": max(map(abs, st.impulses)),
                                               "fail_fraction": st.fail_fraction, "best": st.best}
                                              for st in w.steps],
                                    "reached": w.reached, "target": w.target, "note": w.note}
            summary["grids"][e.label][gname] = gsum
            for (fields, base), bl in zip(groups, baselines, strict=True):
                if fields["config"] != e.label:
                    continue
                m = fields["mode"]
                sel = [r for r in rows if r["config"] == e.label and r["mode"] == m and r["grid"] == gname]
                nominal = [r for r in sel if r["replicate"] == 0]
                counts = count_outcomes(nominal)
                per_seed = [_walked([r for r in sel if r["replicate"] == rp.index]) for rp in reps]
                trials = [sum(1 for r in sel if r["replicate"] == rp.index and r.get("outcome") is not None
                              and r.get("outcome") != "fell_before_push") for rp in reps]
                ci = count_interval(per_seed, len(g), interval, n_per_seed=trials)
                _, src = ctx.kphi_of(e, m)
                cal = ctx.calibration(e, m)
                phases = ("n/a (no reset)" if m == "none" else "config" if ctx.reset_phases != "calibrate" else
                          "calibrated (App. A.2)" if cal and cal.get("ok") else
                          f"config (calibration failed: {(cal or {}).get('reason', 'not run')})")
                jump = bl.reset_jump_rad
                neutral = "" if m == "none" or not math.isfinite(jump) else ("yes" if jump <= NEUTRAL_JUMP_RAD
                                                                             else "NO")
                pend = sum(1 for r in sel if r.get("outcome") is None)
                pr = base.nervous.phase_reset
                count_rows.append({
                    "config": e.label, "grid": gname, "main": int(gname == main),
                    "impulse_max_Ns": max(map(abs, g.impulses_Ns)), "mode": m, "K_phi": base.nervous.k_phi,
                    "kphi_source": src, "phi_off_rad": pr.phi_off_rad, "phi_contact_rad": pr.phi_contact_rad,
                    "reset_phases": phases, "reset_jump_rad": jump, "neutral": neutral, "seeds": len(reps),
                    "walked_pooled": ci.k, "cells_pooled": ci.n, "walked_pct": 100 * ci.p, "ci_lo_pct": 100 * ci.lo,
                    "ci_hi_pct": 100 * ci.hi, "walked_per_seed": " ".join(map(str, per_seed)),
                    "trials_per_seed": " ".join(map(str, trials)), **counts,
                    "pending": pend})
                summary["configs"].setdefault(e.label, {})
                d = {"K_phi": base.nervous.k_phi, "kphi_source": src, "phi_off_rad": pr.phi_off_rad,
                     "phi_contact_rad": pr.phi_contact_rad, "reset_phases": phases, "calibration": cal,
                     "reset_jump_rad": jump, "neutral": neutral, "counts": counts, "interval": ci.as_dict(),
                     "complete": pend == 0, "baseline": bl.measures()}
                summary["grids"][e.label][gname].setdefault("modes", {})[m] = d
                if gname == "paper":
                    summary["configs"][e.label][m] = d
    write_csv(folder / "counts.csv", count_rows, COUNT_COLUMNS)
    if ctx.figures:
        from .figures import fig7_heatmaps

        labels = outcome_labels(ctx.protocol.window_s, ctx.protocol.early_s)
        summary["figures"] = []
        for e in entries:
            for gname, (g, _) in grids[e.label].items():
                sel = [r for r in rows if r["config"] == e.label and r["grid"] == gname and r["replicate"] == 0]
                kp = {m: ctx.base(e, m).nervous.k_phi for m in modes}
                name = f"fig7_{e.label}.png" if gname == "paper" else f"fig7_{e.label}_widened.png"
                p = fig7_heatmaps(sel, g, modes, folder / name, labels, title=f"{e.label}, {gname} grid", kphi=kp)
                summary["figures"].append(p.name)
    write_summary(folder, summary)
    return summary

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
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from typing import Any, Sequence

from ..config import RESET_MODES, Config
from .cache import cell_key
from .context import ConfigEntry, Context, write_csv, write_summary
from .protocol import Baseline, Protocol, physics_dict, push_config, snap
from .spec import SpecError, parse_spec, parse_values

__all__ = ["OUTCOMES", "OUTCOME_LABELS", "SUCCESS", "classify", "GridSpec", "PushCell", "PushJob",
           "run_push_cell", "run_grid_cells", "count_outcomes", "run_grid", "GRID_PRESETS", "RESULT_COLUMNS"]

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


def run_push_cell(job: PushJob) -> dict[str, Any]:
    """Job function: simulate one push cell and classify it (see the module docstring)."""
    b, p, c = job.baseline, job.protocol, job.cell
    if not b.ok:
        return {"outcome": FELL_BEFORE_PUSH, "status": b.status, "t_push_s": None, "end_time_s": b.end_time_s,
                "fall_after_push_s": None, "force_N": c.impulse_Ns / p.push_duration_s,
                "reason": f"baseline failed: {b.reason}"}
    from .protocol import branch_simulator

    dt = job.config.integrator.dt_s
    t_push = snap(b.t_contact + c.timing_pct / 100.0 * b.cycle_s, dt)
    cfg = push_config(job.config, t_push, c.impulse_Ns, p.push_duration_s)
    sim = branch_simulator(cfg, b, p.fall_check)
    sim.step(int(round((t_push + p.window_s - sim.time) / dt)))
    status, end = sim.status, sim.time
    outcome = classify(status, end, t_push, p.window_s, p.early_s)
    reason = ""
    if outcome == FELL_BEFORE_PUSH:
        reason = f"{status} at t = {end:.3f} s, before the push onset"
    return {"outcome": outcome, "status": status, "t_push_s": t_push, "end_time_s": end,
            "fall_after_push_s": None if status == "walking" else end - t_push,
            "force_N": c.impulse_Ns / p.push_duration_s, "reason": reason}


def push_key(ctx: Context, base: Config, cell: PushCell) -> str:
    return cell_key("push", physics_dict(base), ctx.protocol.key(), dataclasses.asdict(cell))


RESULT_COLUMNS = ("config", "mode", "K_phi", "impulse_Ns", "direction", "timing_pct", "outcome", "success",
                  "t_push_s", "fall_after_push_s", "end_time_s", "status", "force_N", "reason", "cell_key")


def run_grid_cells(ctx: Context, groups: Sequence[tuple[dict, Config]], cells: Sequence[PushCell],
                   desc: str = "push cells") -> list[dict]:
    """Run (or reuse) every cell of every group; one row per (group, cell) with the group's fields.

    Parameters
    ----------
    groups : (fields, base config) pairs; ``fields`` (e.g. config label, mode) are copied into each row
    cells : the push cells

    Returns
    -------
    Rows with :data:`RESULT_COLUMNS` (``outcome`` is None for a pending cell, see ``--max-cells``).
    """
    keys = [[push_key(ctx, base, c) for c in cells] for _, base in groups]
    need = [gi for gi, ks in enumerate(keys) if any(k not in ctx.cache for k in ks)]
    bls = dict(zip(need, ctx.baselines([groups[gi][1] for gi in need]), strict=True)) if need else {}
    jobs, flat_keys, meta = [], [], []
    for gi, (fields, base) in enumerate(groups):
        for c, k in zip(cells, keys[gi], strict=True):
            jobs.append(PushJob(base, bls[gi].light(), c, ctx.protocol) if gi in bls else None)
            flat_keys.append(k)
            meta.append((fields, base, c))
    results, stats = ctx.runner.map_cached(run_push_cell, jobs, flat_keys, ctx.cache, kind="push", desc=desc)
    ctx.log(f"{desc}: {stats.total} cells, {stats.cached} reused, {stats.computed} computed"
            + (f", {stats.pending} pending (cell budget reached)" if stats.pending else ""))
    rows = []
    for (fields, base, c), k, r in zip(meta, flat_keys, results, strict=True):
        row: dict[str, Any] = {**fields, "K_phi": base.nervous.K_phi, "impulse_Ns": c.impulse_Ns,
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
def run_grid(ctx: Context, entries: Sequence[ConfigEntry], grid: GridSpec, modes: Sequence[str]) -> dict:
    """Fig. 7 for every config and mode: ``grid/results.csv``, ``grid/counts.csv``, ``fig7_<config>.png``.

    Returns
    -------
    The summary: per config, per mode, the outcome counts, the baseline measures and whether complete.
    """
    for m in modes:
        if m not in RESET_MODES:
            raise SpecError(f"mode {m!r}: allowed values are {', '.join(RESET_MODES)}")
    folder = ctx.folder("grid")
    groups = [({"config": e.label, "mode": m}, ctx.base(e.config, m)) for e in entries for m in modes]
    rows = run_grid_cells(ctx, groups, grid.cells(), desc="Fig. 7 grid")
    write_csv(folder / "results.csv", rows, RESULT_COLUMNS)

    summary: dict[str, Any] = {"experiment": "grid", "grid": grid.describe(), "grid_spec": grid.text,
                               "impulses_Ns": list(grid.impulses_Ns), "timings_pct": list(grid.timings_pct),
                               "modes": list(modes), "window_s": ctx.protocol.window_s,
                               "early_s": ctx.protocol.early_s, "configs": {}}
    count_rows = []
    need_bl = [b for _, b in groups]
    baselines = ctx.baselines(need_bl)
    for (fields, base), bl in zip(groups, baselines, strict=True):
        sel = [r for r in rows if r["config"] == fields["config"] and r["mode"] == fields["mode"]]
        counts = count_outcomes(sel)
        count_rows.append({**fields, "K_phi": base.nervous.K_phi, **counts})
        summary["configs"].setdefault(fields["config"], {})[fields["mode"]] = {
            "K_phi": base.nervous.K_phi, "counts": counts, "complete": counts["pending"] == 0,
            "baseline": bl.measures()}
    write_csv(folder / "counts.csv", count_rows, ("config", "mode", "K_phi", *OUTCOMES, "pending", "total"))
    if ctx.figures:
        from .figures import fig7_heatmaps

        labels = outcome_labels(ctx.protocol.window_s, ctx.protocol.early_s)
        summary["figures"] = []
        for e in entries:
            sel = [r for r in rows if r["config"] == e.label]
            p = fig7_heatmaps(sel, grid, modes, folder / f"fig7_{e.label}.png", labels, title=e.label)
            summary["figures"].append(p.name)
    write_summary(folder, summary)
    return summary

"""Sect. 3.3.3-3.3.4: the largest sudden trunk-mass increase and the steepest up- and downslope tolerated,
with and without phase resetting, found by bisection; and the Fig. 10-12 runs.

Scenarios (branching from the baseline's heel contact at ``t_contact``)
-----------------------------------------------------------------------
* ``mass``: the HAT mass grows by ``value`` kg at ``t_contact``.
* ``upslope`` / ``downslope``: the ground changes from flat to a slope of ``+value`` / ``-value`` degrees at
  ``slope_ahead_m`` ahead of the hip at ``t_contact`` (the next heel contact lands on the slope).

A value is *tolerated* when the model is still walking ``window_s`` (10 s) after ``t_contact``.

Bisection (:class:`Bisection`)
------------------------------
Over ``[lo, hi]`` with resolution ``res`` (``--bisect "mass=0:10:0.1; upslope=0:3:0.02; downslope=0:3:0.02"``):
evaluate ``lo`` (must be tolerated, else the threshold is undefined: "fails at lo"), then ``hi`` (if tolerated the
threshold is reported as ">= hi", censored), then bisect on the resolution grid until the tolerated and the
failing value are one ``res`` apart. The result is the largest tolerated value found; it assumes that tolerance
is monotone in the value (a non-monotone response makes bisection find *a* boundary, not necessarily the
first one). All bisections of a run advance in lockstep, one parallel batch per round, and every evaluation
is a cached cell.

Figures: for each scenario, a value that separates the two modes (midway between the two thresholds when the
reset tolerates more) or else the paper's example (3.2 kg, +1.15 deg, -0.57 deg) is run with both modes.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, Sequence

from ..config import Config
from .cache import cell_key
from .context import ConfigEntry, Context, TraceJob, write_csv, write_summary
from .protocol import Baseline, Protocol, Replicate, branch_simulator, mass_config, physics_dict, slope_config
from .spec import SpecError, parse_spec, parse_values

__all__ = ["QUANTITIES", "BisectSpec", "parse_bisect", "Bisection", "ScenarioJob", "run_scenario_cell",
           "scenario_config", "run_thresholds", "DEFAULT_BISECT", "PAPER_EXAMPLE"]

QUANTITIES: dict[str, dict[str, Any]] = {
    "mass": {"unit": "kg", "paper_none": 2.8, "paper_both": 4.2, "label": "trunk mass increase"},
    "upslope": {"unit": "deg", "paper_none": 0.74, "paper_both": 1.20, "label": "upslope"},
    "downslope": {"unit": "deg", "paper_none": 0.45, "paper_both": 0.74, "label": "downslope (magnitude)"},
}
"""The three thresholds and the paper's values (Sect. 3.3.3-3.3.4; downslope as a magnitude)."""

PAPER_EXAMPLE = {"mass": 3.2, "upslope": 1.15, "downslope": 0.57}
"""The examples of Figs. 10-12 (3.2 kg, +1.15 deg, -0.57 deg)."""

DEFAULT_BISECT = "mass=0:10:0.1; upslope=0:3:0.02; downslope=0:3:0.02"
THRESHOLD_MODES = ("none", "both")


@dataclass(frozen=True)
class BisectSpec:
    """Search range ``[lo, hi]`` and resolution of one quantity."""

    quantity: str
    lo: float
    hi: float
    resolution: float


def parse_bisect(text: str) -> dict[str, BisectSpec]:
    """Parse ``"mass=0:10:0.1; upslope=0:3:0.02; downslope=0:3:0.02"`` (``lo:hi:resolution``; keys optional).

    Raises
    ------
    SpecError
        For an unknown quantity, or a range that is not three numbers with 0 <= lo < hi and resolution > 0.
    """
    parts = parse_spec(text, tuple(QUANTITIES), "--bisect")
    out = {}
    for q, val in parts.items():
        bits = val.split(":")
        if len(bits) != 3:
            raise SpecError(f"--bisect {q}={val!r}: must be lo:hi:resolution, e.g. {q}=0:10:0.1")
        lo, hi, res = (parse_values(b, f"--bisect {q}")[0] for b in bits)
        if not (0 <= lo < hi) or res <= 0 or res > hi - lo:
            raise SpecError(f"--bisect {q}={val!r}: need 0 <= lo < hi and 0 < resolution <= hi - lo")
        if q != "mass" and hi >= 30:
            raise SpecError(f"--bisect {q} hi = {hi:g} deg: allowed slopes are below 30 deg")
        out[q] = BisectSpec(q, lo, hi, res)
    return out


@dataclass
class Bisection:
    """The bisection state of one (config, mode, quantity); see the module docstring."""

    spec: BisectSpec
    tolerated: float | None = None  # largest value known tolerated
    failing: float | None = None  # smallest value known to fail
    evaluations: list[tuple[float, bool]] = field(default_factory=list)
    note: str = ""
    done: bool = False

    def _grid(self, v: float) -> float:
        s = self.spec
        return round(s.lo + round((v - s.lo) / s.resolution) * s.resolution, 9)

    def next_value(self) -> float | None:
        """The next value to evaluate (None when finished)."""
        s = self.spec
        if self.done:
            return None
        if self.tolerated is None and self.failing is None:
            return s.lo
        if self.failing is None and self.tolerated == s.lo and not any(v == s.hi for v, _ in self.evaluations):
            return s.hi
        lo, hi = self.tolerated, self.failing
        if lo is None or hi is None or hi - lo <= s.resolution + 1e-9:
            self.done = True
            return None
        mid = self._grid(0.5 * (lo + hi))
        if mid <= lo or mid >= hi:
            self.done = True
            return None
        return mid

    def update(self, value: float, ok: bool) -> None:
        s = self.spec
        self.evaluations.append((value, ok))
        if ok:
            self.tolerated = value if self.tolerated is None else max(self.tolerated, value)
            if value >= s.hi:
                self.note = f">= {s.hi:g} (the whole range is tolerated)"
                self.done = True
        else:
            self.failing = value if self.failing is None else min(self.failing, value)
            if value <= s.lo:
                self.note = f"fails at {s.lo:g} (the unperturbed walk fails)"
                self.done = True

    @property
    def threshold(self) -> float:
        """The largest tolerated value (NaN if even ``lo`` fails)."""
        if self.tolerated is None or (self.failing is not None and self.failing <= self.spec.lo):
            return math.nan
        return float(self.tolerated)

    @property
    def censored(self) -> bool:
        return self.failing is None and self.tolerated is not None and self.tolerated >= self.spec.hi


# ============================================================================================= cells
def scenario_config(base: Config, baseline: Baseline, quantity: str, value: float, protocol: Protocol) -> Config:
    """The perturbed config of one scenario value (see the module docstring)."""
    if quantity == "mass":
        return mass_config(base, value, baseline.t_contact)
    x0 = baseline.hip_x_m + protocol.slope_ahead_m
    if quantity == "upslope":
        return slope_config(base, value, x0)
    if quantity == "downslope":
        return slope_config(base, -value, x0)
    raise SpecError(f"quantity {quantity!r}: allowed values are {', '.join(QUANTITIES)}")


@dataclass(frozen=True)
class ScenarioJob:
    config: Config  # base config
    baseline: Baseline  # light
    quantity: str
    value: float
    protocol: Protocol


def run_scenario_cell(job: ScenarioJob) -> dict[str, Any]:
    """Job function: is ``value`` of ``quantity`` tolerated for ``window_s`` after the change?"""
    b, p = job.baseline, job.protocol
    if not b.ok:
        return {"tolerated": False, "status": b.status, "end_time_s": b.end_time_s, "fall_after_s": None,
                "reason": f"baseline failed: {b.reason}"}
    cfg = scenario_config(job.config, b, job.quantity, job.value, p)
    sim = branch_simulator(cfg, b, p.fall_check)
    dt = cfg.integrator.dt_s
    sim.step(int(round((b.t_contact + p.window_s - sim.time) / dt)))
    ok = sim.status == "walking"
    return {"tolerated": ok, "status": sim.status, "end_time_s": sim.time,
            "fall_after_s": None if ok else sim.time - b.t_contact, "reason": ""}


def scenario_key(ctx: Context, base: Config, quantity: str, value: float, replicate: Replicate | None = None) -> str:
    spec: dict[str, Any] = {"quantity": quantity, "value": value}
    if replicate is not None and not replicate.nominal:
        spec["replicate"] = replicate.key()
    return cell_key("scenario", physics_dict(base), ctx.protocol.key(), spec)


# ======================================================================================== experiment
def run_thresholds(ctx: Context, entries: Sequence[ConfigEntry], specs: dict[str, BisectSpec],
                   replicates: Sequence[Replicate] | None = None) -> dict:
    """Bisect every (config, mode in none/both, quantity, seed replicate); ``thresholds/results.csv`` (one row per
    evaluation), ``thresholds/thresholds.csv`` (one row per replicate) and the Fig. 10-12 PNGs (nominal).

    Each replicate starts from its own noisy start state (:class:`~cpgwalk.experiments.protocol.Replicate`); the
    summary gives the nominal threshold and its median, min and max over the replicates."""
    from .stats import spread

    reps = list(replicates) if replicates else [Replicate()]
    folder = ctx.folder("thresholds")
    ctx.ensure_calibrations([(e, m, None) for e in entries for m in THRESHOLD_MODES])
    items = []  # (entry, mode, base, bisection, replicate)
    for r_ in reps:
        for e in entries:
            for m in THRESHOLD_MODES:
                base = ctx.base(e, m)
                for s in specs.values():
                    items.append((e, m, base, Bisection(s), r_))
    bl_of = {}
    pending = False
    rows: list[dict] = []
    rnd = 0
    while True:
        probes = [(it, it[3].next_value()) for it in items]
        probes = [(it, v) for it, v in probes if v is not None]
        if not probes:
            break
        rnd += 1
        keys = [scenario_key(ctx, it[2], it[3].spec.quantity, v, it[4]) for it, v in probes]
        need = [i for i, k in enumerate(keys) if k not in ctx.cache]
        for r_ in reps:
            sub = [i for i in need if probes[i][0][4] == r_]
            if sub:
                for i, bl in zip(sub, ctx.baselines([probes[i][0][2] for i in sub], r_), strict=True):
                    bl_of[i] = bl
        jobs = [ScenarioJob(it[2], bl_of[i].light(), it[3].spec.quantity, v, ctx.protocol) if i in bl_of else None
                for i, (it, v) in enumerate(probes)]
        bl_of.clear()
        results, stats = ctx.runner.map_cached(run_scenario_cell, jobs, keys, ctx.cache, kind="scenario",
                                               desc=f"bisection round {rnd}")
        for (it, v), k, r in zip(probes, keys, results, strict=True):
            e, m, base, bis, r_ = it
            if r is None:
                bis.done = True
                bis.note = "incomplete (cell budget reached)"
                pending = True
                continue
            bis.update(v, bool(r["tolerated"]))
            rows.append({"config": e.label, "replicate": r_.index, "mode": m, "quantity": bis.spec.quantity, "unit":
                         QUANTITIES[bis.spec.quantity]["unit"], "value": v, "tolerated": int(bool(r["tolerated"])),
                         "status": r["status"], "end_time_s": r["end_time_s"], "fall_after_s": r["fall_after_s"],
                         "reason": r["reason"], "round": rnd, "cell_key": k[:16]})
    ctx.log(f"thresholds: {rnd} bisection round(s), {len(rows)} evaluations")
    write_csv(folder / "results.csv", rows, ("config", "replicate", "mode", "quantity", "unit", "value", "tolerated",
                                             "status",
                                             "end_time_s", "fall_after_s", "reason", "round", "cell_key"))
    thr_rows = []
    summary: dict[str, Any] = {"experiment": "thresholds", "window_s": ctx.protocol.window_s, "seeds": len(reps),
                               "specs": {q: vars(s) for q, s in specs.items()}, "configs": {}, "complete": not pending}
    for e, m, base, bis, r_ in items:
        q = bis.spec.quantity
        d = {"config": e.label, "replicate": r_.index, "mode": m, "K_phi": base.nervous.k_phi, "quantity": q,
             "unit": QUANTITIES[q]["unit"], "threshold": bis.threshold,
             "censored": int(bis.censored), "failing": bis.failing, "resolution": bis.spec.resolution,
             "lo": bis.spec.lo, "hi": bis.spec.hi, "n_evaluations": len(bis.evaluations), "note": bis.note,
             "paper": QUANTITIES[q][f"paper_{m}"]}
        thr_rows.append(d)
        slot = summary["configs"].setdefault(e.label, {}).setdefault(q, {})
        if r_.nominal:
            slot[m] = {**d, "per_seed": []}
    for e, m, _, bis, _r in items:  # the spread over the replicates
        slot = summary["configs"][e.label][bis.spec.quantity][m]
        slot["per_seed"].append(bis.threshold)
    for by_q in summary["configs"].values():
        for by_m in by_q.values():
            for d in by_m.values():
                d["spread"] = spread(d["per_seed"])
    write_csv(folder / "thresholds.csv", thr_rows, ("config", "replicate", "quantity", "mode", "K_phi", "unit",
                                                    "threshold", "censored", "failing", "resolution", "lo", "hi",
                                                    "n_evaluations", "paper", "note"))
    if ctx.figures:
        summary["figures"] = _figures(ctx, entries, specs, summary, folder)
    write_summary(folder, summary)
    return summary


def figure_value(q: str, by_mode: dict[str, dict], spec: BisectSpec) -> tuple[float, str]:
    """The value shown in the Fig. 10-12 style plot of quantity ``q`` and why it was chosen."""
    a, b = by_mode.get("none", {}).get("threshold"), by_mode.get("both", {}).get("threshold")
    if a is not None and b is not None and math.isfinite(a) and math.isfinite(b) and b > a:
        v = round(spec.lo + round((0.5 * (a + b) - spec.lo) / spec.resolution) * spec.resolution, 9)
        if a < v <= b:
            return v, "between the two thresholds"
    return PAPER_EXAMPLE[q], "the paper's example"


def _figures(ctx: Context, entries: Sequence[ConfigEntry], specs: dict[str, BisectSpec], summary: dict,
             folder) -> list[str]:
    from .figures import fig10_12

    jobs, meta = [], []
    for e in entries:
        bases = {m: ctx.base(e, m) for m in THRESHOLD_MODES}
        bls = dict(zip(THRESHOLD_MODES, ctx.baselines(list(bases.values())), strict=True))
        for q, s in specs.items():
            value, why = figure_value(q, summary["configs"][e.label][q], s)
            for m in THRESHOLD_MODES:
                bl = bls[m]
                if bl.ok:
                    cfg = scenario_config(bases[m], bl, q, value, ctx.protocol)
                    jobs.append(TraceJob(cfg, ctx.protocol.window_s, bl))
                else:
                    cfg = bases[m]
                    jobs.append(TraceJob(cfg, ctx.protocol.warmup_s + ctx.protocol.window_s, None))
                meta.append((e, q, value, why, m, bl))
    trajs, _ = ctx.run_traces(jobs, desc="Fig. 10-12 runs")
    names = []
    for e in entries:
        for q in specs:
            runs = {}
            for (e2, q2, value, why, m, bl), tr in zip(meta, trajs, strict=True):
                if e2.label == e.label and q2 == q:
                    runs[m] = (tr, bl)
                    shown, reason = value, why
            fig_no = {"mass": 10, "upslope": 11, "downslope": 12}[q]
            p = fig10_12(runs, e.config, q, shown, reason, folder / f"fig{fig_no}_{q}_{e.label}.png",
                         title=e.label, protocol=ctx.protocol)
            names.append(p.name)
    return names

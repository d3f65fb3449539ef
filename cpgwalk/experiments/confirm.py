"""The automatic 0.1 ms confirmation of ``cpgwalk robustness --fast`` (issue 9).

A ``--fast`` run computes every experiment at ``integrator.fast_dt_s`` (:mod:`cpgwalk.fast`). Afterwards its
headline answers are re-run at the reference step (:data:`cpgwalk.fast.REFERENCE_DT_S`, 0.1 ms) with the same
protocol, in a cell cache of their own (``DIR/confirm/``):

* **Fig. 7 cells**: of the nominal replicate of each config's main grid, per mode up to ``cells_per_mode``
  cells, the *boundary* cells first (cells whose walked / not-walked outcome differs from a neighbour's in
  impulse or timing, where a coarser step is most likely to change the answer), then cells spread evenly over
  the rest; the outcome at 0.1 ms is compared with the fast one.
* **thresholds**: for each nominal (config, mode, quantity) the largest tolerated value found at the fast step
  (must still be tolerated at 0.1 ms) and the smallest failing one (must still fail), i.e. the bisection's
  bracket, so the threshold is confirmed to one resolution step.

K_phi per mode is the fast run's choice (so ``--kphi tune`` is not re-tuned); the reset phases are calibrated
again at 0.1 ms (``--reset-phases calibrate``), as a run at 0.1 ms would do. Writes ``DIR/confirm/summary.json``
and ``DIR/confirm/cells.csv`` (one row per confirmed cell or threshold bracket) and returns the summary, which
the command line records in ``run.json`` (``confirmation``) and the report.
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any, Callable, Sequence

from ..fast import REFERENCE_DT_S
from .context import Context, read_csv, write_csv, write_summary
from .grid import PushCell, run_grid_cells
from .runner import Runner

__all__ = ["confirm_reference", "pick_cells", "record", "CONFIRM_COLUMNS"]

CONFIRM_COLUMNS = ("kind", "config", "mode", "what", "value", "fast", "reference", "agrees")


def pick_cells(rows: Sequence[dict], n: int) -> list[tuple[float, float]]:
    """Up to ``n`` (impulse, timing) cells of one grid: boundary cells first, then evenly spread (deterministic).

    Parameters
    ----------
    rows : result rows of one (config, mode, grid, replicate 0) with ``impulse_Ns``, ``timing_pct``, ``outcome``
    n : the number of cells wanted
    """
    walked = {(float(r["impulse_Ns"]), float(r["timing_pct"])): r["outcome"] == "walked" for r in rows
              if r.get("outcome")}
    imps = sorted({i for i, _ in walked})
    tims = sorted({t for _, t in walked})
    boundary, rest = [], []
    for (i, t), w in sorted(walked.items()):
        ii, ti = imps.index(i), tims.index(t)
        nb = [(imps[ii + d], t) for d in (-1, 1) if 0 <= ii + d < len(imps)]
        nb += [(i, tims[ti + d]) for d in (-1, 1) if 0 <= ti + d < len(tims)]
        (boundary if any(walked.get(c, w) != w for c in nb) else rest).append((i, t))
    pick = boundary[:n]
    if len(pick) < n and rest:
        k = n - len(pick)
        step = len(rest) / k if k < len(rest) else 1.0
        pick += [rest[int(j * step)] for j in range(min(k, len(rest)))]
    return pick


def confirm_reference(out: str | Path, configs: Sequence[str], experiment: str, settings: Any,
                      user_overrides: dict[str, Any], cells_per_mode: int = 20,
                      log: Callable[[str], None] | None = None) -> dict[str, Any]:
    """Re-run the headline cells and threshold brackets of a ``--fast`` run in ``out`` at 0.1 ms.

    Parameters
    ----------
    out : the run's output folder (its ``grid/`` and ``thresholds/`` are read; ``confirm/`` is written)
    configs : the configs of the run
    experiment : the experiment that was run (``grid``, ``thresholds`` or ``all`` are confirmed)
    settings : the run's :class:`~cpgwalk.experiments.run.Settings`
    user_overrides : the ``--set`` overrides (without the fast step)
    cells_per_mode : Fig. 7 cells confirmed per (config, mode)

    Returns
    -------
    dict
        ``reference_dt_s``, ``grid`` (cells, agree, agreement, per mode) and ``thresholds`` (brackets, agree),
        and a one-line ``summary``.
    """
    from .run import load_entries
    from .thresholds import ScenarioJob, run_scenario_cell, scenario_key

    out = Path(out)
    log = log or (lambda m: None)
    r = settings.resolve()
    over = {**user_overrides, "integrator.dt_s": REFERENCE_DT_S}
    entries = load_entries(configs, over)
    runner = Runner(settings.workers, settings.scheduler, progress=settings.progress)
    ctx = Context(out / "confirm", r["protocol"], runner, figures=False, mode_kphi=r["mode_kphi"], log=log,
                  reset_phases=settings.reset_phases, calibrate_s=settings.calibrate_s)
    setup = _json(out / "setup" / "summary.json")
    for e in entries:  # the fast run's K_phi per mode (not re-tuned)
        for m, d in (setup.get("configs", {}).get(e.label, {}) or {}).items():
            if "K_phi_chosen" in d:
                ctx.choice.setdefault(e.label, {})[m] = {"K_phi": float(d["K_phi_chosen"]),
                                                         "kphi_source": f"the --fast run's ({d.get('kphi_source')})"}
    rows_out: list[dict] = []
    res: dict[str, Any] = {"reference_dt_s": REFERENCE_DT_S, "cells_per_mode": cells_per_mode}
    try:
        if experiment in ("grid", "all") and (out / "grid" / "results.csv").exists():
            res["grid"] = _confirm_grid(ctx, entries, out, cells_per_mode, rows_out)
        if experiment in ("thresholds", "all") and (out / "thresholds" / "summary.json").exists():
            res["thresholds"] = _confirm_thresholds(ctx, entries, out, rows_out, ScenarioJob, run_scenario_cell,
                                                    scenario_key)
    finally:
        runner.close()
    parts = []
    if "grid" in res:
        g = res["grid"]
        parts.append(f"Fig. 7: {g['agree']} of {g['cells']} cells agree at {REFERENCE_DT_S:g} s"
                     + (f" ({100 * g['agreement']:.1f} %)" if g["cells"] else ""))
    if "thresholds" in res:
        t = res["thresholds"]
        parts.append(f"thresholds: {t['agree']} of {t['checks']} bracket values agree")
    res["summary"] = "; ".join(parts) or "nothing to confirm for this experiment"
    write_csv(out / "confirm" / "cells.csv", rows_out, CONFIRM_COLUMNS)
    write_summary(out / "confirm", res)
    return res


def _json(p: Path) -> dict:
    try:
        return json.loads(p.read_text())
    except (OSError, json.JSONDecodeError):
        return {}


def _confirm_grid(ctx: Context, entries, out: Path, n: int, rows_out: list[dict]) -> dict:
    rows = read_csv(out / "grid" / "results.csv")
    gsum = _json(out / "grid" / "summary.json")
    total, agree, per = 0, 0, {}
    for e in entries:
        main = gsum.get("grids", {}).get(e.label, {}).get("main", "paper")
        for m in sorted({r["mode"] for r in rows if r["config"] == e.label}):
            sel = [r for r in rows if r["config"] == e.label and r["mode"] == m and r["grid"] == main
                   and str(r["replicate"]) == "0" and r.get("outcome")]
            cells = pick_cells(sel, n)
            if not cells:
                continue
            fast = {(float(r["impulse_Ns"]), float(r["timing_pct"])): r["outcome"] for r in sel}
            got = run_grid_cells(ctx, [({"config": e.label, "mode": m}, ctx.base(e, m))],
                                 [PushCell(i, t) for i, t in cells], f"0.1 ms confirmation ({e.label}, {m})")
            a = 0
            for row in got:
                c = (float(row["impulse_Ns"]), float(row["timing_pct"]))
                ok = row.get("outcome") == fast[c]
                a += ok
                rows_out.append({"kind": "push", "config": e.label, "mode": m,
                                 "what": f"{c[0]:g} N s @ {c[1]:g} %", "value": "", "fast": fast[c],
                                 "reference": row.get("outcome"), "agrees": int(ok)})
            per[f"{e.label}/{m}"] = {"cells": len(got), "agree": a, "grid": main}
            total += len(got)
            agree += a
    return {"cells": total, "agree": agree, "agreement": agree / total if total else math.nan, "per_mode": per}


def _confirm_thresholds(ctx: Context, entries, out: Path, rows_out: list[dict], ScenarioJob, run_cell,
                        key_fn) -> dict:
    tsum = _json(out / "thresholds" / "summary.json")
    checks = []  # (entry, mode, quantity, value, expected tolerated)
    for e in entries:
        for q, by_m in tsum.get("configs", {}).get(e.label, {}).items():
            for m, d in by_m.items():
                thr, fail = d.get("threshold"), d.get("failing")
                if thr is not None and math.isfinite(float(thr)):
                    checks.append((e, m, q, float(thr), True))
                if fail is not None:
                    checks.append((e, m, q, float(fail), False))
    if not checks:
        return {"checks": 0, "agree": 0, "per": {}}
    bases = [ctx.base(e, m) for e, m, *_ in checks]
    bls = ctx.baselines(bases)
    jobs = [ScenarioJob(b, bl.light(), q, v, ctx.protocol) for b, bl, (_, _, q, v, _) in zip(bases, bls, checks,
                                                                                            strict=True)]
    keys = [key_fn(ctx, b, q, v) for b, (_, _, q, v, _) in zip(bases, checks, strict=True)]
    results, _ = ctx.runner.map_cached(run_cell, jobs, keys, ctx.cache, kind="scenario",
                                       desc="0.1 ms confirmation (thresholds)")
    agree, per = 0, {}
    for (e, m, q, v, want), r in zip(checks, results, strict=True):
        got = bool(r["tolerated"]) if r is not None else None
        ok = got == want
        agree += ok
        p = per.setdefault(f"{e.label}/{m}/{q}", {"checks": 0, "agree": 0})
        p["checks"] += 1
        p["agree"] += ok
        rows_out.append({"kind": "threshold", "config": e.label, "mode": m, "what": q, "value": v,
                         "fast": "tolerated" if want else "fails",
                         "reference": None if got is None else ("tolerated" if got else "fails"), "agrees": int(ok)})
    return {"checks": len(checks), "agree": agree, "per": per}


def record(out: str | Path, info: dict, confirmation: dict | None) -> None:
    """Add ``integration`` (:func:`cpgwalk.fast.fast_info`) and ``confirmation`` to ``DIR/run.json``."""
    from ..io import write_json

    p = Path(out) / "run.json"
    run = _json(p)
    run["integration"] = info
    if confirmation is not None:
        run["confirmation"] = confirmation
    write_json(p, run)


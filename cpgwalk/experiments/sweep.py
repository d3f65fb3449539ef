"""Fig. 9: tolerance of perturbing forces against the interlimb coupling gain K_phi (eq. 4 / 7).

For each K_phi the Fig. 7 grid is run with phase resetting at both foot off and foot contact, and the
successful cells (walked > ``window_s`` after the push; the paper's white boxes) are counted. The reference is
the same grid without phase resetting at the config's own K_phi (the paper's Fig. 7A count). Cells are shared
with the Fig. 7 grid through the cell cache (same config, mode and cell give the same key).

Derived numbers (:func:`analyse_sweep`): the K_phi with the largest count (all ties listed) and the K_phi values
where the count curve crosses the no-reset reference (linear interpolation between neighbouring K_phi; the
paper: optimum 1.7, crossings 0.8 and 3.4).
"""

from __future__ import annotations

import math
from typing import Any, Sequence

from .context import ConfigEntry, Context, write_csv, write_summary
from .grid import OUTCOMES, GridSpec, count_outcomes, run_grid_cells

__all__ = ["DEFAULT_KPHI", "analyse_sweep", "crossings", "run_kphi_sweep", "best_kphi", "tune_kphi"]

DEFAULT_KPHI = "0.2,0.5,0.8,1.1,1.4,1.7,2.0,2.5,3.0,3.4,4.0,5.0"
"""Default K_phi values [rad/s] (around the paper's optimum 1.7 and its crossings 0.8 / 3.4)."""


def crossings(xs: Sequence[float], ys: Sequence[float], level: float) -> list[float]:
    """x where the piecewise-linear curve ``ys(xs)`` crosses ``level`` (a touch counts once)."""
    out: list[float] = []
    for (x0, y0), (x1, y1) in zip(zip(xs, ys, strict=True), zip(xs[1:], ys[1:], strict=True), strict=False):
        d0, d1 = y0 - level, y1 - level
        if d0 == 0 and (not out or out[-1] != x0):
            out.append(float(x0))
        elif d0 * d1 < 0:
            out.append(float(x0 + (x1 - x0) * d0 / (d0 - d1)))
    if len(xs) and ys[-1] == level and (not out or out[-1] != xs[-1]):
        out.append(float(xs[-1]))
    return out


def analyse_sweep(kphi: Sequence[float], counts: Sequence[int], reference: int | None) -> dict[str, Any]:
    """Optimum K_phi (argmax of ``counts``, ties kept) and crossings with the reference count.

    Returns
    -------
    dict with ``best_count``, ``optimum_K_phi`` (list), ``crossings`` (list), ``lower_crossing`` and
    ``upper_crossing`` (the crossings below / above the optimum nearest to it, NaN if none).
    """
    if not len(kphi):
        return {"best_count": None, "optimum_K_phi": [], "crossings": [], "lower_crossing": math.nan,
                "upper_crossing": math.nan}
    best = max(counts)
    opt = [float(k) for k, c in zip(kphi, counts, strict=True) if c == best]
    cr = crossings(list(kphi), list(counts), reference) if reference is not None else []
    lo = [c for c in cr if c <= min(opt)]
    hi = [c for c in cr if c >= max(opt)]
    return {"best_count": int(best), "optimum_K_phi": opt, "crossings": cr,
            "lower_crossing": max(lo) if lo else math.nan, "upper_crossing": min(hi) if hi else math.nan}


def run_kphi_sweep(ctx: Context, entries: Sequence[ConfigEntry], grid: GridSpec, kphi: Sequence[float]) -> dict:
    """Fig. 9 for every config: ``kphi/results.csv`` (one row per K_phi and mode) and ``fig9_<config>.png``."""
    folder = ctx.folder("kphi")
    kphi = sorted(float(k) for k in kphi)
    ctx.ensure_calibrations([(e, "both", k) for e in entries for k in kphi])
    groups = []
    for e in entries:
        groups.append(({"config": e.label, "mode": "none", "role": "reference"}, ctx.base(e, "none")))
        for k in kphi:
            groups.append(({"config": e.label, "mode": "both", "role": "sweep"}, ctx.base(e, "both", k)))
    rows = run_grid_cells(ctx, groups, grid.cells(), desc="Fig. 9 K_phi sweep")

    table, summary = [], {"experiment": "kphi", "grid": grid.describe(), "K_phi": kphi, "configs": {}}
    for e in entries:
        ref_rows = [r for r in rows if r["config"] == e.label and r["role"] == "reference"]
        ref = count_outcomes(ref_rows)
        table.append({"config": e.label, "mode": "none", "role": "reference", "K_phi": ref_rows[0]["K_phi"], **ref})
        counts, complete = [], ref["pending"] == 0
        for k in kphi:
            sel = [r for r in rows if r["config"] == e.label and r["role"] == "sweep" and r["K_phi"] == k]
            c = count_outcomes(sel)
            complete &= c["pending"] == 0
            counts.append(c["walked"])
            table.append({"config": e.label, "mode": "both", "role": "sweep", "K_phi": k, **c})
        ana = analyse_sweep(kphi, counts, ref["walked"])
        bases = [ctx.base(e, "none")] + [ctx.base(e, "both", k) for k in kphi]
        bls = ctx.baselines(bases)
        summary["configs"][e.label] = {
            "walked": counts, "reference_walked": ref["walked"], "reference_K_phi": ref_rows[0]["K_phi"],
            "n_cells": len(grid), "complete": complete, **ana,
            "baseline_ok": [bl.ok for bl in bls[1:]], "reference_baseline_ok": bls[0].ok,
            "fell_before_push": [r["fell_before_push"] for r in table if r["config"] == e.label
                                 and r["role"] == "sweep"],
        }
    write_csv(folder / "results.csv", table, ("config", "role", "mode", "K_phi", *OUTCOMES, "pending", "total"))
    if ctx.figures:
        from .figures import fig9_kphi

        summary["figures"] = [fig9_kphi(summary["configs"][e.label], kphi, folder / f"fig9_{e.label}.png",
                                        title=e.label).name for e in entries]
    write_summary(folder, summary)
    return summary


def best_kphi(kphi: Sequence[float], walked: Sequence[int], prefer: float) -> float:
    """The K_phi with the most walked cells; ties go to the value closest to ``prefer`` (the config's; our choice:
    the least change), then to the smaller one."""
    best = max(walked)
    tied = [float(k) for k, w in zip(kphi, walked, strict=True) if w == best]
    return min(tied, key=lambda k: (abs(k - prefer), k))


def tune_kphi(ctx: Context, entries: Sequence[ConfigEntry], grid: GridSpec, kphi: Sequence[float],
              modes: Sequence[str]) -> dict:
    """``--kphi tune``: each mode's most robust K_phi (the paper's way, Sect. 3.3.2 / App. A.1), ``none`` included.

    For every config, mode and K_phi of the list, the grid is run (nominal replicate; reset phases calibrated per
    K_phi when calibrating) and the K_phi with the most walked cells is chosen (:func:`best_kphi`). The choice is
    stored in ``ctx.choice`` so that every later experiment uses it. Writes ``kphi_tune/results.csv`` and
    ``summary.json``.
    """
    folder = ctx.folder("kphi_tune")
    kphi = sorted(float(k) for k in kphi)
    ctx.ensure_calibrations([(e, m, k) for e in entries for m in modes for k in kphi])
    groups = [({"config": e.label, "mode": m, "K_phi_sweep": k}, ctx.base(e, m, k))
              for e in entries for m in modes for k in kphi]
    rows = run_grid_cells(ctx, groups, grid.cells(), desc="K_phi tuning per mode")
    table, summary = [], {"experiment": "kphi_tune", "grid": grid.describe(), "K_phi": kphi, "modes": list(modes),
                          "configs": {}}
    for e in entries:
        for m in modes:
            walked, pend = [], 0
            for k in kphi:
                sel = [r for r in rows if r["config"] == e.label and r["mode"] == m and r["K_phi_sweep"] == k]
                c = count_outcomes(sel)
                pend += c["pending"]
                walked.append(c["walked"])
                table.append({"config": e.label, "mode": m, "K_phi": k, **c})
            prefer = e.config.nervous.k_phi_for(m)
            best = best_kphi(kphi, walked, prefer)
            ks = ", ".join(f"{k:g}" for k in kphi)
            src = f"tuned: most walked cells ({max(walked)} of {len(grid)}, seed replicate 0) over K_phi {ks}"
            ctx.choice.setdefault(e.label, {})[m] = {"K_phi": best, "kphi_source": src}
            summary["configs"].setdefault(e.label, {})[m] = {"walked": walked, "best_K_phi": best,
                                                             "config_K_phi": prefer, "complete": pend == 0,
                                                             "source": src}
    write_csv(folder / "results.csv", table, ("config", "mode", "K_phi", *OUTCOMES, "pending", "total"))
    write_summary(folder, summary)
    return summary

"""Sect. 3.2 / Fig. 6: the contribution of posture control.

* **Posture share** (eq. 11) of IL, GM, TA and SO: ``int |Pos_m| / int (|Mov_m| + |Pos_m|)`` over one steady
  gait cycle of the reference leg, the last full cycle before the baseline's branching contact, in the
  config's own phase-reset mode (the paper: 4, 23, 3 and 4 %).
* **Ablations** (Fig. 6): from the branching state, posture control of the trunk pitch (eq. 8) or of the COM
  velocity (eq. 9) is switched off and the model runs ``window_s``; the intact model is run alongside. The
  outcome (walked / fell and when), the mean speed over the last stride-averaged cycle and the COM velocity
  trace are reported. If the config does not reach a steady gait, the ablations run from the initial state
  instead (``start`` in the ``from`` column) so that the figure still shows what happens.
"""

from __future__ import annotations

import math
from typing import Any, Sequence

from ..config import replace
from ..measures import exact_mean, exact_std
from .context import ConfigEntry, Context, TraceJob, write_csv, write_summary
from .protocol import POSTURE_MUSCLES
from .recovery import stride_means

__all__ = ["PAPER_SHARES_PCT", "VARIANTS", "run_posture"]

PAPER_SHARES_PCT: dict[str, float] = {"IL": 4.0, "GM": 23.0, "TA": 3.0, "SO": 4.0}
"""Eq. 11 in the paper's steady walking (Sect. 3.2)."""

VARIANTS: dict[str, dict[str, bool]] = {
    "intact": {},
    "no_trunk": {"nervous.posture.trunk_enabled": False},
    "no_com": {"nervous.posture.com_enabled": False},
}
"""The Fig. 6 runs: intact, no trunk-pitch control (Fig. 6A), no COM-velocity control (Fig. 6B, C)."""


def run_posture(ctx: Context, entries: Sequence[ConfigEntry]) -> dict:
    """Posture shares and Fig. 6 ablations: ``posture/results.csv``, ``shares.csv`` and ``fig6_<config>.png``."""
    folder = ctx.folder("posture")
    p = ctx.protocol
    bases = [ctx.base(e, e.config.nervous.phase_reset.mode) for e in entries]
    bls = ctx.baselines(bases)
    jobs, meta = [], []
    for e, base, bl in zip(entries, bases, bls, strict=True):
        for v, over in VARIANTS.items():
            cfg = replace(base, **over) if over else base
            if bl.ok:
                jobs.append(TraceJob(cfg, p.window_s, bl))
            else:
                jobs.append(TraceJob(cfg, p.warmup_s + p.window_s, None))
            meta.append((e, base, bl, v))
    trajs, _ = ctx.run_traces(jobs, desc="Fig. 6 runs")
    rows, share_rows, summary = [], [], {"experiment": "posture", "window_s": p.window_s, "configs": {}}
    runs: dict[str, dict] = {}
    for (e, base, bl, v), tr in zip(meta, trajs, strict=True):
        t_switch = bl.t_contact if bl.ok else (tr.start_time if tr is not None else math.nan)
        row: dict[str, Any] = {"config": e.label, "mode": base.nervous.phase_reset.mode, "variant": v,
                               "from": "baseline" if bl.ok else "start", "t_switch_s": t_switch}
        if tr is None:
            row["outcome"] = None
        else:
            walked = tr.status == "walking"
            row.update(outcome="walked" if walked else tr.status, status=tr.status,
                       time_walked_s=tr.end_time - t_switch,
                       fall_time_s=None if walked else tr.end_time)
            strides = stride_means(tr, t_switch + (0.0 if bl.ok else p.warmup_s))
            row["last_stride_speed_mps"] = strides[-1][2] if strides else math.nan
            late = tr.t >= tr.end_time - 2.0
            row["com_vx_mean_last2s_mps"] = float(exact_mean(tr.com_vx[late])) if late.any() else math.nan
            row["com_vx_sd_last2s_mps"] = float(exact_std(tr.com_vx[late])) if late.any() else math.nan
            runs.setdefault(e.label, {})[v] = tr
        rows.append(row)
    for e, base, bl in zip(entries, bases, bls, strict=True):
        shares = {m: 100.0 * bl.shares.get(m, math.nan) for m in POSTURE_MUSCLES}
        for m in POSTURE_MUSCLES:
            share_rows.append({"config": e.label, "mode": base.nervous.phase_reset.mode, "muscle": m,
                               "share_pct": shares[m], "paper_pct": PAPER_SHARES_PCT[m],
                               "cycle_start_s": bl.t_contact - bl.cycle_s if bl.ok else math.nan,
                               "baseline": "ok" if bl.ok else bl.reason})
        summary["configs"][e.label] = {
            "mode": base.nervous.phase_reset.mode, "baseline": bl.measures(), "shares_pct": shares,
            "variants": {r["variant"]: r for r in rows if r["config"] == e.label}}
    write_csv(folder / "results.csv", rows, ("config", "mode", "variant", "from", "t_switch_s", "outcome", "status",
                                             "time_walked_s", "fall_time_s", "last_stride_speed_mps",
                                             "com_vx_mean_last2s_mps", "com_vx_sd_last2s_mps"))
    write_csv(folder / "shares.csv", share_rows, ("config", "mode", "muscle", "share_pct", "paper_pct",
                                                  "cycle_start_s", "baseline"))
    if ctx.figures:
        from .figures import fig6_posture

        summary["figures"] = [fig6_posture(runs.get(e.label, {}), bl, e.config, summary["configs"][e.label],
                                           folder / f"fig6_{e.label}.png", title=e.label).name
                              for e, bl in zip(entries, bls, strict=True)]
    write_summary(folder, summary)
    return summary

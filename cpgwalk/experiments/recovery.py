"""Fig. 8: trunk pitch and COM velocity after chosen pushes, without and with phase resetting, and how fast
the COM velocity converges back.

Runs
----
Every push of ``--pushes`` (default the paper's four: +2 Ns at 0 %, -2 Ns at 15 %, +7 Ns at 15 %, -7 Ns at
10 %) is applied in both modes ``none`` and ``both`` (so each push can be compared across modes), from the
baseline's heel contact, and recorded for ``window_s`` after the push onset.

Convergence measure (:func:`convergence_time`, a cycle-averaged, per-stride criterion)
--------------------------------------------------------------------------------------
* steady velocity ``v_steady`` = mean COM forward velocity over the last full gait cycle before the branching
  contact (the cycle before the push);
* a *stride* = a counted heel contact of either foot to the next counted heel contact of the same foot, with
  its start at or after the push onset; its velocity is the mean COM forward velocity over the stride (so the
  within-cycle oscillation of the velocity does not count);
* the COM velocity has *converged* at the end of the first stride from which on every stride (this one and
  all later ones, at least ``min_strides`` of them) has a mean within ``tol`` (5 %) of ``v_steady``;
* convergence time = that stride's end minus the push onset [s]. NaN when the model fell, or when the last
  strides of the run are not within the band ("not converged").
"""

from __future__ import annotations

import math
from typing import Any, Sequence

import numpy as np

from ..measures import exact_mean, steps
from ..sim.trajectory import Trajectory
from .context import ConfigEntry, Context, TraceJob, write_csv, write_summary
from .grid import classify
from .protocol import push_config, snap
from .spec import parse_pushes

__all__ = ["DEFAULT_PUSHES", "RECOVERY_MODES", "convergence_time", "stride_means", "run_recovery"]

DEFAULT_PUSHES = "2@0,-2@15,7@15,-7@10"
"""The pushes of Fig. 8 (impulse Ns @ % of the gait cycle after foot contact)."""
RECOVERY_MODES = ("none", "both")


def stride_means(traj: Trajectory, t_from: float) -> list[tuple[float, float, float]]:
    """``[(start, end, mean COM vx), ...]`` of the strides of both feet starting at or after ``t_from``, by end."""
    out = []
    for leg in (0, 1):
        c, _ = steps(traj, leg)
        c = c[c >= t_from]
        for a, b in zip(c[:-1], c[1:], strict=True):
            sel = (traj.t >= a) & (traj.t < b)
            if sel.any():
                out.append((float(a), float(b), float(exact_mean(traj.com_vx[sel]))))
    return sorted(out, key=lambda s: s[1])


def convergence_time(traj: Trajectory, t_push: float, v_steady: float, tol: float = 0.05, min_strides: int = 2
                     ) -> dict[str, Any]:
    """Time from the push onset until the stride-averaged COM velocity stays within ``tol`` of ``v_steady``.

    Returns
    -------
    dict with ``convergence_s`` (NaN if fell / not converged), ``converged`` (bool), ``n_strides`` and
    ``last_stride_error`` (relative error of the last stride's mean velocity).
    """
    strides = stride_means(traj, t_push)
    err = [abs(v - v_steady) / abs(v_steady) if v_steady else math.inf for _, _, v in strides]
    res = {"convergence_s": math.nan, "converged": False, "n_strides": len(strides),
           "last_stride_error": err[-1] if err else math.nan}
    if traj.status != "walking" or len(strides) < min_strides or not math.isfinite(v_steady):
        return res
    k = len(err)
    while k > 0 and err[k - 1] <= tol:
        k -= 1
    if len(err) - k < min_strides:
        return res
    res.update(convergence_s=strides[k][1] - t_push, converged=True)
    return res


def _pitch_dev(traj: Trajectory, t_push: float, ref: float) -> float:
    sel = traj.t >= t_push
    return float(np.max(np.abs(traj.trunk_pitch[sel] - ref))) if sel.any() else math.nan


def run_recovery(ctx: Context, entries: Sequence[ConfigEntry], pushes_text: str = DEFAULT_PUSHES,
                 tol: float = 0.05) -> dict:
    """Fig. 8 for every config: ``recovery/results.csv`` (one row per config, mode and push), ``fig8_<config>.png``.
    """
    pushes = parse_pushes(pushes_text)
    folder = ctx.folder("recovery")
    p = ctx.protocol
    jobs, meta = [], []
    for e in entries:
        bases = {m: ctx.base(e, m) for m in RECOVERY_MODES}
        bls = dict(zip(RECOVERY_MODES, ctx.baselines(list(bases.values())), strict=True))
        for m in RECOVERY_MODES:
            bl = bls[m]
            for imp, tim in pushes:
                if not bl.ok:
                    meta.append((e, m, imp, tim, bl, math.nan, None))
                    continue
                t_push = snap(bl.t_contact + tim / 100.0 * bl.cycle_s, bases[m].integrator.dt_s)
                cfg = push_config(bases[m], t_push, imp, p.push_duration_s)
                meta.append((e, m, imp, tim, bl, t_push, len(jobs)))
                jobs.append(TraceJob(cfg, t_push + p.window_s - bl.t_contact, bl))
    trajs, _ = ctx.run_traces(jobs, desc="Fig. 8 runs") if jobs else ([], None)
    rows, runs = [], {}
    for e, m, imp, tim, bl, t_push, j in meta:
        row: dict[str, Any] = {"config": e.label, "mode": m, "impulse_Ns": imp, "timing_pct": tim,
                               "t_push_s": t_push, "v_steady_mps": bl.v_steady, "tol_pct": 100 * tol}
        tr = trajs[j] if j is not None else None
        if tr is None:
            row.update(outcome="fell_before_push" if j is None else None,
                       reason=f"baseline failed: {bl.reason}" if j is None else "pending (cell budget)")
        else:
            row["outcome"] = classify(tr.status, tr.end_time, t_push, p.window_s, p.early_s)
            row["fall_after_push_s"] = tr.end_time - t_push if tr.status != "walking" else None
            row.update(convergence_time(tr, t_push, bl.v_steady, tol))
            row["max_pitch_dev_rad"] = _pitch_dev(tr, t_push, bl.pitch_mean_rad)
            runs.setdefault(e.label, []).append((m, imp, tim, t_push, bl, tr))
        rows.append(row)
    write_csv(folder / "results.csv", rows, ("config", "mode", "impulse_Ns", "timing_pct", "outcome", "t_push_s",
                                             "fall_after_push_s", "v_steady_mps", "tol_pct", "convergence_s",
                                             "converged", "n_strides", "last_stride_error", "max_pitch_dev_rad",
                                             "reason"))
    summary: dict[str, Any] = {"experiment": "recovery", "pushes": [list(x) for x in pushes], "tol": tol,
                               "window_s": p.window_s, "configs": {}}
    for e in entries:
        sel = [r for r in rows if r["config"] == e.label]
        summary["configs"][e.label] = {
            m: {"converged": sum(1 for r in sel if r["mode"] == m and r.get("converged")),
                "walked": sum(1 for r in sel if r["mode"] == m and r.get("outcome") == "walked"),
                "n": sum(1 for r in sel if r["mode"] == m),
                "mean_convergence_s": _nanmean([r.get("convergence_s") for r in sel if r["mode"] == m])}
            for m in RECOVERY_MODES}
        summary["configs"][e.label]["rows"] = sel
    if ctx.figures:
        from .figures import fig8_recovery

        summary["figures"] = [fig8_recovery(runs.get(e.label, []), [r for r in rows if r["config"] == e.label],
                                            folder / f"fig8_{e.label}.png", title=e.label, tol=tol).name
                              for e in entries]
    write_summary(folder, summary)
    return summary


def _nanmean(v: list) -> float:
    x = [a for a in v if a is not None and isinstance(a, float) and math.isfinite(a)]
    return float(exact_mean(x)) if x else math.nan

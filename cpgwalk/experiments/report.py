"""The Markdown report: our numbers beside the paper's, one column per parameter set, with computed verdicts.

The report reads the ``summary.json`` of each experiment folder (``posture``, ``grid``, ``recovery``, ``kphi``,
``thresholds``) and ``run.json``; an experiment that was not run is reported as such. Every verdict is
computed from the numbers by the functions below (never written by hand):

============================ ====================================================================
claim (paper)                "reproduced" when
============================ ====================================================================
speed 1.4 m/s, cycle 1.0 s   within :data:`REL_TOL_GAIT` (10 %) of the paper's value
posture shares 4/23/3/4 %    every share within :data:`SHARE_TOL_PP` (5 percentage points)
Fig. 7 ordering              on the main grid (widened if it was), with the walked cells of every
                             mode pooled over the seed replicates and their binomial intervals:
                             "reproduced" when every neighbour pair none < off < contact < both is
                             distinguishable and increasing, "not reproduced" when a pair is
                             distinguishably reversed, else "not distinguishable" (overlapping
                             intervals); a mode whose resets are not neutral is named (without
                             seeds: strict counts, "partly" when both is best and none worst)
K_phi optimum 1.7            an optimum within :data:`REL_TOL_KPHI` (25 %) of 1.7
K_phi crossings 0.8 / 3.4    both crossings exist and are within 25 % of 0.8 and 3.4 ("partly": one)
mass / slope thresholds      the reset tolerates more than no reset and both values are within
                             :data:`REL_TOL_THRESHOLD` (25 %) of the paper's ("qualitatively": only
                             the reset tolerates more); "not distinguishable" when the min-max ranges
                             over the seed replicates overlap
recovery (Fig. 8)            with reset, more pushes converge (or the same number, faster)
============================ ====================================================================

Anything that cannot be judged (no walking baseline, an incomplete grid, an experiment not run, a censored
threshold) is "n/a" with the reason.
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any, Sequence

from ..io import atomic_write_text
from ..params import paper_k_phi
from .stats import ordering_with_intervals

__all__ = ["build_report", "verdict_close", "verdict_shares", "verdict_ordering", "verdict_ordering_intervals",
           "verdict_kphi",
           "verdict_threshold", "verdict_recovery", "REL_TOL_GAIT", "SHARE_TOL_PP", "REL_TOL_KPHI",
           "REL_TOL_THRESHOLD", "PAPER"]

REL_TOL_GAIT = 0.10
SHARE_TOL_PP = 5.0
REL_TOL_KPHI = 0.25
REL_TOL_THRESHOLD = 0.25
MODES4 = ("none", "off", "contact", "both")

PAPER: dict[str, Any] = {
    "speed_mps": 1.4, "cycle_s": 1.0, "shares_pct": {"IL": 4.0, "GM": 23.0, "TA": 3.0, "SO": 4.0},
    "kphi_optimum": paper_k_phi()["both"], "kphi_crossings": (0.8, 3.4),  # Fig. 9; the optimum is App. A.1's K_phi
    "mass": (2.8, 4.2), "upslope": (0.74, 1.20), "downslope": (0.45, 0.74),
}
"""The paper's numbers (Sect. 3.1-3.3; downslopes as magnitudes of -0.45 / -0.74 deg)."""

REPRODUCED, PARTLY, QUALITATIVE, NOT = "reproduced", "partly", "qualitatively", "not reproduced"


def _finite(x: Any) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


def _na(reason: str) -> str:
    return f"n/a ({reason})"


# =========================================================================================== verdicts
def verdict_close(ours: float | None, paper: float, rel_tol: float, why_missing: str = "not measured") -> str:
    """"reproduced" if ``|ours - paper| <= rel_tol * |paper|``, else "not reproduced"; n/a without a value."""
    if not _finite(ours):
        return _na(why_missing)
    return REPRODUCED if abs(ours - paper) <= rel_tol * abs(paper) + 1e-12 else NOT


def verdict_shares(ours: dict[str, float | None], paper: dict[str, float], tol_pp: float = SHARE_TOL_PP,
                   why_missing: str = "no steady cycle") -> str:
    """"reproduced" if every share is within ``tol_pp`` points, "partly" if some are."""
    vals = [ours.get(m) for m in paper]
    if not all(_finite(v) for v in vals):
        return _na(why_missing)
    ok = [abs(ours[m] - paper[m]) <= tol_pp + 1e-12 for m in paper]
    return REPRODUCED if all(ok) else (PARTLY if any(ok) else NOT)


def verdict_ordering(walked: dict[str, int], fell_before: dict[str, int] | None = None,
                     totals: dict[str, int] | None = None, pending: int = 0) -> str:
    """Fig. 7: none < off < contact < both (strict) in the number of walked cells."""
    missing = [m for m in MODES4 if m not in walked]
    if missing:
        return _na(f"needs all four modes; missing {', '.join(missing)}")
    if pending:
        return _na(f"incomplete grid: {pending} cell(s) not run")
    if fell_before and totals:
        dead = [m for m in MODES4 if totals.get(m, 0) and fell_before.get(m, 0) == totals[m]]
        if dead:
            return _na(f"no walking baseline in mode(s) {', '.join(dead)}: every cell fell before the push")
    w = [walked[m] for m in MODES4]
    if all(a < b for a, b in zip(w, w[1:], strict=False)):
        return REPRODUCED
    if w[3] > max(w[:3]) and w[0] < min(w[1:]):
        return PARTLY + " (both best, none worst; middle order differs)"
    return NOT


def verdict_ordering_intervals(modes: dict[str, dict], pending: int = 0) -> str:
    """Fig. 7 with intervals: ``modes[m]`` holds ``interval`` ({lo, hi} fractions), ``counts`` and ``neutral``.

    See the module docstring; n/a without all four modes, with pending cells or a mode without a walking
    baseline."""
    missing = [m for m in MODES4 if m not in modes]
    if missing:
        return _na(f"needs all four modes; missing {', '.join(missing)}")
    if pending:
        return _na(f"incomplete grid: {pending} cell(s) not run")
    dead = [m for m in MODES4 if modes[m]["counts"]["total"] and
            modes[m]["counts"]["fell_before_push"] == modes[m]["counts"]["total"]]
    dead += [m for m in MODES4 if m not in dead and modes[m].get("interval", {}).get("n") == 0]
    if dead:
        return _na(f"no walking baseline in mode(s) {', '.join(dead)}: every cell fell before the push")
    iv = {m: (modes[m]["interval"]["lo"], modes[m]["interval"]["hi"]) for m in MODES4}
    v = ordering_with_intervals(iv, MODES4)["verdict"]
    bad = [m for m in MODES4 if modes[m].get("neutral") == "NO"]
    if bad:
        v += f"; resets not neutral in {', '.join(bad)}"
    return v


def verdict_kphi(optimum: Sequence[float], crossings: tuple[float, float], best_count: int | None,
                 reference_ok: bool = True, any_baseline: bool = True) -> tuple[str, str]:
    """(optimum verdict, crossings verdict) for Fig. 9."""
    if not any_baseline:
        return _na("no walking baseline at any K_phi"), _na("no walking baseline at any K_phi")
    if not best_count:
        return _na("no successful cell at any K_phi"), _na("no successful cell at any K_phi")
    p_opt = PAPER["kphi_optimum"]
    v_opt = REPRODUCED if any(abs(k - p_opt) <= REL_TOL_KPHI * p_opt for k in optimum) else NOT
    lo, hi = crossings
    p_lo, p_hi = PAPER["kphi_crossings"]
    ok = [_finite(lo) and abs(lo - p_lo) <= REL_TOL_KPHI * p_lo, _finite(hi) and abs(hi - p_hi) <= REL_TOL_KPHI * p_hi]
    if not reference_ok:
        v_cr = _na("the no-reset reference has no walking baseline")
    elif not (_finite(lo) or _finite(hi)):
        v_cr = _na("the curve never crosses the no-reset count")
    else:
        v_cr = REPRODUCED if all(ok) else (PARTLY if any(ok) else NOT)
    return v_opt, v_cr


def verdict_threshold(none: dict | None, both: dict | None, paper: tuple[float, float]) -> str:
    """Mass / slope: the reset tolerates more (qualitatively), and both values within 25 % (reproduced);
    "not distinguishable" when both carry a ``spread`` over seeds whose min-max ranges overlap."""
    if not none or not both:
        return _na("not run")
    sa, sb = none.get("spread") or {}, both.get("spread") or {}
    if (sa.get("n") or 0) > 1 and (sb.get("n") or 0) > 1 and _finite(sa.get("min")) and _finite(sb.get("min")) \
            and not (sa["max"] < sb["min"] or sb["max"] < sa["min"]):
        return "not distinguishable (the ranges over the seeds overlap)"
    a, b = none.get("threshold"), both.get("threshold")
    if not (_finite(a) and _finite(b)):
        return _na("the unperturbed walk fails" if (none.get("note") or both.get("note") or "").startswith("fails")
                   or not (_finite(a) or _finite(b)) else "incomplete bisection")
    ca, cb = bool(none.get("censored")), bool(both.get("censored"))
    if ca and cb:
        return _na("both tolerate the whole range; widen --bisect")
    if ca and not cb:
        return NOT
    if cb:  # both >= hi > a
        return QUALITATIVE + " (with reset >= the range)"
    if not b > a:
        return NOT
    close = abs(a - paper[0]) <= REL_TOL_THRESHOLD * paper[0] and abs(b - paper[1]) <= REL_TOL_THRESHOLD * paper[1]
    return REPRODUCED if close else QUALITATIVE


def verdict_recovery(none: dict | None, both: dict | None, baseline_ok: bool = True) -> str:
    """Fig. 8: more pushes converge with reset, or as many and faster on average."""
    if not baseline_ok:
        return _na("no walking baseline")
    if not none or not both or not none.get("n") or not both.get("n"):
        return _na("not run")
    cn, cb = none.get("converged", 0), both.get("converged", 0)
    if cb > cn:
        return REPRODUCED
    if cb == cn and cb > 0:
        tn, tb = none.get("mean_convergence_s"), both.get("mean_convergence_s")
        if _finite(tn) and _finite(tb):
            return REPRODUCED if tb < tn else NOT
    if cb == cn == 0:
        return _na("no push converged in either mode")
    return NOT


# ============================================================================================== report
def _load(out: Path, name: str) -> dict | None:
    p = out / name / "summary.json"
    if not p.exists():
        return None
    try:
        return json.loads(p.read_text())
    except json.JSONDecodeError:
        return None


def _f(x: Any, spec: str = ".2f", unit: str = "") -> str:
    if not _finite(x):
        return "n/a"
    return f"{x:{spec}}{unit}"


def _baseline_text(b: dict | None) -> str:
    if not b:
        return "not run"
    if b.get("ok"):
        return (f"walking; steady cycle {_f(b.get('cycle_s'), '.3f')} s, speed {_f(b.get('speed_mps'))} m/s "
                f"(branch at t = {_f(b.get('t_contact'))} s)")
    return f"**no walking baseline**: {b.get('reason')}"


def _img(folder: str, names: Sequence[str] | None) -> list[str]:
    return [f"![{n}]({folder}/{n})" for n in (names or [])]


def _integration_lines(run: dict) -> list[str]:
    """The integration step of the run and, after ``--fast``, its 0.1 ms confirmation (issue 9)."""
    info = run.get("integration") or {}
    if not info.get("fast"):
        return []
    out = [f"Integration: **--fast**, dt = {info.get('dt_s')} s (integrator.fast_dt_s: {info.get('source')}); "
           f"the paper's step is {info.get('reference_dt_s')} s."]
    c = run.get("confirmation")
    if c:
        out.append(f"Confirmation at {c.get('reference_dt_s')} s (`confirm/`): {c.get('summary')}.")
    return out


def _runs_behind(history: list[dict]) -> list[str]:
    """The report's list of the runs whose results it holds: the last run of each ``--experiment`` in the
    folder's ``run.json`` history, oldest first (nothing when one experiment made everything)."""
    last: dict[str, dict] = {}
    for h in history:
        last.pop(str(h.get("experiment")), None)  # a re-run moves to the end
        last[str(h.get("experiment"))] = h
    if len(last) < 2:
        return []
    L = ["The results come from these runs in this folder (the last run of each experiment):", ""]
    for name, h in last.items():
        wall = h.get("wall_s")
        took = f", {wall:.0f} s" if isinstance(wall, (int, float)) else ""
        L.append(f"- `--experiment {name}`, finished {h.get('finished', '?')}{took}: `{h.get('command', '')}`")
    return L + [""]


def build_report(out: str | Path, labels: Sequence[str] | None = None) -> Path:
    """Write ``<out>/report.md`` from the experiment summaries in ``out``; returns its path."""
    out = Path(out)
    run = {}
    if (out / "run.json").exists():
        run = json.loads((out / "run.json").read_text())
    S = {n: _load(out, n) for n in ("posture", "grid", "recovery", "kphi", "thresholds")}
    if labels is None:
        labels = [c["label"] for c in run.get("configs", [])]
        if not labels:
            seen: list[str] = []
            for s in S.values():
                for k in (s or {}).get("configs", {}):
                    if k not in seen:
                        seen.append(k)
            labels = seen
    L: list[str] = ["# cpgwalk robustness report (Aoi et al. 2010, Sect. 3)", ""]
    if run:
        L += [f"Generated {run.get('finished', run.get('started', ''))} by `{run.get('command', '')}` "
              f"(cpgwalk {run.get('version', '?')}, code digest `{run.get('code_digest', '?')}`).", ""]
        L += _runs_behind(run.get("history", []))
        L += ["| parameter set | file | dt [s] | K_phi | phase reset of the config |", "|---|---|---|---|---|"]
        for c in run.get("configs", []):
            L.append(f"| {c['label']} | `{c['path']}` | {c.get('dt_s')} | {c.get('K_phi')} | {c.get('mode')} |")
        pr = run.get("protocol", {})
        leg = ("right", "left")[int(pr.get("leg", 0))]
        steady = ("a baseline counts only if the unperturbed walk goes on for the window plus one cycle"
                  if pr.get("require_steady", True) else
                  "**--allow-unsteady: baselines whose unperturbed walk falls are used; cells are not meaningful**")
        L += ["", f"Protocol: warm-up {pr.get('warmup_s')} s, then branch at the next {leg} heel contact; {steady}; "
                  f"observation window {pr.get('window_s')} s after each perturbation (fell early: within "
                  f"{pr.get('early_s')} s); pushes last {pr.get('push_duration_s')} s. Grid: "
                  f"{run.get('grid', 'n/a')}. K_phi per mode: `--kphi {run.get('kphi', 'config')}`"
                  f"{' with --mode-kphi ' + str(run.get('mode_kphi')) if run.get('mode_kphi') else ''} (see Sect. 0); "
                  f"reset phases: `--reset-phases {run.get('reset_phases', 'config')}`; {run.get('seeds', 1)} seed "
                  f"replicate(s) (seed {run.get('seed', 0)}); {run.get('interval', 'wilson')} intervals."]
        st = run.get("stats", {})
        if st:
            L.append(f"Cells this run: {st.get('computed', 0)} computed, {st.get('cached', 0)} reused from the "
                     f"cache, {st.get('pending', 0)} not run (cell budget). "
                     f"Wall time {_f(run.get('wall_s'), '.1f')} s.")
        L += _integration_lines(run)
        L.append("")

    # ---------------------------------------------------------------- honest status
    notes = []
    for lab in labels:
        gb = ((S["grid"] or {}).get("configs", {}).get(lab) or {})
        bad = [m for m, d in gb.items() if not d.get("baseline", {}).get("ok", True)]
        pb = ((S["posture"] or {}).get("configs", {}).get(lab) or {}).get("baseline")
        if pb and not pb.get("ok"):
            notes.append(f"- **{lab}** does not walk: {pb.get('reason')}. Its perturbation cells are all "
                         f"\"fell before push\" and its comparisons are n/a.")
        elif bad:
            notes.append(f"- **{lab}**: no walking baseline in mode(s) {', '.join(bad)}; those cells are \"fell "
                         f"before push\".")
    if notes:
        L += ["## Status", "", *notes, ""]

    # ---------------------------------------------------------------- summary table
    L += ["## Summary: our numbers beside the paper's", "",
          "| claim | Aoi et al. 2010 | " + " | ".join(f"{lab} | verdict" for lab in labels) + " |",
          "|---|---|" + "---|---|" * len(labels)]

    def row(claim: str, paper: str, cells: list[tuple[str, str]]) -> None:
        L.append(f"| {claim} | {paper} | " + " | ".join(f"{a} | {b}" for a, b in cells) + " |")

    post = S["posture"] or {}
    cells_speed, cells_cycle, cells_share = [], [], []
    for lab in labels:
        c = post.get("configs", {}).get(lab)
        if not c:
            cells_speed.append(("not run", _na("posture not run")))
            cells_cycle.append(("not run", _na("posture not run")))
            cells_share.append(("not run", _na("posture not run")))
            continue
        b = c["baseline"]
        why = "no walking baseline" if not b.get("ok") else "not measured"
        cells_speed.append((_f(b.get("speed_mps"), ".2f", " m/s"), verdict_close(b.get("speed_mps"),
                                                                               PAPER["speed_mps"], REL_TOL_GAIT, why)))
        cells_cycle.append((_f(b.get("cycle_s"), ".3f", " s"), verdict_close(b.get("cycle_s"), PAPER["cycle_s"],
                                                                            REL_TOL_GAIT, why)))
        sh = c.get("shares_pct", {})
        sh_txt = "/".join(_f(sh.get(m), ".1f") for m in PAPER["shares_pct"]) + " %"
        cells_share.append((sh_txt if any(_finite(sh.get(m)) for m in PAPER["shares_pct"]) else "n/a",
                            verdict_shares(sh, PAPER["shares_pct"], why_missing=why if not b.get("ok") else
                                           "no steady cycle")))
    row("walking speed (Sect. 3.1)", "1.4 m/s", cells_speed)
    row("gait cycle (Sect. 3.1)", "1.0 s", cells_cycle)
    row("posture share IL/GM/TA/SO (eq. 11)", "4/23/3/4 %", cells_share)

    grid = S["grid"] or {}
    cells = []
    for lab in labels:
        g = grid.get("configs", {}).get(lab)
        if not g:
            cells.append(("not run", _na("grid not run")))
            continue
        gg = (grid.get("grids") or {}).get(lab)
        if gg and gg.get(gg.get("main", "paper"), {}).get("modes"):
            main = gg["main"]
            md = gg[main]["modes"]
            pend = sum(d["counts"]["pending"] for d in md.values())
            txt = "; ".join((f"{m} {100 * md[m]['interval']['p']:.0f} % [{100 * md[m]['interval']['lo']:.0f}-"
                             f"{100 * md[m]['interval']['hi']:.0f}]") if md[m]["interval"].get("n")
                            else f"{m} n/a (no push trials)" for m in MODES4 if m in md)
            txt += f" ({main} grid, {grid.get('seeds', 1)} seed(s))"
            cells.append((txt, verdict_ordering_intervals(md, pend)))
            continue
        walked = {m: d["counts"]["walked"] for m, d in g.items()}
        fb = {m: d["counts"]["fell_before_push"] for m, d in g.items()}
        tot = {m: d["counts"]["total"] for m, d in g.items()}
        pend = sum(d["counts"]["pending"] for d in g.values())
        txt = "/".join(str(walked.get(m, "-")) for m in MODES4) + f" of {max(tot.values()) if tot else 0}"
        cells.append((txt, verdict_ordering(walked, fb, tot, pend)))
    row("Fig. 7 walked cells none/off/contact/both", "none < off < contact < both", cells)

    kp = S["kphi"] or {}
    c_opt, c_cr = [], []
    for lab in labels:
        k = kp.get("configs", {}).get(lab)
        if not k:
            c_opt.append(("not run", _na("K_phi sweep not run")))
            c_cr.append(("not run", _na("K_phi sweep not run")))
            continue
        v_opt, v_cr = verdict_kphi(k.get("optimum_K_phi", []), (k.get("lower_crossing"), k.get("upper_crossing")),
                                   k.get("best_count"), k.get("reference_baseline_ok", True),
                                   any(k.get("baseline_ok", [])))
        if not k.get("complete", True):
            v_opt = v_cr = _na("incomplete sweep")
        opt_txt = ", ".join(f"{x:g}" for x in k.get("optimum_K_phi", [])) if k.get("best_count") else "none"
        c_opt.append((f"{opt_txt} ({k.get('best_count')} cells)", v_opt))
        cr_txt = f"{_f(k.get('lower_crossing'))} / {_f(k.get('upper_crossing'))}" if k.get("best_count") else "n/a"
        c_cr.append((cr_txt, v_cr))
    row("Fig. 9 K_phi optimum", f"{PAPER['kphi_optimum']:g}", c_opt)
    row("Fig. 9 crossings of the no-reset count", "0.8 / 3.4", c_cr)

    th = S["thresholds"] or {}
    for q, claim, unit in (("mass", "trunk mass increase none / both (Sect. 3.3.3)", "kg"),
                           ("upslope", "upslope none / both (Sect. 3.3.4)", "deg"),
                           ("downslope", "downslope none / both (magnitude)", "deg")):
        cells = []
        for lab in labels:
            d = th.get("configs", {}).get(lab, {}).get(q)
            if not d:
                cells.append(("not run", _na("thresholds not run")))
                continue
            a, b = d.get("none", {}), d.get("both", {})
            txt = f"{_thr(a)} / {_thr(b)} {unit}"
            cells.append((txt, verdict_threshold(a, b, PAPER[q])))
        p = PAPER[q]
        sign = "-" if q == "downslope" else ("+" if q == "upslope" else "")
        row(claim, f"{sign}{p[0]:g} / {sign}{p[1]:g} {unit}", cells)

    rec = S["recovery"] or {}
    cells = []
    for lab in labels:
        r = rec.get("configs", {}).get(lab)
        if not r:
            cells.append(("not run", _na("recovery not run")))
            continue
        n, b = r.get("none", {}), r.get("both", {})
        ok = any(x.get("outcome") != "fell_before_push" for x in r.get("rows", []))
        cells.append((f"converged {n.get('converged', 0)}/{n.get('n', 0)} vs {b.get('converged', 0)}/{b.get('n', 0)}",
                      verdict_recovery(n, b, ok)))
    row("Fig. 8 convergence (none vs both)", "faster with reset", cells)
    L.append("")

    # ---------------------------------------------------------------- sections
    L += _setup_section(_load(out, "setup") or {}, labels)
    L += _posture_section(post, labels)
    L += _grid_section(grid, labels)
    L += _recovery_section(rec, labels)
    L += _kphi_section(kp, labels)
    L += _threshold_section(th, labels)
    L += ["## Definitions and tolerances", "",
          "- Outcomes of a perturbation (times after the push onset): *walked* = still walking after the window; "
          "*fell within 10 s* / *fell within 5 s* (the paper's gray / black boxes); *fell before push* = the "
          "unperturbed walk failed first, so no push was applied; *diverged* = numerical failure.",
          "- Steady state: the mean of the last 3 gait cycles before the branching right heel contact (cycle), the "
          "mean COM velocity over the last cycle (steady velocity).",
          "- Convergence (Fig. 8): per stride (heel contact to heel contact of one foot, both feet), the mean COM "
          "velocity; converged at the end of the first stride from which on every stride is within 5 % of the "
          "steady velocity (at least 2 strides).",
          "- Thresholds: bisection over the stated range to its resolution, assuming monotone tolerance; "
          "tolerated = still walking for the window after the change (at the branching contact; a slope "
          "starts 0.5 m ahead of the hip).",
          f"- Verdicts: speed and cycle within {100 * REL_TOL_GAIT:g} %; shares within {SHARE_TOL_PP:g} points; "
          f"K_phi optimum and crossings within {100 * REL_TOL_KPHI:g} %; thresholds: *qualitatively* when the reset "
          f"tolerates more, *reproduced* when also both within {100 * REL_TOL_THRESHOLD:g} % of the paper's values. "
          "Computed by `cpgwalk/experiments/report.py`.", ""]
    path = out / "report.md"
    atomic_write_text(path, "\n".join(L) + "\n")
    return path


def _thr(d: dict) -> str:
    t = d.get("threshold")
    if not _finite(t):
        return "n/a"
    sp = d.get("spread") or {}
    rng = f" ({sp['min']:g}-{sp['max']:g} over {sp['n']} seeds)" if (sp.get("n") or 0) > 1 else ""
    return (">= " if d.get("censored") else "") + f"{t:g}" + rng


def _setup_section(st: dict, labels: Sequence[str]) -> list[str]:
    L = ["## 0  Set-up of the comparison: K_phi and reset phases per mode (App. A.1-A.2)", ""]
    if not st or not st.get("configs"):
        return L + ["Not recorded (run any experiment).", ""]
    thr = st.get("neutral_jump_rad", 0.05)
    L += [f"K_phi: `--kphi {st.get('kphi')}`; reset phases: `--reset-phases {st.get('reset_phases')}` (App. A.2: a "
          f"{_f(st.get('calibrate_s'), 'g')} s walk without reset at the mode's K_phi, first "
          f"{_f(st.get('calibrate_transient_s'), 'g')} s skipped). Mean |phase jump| = mean over the resets of the "
          f"steady warm-up of |wrap(reset phase - phase just before the reset)|; resets with a mean jump above "
          f"{thr:g} rad are **not neutral** and the comparisons that use them are flagged.", "",
          "| parameter set | mode | K_phi [rad/s] | K_phi chosen by | phi_off / phi_contact [rad] | phases | "
          r"mean \|jump\| [rad] (off / contact signed) | neutral | baseline |",
          "|---|---|---|---|---|---|---|---|---|"]
    for lab in labels:
        for m, d in (st["configs"].get(lab) or {}).items():
            jumps = (f"{_f(d.get('reset_jump_rad'), '.3f')} ({_f(d.get('reset_jump_off_mean_rad'), '+.3f')} / "
                     f"{_f(d.get('reset_jump_contact_mean_rad'), '+.3f')})") if m != "none" else "n/a"
            bl = d.get("baseline")
            L.append(f"| {lab} | {m} | {_f(d.get('K_phi'), '.3g')} | {d.get('kphi_source')} | "
                     f"{_f(d.get('phi_off_rad'), '.3f')} / {_f(d.get('phi_contact_rad'), '.3f')} | "
                     f"{d.get('reset_phases')} | {jumps} | {d.get('neutral')} | "
                     f"{'walking' if bl == 'walking' else 'no: ' + str(bl)} |")
    return L + [""]


def _posture_section(post: dict, labels: Sequence[str]) -> list[str]:
    L = ["## 1  Posture control (Sect. 3.2, Fig. 6)", ""]
    if not post:
        return L + ["Not run (`--experiment posture`).", ""]
    L += ["| parameter set | baseline | variant | outcome | walked after switch [s] | last stride speed [m/s] |",
          "|---|---|---|---|---|---|"]
    for lab in labels:
        c = post.get("configs", {}).get(lab)
        if not c:
            continue
        for v, r in c.get("variants", {}).items():
            L.append(f"| {lab} | {_baseline_text(c['baseline']) if v == 'intact' else ''} | {v} | {r.get('outcome')} "
                     f"| {_f(r.get('time_walked_s'))} | {_f(r.get('last_stride_speed_mps'))} |")
    L += ["", "Paper: without trunk-pitch control the model falls (Fig. 6A); without COM-velocity control it walks "
              "slower with a slightly fluctuating velocity (Fig. 6B, C).", ""]
    L += _img("posture", post.get("figures"))
    return L + [""]


def _grid_section(grid: dict, labels: Sequence[str]) -> list[str]:
    L = ["## 2  Tolerance of perturbing forces (Sect. 3.3.1, Fig. 7)", ""]
    if not grid:
        return L + ["Not run (`--experiment grid`).", ""]
    w, e = grid.get("window_s"), grid.get("early_s")
    seeds = grid.get("seeds", 1)
    noise = grid.get("noise") or {}
    L += [f"Paper-like grid: {grid.get('grid')}; window {w} s. {seeds} seed replicate(s): replicate 0 is the "
          f"nominal grid, the others add start-state noise +-{noise.get('start', 0):g}, push-onset jitter "
          f"+-{noise.get('timing_pct', 0):g} % and impulse jitter +-{100 * noise.get('impulse_rel', 0):g} % (our "
          f"choice). *walked* pools the replicates, with the 95 % {grid.get('interval', 'wilson')} interval; the "
          f"outcome columns are replicate 0.", ""]
    for lab in labels:
        gg = (grid.get("grids") or {}).get(lab)
        if not gg:
            continue
        for gname in ("paper", "widened"):
            gs = gg.get(gname)
            if not gs:
                continue
            main = " (**main grid**)" if gs.get("main") else ""
            L += [f"**{lab}, {gname} grid**{main}: {gs.get('grid')}.", ""]
            wd = gs.get("widening")
            if wd:
                steps = "; ".join(f"x{st['scale']:g} (|impulse| <= {st['impulse_max_Ns']:g} N s): best mode "
                                  f"{st['best']} fails {100 * st['fail_fraction']:.0f} %" for st in wd["steps"])
                L += [f"Widening (target: the best mode fails in >= {100 * wd['target']:.0f} % of its cells): "
                      f"{steps}." + (f" {wd['note']}" if wd.get("note") else ""), ""]
            L += [f"| mode | K_phi | walked (pooled, 95 % CI; per seed) | walked > {w:g} s | fell within {w:g} s | "
                  f"fell within {e:g} s | fell before push | diverged | not run | neutral resets |",
                  "|---|---|---|---|---|---|---|---|---|---|"]
            for m, d in (gs.get("modes") or {}).items():
                c, iv = d["counts"], d["interval"]
                per = iv.get("per_seed") or []
                nps = iv.get("n_per_seed") or [iv.get("cells_per_seed")] * len(per)
                seeds = "/".join(f"{k}" if n else "-" for k, n in zip(per, nps, strict=True))
                dropped = sum(1 for n in nps if not n)
                ci = (f"{iv['k']} of {iv['n']} ({100 * iv['p']:.1f} %, {100 * iv['lo']:.1f}-{100 * iv['hi']:.1f} %; "
                      f"{seeds}" + (f"; {dropped} replicate(s) without a walking baseline left out" if dropped
                                    else "") + ")") if iv.get("n") else "n/a"
                L.append(f"| {m} | {_f(d.get('K_phi'), '.3g')} | {ci} | {c['walked']} | {c['fell_late']} | "
                         f"{c['fell_early']} | {c['fell_before_push']} | {c['diverged']} | {c['pending']} | "
                         f"{d.get('neutral') or 'n/a'} |")
            L.append("")
    if not grid.get("grids"):  # an older summary
        for lab in labels:
            for m, d in (grid.get("configs", {}).get(lab) or {}).items():
                c = d["counts"]
                L.append(f"- {lab} {m} (K_phi {d.get('K_phi')}): {c['walked']} of {c['total']} walked")
    L += [""] + _img("grid", grid.get("figures")) + [""]
    return L


def _recovery_section(rec: dict, labels: Sequence[str]) -> list[str]:
    L = ["## 3  Recovery after pushes (Fig. 8)", ""]
    if not rec:
        return L + ["Not run (`--experiment recovery`).", ""]
    L += ["| parameter set | mode | push | outcome | convergence [s] | max trunk pitch deviation [rad] |",
          "|---|---|---|---|---|---|"]
    for lab in labels:
        for r in (rec.get("configs", {}).get(lab) or {}).get("rows", []):
            L.append(f"| {lab} | {r['mode']} | {r['impulse_Ns']:+g} N s at {r['timing_pct']:g} % | {r.get('outcome')} "
                     f"| {_f(r.get('convergence_s'))} | {_f(r.get('max_pitch_dev_rad'), '.3f')} |")
    L += ["", "Paper: without resetting the trunk pitch and COM velocity still fluctuate 10 s after the push; with "
              "resetting they recover quickly.", ""] + _img("recovery", rec.get("figures")) + [""]
    return L


def _kphi_section(kp: dict, labels: Sequence[str]) -> list[str]:
    L = ["## 4  Interlimb coordination: K_phi (Sect. 3.3.2, Fig. 9)", ""]
    if not kp:
        return L + ["Not run (`--experiment kphi`).", ""]
    ks = kp.get("K_phi", [])
    L += [f"Grid per K_phi: {kp.get('grid')}.", "",
          "| parameter set | no reset | " + " | ".join(f"K={k:g}" for k in ks) + " |",
          "|---|---|" + "---|" * len(ks)]
    for lab in labels:
        k = kp.get("configs", {}).get(lab)
        if k:
            L.append(f"| {lab} | {k['reference_walked']} | " + " | ".join(str(c) for c in k["walked"]) + " |")
    return L + [""] + _img("kphi", kp.get("figures")) + [""]


def _threshold_section(th: dict, labels: Sequence[str]) -> list[str]:
    L = ["## 5  Trunk mass and slope (Sect. 3.3.3-3.3.4, Figs. 10-12)", ""]
    if not th:
        return L + ["Not run (`--experiment thresholds`).", ""]
    L += ["| parameter set | quantity | mode | threshold | resolution | smallest failing | evaluations | note |",
          "|---|---|---|---|---|---|---|---|"]
    for lab in labels:
        for q, by in (th.get("configs", {}).get(lab) or {}).items():
            for m, d in by.items():
                L.append(f"| {lab} | {q} | {m} | {_thr(d)} {d.get('unit')} | {d.get('resolution')} | "
                         f"{_f(d.get('failing'), 'g')} | {d.get('n_evaluations')} | {d.get('note') or ''} |")
    return L + [""] + _img("thresholds", th.get("figures")) + [""]

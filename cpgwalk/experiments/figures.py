"""Figures of the robustness experiments (Figs. 6-12 style). matplotlib is imported lazily (Agg canvas, no
pyplot); every PNG is written atomically with :func:`cpgwalk.plots.save_figure`.

Every figure states in its title what it shows and, when the model did not walk, says so on the panel
instead of leaving it empty.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Sequence

import numpy as np

from ..config import Config
from ..measures import steps
from ..params import build_params
from ..plots import save_figure
from ..sim.trajectory import Trajectory
from .grid import OUTCOMES, GridSpec, count_outcomes
from .protocol import Baseline, Protocol, concat

__all__ = ["fig7_heatmaps", "fig9_kphi", "fig8_recovery", "fig10_12", "fig6_posture", "OUTCOME_COLORS"]

OUTCOME_COLORS: dict[str, str] = {"walked": "#ffffff", "fell_late": "#9a9a9a", "fell_early": "#111111",
                                  "fell_before_push": "#f2b8b5", "diverged": "#8e6bbf", "pending": "#fff3b0"}
"""Cell colours: the paper's white / gray / black, plus red-ish (fell before push), purple, yellow (not run)."""

MODE_COLORS = {"none": "tab:red", "off": "tab:orange", "contact": "tab:green", "both": "tab:blue"}
MODE_TITLES = {"none": "without phase resetting", "off": "reset at foot off only",
               "contact": "reset at foot contact only", "both": "reset at foot off and contact"}


def _figure(w: float, h: float):
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(w, h), dpi=100, layout="constrained")
    FigureCanvasAgg(fig)
    return fig


def _note(ax, text: str, color: str = "tab:red") -> None:
    ax.text(0.5, 0.5, text, transform=ax.transAxes, ha="center", va="center", fontsize=9, color=color, wrap=True,
            bbox=dict(boxstyle="round", fc="white", ec=color, alpha=0.9))


def _short(text: str, n: int = 90) -> str:
    return text if len(text) <= n else text[:n - 3] + "..."


# ============================================================================================ Fig. 7
def fig7_heatmaps(rows: Sequence[dict], grid: GridSpec, modes: Sequence[str], path: str | Path,
                  labels: dict[str, str], title: str = "", kphi: dict[str, float] | None = None) -> Path:
    """One heatmap (impulse x timing) per mode, coloured by outcome, and the count table below.

    ``rows`` are the grid rows of one config and one replicate (:data:`~cpgwalk.experiments.grid.RESULT_COLUMNS`);
    ``kphi`` the K_phi of each mode (shown in the panel titles and the table). The figure is at least 11 inches
    wide whatever the number of modes, so the table's labels and the legend are never clipped.
    """
    from matplotlib.colors import ListedColormap
    from matplotlib.patches import Patch

    codes = list(OUTCOMES) + ["pending"]
    cmap = ListedColormap([OUTCOME_COLORS[c] for c in codes])
    n = max(1, len(modes))
    width = max(3.3 * n + 0.6, 11.0)
    fig = _figure(width, 5.8)
    gs = fig.add_gridspec(2, n, height_ratios=[4.0, 1.2])
    imps, tims = list(grid.impulses_Ns), list(grid.timings_pct)
    for k, m in enumerate(modes):
        ax = fig.add_subplot(gs[0, k])
        Z = np.full((len(imps), len(tims)), codes.index("pending"), float)
        sel = [r for r in rows if r["mode"] == m]
        for r in sel:
            i, j = imps.index(r["impulse_Ns"]), tims.index(r["timing_pct"])
            Z[i, j] = codes.index(r["outcome"] if r["outcome"] is not None else "pending")
        ax.pcolormesh(np.arange(len(tims) + 1), np.arange(len(imps) + 1), Z, cmap=cmap, vmin=-0.5,
                      vmax=len(codes) - 0.5, edgecolors="0.75", linewidth=0.4)
        ax.set_xticks(np.arange(len(tims)) + 0.5, [f"{t:g}" for t in tims], fontsize=7,
                      rotation=90 if len(tims) > 12 else 0)
        ax.set_yticks(np.arange(len(imps)) + 0.5, [f"{i:g}" for i in imps], fontsize=7)
        ax.set_xlabel("push onset [% of gait cycle after foot contact]", fontsize=8)
        if k == 0:
            ax.set_ylabel("impulse [N s]  (+ forward, - backward)", fontsize=8)
        c = count_outcomes(sel)
        kp = f", K_phi {kphi[m]:g}" if kphi and m in kphi else ""
        ax.set_title(f"{'ABCD'[k] if k < 4 else ''} {m}: {MODE_TITLES.get(m, m)}\n"
                     f"{c['walked']} of {c['total']} walked{kp}", fontsize=9)
        if sel and c["fell_before_push"] == c["total"]:
            reason = next((r.get("reason") or "" for r in sel if r.get("reason")), "")
            _note(ax, "no walking baseline:\nevery cell fell before the push\n" + _short(reason, 60).replace(
                "baseline failed: ", ""))
    # count table
    tax = fig.add_subplot(gs[1, :])
    tax.axis("off")
    cols = ["mode", "K_phi"] + [labels.get(o, o) for o in OUTCOMES] + ["not run", "total"]
    cell_text = []
    for m in modes:
        c = count_outcomes([r for r in rows if r["mode"] == m])
        kp = f"{kphi[m]:g}" if kphi and m in kphi else ""
        cell_text.append([m, kp] + [str(c[o]) for o in OUTCOMES] + [str(c["pending"]), str(c["total"])])
    if cell_text:
        # the mode is a column (row labels are drawn outside the axes and were clipped); widths from the text
        tab = tax.table(cellText=cell_text, colLabels=cols, loc="center", cellLoc="center")
        tab.auto_set_font_size(False)
        tab.set_fontsize(8)
        tab.auto_set_column_width(list(range(len(cols))))
        tab.scale(1.0, 1.2)
    ncol = len(codes) if width >= 11.0 else 3
    fig.legend(handles=[Patch(fc=OUTCOME_COLORS[c], ec="0.4", label=labels.get(c, "not run")) for c in codes],
               loc="outside lower center", ncol=ncol, fontsize=8, frameon=False)
    fig.suptitle(f"Fig. 7  Tolerance of perturbing forces (push {grid.describe()})" + (f" - {title}" if title else ""),
                 fontsize=10)
    return save_figure(fig, path)


# ============================================================================================ Fig. 9
def fig9_kphi(summary: dict, kphi: Sequence[float], path: str | Path, title: str = "") -> Path:
    """Successful cells against K_phi (resets at both events) with the no-reset count as a reference line."""
    fig = _figure(6.4, 4.2)
    ax = fig.subplots()
    counts = summary["walked"]
    ax.plot(kphi, counts, "o-", color=MODE_COLORS["both"], label="phase reset at foot off and contact")
    ax.axhline(summary["reference_walked"], color=MODE_COLORS["none"], ls="--",
               label=f"without phase resetting (K_phi = {summary['reference_K_phi']:g})")
    from .report import PAPER

    lo, hi = PAPER["kphi_crossings"]
    opt = PAPER["kphi_optimum"]
    for x, lab in ((lo, f"paper {lo:g}"), (opt, f"paper optimum {opt:g}"), (hi, f"paper {hi:g}")):
        ax.axvline(x, color="0.6", ls=":", lw=0.9)
        ax.text(x, 1.0, lab, transform=ax.get_xaxis_transform(), fontsize=7, ha="center", va="bottom", color="0.4")
    for x in summary.get("crossings", []):
        ax.plot([x], [summary["reference_walked"]], "kx", ms=7)
    ax.set_xlabel("K_phi [rad/s]")
    ax.set_ylabel(f"successful cells (of {summary['n_cells']})")
    ax.set_ylim(-0.5, max(summary["n_cells"], 1) + 0.5)
    ax.grid(True, lw=0.3, alpha=0.5)
    ax.legend(fontsize=8, loc="upper right")
    if not any(summary.get("baseline_ok", [])):
        _note(ax, "no walking baseline at any K_phi:\nevery cell fell before the push")
    opt = summary.get("optimum_K_phi") or []
    sub = f"optimum {', '.join(f'{k:g}' for k in opt)}" if opt and summary.get("best_count") else "no success"
    fig.suptitle(f"Fig. 9  Tolerance of perturbing forces vs K_phi ({sub})" + (f" - {title}" if title else ""),
                 fontsize=10)
    return save_figure(fig, path)


# ============================================================================================ Fig. 8
def fig8_recovery(runs: list[tuple], rows: Sequence[dict], path: str | Path, title: str = "",
                  tol: float = 0.05) -> Path:
    """Trunk pitch and COM velocity after each push, one column per mode (none, both).

    ``runs``: ``(mode, impulse, timing, t_push, baseline, trajectory)``; the warm-up tail is drawn before the push.
    """
    modes = ("none", "both")
    fig = _figure(11.0, 6.2)
    axs = fig.subplots(2, 2, sharex="col", squeeze=False)
    colors = ["tab:red", "tab:blue", "tab:green", "tab:purple", "tab:orange", "tab:brown", "tab:pink", "tab:olive"]
    for k, m in enumerate(modes):
        ax_p, ax_v = axs[0, k], axs[1, k]
        mine = [r for r in runs if r[0] == m]
        if not mine:
            reason = next((r.get("reason") or "" for r in rows if r["mode"] == m), "")
            for ax in (ax_p, ax_v):
                _note(ax, "no run: " + _short(reason.replace("baseline failed: ", ""), 70))
        bl = None
        for j, (_, imp, tim, t_push, bl, tr) in enumerate(mine):
            full = concat(bl.tail, tr) if bl is not None else tr
            t = full.t - t_push
            row = next((r for r in rows if r["mode"] == m and r["impulse_Ns"] == imp and r["timing_pct"] == tim), {})
            conv = row.get("convergence_s")
            fa = row.get("fall_after_push_s")
            what = "walked" if row.get("outcome") == "walked" else (
                f"fell {fa:.2f} s after" if fa is not None and math.isfinite(fa) else str(row.get("outcome")))
            lab = f"{imp:+g} N s at {tim:g} %: {what}" + (
                f", converged {conv:.1f} s" if conv is not None and math.isfinite(conv) else "")
            col = colors[j % len(colors)]
            ax_p.plot(t, full.trunk_pitch, color=col, lw=0.9, label=lab)
            ax_v.plot(t, full.com_vx, color=col, lw=0.9)
        if bl is not None and math.isfinite(bl.v_steady):
            ax_v.axhspan(bl.v_steady * (1 - tol), bl.v_steady * (1 + tol), color="0.5", alpha=0.15, lw=0,
                         label=f"steady ± {100 * tol:g} %")
            ax_v.axhline(bl.v_steady, color="0.4", lw=0.6)
        for ax in (ax_p, ax_v):
            ax.axvline(0.0, color="k", ls="--", lw=0.7)
            ax.grid(True, lw=0.3, alpha=0.5)
        ax_p.set_title(f"{'AB'[k]}  {MODE_TITLES[m]}", fontsize=9)
        ax_p.set_ylabel("trunk pitch [rad]")
        ax_v.set_ylabel("COM velocity [m/s]")
        ax_v.set_xlabel("time after push onset [s]")
        if mine:
            ax_p.legend(fontsize=7, loc="lower left")
            ax_v.legend(fontsize=7, loc="lower left")
    fig.suptitle("Fig. 8  Response to pushes (dashed: push onset)" + (f" - {title}" if title else ""), fontsize=10)
    return save_figure(fig, path)


# ====================================================================================== Figs. 10-12
def _stick_strip(ax, traj: Trajectory, P: np.ndarray, interval_s: float, t_mark: float | None,
                 max_figures: int = 80) -> None:
    from ..render import draw_ground, draw_stick, landmarks

    if len(traj.t) == 0:
        _note(ax, "empty run")
        return
    span = traj.t[-1] - traj.t[0]
    interval = max(interval_s, span / max_figures)
    times = np.arange(traj.t[0], traj.t[-1] + 1e-9, interval)
    idx = np.unique(traj.index_at(times))
    xs, ys = [], []
    for i in idx:
        lm = landmarks(traj.q[i], P)
        xs.append(lm[..., 0])
        ys.append(lm[..., 1])
        after = t_mark is not None and traj.t[i] >= t_mark
        draw_stick(ax, traj.q[i], P, lw=0.7, alpha=0.8 if after else 0.35)
    x0, x1 = float(np.min(xs)) - 0.2, float(np.max(xs)) + 0.2
    draw_ground(ax, P, x0, x1)
    if t_mark is not None and traj.t[0] <= t_mark <= traj.t[-1]:
        xm = float(np.interp(t_mark, traj.t, traj.q[:, 0]))
        ax.axvline(xm, color="tab:orange", ls="--", lw=0.8)
    ax.set_xlim(x0, x1)
    ax.set_ylim(min(-0.15, float(np.min(ys)) - 0.05), max(1.9, float(np.max(ys)) + 0.05))
    ax.set_aspect("equal")
    ax.tick_params(labelsize=7)
    ax.set_yticks([])


def fig10_12(runs: dict[str, tuple[Trajectory | None, Baseline]], config: Config, quantity: str, value: float,
             reason: str, path: str | Path, title: str = "", protocol: Protocol | None = None) -> Path:
    """Figs. 10-12 layout for one scenario: A/B stick diagrams (without / with reset), C COM velocity,
    D phase just before each contact reset, E gait cycle, F hip and ankle angles (right leg).

    ``runs`` maps ``none`` / ``both`` to ``(trajectory, baseline)``; the warm-up tail is drawn first, the change
    (dashed orange) is at the branching contact.
    """
    from .thresholds import QUANTITIES, scenario_config

    protocol = protocol or Protocol()
    unit = QUANTITIES[quantity]["unit"]
    shown = {"mass": f"+{value:g} kg trunk mass", "upslope": f"upslope {value:g} deg",
             "downslope": f"downslope -{value:g} deg"}[quantity]
    fig = _figure(12.0, 11.0)
    gs = fig.add_gridspec(4, 2, height_ratios=[1.0, 1.0, 1.3, 1.3])
    full: dict[str, tuple[Trajectory, Baseline, float | None]] = {}
    for k, m in enumerate(("none", "both")):
        ax = fig.add_subplot(gs[k, :])
        tr, bl = runs.get(m, (None, None))
        if tr is None:
            _note(ax, "not run (cell budget)")
            continue
        if bl is not None and bl.ok:
            P = build_params(scenario_config(config, bl, quantity, value, protocol))
            f = concat(bl.tail, tr)
            t_mark = bl.t_contact
        else:
            P = build_params(config)
            f, t_mark = tr, None
        full[m] = (f, bl, t_mark)
        _stick_strip(ax, f, P, 0.2, t_mark)
        status = "walking" if f.status == "walking" else f"{f.status} at t = {f.end_time:.2f} s"
        extra = "" if t_mark is not None else f" - no steady baseline ({_short(bl.reason, 70)}); unperturbed run"
        ax.set_title(f"{'AB'[k]}  {MODE_TITLES[m]}: {status}{extra}", fontsize=9)
    ax_c = fig.add_subplot(gs[2, 0])
    ax_d = fig.add_subplot(gs[2, 1])
    ax_e = fig.add_subplot(gs[3, 0])
    ax_f = fig.add_subplot(gs[3, 1])
    for m, (f, _, _) in full.items():
        col = MODE_COLORS[m]
        ax_c.plot(f.t, f.com_vx, color=col, lw=0.8, label=m)
        for leg, mk in ((0, "o"), (1, "s")):
            tt, ph = f.reset_phases("contact", leg)
            if len(tt):
                ax_d.plot(tt, ph, mk, color=col, ms=3.5, mfc="none" if leg else col,
                          label=f"{m}, {('right', 'left')[leg]}")
        c, _ = steps(f, protocol.leg)
        if len(c) > 1:
            ax_e.plot(c[1:], np.diff(c), "o-", color=col, ms=3, lw=0.8, label=m)
        ax_f.plot(f.t, f.joint("hip", 0), color=col, lw=0.7, label=f"hip ({m})")
        ax_f.plot(f.t, f.joint("ankle", 0), color=col, lw=0.7, ls="--", label=f"ankle ({m})")
    if not ax_e.lines:
        _note(ax_e, "no complete gait cycle", color="0.3")
    phi_c = config.nervous.phase_reset.phi_contact_rad
    ax_d.axhline(phi_c, color="0.4", ls=":", lw=0.8, label=f"phi_contact = {phi_c:g} rad")
    if not any(len(f.reset_phases("contact", leg)[0]) for f, _, _ in full.values() for leg in (0, 1)):
        _note(ax_d, "no contact reset in these runs")
    for ax, lab, yl in ((ax_c, "C  COM velocity", "[m/s]"), (ax_d, "D  phase just before contact reset", "[rad]"),
                        (ax_e, f"E  gait cycle ({('right', 'left')[protocol.leg]} heel contact to contact)", "[s]"),
                        (ax_f, "F  right hip (solid) and ankle (dashed) angle", "[rad]")):
        ax.set_title(lab, fontsize=9)
        ax.set_ylabel(yl)
        ax.set_xlabel("time [s]")
        ax.grid(True, lw=0.3, alpha=0.5)
        for _, _, t_mark in full.values():
            if t_mark is not None:
                ax.axvline(t_mark, color="tab:orange", ls="--", lw=0.8)
                break
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=7, loc="best")
    no = {"mass": 10, "upslope": 11, "downslope": 12}[quantity]
    if not any(t_mark is not None for _, _, t_mark in full.values()):
        reason = "NOT applied: no steady baseline, unperturbed runs shown"
    fig.suptitle(f"Fig. {no}  Sudden {QUANTITIES[quantity]['label']}: {shown} ({reason}; unit {unit})"
                 + (f" - {title}" if title else ""), fontsize=10)
    return save_figure(fig, path)


# ============================================================================================ Fig. 6
def fig6_posture(runs: dict[str, Trajectory], baseline: Baseline, config: Config, summary: dict, path: str | Path,
                 title: str = "") -> Path:
    """A/B stick diagrams without trunk / without COM posture control, C COM velocity of all variants,
    D posture shares (eq. 11) against the paper's."""
    from .posture import PAPER_SHARES_PCT

    P = build_params(config)
    fig = _figure(12.0, 8.5)
    gs = fig.add_gridspec(3, 2, height_ratios=[1.0, 1.0, 1.5])
    t_mark = baseline.t_contact if baseline.ok else None
    names = {"intact": "intact", "no_trunk": "no trunk-pitch control", "no_com": "no COM-velocity control"}
    cols = {"intact": "k", "no_trunk": "tab:red", "no_com": "tab:blue"}
    full = {}
    for v, tr in runs.items():
        full[v] = concat(baseline.tail, tr) if baseline.ok else tr
    for k, v in enumerate(("no_trunk", "no_com")):
        ax = fig.add_subplot(gs[k, :])
        f = full.get(v)
        if f is None:
            _note(ax, "not run")
            continue
        _stick_strip(ax, f, P, 0.2, t_mark)
        status = "walking" if f.status == "walking" else f"{f.status} at t = {f.end_time:.2f} s"
        start = "switched off at the dashed line" if t_mark is not None else "from the initial state (no steady gait)"
        ax.set_title(f"{'AB'[k]}  {names[v]} ({start}): {status}", fontsize=9)
    ax_c = fig.add_subplot(gs[2, 0])
    for v, f in full.items():
        ax_c.plot(f.t, f.com_vx, color=cols[v], lw=0.8, label=f"{names[v]}: "
                  + ("walked" if f.status == "walking" else f"{f.status} at {f.end_time:.2f} s"))
    if t_mark is not None:
        ax_c.axvline(t_mark, color="tab:orange", ls="--", lw=0.8)
    ax_c.set_title("C  COM velocity", fontsize=9)
    ax_c.set_xlabel("time [s]")
    ax_c.set_ylabel("[m/s]")
    ax_c.grid(True, lw=0.3, alpha=0.5)
    if full:
        ax_c.legend(fontsize=7, loc="best")
    ax_d = fig.add_subplot(gs[2, 1])
    muscles = list(PAPER_SHARES_PCT)
    x = np.arange(len(muscles))
    ours = [summary["shares_pct"].get(m, math.nan) for m in muscles]
    ax_d.bar(x - 0.2, [PAPER_SHARES_PCT[m] for m in muscles], 0.4, color="0.6", label="paper (Sect. 3.2)")
    ax_d.bar(x + 0.2, [0 if not math.isfinite(o) else o for o in ours], 0.4, color="tab:blue", label="this model")
    ax_d.set_xticks(x, muscles)
    ax_d.set_ylabel("posture share, eq. 11 [%]")
    ax_d.set_title("D  posture-control share over one steady cycle", fontsize=9)
    ax_d.legend(fontsize=7)
    ax_d.grid(True, axis="y", lw=0.3, alpha=0.5)
    if not all(math.isfinite(o) for o in ours):
        _note(ax_d, "no steady cycle: " + _short(baseline.reason, 60), color="tab:red")
    fig.suptitle("Fig. 6  Abolition of posture control" + (f" - {title}" if title else ""), fontsize=10)
    return save_figure(fig, path)



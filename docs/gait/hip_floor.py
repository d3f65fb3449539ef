"""What Winter's hip angle asks of a left-right symmetric body: the floor under issue 14's hip bound.

Winter's App. A hip angle (Table A.4) is the thigh's segment angle minus the trunk's (Table A.3(d), the line from
the greater trochanter marker to the rib-cage marker). That trunk line swings mostly at the stride frequency,
with the right thigh. A left-right symmetric gait repeats every half cycle in the trunk's pitch, so its trunk
has only even harmonics (:func:`cpgwalk.reference.even_harmonics`) and its hip angle carries the odd part of
Winter's trunk motion as an error. This script measures:

1. Winter's own tables: hip = thigh - trunk, and the harmonics of the three angles;
2. the floor: the hip RMS of a symmetric body whose thighs swing as Winter's right thigh does;
3. a kinematic playback on this body (:func:`cpgwalk.measures.playback_stride`, checked on the default's own
   reset-free walk): the stride that Winter's knee and ankle with thighs between Winter's hip angle (alpha 0)
   and Winter's thigh angle (alpha 1) give, and so the hip RMS that issue 14's speed bound leaves;
4. the shipped gaits (60 s at 0.1 ms as the status tables, modes none and both, cycles from 3 s): the hip RMS
   of the issue, the hip against the symmetric-trunk reference, the thigh and the trunk against Winter's
   segments;
5. whether Winter's ankle angle has another zero than this body's (his markers in foot-flat).

    python docs/gait/hip_floor.py > docs/gait/hip_floor.txt        # also writes docs/gait/hip_floor.png

Optional arguments: the configs of part 4 (default: the gaits of the README's issue-14 table, :data:`GAITS`).
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np

from cpgwalk import load_config
from cpgwalk.config import ConfigError
from cpgwalk.experiments.neutral import walk_with_resets_on
from cpgwalk.measures import playback_stride, steps
from cpgwalk.params import build_params
from cpgwalk.plots import mean_joint_cycle, rms_vs_winter, segment_rms_vs_winter
from cpgwalk.reference import winter_cycle, winter_frames, winter_markers, winter_segments

GAITS = ("tuned", "tuned_symmetric", "tuned_compass", "tuned_window_effort", "tuned_effort", "tuned_fit", "tuned_vmax")
SECONDS = 60.0  # each gait's walk in part 4, as docs/gait/measure_status.py
WINTER_CYCLE_S = 0.987  # HCR 28 -> 97 at 69.9 frames/s (shared/reference/gait/README.md)
OUT_PNG = Path(__file__).with_name("hip_floor.png")


def rms(d: np.ndarray) -> float:
    return float(np.sqrt(np.mean(np.asarray(d) ** 2)))


def harmonics_deg(x: np.ndarray, k_max: int = 4) -> list[float]:
    """Amplitudes [deg] of harmonics 1..k_max of a closed 101-point cycle (samples 0..99)."""
    c = np.fft.rfft(x[:-1]) * 2.0 / (len(x) - 1)
    return [round(float(np.rad2deg(abs(c[k]))), 2) for k in range(1, k_max + 1)]


def cycle_postures(thigh: np.ndarray, knee: np.ndarray, ankle: np.ndarray, lean: float = 0.0) -> np.ndarray:
    """(101, 9) postures of one cycle: the right leg on the given 101-point curves, the left half a cycle on,
    the thighs from the vertical (trunk 0, so the hip angle is the thigh's), both leaning by ``lean`` [rad]."""
    n = len(thigh) - 1
    q = np.zeros((n + 1, 9))
    for leg, shift in ((0, 0), (1, n // 2)):
        for col, y in ((3, thigh + lean), (4, knee), (5, ankle)):
            r = np.roll(np.asarray(y)[:-1], -shift)
            q[:, col + 3 * leg] = np.append(r, r[0])
    return q


def level_lean(q0: np.ndarray, P: np.ndarray) -> float:
    """The common lean [rad] (in -0.4..0.4) that puts the two feet's lowest sole points at one height in
    posture ``q0`` (9,) (heel contact), or NaN where none does."""
    from scipy.optimize import brentq

    from cpgwalk.measures import SOLE_POINTS
    from cpgwalk.sim.model import landmarks

    def dh(b: float) -> float:
        q = q0.copy()
        q[[3, 6]] += b
        lm = landmarks(q, P)[:, list(SOLE_POINTS), 1]
        return float(lm[0].min() - lm[1].min())

    grid = np.linspace(-0.4, 0.4, 81)
    f = [dh(b) for b in grid]
    for a, b, fa, fb in zip(grid[:-1], grid[1:], f[:-1], f[1:], strict=True):
        if fa * fb <= 0.0:
            return float(brentq(dh, a, b))
    return math.nan


def part_winter() -> list[str]:
    w, s = winter_cycle(), winter_segments()
    floor = rms(w["hip"] - s["hip_symmetric_trunk"])
    return [
        "## 1. Winter's tables (App. A, right leg, 101 points from heel contact)",
        f"max |hip (A.4) - (thigh - trunk) (A.3)| = {np.abs(w['hip'] - (s['thigh'] - s['trunk'])).max():.4f} rad "
        "(the tables' 0.1 deg rounding)",
        "harmonic amplitudes 1..4 of the stride frequency [deg]:",
        f"  trunk line  {harmonics_deg(s['trunk'])}   (a symmetric body's trunk has only 2 and 4)",
        f"  thigh       {harmonics_deg(s['thigh'])}",
        f"  hip         {harmonics_deg(w['hip'])}",
        f"ranges [rad]: hip {np.ptp(w['hip']):.3f}, thigh {np.ptp(s['thigh']):.3f}, trunk line {np.ptp(s['trunk']):.3f}"
        f" (its even part {np.ptp(s['trunk_even']):.3f})",
        "",
        "## 2. The floor",
        f"hip RMS of a symmetric body with Winter's right thigh and the even part of Winter's trunk: {floor:.3f} rad"
        " (issue 14's bound: 0.12)",
        "",
    ], floor


def part_playback() -> list[str]:
    cfg = load_config("tuned", {"nervous.phase_reset.mode": "none"})
    P = build_params(cfg)
    t = walk_with_resets_on(cfg, 12.0, 0.0)
    c, _ = steps(t, 0)
    c = c[c >= 3.0]
    ratios = []
    for a, b in zip(c[:-1], c[1:], strict=True):
        sel = (t.t >= a) & (t.t <= b)
        ratios.append(playback_stride(t.q[sel], P) / (t.q[sel][-1, 0] - t.q[sel][0, 0]))
    lines = ["## 3. Kinematic playback on this body (configs/tuned.yaml's geometry)",
             f"check on the default's own reset-free walk ({len(ratios)} cycles from 3 s): playback / simulated "
             f"advance {min(ratios):.4f}..{max(ratios):.4f}",
             "Winter's knee and ankle, both legs half a cycle apart, thighs = Winter's hip + alpha (Winter's thigh -"
             " Winter's hip);",
             "hip RMS floor = that with alpha x the even part of Winter's trunk line as the (symmetric) trunk;",
             "stride without lean / with the lean that levels the feet at heel contact (a constant lean leaves the"
             " hip angles alone):",
             "alpha | thigh range | hip RMS floor | stride [m] | speed at 0.95 s | at 0.987 s (Winter) | at 1.05 s"]
    w, s = winter_cycle(), winter_segments()
    rows = []
    for alpha in np.linspace(0.0, 1.0, 6):
        thigh = w["hip"] + alpha * (s["thigh"] - w["hip"])
        hip_floor = rms(thigh - alpha * s["trunk_even"] - w["hip"])
        q = cycle_postures(thigh, w["knee"], w["ankle"])
        lean = level_lean(q[0], P)
        s0 = playback_stride(q, P)
        s1 = playback_stride(cycle_postures(thigh, w["knee"], w["ankle"], lean), P) if math.isfinite(lean) \
            else math.nan
        lo, hi = min(s0, s1), max(s0, s1)
        rows.append((alpha, hip_floor, lo, hi))
        lines.append(f"{alpha:.1f} | {np.ptp(thigh):.3f} | {hip_floor:.3f} | {s0:.3f} / {s1:.3f} (lean {lean:+.3f})"
                     f" | {lo / 0.95:.2f}-{hi / 0.95:.2f} | {lo / WINTER_CYCLE_S:.2f}-{hi / WINTER_CYCLE_S:.2f} | "
                     f"{lo / 1.05:.2f}-{hi / 1.05:.2f}")
    ok = [r for r in rows if r[3] / 0.95 >= 1.3]
    lines.append("issue 14 asks 1.3-1.5 m/s at a 0.95-1.05 s cycle: the smallest alpha of this family that "
                 "reaches 1.3 m/s at 0.95 s (on the larger stride) is "
                 + (f"{ok[0][0]:.1f}, hip RMS floor {ok[0][1]:.3f} rad" if ok else "none"))
    lines.append("")
    return lines


def part_ankle_zero() -> list[str]:
    """Whether Winter's ankle angle has a zero that differs from this body's (0 with the shank upright over a flat
    sole): over the stance frames where his foot is flat (the line from his heel marker to his toe marker within
    1 deg of level; smoothed markers, :func:`cpgwalk.reference.winter_markers`), his Table A.4 ankle angle
    against the shank's forward tilt (knee marker over ankle marker) plus that line's small inclination."""
    m, frames = winter_markers(), winter_frames()
    knee, ankle, heel, toe = m["knee"], m["ankle"], m["heel"], m["toe"]
    pct, winter = frames["pct_stride_from_HCR28"], frames["ankle_dorsiflexion_rad"]
    tilt = np.arctan2(*(knee - ankle).T)  # the shank's forward tilt from the vertical
    foot = np.arctan2((toe - heel)[:, 1], (toe - heel)[:, 0])
    flat = (pct >= 0.0) & (pct <= 60.9) & (np.abs(foot) <= np.deg2rad(1.0))
    off = np.rad2deg(winter - (tilt + foot))[flat]
    return ["## 5. The ankle's zero (Winter's markers, the stance frames with the foot flat)",
            f"{flat.sum()} frames ({pct[flat].min():.0f}-{pct[flat].max():.0f} % of the cycle): ankle (A.4) - "
            f"(shank tilt + foot line's inclination) = {off.mean():+.1f} deg (sd {off.std():.1f})",
            "so this body (ankle 0 with the shank upright over a flat sole) in Winter's posture would read "
            f"{-np.deg2rad(off.mean()):+.3f} rad against App. A's ankle, as a constant"]


def gait_row(job: tuple[str, str]) -> tuple[str, dict]:
    """One line of part 4 and the mean cycle, for ``(config, mode)``."""
    name, mode = job
    cfg = load_config(name, {"nervous.phase_reset.mode": mode})
    t = walk_with_resets_on(cfg, SECONDS, 0.0)
    cyc = mean_joint_cycle(t, 3.0)
    r = rms_vs_winter(cyc)
    g = segment_rms_vs_winter(cyc)
    th = cyc["hip"] + cyc["trunk"]
    return (f"{name} | {mode} | {t.status} | {r['hip']:.3f} | {g['hip_symmetric_trunk']:.3f} | {g['thigh']:.3f} | "
            f"{g['trunk']:.3f} | {np.nanmean(cyc['trunk']):+.3f} / {np.ptp(cyc['trunk']):.3f} | "
            f"{np.ptp(cyc['hip']):.3f} / {np.ptp(th):.3f}"), cyc


def part_gaits(names: list[str]) -> tuple[list[str], dict]:
    lines = [f"## 4. The gaits ({SECONDS:g} s at the config's step from its shipped start; cycles from 3 s)",
             "config | mode | status | hip RMS (issue 14) | hip vs symmetric-trunk reference | thigh RMS | trunk RMS |"
             " trunk mean / range | hip range / thigh range  [rad]",
             f"(Winter: thigh range {np.ptp(winter_segments()['thigh']):.3f}, hip range "
             f"{np.ptp(winter_cycle()['hip']):.3f})"]
    from cpgwalk.sim.batch import map_jobs

    jobs = [(name, mode) for name in names for mode in ("none", "both")]
    cycles = {}
    for job, (line, cyc) in zip(jobs, map_jobs(gait_row, jobs, workers=2, progress=True, desc="gaits"),
                                strict=True):
        lines.append(line)
        cycles[job] = cyc
    return lines, cycles


def plot(cycles: dict, floor: float) -> None:
    from cpgwalk.plots import _figure, save_figure

    w, s = winter_cycle(), winter_segments()
    fig = _figure(10.0, 3.6)
    ax1, ax2 = fig.subplots(1, 2)
    ax1.plot(w["pct"], w["hip"], "k", lw=2, label="Winter hip (A.4) = thigh - trunk line")
    ax1.plot(s["pct"], s["thigh"], "k--", label="Winter thigh (A.3c)")
    ax1.plot(s["pct"], s["hip_symmetric_trunk"], color="tab:green",
             label=f"thigh - even part of trunk (RMS to hip {floor:.3f})")
    cyc = cycles.get(("tuned", "none"))
    if cyc is not None:
        ax1.plot(cyc["pct"], cyc["hip"], color="tab:red", label="default gait, hip (mode none)")
    ax1.set(xlabel="% gait cycle (right heel contact)", ylabel="rad, flexion +", title="hip and thigh")
    ax1.legend(fontsize=7)
    ax2.plot(s["pct"], s["trunk"], "k", lw=2, label="Winter trunk line (trochanter to rib cage)")
    ax2.plot(s["pct"], s["trunk_even"], color="tab:green", label="its even harmonics (a symmetric trunk)")
    if cyc is not None:
        ax2.plot(cyc["pct"], cyc["trunk"], color="tab:red", label="default gait, trunk pitch")
    ax2.set(xlabel="% gait cycle (right heel contact)", ylabel="rad, leaning back +", title="trunk")
    ax2.legend(fontsize=7)
    save_figure(fig, OUT_PNG)


def main(argv: list[str]) -> int:
    """``[CONFIG ...]``: print the report, write the figure; a bad argument is one line on stderr (exit 2)."""
    if any(a.startswith("-") for a in argv):
        print("usage: python docs/gait/hip_floor.py [CONFIG ...]", file=sys.stderr)
        return 2
    names = argv or list(GAITS)
    try:
        for n in names:
            load_config(n)
    except ConfigError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    lines, floor = part_winter()
    lines += part_playback()
    gl, cycles = part_gaits(names)
    lines += gl + [""] + part_ankle_zero()
    print("\n".join(lines))
    plot(cycles, floor)
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))

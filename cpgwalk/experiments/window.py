"""Reset-phase window: how far the reset phases phi_off / phi_contact (eq. 7) can move before the gait falls.

App. A.2 places phi_off and phi_contact where the resets leave the steady gait unchanged (neutral resets). This
measure asks how far from that point the gait still walks: the phases are shifted by an offset ``d`` [rad] from
the config's values (``contact``: phi_contact only; ``off``: phi_off only; ``pattern``: both by the same ``d``,
which shifts the whole muscle pattern against the foot events), and the gait walks ``seconds`` in the reset
mode from the config's initial state. The window is the interval of offsets around 0 in which it walks.

A narrow window means that the resetting gait sits near a bifurcation of its reset map: a perturbation that
moves its event timing by a fraction of a millisecond can tip it over. It is our diagnostic, not the paper's
(nothing in Sect. 3 measures it); it uses no perturbation of the Fig. 7 grid, so it can be required of a gait
without tuning the reset comparison in.

Search (:func:`contiguous_window`): offsets ``0, +-step, +-2 step, ...`` up to ``+-span`` are walked in one
batch; on each side the first offset that falls bounds the window, then bisection between it and the last one
that walked narrows the bound to ``resolution``. Only the walking interval that contains 0 is reported:
beyond a fall there can be other walking branches (a different, e.g. much slower, gait); the scan table lists
every offset walked, so they can be seen.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable, Sequence

from ..config import RESETTING_MODES, Config, ConfigError, replace

__all__ = ["SHIFTS", "WindowSettings", "contiguous_window", "edge_labels", "plot_windows", "reset_window",
           "shifted"]

TWO_PI = 2.0 * math.pi
SHIFTS = ("pattern", "contact", "off")
"""Which reset phases an offset moves: both by the same amount, phi_contact only, phi_off only."""


@dataclass(frozen=True)
class WindowSettings:
    """Options of :func:`reset_window`. Units: rad and s."""

    mode: str = "both"
    seconds: float = 20.0
    span: float = 0.1
    step: float = 0.005
    resolution: float = 5.0e-4
    dt: float | None = None  # integration step [s]; None: the config's

    def check(self) -> None:
        """Raise ``ConfigError`` naming the first bad option."""
        if self.mode not in RESETTING_MODES:
            raise ConfigError(f"--mode {self.mode!r}: expected off, contact or both (a mode with resets)")
        for name in ("seconds", "span", "step", "resolution"):
            v = getattr(self, name)
            if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0):
                raise ConfigError(f"--{name} {v}: must be a positive number")
        if not self.resolution <= self.step <= self.span:
            raise ConfigError(f"--resolution {self.resolution}, --step {self.step}, --span {self.span}: expected "
                              f"resolution <= step <= span")
        if self.span > math.pi:
            raise ConfigError(f"--span {self.span}: must be at most pi rad")
        if self.dt is not None and not 0 < self.dt <= 1e-3:
            raise ConfigError(f"--dt {self.dt}: must lie in (0, 1e-3] s")


def contiguous_window(walks: Callable[[Sequence[float]], Sequence[bool]], span: float, step: float,
                      resolution: float) -> dict:
    """The interval of offsets around 0 where ``walks`` holds, searched as the module docstring says.

    Parameters
    ----------
    walks : maps a list of offsets [rad] to one bool each (evaluated as one batch, so it can run in parallel)
    span, step, resolution : scan half-width, scan step and final bracket width [rad]

    Returns
    -------
    dict with ``lower_rad`` / ``upper_rad`` (the outermost offsets known to walk on each side, within
    ``resolution`` of the first that falls; +-``span`` when none falls there), ``lower_open`` / ``upper_open``
    (True when the scan reached ``span`` without a fall), ``width_rad``, ``scan`` ([(offset, walked)] sorted)
    and ``evaluations``. ``walks([0])`` False gives ``lower_rad = upper_rad = NaN``.
    """
    n = int(math.floor(span / step + 1e-9))
    grid = [0.0] + [s * k * step for k in range(1, n + 1) for s in (-1.0, 1.0)]
    ok = [bool(w) for w in walks(grid)]
    scan = dict(zip(grid, ok, strict=True))
    evaluations = len(grid)
    if not scan[0.0]:
        return {"lower_rad": math.nan, "upper_rad": math.nan, "lower_open": False, "upper_open": False,
                "width_rad": 0.0, "scan": sorted(scan.items()), "evaluations": evaluations}
    brackets = {}  # side -> [last walking, first falling] (None: no fall within span)
    for side in (-1.0, 1.0):
        last = 0.0
        for k in range(1, n + 1):
            d = side * k * step
            if not scan[d]:
                brackets[side] = [last, d]
                break
            last = d
        else:
            brackets[side] = [last, None]
    while True:
        open_ = [s for s, b in brackets.items() if b[1] is not None and abs(b[1] - b[0]) > resolution]
        if not open_:
            break
        mids = [0.5 * (brackets[s][0] + brackets[s][1]) for s in open_]
        res = [bool(w) for w in walks(mids)]
        evaluations += len(mids)
        for s, m, w in zip(open_, mids, res, strict=True):
            scan[m] = w
            brackets[s][0 if w else 1] = m
    lo, hi = brackets[-1.0][0], brackets[1.0][0]
    return {"lower_rad": lo, "upper_rad": hi, "lower_open": brackets[-1.0][1] is None,
            "upper_open": brackets[1.0][1] is None, "width_rad": hi - lo, "scan": sorted(scan.items()),
            "evaluations": evaluations}


def shifted(cfg: Config, shift: str, d: float) -> Config:
    """``cfg`` with its reset phases moved by ``d`` [rad] as ``shift`` (one of :data:`SHIFTS`) says, wrapped
    into [0, 2 pi)."""
    if shift not in SHIFTS:
        raise ConfigError(f"shift {shift!r}: expected one of {', '.join(SHIFTS)}")
    pr = cfg.nervous.phase_reset
    keys = {}
    if shift in ("pattern", "off"):
        keys["nervous.phase_reset.phi_off_rad"] = (pr.phi_off_rad + d) % TWO_PI
    if shift in ("pattern", "contact"):
        keys["nervous.phase_reset.phi_contact_rad"] = (pr.phi_contact_rad + d) % TWO_PI
    return replace(cfg, **keys)


def _walks(summaries: list[dict]) -> list[dict]:
    """The part of each walk's :func:`cpgwalk.measures.summarize` the window keeps."""
    return [{"walking": r["summary"]["status"] == "walking", "walked_s": r["summary"]["time_walked_s"],
             "speed_mps": r["summary"].get("mean_speed_mps")} for r in summaries]


def reset_window(cfg: Config, settings: WindowSettings, shifts: Sequence[str] = SHIFTS,
                 workers: int | None = None, progress: Callable[[str], None] | None = None) -> dict:
    """The reset-phase window of ``cfg`` for each of ``shifts`` (module docstring).

    The reset phases are the config's own (calibrate them first, e.g. ``cpgwalk calibrate-reset``, for App.
    A.2's neutral ones). Returns ``{shift: contiguous_window(...) + {"walks": {offset: walk summary}}}`` and
    ``"cycle_ms_per_rad"``: 1000 / omega, to read an offset as a shift of the pattern in time.
    """
    from ..sim.batch import RolloutJob, map_jobs, run_job

    settings.check()
    sets = {"nervous.phase_reset.mode": settings.mode}
    if settings.dt is not None:
        sets["integrator.dt_s"] = settings.dt
    base = replace(cfg, **sets)
    transient = min(3.0, settings.seconds / 2)  # of the speed measure [s]
    out: dict = {"cycle_ms_per_rad": 1000.0 / base.nervous.omega_rad_s}
    for shift in shifts:
        walks: dict[float, dict] = {}

        def evaluate(offsets: Sequence[float], shift=shift, walks=walks) -> list[bool]:
            todo = [d for d in offsets if d not in walks]
            jobs = [RolloutJob(shifted(base, shift, d), settings.seconds, extra={"transient_s": transient})
                    for d in todo]
            res = _walks(map_jobs(run_job, jobs, workers=workers, progress=progress is not None and len(todo) > 2,
                                  desc=f"reset window ({shift})"))
            walks.update(zip(todo, res, strict=True))
            return [walks[d]["walking"] for d in offsets]

        w = contiguous_window(evaluate, settings.span, settings.step, settings.resolution)
        w["walks"] = {float(d): walks[d] for d in sorted(walks)}
        out[shift] = w
        if progress is not None:
            progress(f"{shift}: walks from {w['lower_rad']:+.4f} to {w['upper_rad']:+.4f} rad "
                     f"({w['evaluations']} walks of {settings.seconds:g} s)")
    return out


def edge_labels(window: dict, gap: str = "") -> tuple[str, str]:
    """The lower and upper edge of one shift's window as text [rad], an edge beyond the scan marked ``<=`` /
    ``>=`` (followed by ``gap``)."""
    lo = ("<=" + gap if window["lower_open"] else "") + f"{window['lower_rad']:+.4f}"
    hi = (">=" + gap if window["upper_open"] else "") + f"{window['upper_rad']:+.4f}"
    return lo, hi


def plot_windows(windows: dict[str, dict], path, shift: str = "pattern", title: str = ""):
    """Figure of one or more gaits' windows (``windows`` maps a label to :func:`reset_window`'s result), written
    atomically as PNG to ``path``. Top: one row per gait, its window as a bar, every offset walked as a dot (walked
    ``seconds``) or a cross (fell). Bottom: the mean speed [m/s] of the walks that did not fall against the offset
    (inside the window joined by a line; open dots: walking branches beyond a fall)."""
    from ..plots import save_figure
    from .figures import _figure

    n = len(windows)
    fig = _figure(7.5, 3.0 + 0.35 * n)
    top, bottom = fig.subplots(2, 1, sharex=True, height_ratios=[max(1.0, 0.35 * n), 2.0])
    for k, (label, res) in enumerate(windows.items()):
        w = res[shift]
        color, y = f"C{k % 10}", n - 1 - k
        walks = {float(d): r for d, r in w["walks"].items()}
        ds = sorted(walks)
        ok = [d for d in ds if walks[d]["walking"]]
        bad = [d for d in ds if not walks[d]["walking"]]
        if not math.isnan(w["lower_rad"]):
            top.barh(y, w["upper_rad"] - w["lower_rad"], left=w["lower_rad"], height=0.6, color=color, alpha=0.35)
        top.plot(ok, [y] * len(ok), "o", ms=3.5, color=color)
        top.plot(bad, [y] * len(bad), "x", ms=4.5, color=color)
        inside = [d for d in ok if w["lower_rad"] <= d <= w["upper_rad"]]  # the window: joined by a line
        bottom.plot(inside, [walks[d]["speed_mps"] for d in inside], "o-", ms=3, lw=0.8, color=color,
                    label=f"{label}: {w['lower_rad']:+.3f} .. {w['upper_rad']:+.3f} rad")
        other = [d for d in ok if d not in inside]  # walking branches beyond a fall
        bottom.plot(other, [walks[d]["speed_mps"] for d in other], "o", ms=3, mfc="none", color=color)
    top.set_yticks(range(n), list(windows)[::-1], fontsize=8)
    top.set_title(title or "Reset-phase window (cpgwalk reset-window): o walked, x fell", fontsize=10)
    bottom.set_ylabel("mean speed [m/s]\n(walks that did not fall)")
    bottom.set_xlabel(f"offset of the reset phases from the config's ({shift}) [rad]")
    for ax in (top, bottom):
        ax.axvline(0.0, color="0.4", lw=0.8, ls="--")
        ax.grid(alpha=0.3)
    bottom.legend(fontsize=7, loc="best")
    return save_figure(fig, path)

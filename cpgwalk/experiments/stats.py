"""Uncertainty of the robustness numbers (issue 15): binomial intervals for counts of cells, spreads of
thresholds over seeds, "distinguishable" comparisons, and the automatic widening of a saturated grid.

Everything here is pure (no simulation), so it is tested on known cases and synthetic outcome functions.

Counts of cells
---------------
A mode's grid over ``R`` seed replicates is ``n = R x cells`` trials of which ``k`` walked. The interval of the
walked *fraction* is the Wilson score interval (default; :func:`wilson_interval`) or the exact Clopper-Pearson
interval (:func:`clopper_pearson_interval`), both at 95 % by default. Treating the cells as independent
Bernoulli trials is a model (neighbouring cells are correlated), so the intervals say how far a count could
move under a small perturbation of the protocol, not a population statement; this is our choice, not the
paper's (the paper gives counts without any spread, Sect. 3.3.1).

Comparisons
-----------
Two intervals that overlap are "not distinguishable" (:func:`compare_intervals`); this is conservative (two
overlapping 95 % intervals can still differ at the 5 % level), which is the side we want to err on when a
verdict is printed.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Callable, Sequence

__all__ = ["wilson_interval", "clopper_pearson_interval", "binomial_interval", "CountInterval", "count_interval",
           "spread", "compare_intervals", "ordering_with_intervals", "WideningStep", "Widening", "widen_impulses",
           "scale_impulses", "INTERVAL_METHODS", "DEFAULT_CONFIDENCE"]

INTERVAL_METHODS = ("wilson", "clopper-pearson")
DEFAULT_CONFIDENCE = 0.95


def _z(confidence: float) -> float:
    from scipy.stats import norm

    return float(norm.ppf(0.5 + confidence / 2.0))


def _check(k: int, n: int, confidence: float) -> None:
    if not (isinstance(n, int) and n >= 0 and isinstance(k, int) and 0 <= k <= n):
        raise ValueError(f"binomial interval: need integers 0 <= k <= n, got k = {k!r}, n = {n!r}")
    if not 0.0 < confidence < 1.0:
        raise ValueError(f"binomial interval: confidence = {confidence!r}: allowed range is (0, 1)")


def wilson_interval(k: int, n: int, confidence: float = DEFAULT_CONFIDENCE) -> tuple[float, float]:
    """Wilson score interval of a binomial proportion ``k / n`` (fractions in [0, 1]; (0, 1) for n = 0).

    Wilson (1927); equals ``scipy.stats.binomtest(k, n).proportion_ci(confidence, method="wilson")``.
    """
    _check(k, n, confidence)
    if n == 0:
        return 0.0, 1.0
    z = _z(confidence)
    p = k / n
    den = 1.0 + z * z / n
    centre = (p + z * z / (2 * n)) / den
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / den
    return max(0.0, centre - half), min(1.0, centre + half)


def clopper_pearson_interval(k: int, n: int, confidence: float = DEFAULT_CONFIDENCE) -> tuple[float, float]:
    """Exact (Clopper-Pearson 1934) interval of ``k / n`` from the beta quantiles (fractions in [0, 1])."""
    _check(k, n, confidence)
    if n == 0:
        return 0.0, 1.0
    from scipy.stats import beta

    a = 1.0 - confidence
    lo = 0.0 if k == 0 else float(beta.ppf(a / 2, k, n - k + 1))
    hi = 1.0 if k == n else float(beta.ppf(1 - a / 2, k + 1, n - k))
    return lo, hi


def binomial_interval(k: int, n: int, method: str = "wilson", confidence: float = DEFAULT_CONFIDENCE
                      ) -> tuple[float, float]:
    """The interval of ``method`` (``wilson`` or ``clopper-pearson``)."""
    if method == "wilson":
        return wilson_interval(k, n, confidence)
    if method == "clopper-pearson":
        return clopper_pearson_interval(k, n, confidence)
    raise ValueError(f"interval method {method!r}: allowed values are {', '.join(INTERVAL_METHODS)}")


@dataclass(frozen=True)
class CountInterval:
    """``k`` of ``n`` cells (pooled over seeds) with the interval of the fraction and the per-seed counts."""

    k: int
    n: int
    lo: float  # fraction
    hi: float  # fraction
    per_seed: tuple[int, ...] = ()
    cells_per_seed: int = 0
    method: str = "wilson"
    confidence: float = DEFAULT_CONFIDENCE
    n_per_seed: tuple[int, ...] = ()  # the cells of each replicate that count (0: its baseline did not walk)

    @property
    def p(self) -> float:
        return self.k / self.n if self.n else math.nan

    def text(self) -> str:
        """E.g. ``"431 of 600 (71.8 %, 95 % CI 68.1-75.3 %; per seed 140-147 of 200)"``."""
        if not self.n:
            return "no cells"
        seeds = ""
        if len(self.per_seed) > 1:
            seeds = f"; per seed {min(self.per_seed)}-{max(self.per_seed)} of {self.cells_per_seed}"
        return (f"{self.k} of {self.n} ({100 * self.p:.1f} %, {100 * self.confidence:g} % CI "
                f"{100 * self.lo:.1f}-{100 * self.hi:.1f} %{seeds})")

    def as_dict(self) -> dict:
        return {"k": self.k, "n": self.n, "p": self.p, "lo": self.lo, "hi": self.hi, "per_seed": list(self.per_seed),
                "cells_per_seed": self.cells_per_seed, "method": self.method, "confidence": self.confidence,
                "n_per_seed": list(self.n_per_seed or [self.cells_per_seed] * len(self.per_seed))}


def count_interval(per_seed: Sequence[int], cells_per_seed: int, method: str = "wilson",
                   confidence: float = DEFAULT_CONFIDENCE,
                   n_per_seed: Sequence[int] | None = None) -> CountInterval:
    """Pool the walked counts of the seed replicates (each of ``cells_per_seed`` cells) into one interval.

    ``n_per_seed`` gives the cells of each replicate that count (default: all ``cells_per_seed``): cells whose
    unperturbed walk fell before the push are no trials of the push and are left out of the pool.
    """
    ns = [int(cells_per_seed)] * len(per_seed) if n_per_seed is None else [int(v) for v in n_per_seed]
    k, n = int(sum(per_seed)), int(sum(ns))
    lo, hi = binomial_interval(k, n, method, confidence)
    return CountInterval(k, n, lo, hi, tuple(int(c) for c in per_seed), int(cells_per_seed), method, confidence,
                         tuple(ns))


def spread(values: Sequence[float]) -> dict:
    """Median, min and max of the finite values (a threshold over seeds); NaN when there is none."""
    v = sorted(float(x) for x in values if x is not None and math.isfinite(float(x)))
    if not v:
        return {"median": math.nan, "min": math.nan, "max": math.nan, "n": 0}
    m = len(v)
    med = v[m // 2] if m % 2 else 0.5 * (v[m // 2 - 1] + v[m // 2])
    return {"median": med, "min": v[0], "max": v[-1], "n": m}


def compare_intervals(a: tuple[float, float], b: tuple[float, float]) -> str:
    """``"<"`` if ``a`` lies entirely below ``b``, ``">"`` if entirely above, else ``"~"`` (not distinguishable)."""
    if a[1] < b[0]:
        return "<"
    if a[0] > b[1]:
        return ">"
    return "~"


def ordering_with_intervals(intervals: dict[str, tuple[float, float]], order: Sequence[str]) -> dict:
    """Check the ordering ``order[0] < order[1] < ...`` pair by pair with intervals.

    Returns
    -------
    dict with ``pairs`` (``[(a, b, "<" | ">" | "~"), ...]`` for neighbours in ``order``) and ``verdict``:
    ``"reproduced"`` (every pair distinguishably increasing), ``"not reproduced"`` (some pair distinguishably
    reversed) or ``"not distinguishable (...)"`` naming the pairs whose intervals overlap.
    """
    pairs = [(a, b, compare_intervals(intervals[a], intervals[b])) for a, b in zip(order, order[1:], strict=False)]
    rev = [f"{a} > {b}" for a, b, c in pairs if c == ">"]
    tie = [f"{a} ~ {b}" for a, b, c in pairs if c == "~"]
    if rev:
        more = f"; not distinguishable: {', '.join(tie)}" if tie else ""
        verdict = "not reproduced (" + ", ".join(rev) + more + ")"
    elif tie:
        verdict = "not distinguishable (" + ", ".join(tie) + ")"
    else:
        verdict = "reproduced"
    return {"pairs": pairs, "verdict": verdict}


# ============================================================================================ widening
def scale_impulses(impulses: Sequence[float], scale: float, decimals: int = 2) -> tuple[float, ...]:
    """The impulses times ``scale``, rounded to ``decimals`` (0.01 N s by default, our choice)."""
    return tuple(sorted({round(float(i) * scale, decimals) for i in impulses}))


@dataclass(frozen=True)
class WideningStep:
    scale: float
    impulses: tuple[float, ...]
    fail_fraction: float
    best: str = ""


@dataclass
class Widening:
    """The rounds of :func:`widen_impulses`; ``final`` is the first grid whose best mode fails often enough."""

    steps: list[WideningStep] = field(default_factory=list)
    target: float = 1.0 / 3.0
    reached: bool = False
    note: str = ""

    @property
    def final(self) -> WideningStep:
        return self.steps[-1]

    @property
    def widened(self) -> bool:
        return len(self.steps) > 1


def widen_impulses(fail_fraction: Callable[[tuple[float, ...]], tuple[float, str]], impulses: Sequence[float],
                   target: float = 1.0 / 3.0, factor: float = 1.5, max_abs_Ns: float = 500.0,
                   max_rounds: int = 10) -> Widening:
    """Scale the impulse range by ``factor`` until the best mode fails in at least ``target`` of its cells.

    Parameters
    ----------
    fail_fraction : impulses -> (fraction of the cells the *best* mode fails in, name of that mode); the best mode
        is the one that walks the most cells on that grid. The caller runs the grid (one seed) there.
    impulses : the starting (paper-like) impulse list [N s]; round 0 evaluates it unchanged
    target : stop at the first grid with ``fail >= target`` (the issue: a third of the cells)
    factor : each round multiplies every impulse by this (> 1); the number of cells stays the same
    max_abs_Ns : largest |impulse| allowed [N s] (500 N s = the config's 5000 N limit over 0.1 s)
    max_rounds : at most this many widenings

    Returns
    -------
    :class:`Widening` with every evaluated step; ``reached`` is False when a limit stopped it first.
    """
    if not 0.0 < target <= 1.0:
        raise ValueError(f"widening target = {target!r}: allowed range is (0, 1]")
    if not factor > 1.0:
        raise ValueError(f"widening factor = {factor!r}: must be > 1")
    w = Widening(target=target)
    base = tuple(float(i) for i in impulses)
    scale = 1.0
    for rnd in range(max_rounds + 1):
        imp = base if rnd == 0 else scale_impulses(base, scale)
        f, best = fail_fraction(imp)
        w.steps.append(WideningStep(scale, imp, float(f), best))
        if f >= target - 1e-12:
            w.reached = True
            return w
        nxt = scale * factor
        if max(abs(i) for i in base) * nxt > max_abs_Ns + 1e-9:
            w.note = (f"stopped at scale {scale:g}: the next widening exceeds |impulse| <= {max_abs_Ns:g} N s; the "
                      f"best mode still fails in only {100 * f:.0f} % of the cells")
            return w
        scale = nxt
    w.note = f"stopped after {max_rounds} widenings; the best mode fails in only {100 * w.final.fail_fraction:.0f} %"
    return w

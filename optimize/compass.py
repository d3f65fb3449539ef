"""One iteration of the compass search of ``python -m optimize.fit --method compass`` (session 19).

Why: the Levenberg-Marquardt steps of :mod:`optimize.fit` move all 64 parameters at once, and around our gaits
such steps leave the walking region of the resetting modes after a few iterations (README, "Toward a human-like
gait"), even when they are 1e-4 of the ranges. Steps along one parameter at a time are tolerated much further
(from the default's steady state, one CPG weight moved by 0.1, 5 % of its range, walks in most cases). So this
search moves one coordinate at a time, a classical compass (coordinate pattern) search, derivative-free. It is
our tool, as the fit is; nothing in it is from the paper.

An iteration, from the current gait ``u`` (the tuner's normalised space, as the fit's):

1. **Scan.** For every parameter ``i`` and sign, ``u +- step_i e_i`` (clipped to [0, 1]) walks the fit's
   residual walk (:func:`optimize.fit.residuals`, no check); its cost ``sum r^2`` is that of the fit.
2. **Moves.** The coordinates whose better sign lowered the cost, best first: each is applied to the *current*
   gait (which moves as moves are accepted) and walks the fit's whole check (:func:`optimize.fit.candidate`:
   the residual walk, then ``--check-seconds`` in ``--check-modes`` with calibrated phases, inside the box).
   A move is accepted when it passes and lowers the current cost. At most ``--moves`` moves per iteration.
3. **Steps.** A coordinate that moved keeps its step; every other one's shrinks by :data:`SHRINK`. The search
   stops when the largest step is below ``--min-radius`` (or after ``--iterations``). Every step starts at
   ``--radius``.

Nothing here is random, so a run is deterministic, serial or parallel (the scan runs on the pool, the moves
one after another with their check's modes on the pool).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from cpgwalk.config import Config

SHRINK = 0.7
"""Factor on the step of a coordinate that did not move in an iteration (our choice)."""


def moved_point(u: np.ndarray, i: int, delta: float) -> np.ndarray:
    """``u`` (normalised, shape (n,)) with coordinate ``i`` moved by ``delta``, clipped to [0, 1]."""
    x = u.copy()
    x[i] = min(1.0, max(0.0, u[i] + delta))
    return x


def scan(cur: Config, steps: np.ndarray, s, space_of: Callable, workers: int | None) -> list[dict]:
    """Step 1: the cost of every single-coordinate move ``+-steps[i]`` from ``cur``, as
    ``[{"index", "name", "sign", "cost", "status"}]`` (moves that the bounds leave at the same point are left out)."""
    from cpgwalk.sim.batch import map_jobs

    from .fit import _residual_job, cost_of

    space = space_of(cur)
    u = np.clip(space.x0, 0.0, 1.0)
    moves, points = [], []
    for i in range(space.n):
        for sign in (1.0, -1.0):
            x = moved_point(u, i, sign * steps[i])
            if x[i] != u[i]:
                moves.append({"index": i, "name": space.names[i], "sign": sign})
                points.append(x)
    res = map_jobs(_residual_job, [(space.decode(x), s) for x in points], workers=workers, progress=True,
                   desc="compass scan")
    for m, (r, info) in zip(moves, res, strict=True):
        m.update(cost=cost_of(r), status=info["status"])
    return moves


def ranked(moves: list[dict], cost: float) -> list[dict]:
    """The better sign of every coordinate whose scan lowered ``cost``, lowest cost first (ties: parameter order)."""
    best: dict[int, dict] = {}
    for m in moves:
        if m["cost"] < cost and (m["index"] not in best or m["cost"] < best[m["index"]]["cost"]):
            best[m["index"]] = m
    return sorted(best.values(), key=lambda m: (m["cost"], m["index"]))


def iteration(cur: Config, cost: float, steps: np.ndarray, s, space_of: Callable,
              workers: int | None) -> tuple[Config | None, float, np.ndarray, dict]:
    """Steps 1-3 from ``cur`` (cost ``cost``, per-coordinate ``steps`` in normalised units).

    Returns (the gait after the accepted moves, its phases calibrated, or ``None`` when none was accepted; its
    cost; the new steps; the log line ``{"scanned", "improving", "moves": [...], "info", "check"}``)."""
    from .fit import candidate, cost_of

    moves = scan(cur, steps, s, space_of, workers)
    order = ranked(moves, cost)
    tried, moved, last = [], set(), None
    for m in order:
        if len(moved) >= s.moves:
            break
        space = space_of(cur)
        u = np.clip(space.x0, 0.0, 1.0)
        i = m["index"]
        x = moved_point(u, i, m["sign"] * steps[i])
        if x[i] == u[i]:
            continue
        c = candidate(space.decode(x), s, workers)
        c_cost = cost_of(c["r"])
        ok = c["passed"] and c_cost < cost
        tried.append({"name": m["name"], "delta_u": float(x[i] - u[i]), "scan_cost": m["cost"], "cost": c_cost,
                      "accepted": ok, "fails": c["fails"] if not c["passed"] else
                      ([] if ok else [f"cost {c_cost:.6g} not below {cost:.6g}"])})
        if ok:
            cur, cost, last = c["config"], c_cost, c
            moved.add(i)
    new = np.array([v if k in moved else v * SHRINK for k, v in enumerate(steps)])
    line = {"scanned": len(moves), "improving": len(order), "moves": tried}
    if last is not None:
        line.update(info=last["info"], check=last["check"])
    return (cur if moved else None), cost, new, line

"""Wall time of the full Fig. 7 grid (issue 4, "Benchmark"): 4 modes x 2 directions x 10 impulses x 10 timings.

Every cell runs through the real machinery (:func:`cpgwalk.experiments.grid.run_push_cell` on a
:class:`cpgwalk.experiments.runner.Runner` with the JSON-lines cell cache, in a fresh temporary folder), from the
baseline of its mode to ``window_s`` after the push onset. So that every cell costs what a walking cell costs
(no parameter set walks yet; a falling cell ends early and would flatter the number) the fall criterion is
switched off (``Protocol.fall_check = False``); the outcomes are therefore meaningless here, only the time
counts. When a mode's warm-up finds no heel contact to branch from, a stand-in baseline (the state at the end
of the warm-up, nominal 1.0 s cycle) is used so that the cells still run their full length.

``--fraction F`` runs an evenly spread subset of the cells (every k-th) and extrapolates linearly: the cells
all simulate about the same time, so the cost per cell is the same. Warm-ups and the worker start-up are
fixed costs, timed and reported separately (and included once in the extrapolated total).

Prints, and writes to ``--json FILE``: cells run, simulated seconds per cell, wall time, cells/s, the
aggregate real-time factor and the extrapolated wall time of the full grid.

Usage::

    python bench/robustness_grid.py [--config configs/paper.yaml] [--fraction 0.1] [--workers 2]
        [--grid paper] [--window 10] [--dt 1e-4] [--json FILE]
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from cpgwalk.config import RESET_MODES, load_config  # noqa: E402
from cpgwalk.experiments.cache import CellCache  # noqa: E402
from cpgwalk.experiments.grid import GridSpec, PushJob, push_key, run_push_cell  # noqa: E402
from cpgwalk.experiments.protocol import Baseline, Protocol, base_config, disable_fall_check, warm_up  # noqa: E402
from cpgwalk.experiments.runner import Runner, default_workers  # noqa: E402
from cpgwalk.io import atomic_write_text  # noqa: E402
from cpgwalk.sim.simulator import Simulator  # noqa: E402


def stand_in_baseline(cfg, protocol: Protocol) -> Baseline:
    """The state at the end of the warm-up as a baseline (used only when no heel contact was found)."""
    sim = Simulator(cfg)
    disable_fall_check(sim)
    sim.step(int(round(protocol.warmup_s / sim.dt)))
    return Baseline(ok=True, status=sim.status, t_contact=sim.time, cycle_s=1.0, v_steady=1.4, speed_mps=1.4,
                    hip_x_m=float(sim.q[0]), state=sim.get_state(), reason="stand-in (no heel contact found)")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--config", default=str(Path(__file__).resolve().parents[1] / "configs" / "paper.yaml"))
    ap.add_argument("--fraction", type=float, default=1.0, help="part of the cells to run (0 < F <= 1)")
    ap.add_argument("--workers", type=int, default=None, help="worker processes (default: all cores)")
    ap.add_argument("--grid", default="paper", help="grid spec or preset (default: paper, 200 cells per mode)")
    ap.add_argument("--modes", default=",".join(RESET_MODES))
    ap.add_argument("--window", type=float, default=10.0, help="observation window after the push [s] (10)")
    ap.add_argument("--warmup", type=float, default=5.0, help="warm-up [s] (5)")
    ap.add_argument("--dt", type=float, default=None, help="integration step [s] (default: the config's)")
    ap.add_argument("--json", type=Path, default=None, help="also write the numbers to this file")
    a = ap.parse_args(argv)
    if not 0 < a.fraction <= 1:
        ap.error(f"--fraction {a.fraction}: must be in (0, 1]")
    modes = a.modes.split(",")
    over = {} if a.dt is None else {"integrator.dt_s": a.dt}
    cfg = load_config(a.config, over)
    protocol = Protocol(warmup_s=a.warmup, window_s=a.window, early_s=a.window / 2, require_steady=False,
                        fall_check=False)
    grid = GridSpec.parse(a.grid, protocol.push_duration_s)
    cells = grid.cells()
    n_total = len(cells) * len(modes)
    workers = a.workers or default_workers()

    with tempfile.TemporaryDirectory(prefix="cpgwalk-bench-") as tmp, \
            Runner(workers=workers, progress=False) as runner:
        t0 = time.perf_counter()
        bases = [base_config(cfg, m) for m in modes]
        baselines = runner.map(_warm, [(b, protocol) for b in bases], desc="warm-up")
        t_warm = time.perf_counter() - t0
        stand_ins = [m for m, b in zip(modes, baselines, strict=True) if b.reason]
        jobs, keys = [], []
        for base, bl in zip(bases, baselines, strict=True):
            for c in cells:
                jobs.append(PushJob(base, bl.light(), c, protocol))
                keys.append(push_key_standalone(base, c, protocol))
        # every k-th cell, k coprime with the number of timings so that the subset covers every timing
        step = max(1, round(1.0 / a.fraction))
        while step > 1 and math.gcd(step, len(grid.timings_pct)) != 1:
            step += 1
        sel = list(range(0, len(jobs), step))
        cache = CellCache(Path(tmp) / "cells.jsonl")
        t1 = time.perf_counter()
        results, stats = runner.map_cached(run_push_cell, [jobs[i] for i in sel], [keys[i] for i in sel], cache,
                                           kind="push", desc="bench cells")
        t_cells = time.perf_counter() - t1
    sim_s = [r["end_time_s"] - jobs[i].baseline.t_contact for i, r in zip(sel, results, strict=True)]
    n_run = len(sel)
    per_cell = t_cells / n_run
    full_cells = per_cell * n_total
    out = {
        "config": a.config, "dt_s": cfg.integrator.dt_s, "workers": workers, "modes": modes,
        "grid": grid.describe(), "cells_total": n_total, "cells_run": n_run, "fraction": n_run / n_total,
        "window_s": a.window, "sim_s_per_cell_mean": sum(sim_s) / n_run,
        "warmup_wall_s": t_warm, "cells_wall_s": t_cells, "cells_per_s": n_run / t_cells,
        "aggregate_real_time_factor": sum(sim_s) / t_cells,
        "extrapolated_full_grid_wall_s": t_warm + full_cells,
        "stand_in_baselines": stand_ins, "statuses": sorted({r["status"] for r in results}),
    }
    print(f"Fig. 7 grid benchmark: {grid.describe()} x {len(modes)} modes = {n_total} cells, dt = "
          f"{cfg.integrator.dt_s:g} s, {workers} workers")
    print(f"  ran {n_run} cells ({100 * n_run / n_total:.1f} %), {out['sim_s_per_cell_mean']:.2f} simulated s per cell "
          f"(fall check off{'; stand-in baseline for ' + ','.join(stand_ins) if stand_ins else ''})")
    print(f"  warm-ups {t_warm:.1f} s; cells {t_cells:.1f} s wall -> {out['cells_per_s']:.2f} cells/s, aggregate "
          f"{out['aggregate_real_time_factor']:.1f}x real time")
    print(f"  full grid (extrapolated): {out['extrapolated_full_grid_wall_s']:.0f} s = "
          f"{out['extrapolated_full_grid_wall_s'] / 60:.1f} min (goal <= 10 min)")
    if a.json:
        atomic_write_text(a.json, json.dumps({k: (None if isinstance(v, float) and not math.isfinite(v) else v)
                                              for k, v in out.items()}, indent=2) + "\n")
    return 0


def _warm(job: tuple) -> Baseline:
    cfg, protocol = job
    b = warm_up(cfg, protocol)
    if b.ok:
        return dataclasses.replace(b, reason="")
    return stand_in_baseline(cfg, protocol)


def push_key_standalone(base, cell, protocol: Protocol) -> str:
    """:func:`cpgwalk.experiments.grid.push_key` without a Context."""

    class _Ctx:
        pass

    c = _Ctx()
    c.protocol = protocol
    return push_key(c, base, cell)  # type: ignore[arg-type]


if __name__ == "__main__":
    sys.exit(main())

"""How far a gait's parameters can move before it stops walking, without resets and with them.

From the gait's own steady state (its reset-free walk of ``--start-at`` seconds from the shipped initial state,
saved and used as ``scenario.initial_state``, so that the start itself is not what fails), each of ``--directions``
random corner steps ``u0 + r * (+-1, ..., +-1)`` in the tuner's normalised parameter space (``--tune-config``,
the space of ``optimize.fit``; each coordinate clipped to [0, 1]) walks ``--seconds`` at 0.1 ms in each reset
mode, with the phases of the resetting modes calibrated on the step's own reset-free walk (App. A.2,
``optimize.verify.calibrated_walks``; resets from t = 0). The same directions serve every radius and mode
(``np.random.default_rng(--seed)``), so the modes compare direction by direction.

    python docs/gait/param_region.py tuned_window_effort > docs/gait_window_effort/param_region.txt

A count is the number of directions that walked the whole time; a narrower region in a resetting mode means its
gait is more sensitive to the parameters than the reset-free one.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))


def _walk(args: tuple) -> dict[str, tuple[str, float]]:
    """``{mode: (status, time walked [s])}`` of ``cfg`` in each of ``modes`` with calibrated phases, on one
    reset-free walk: ``(cfg, modes, seconds)``. Mode ``none`` is the reset-free walk itself; a resetting mode
    whose reset-free walk gave no phases to calibrate is ``uncalibrated``."""
    from optimize.verify import calibrated_walks

    cfg, modes, seconds = args
    res = calibrated_walks(cfg, tuple(modes), seconds, 3.0, 0.0, workers=1)
    return {m: (s["status"], float(s["time_walked_s"]))
            for m, s in ((m, res["free"] if m == "none" else res["summaries"][m]) for m in modes)}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("config", help="config name or file")
    ap.add_argument("--radii", type=float, nargs="+", default=[1e-3, 2e-3, 5e-3],
                    help="corner step per normalised coordinate")
    ap.add_argument("--modes", nargs="+", default=["none", "both"], choices=["none", "off", "contact", "both"])
    ap.add_argument("--directions", type=int, default=16)
    ap.add_argument("--seconds", type=float, default=30.0)
    ap.add_argument("--start-at", type=float, default=6.0, help="steady start: the reset-free walk's state at [s]")
    ap.add_argument("--tune-config", default="configs/tune_ankle.yaml", help="parameter space (optimize.fit's)")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--workers", type=int, default=2)
    a = ap.parse_args(argv)
    if a.directions < 1 or a.workers < 1 or not a.seconds > 3.0 or not all(0.0 < r < 1.0 for r in a.radii):
        print("param_region: error: --directions and --workers >= 1, --seconds > 3, --radii in (0, 1)",
              file=sys.stderr)
        return 2
    from cpgwalk import load_config
    from cpgwalk.config import ConfigError, replace
    from cpgwalk.experiments.neutral import reset_free_state
    from cpgwalk.sim.batch import map_jobs
    from optimize.fit import _space

    try:
        cfg = replace(load_config(a.config), **{"integrator.dt_s": 1e-4})
        _space(cfg, a.tune_config)  # a bad --tune-config is refused before any walk
    except (ConfigError, OSError) as exc:
        print(f"param_region: error: {exc}", file=sys.stderr)
        return 2
    t0 = time.perf_counter()
    with tempfile.TemporaryDirectory() as tmp:
        start = Path(tmp) / "steady.npz"
        reset_free_state(cfg, a.start_at).save(start)
        base = replace(cfg, **{"scenario.initial_state": str(start)})
        space = _space(base, a.tune_config)  # every step keeps the steady start (decode starts from base)
        u0 = space.encode(base)
        if space.decode(u0).scenario.initial_state != str(start):
            raise AssertionError("the parameter space dropped the steady start")
        signs = np.random.default_rng(a.seed).choice([-1.0, 1.0], size=(a.directions, space.n))
        steps = [(r, k) for r in a.radii for k in range(a.directions)]
        jobs = [(space.decode(np.clip(u0 + r * signs[k], 0.0, 1.0)), a.modes, a.seconds) for r, k in steps]
        walks = map_jobs(_walk, jobs, workers=a.workers, progress=True, desc="steps")
        out = {(r, m, k): w[m] for (r, k), w in zip(steps, walks, strict=True) for m in a.modes}
        base_ok = _walk((base, a.modes, a.seconds))
    print(f"{a.config}: {space.n} parameters of {a.tune_config}; steady start at {a.start_at:g} s of the reset-free "
          f"walk; {a.directions} corner directions (seed {a.seed}); {a.seconds:g} s at 0.1 ms, phases calibrated")
    print("unstepped: " + ", ".join(f"{m} {s} {t:.1f} s" for m, (s, t) in base_ok.items()))
    print("walked / directions (falls: their mean time walked; uncalibrated: the reset-free walk fell first)")
    print(f"{'radius':>8} " + " ".join(f"{m:>36}" for m in a.modes))
    for r in a.radii:
        cells = []
        for m in a.modes:
            res = [out[(r, m, k)] for k in range(a.directions)]
            fell = [t for s, t in res if s not in ("walking", "uncalibrated")]
            uncal = sum(s == "uncalibrated" for s, _ in res)
            walked = sum(s == "walking" for s, _ in res)
            cells.append(f"{walked:>3} / {a.directions}" + (f" (falls {np.mean(fell):4.1f} s)" if fell else "")
                         + (f" ({uncal} uncalibrated)" if uncal else ""))
        print(f"{r:8.0e} " + " ".join(f"{c:>36}" for c in cells))
    both_only = [(r, k) for r in a.radii for k in range(a.directions) if "none" in a.modes and "both" in a.modes
                 and out[(r, "none", k)][0] == "walking" and out[(r, "both", k)][0] != "walking"]
    if "none" in a.modes and "both" in a.modes:
        print(f"(radius, direction) pairs that walk without resets but not with both: {len(both_only)}")
    print(f"wall {time.perf_counter() - t0:.0f} s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

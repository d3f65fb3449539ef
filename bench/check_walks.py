"""Wall time of one step check of the co-contraction homotopy (``optimize.cocontraction.check``), or of
``optimize.verify --calibrate`` over several candidates (``--candidates N``), two ways.

* ``per_mode``: one :func:`optimize.verify.calibrated_job` per reset mode on the process pool (the check up to
  session 16): every job walks the gait without resets, calibrates its phases on that walk (App. A.2) and then
  walks its mode, so the reset-free walk is repeated once per mode;
* ``shared``: :func:`optimize.verify.calibrated_checks` with the same workers (the check since session 17,
  verify's since session 18): for one candidate the reset-free walk once, in this process, then the resetting
  modes on the pool; for several, one pool job per candidate that walks reset-free once, then its modes.

With ``--candidates N`` the N candidates are the config with its COM-velocity reference raised by 0, 0.01, ...
m/s (distinct gaits, so no result can be shared by accident), walked in ``--modes`` (verify's default none
both).

Both give the same summaries (``tests/test_fit.py``; checked here too). Each repeat times the two back to back,
in alternating order; the machine's speed drifts, so the figure is ``speedup``, the median over repeats of the
per-repeat ratio per_mode / shared, beside the median wall times.

Usage::

    python bench/check_walks.py [--config tuned_window_effort] [--seconds 20] [--dt 2.5e-4] [--repeats 5]
                                [--workers 2] [--candidates 1] [--modes both none off contact] [--json FILE]
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from cpgwalk import load_config  # noqa: E402
from cpgwalk.config import ConfigError, replace  # noqa: E402
from cpgwalk.io import atomic_write_text  # noqa: E402
from cpgwalk.sim.batch import map_jobs  # noqa: E402
from optimize.records import config_diff  # noqa: E402
from optimize.verify import calibrated_checks, calibrated_job  # noqa: E402

MODES = ("both", "none", "off", "contact")  # the order of configs/pipeline_window_effort.yaml's stage


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--config", default="tuned_window_effort", help="config file or shipped name")
    ap.add_argument("--seconds", type=float, default=20.0, help="length of each walk [s] (the check's 20 s)")
    ap.add_argument("--dt", type=float, default=2.5e-4, help="integration step [s] (the check's 0.25 ms)")
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--candidates", type=int, default=1, help="candidates checked together (verify's --top)")
    ap.add_argument("--modes", nargs="+", choices=MODES, default=None,
                    help="reset modes walked (default: the co-contraction check's four for one candidate, "
                         "verify's none both for several)")
    ap.add_argument("--json", type=Path, help="also write the figures here")
    a = ap.parse_args(argv)
    if a.repeats < 1 or a.workers < 1 or a.candidates < 1 or not a.seconds > 3.0:
        print("check_walks: error: --repeats, --workers and --candidates must be >= 1 and --seconds > 3",
              file=sys.stderr)
        return 2
    modes = tuple(a.modes) if a.modes else (MODES if a.candidates == 1 else ("none", "both"))
    try:
        cfg = replace(load_config(a.config), **{"integrator.dt_s": a.dt})
    except (ConfigError, FileNotFoundError) as exc:
        print(f"check_walks: error: {exc}", file=sys.stderr)
        return 2

    v_ref = cfg.nervous.posture.v_com_ref_m_s
    cands = [replace(cfg, **{"nervous.posture.v_com_ref_m_s": v_ref + 0.01 * k}) for k in range(a.candidates)]
    keys = [(k, m) for k in range(a.candidates) for m in modes]

    def per_mode() -> dict:
        res = map_jobs(calibrated_job, [(cands[k], m, a.seconds, 3.0, 0.0) for k, m in keys], workers=a.workers)
        return {key: r["summary"] for key, r in zip(keys, res, strict=True)}

    def shared() -> dict:
        res = calibrated_checks(cands, modes, a.seconds, 3.0, 0.0, workers=a.workers)
        return {(k, m): res[k]["summaries"][m] for k, m in keys}

    per_mode(), shared()  # warm: compile, start the pool
    t_old, t_new, ratios = [], [], []
    for i in range(a.repeats):
        order = (per_mode, shared) if i % 2 == 0 else (shared, per_mode)
        wall, out = {}, {}
        for fn in order:
            t0 = time.perf_counter()
            out[fn.__name__] = fn()
            wall[fn.__name__] = time.perf_counter() - t0
        if any(config_diff(out["per_mode"][key], out["shared"][key]) for key in keys):  # NaN equals NaN
            print("check_walks: error: the two ways gave different summaries", file=sys.stderr)
            return 1
        t_old.append(wall["per_mode"])
        t_new.append(wall["shared"])
        ratios.append(wall["per_mode"] / wall["shared"])
    fig = {"config": a.config, "seconds": a.seconds, "dt_s": a.dt, "workers": a.workers, "repeats": a.repeats,
           "candidates": a.candidates, "modes": list(modes),
           "per_mode_s": statistics.median(t_old), "shared_s": statistics.median(t_new),
           "speedup": statistics.median(ratios), "ratios": ratios}
    what = "one check" if a.candidates == 1 else f"{a.candidates} candidates"
    print(f"{what} ({len(modes)} modes, {a.seconds:g} s at {a.dt * 1e3:g} ms, {a.workers} workers): per mode "
          f"{fig['per_mode_s']:.2f} s, shared reset-free walk {fig['shared_s']:.2f} s (medians of {a.repeats}); "
          f"speedup {fig['speedup']:.2f} (median of the per-repeat ratios {', '.join(f'{r:.2f}' for r in ratios)})")
    if a.json:
        import json

        atomic_write_text(a.json, json.dumps(fig, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

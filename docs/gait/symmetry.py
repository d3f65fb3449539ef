"""Left-right symmetry along the direction that frees a gait's stance knee (session 19).

The default's knee sits on its extension stop through stance partly because VA (the vasti) is on in its third
pulse, late stance (``docs/gait/knee_moments.py``: at 40-45 % of the cycle VA and RF extend the knee with
106-110 N m against the flexors' 33-39). Lowering that one weight frees the knee in the reset-free walk, but the gait
then stops being left-right symmetric. This script measures that: for each scale ``s`` of ``--weight`` (default
``VA[2]``, the paper's w_VA,3; the other 63 parameters as shipped), the gait walks ``--seconds`` without phase
resetting at 0.1 ms from two starts:

* ``steady``: the gait's own steady state (the shipped gait's reset-free walk at ``--start-at`` seconds, right
  leg as it stands there; as ``docs/gait/param_region.py``);
* ``shipped``: the config's own initial state (Winter's pose at right heel contact for every shipped gait but
  tuned_compass, which starts from its saved state).

Printed per start, from the last ``--window`` seconds: the right-minus-left oscillator phase at foot contact
and foot-off (:func:`cpgwalk.experiments.neutral.leg_asymmetry`; a common reset phase pair cannot be neutral
for both legs when these are not 0: its least mean |jump| is about half of them), the step-time asymmetry, and
each leg's RMS against Winter App. A, hip / knee / ankle [rad] (the status table measures the right leg only).
Mirror-image results from the two starts (the legs' numbers swapped) mean that the symmetric gait has given way
to two limping ones, one per leg.

    python docs/gait/symmetry.py tuned > docs/gait/symmetry.txt
"""

from __future__ import annotations

import argparse
import re
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))


def _walk(args: tuple) -> dict:
    """One reset-free walk ``(cfg, seconds, window)``: status, time walked, the asymmetry measures and each leg's
    RMS against Winter over the last ``window`` seconds."""
    from cpgwalk import Simulator
    from cpgwalk.config import replace
    from cpgwalk.experiments.neutral import leg_asymmetry
    from cpgwalk.plots import mean_joint_cycle, rms_vs_winter

    cfg, seconds, window = args
    c = replace(cfg, **{"nervous.phase_reset.mode": "none"})
    tr = Simulator(c).rollout(seconds)
    out = {"status": tr.status, "walked_s": float(tr.end_time - tr.start_time)}
    if tr.status == "walking":
        t0 = tr.end_time - window
        out.update(leg_asymmetry(tr, c, t0))
        out["rms"] = [rms_vs_winter(mean_joint_cycle(tr, t0, leg)) for leg in (0, 1)]
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("config", help="config name or file")
    ap.add_argument("--weight", default="VA[2]", help="the CPG weight to scale, MUSCLE[i] (0-based pulse index)")
    ap.add_argument("--scales", type=float, nargs="+", default=[1.0, 0.8, 0.6, 0.5, 0.4, 0.35, 0.3])
    ap.add_argument("--seconds", type=float, default=40.0)
    ap.add_argument("--window", type=float, default=10.0, help="measured over the walk's last [s]")
    ap.add_argument("--start-at", type=float, default=6.0, help="steady start: the reset-free walk's state at [s]")
    ap.add_argument("--workers", type=int, default=2)
    a = ap.parse_args(argv)
    from cpgwalk import load_config
    from cpgwalk.config import MUSCLES, ConfigError, replace
    from cpgwalk.experiments.neutral import reset_free_state
    from cpgwalk.sim.batch import map_jobs

    m = re.fullmatch(r"([A-Z]+)\[([0-4])\]", a.weight)
    bad = (None if m and m.group(1) in MUSCLES else f"--weight {a.weight!r}: expected MUSCLE[i], MUSCLE one of "
           f"{', '.join(MUSCLES)}, i in 0..4")
    if bad is None and not (a.scales and all(s >= 0.0 for s in a.scales)):
        bad = f"--scales {a.scales}: give one or more factors >= 0"
    if bad is None and not (3.0 < a.window < a.seconds and a.workers >= 1 and 0.0 < a.start_at):
        bad = "--window must lie in (3, --seconds), --workers >= 1, --start-at > 0"
    if bad:
        print(f"symmetry: error: {bad}", file=sys.stderr)
        return 2
    try:
        cfg = replace(load_config(a.config), **{"integrator.dt_s": 1e-4})
    except (ConfigError, OSError) as exc:
        print(f"symmetry: error: {exc}", file=sys.stderr)
        return 2
    muscle, i = m.group(1), int(m.group(2))
    w0 = list(cfg.nervous.weights[muscle])
    t_start = time.perf_counter()
    with tempfile.TemporaryDirectory() as tmp:
        steady = Path(tmp) / "steady.npz"
        reset_free_state(cfg, a.start_at).save(steady)
        starts = {"steady": str(steady), "shipped": cfg.scenario.initial_state}
        jobs, keys = [], []
        for s in a.scales:
            w = list(w0)
            w[i] = w0[i] * s
            for name, state in starts.items():
                jobs.append((replace(cfg, **{f"nervous.weights.{muscle}": w, "scenario.initial_state": state}),
                             a.seconds, a.window))
                keys.append((s, name))
        res = map_jobs(_walk, jobs, workers=a.workers, progress=True, desc="walks")
    print(f"{a.config}: w_{muscle}[{i}] = {w0[i]:.4f} scaled; {a.seconds:g} s without resets at 0.1 ms, measured "
          f"over the last {a.window:g} s; steady start at {a.start_at:g} s of the shipped gait's reset-free walk")
    print("scale  start    right-left phase at contact / off [rad]  step asym  RMS right hip/knee/ankle  "
          "RMS left hip/knee/ankle [rad]")
    for (s, name), r in zip(keys, res, strict=True):
        if r["status"] != "walking":
            print(f"{s:5.2f}  {name:8s} {r['status']} at {r['walked_s']:.1f} s")
            continue
        rms = "  ".join(" / ".join(f"{leg[j]:.3f}" for j in ("hip", "knee", "ankle")) for leg in r["rms"])
        print(f"{s:5.2f}  {name:8s} {r['contact_rad']:+.3f} / {r['off_rad']:+.3f}{'':27s} "
              f"{100 * r['step_asymmetry']:5.1f} %   {rms}")
    print(f"wall {time.perf_counter() - t_start:.0f} s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

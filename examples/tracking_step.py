"""Step 1 of the paper's parameter search (Sect. 2.4) on our body: walk by muscle-length tracking alone.

The CPG is silenced (all w_mi = 0), phase resetting is off, posture control keeps the paper's gains, and each
muscle's activation is the PD tracking of the length that Winter's App. A joint angles give through the
constant moment arms (``nervous.tracking``). Prints, for a few gains, how long the model walks, its speed, the
largest trunk pitch and the effort.

    python examples/tracking_step.py [--seconds 10] [--dt 2.5e-4] [--workers 2]
"""

from __future__ import annotations

import argparse
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

from cpgwalk import Simulator, load_config
from cpgwalk.config import MUSCLES
from cpgwalk.measures import summarize

PAPER = Path(__file__).resolve().parents[1] / "configs" / "paper.yaml"


def walk(args: tuple[float, float, float, float]) -> dict:
    kp, kd, seconds, dt = args
    over = {f"nervous.weights.{m}": [0.0] * 5 for m in MUSCLES}
    over.update({"nervous.phase_reset.mode": "none", "nervous.tracking.kp_per_m": kp,
                 "nervous.tracking.kd_s_per_m": kd, "integrator.dt_s": dt})
    s = summarize(Simulator(load_config(PAPER, over)).rollout(seconds))
    return {"kp": kp, "kd": kd, **{k: s[k] for k in ("status", "time_walked_s", "mean_speed_mps",
                                                    "trunk_pitch_max_abs_rad", "mean_activation_sq")}}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seconds", type=float, default=10.0)
    ap.add_argument("--dt", type=float, default=2.5e-4)
    ap.add_argument("--workers", type=int, default=2)
    a = ap.parse_args()
    grid = [(kp, kp * f, a.seconds, a.dt) for kp in (50.0, 150.0, 400.0) for f in (0.05, 0.2)]
    print(f"{'kp 1/m':>7} {'kd s/m':>7} {'status':>8} {'walked s':>9} {'speed':>6} {'|pitch| max':>11} {'sum a^2':>8}")
    with ProcessPoolExecutor(a.workers) as ex:
        for r in ex.map(walk, grid):
            print(f"{r['kp']:7.0f} {r['kd']:7.1f} {r['status']:>8} {r['time_walked_s']:9.2f} "
                  f"{r['mean_speed_mps']:6.2f} {r['trunk_pitch_max_abs_rad']:11.3f} {r['mean_activation_sq']:8.2f}")


if __name__ == "__main__":
    main()

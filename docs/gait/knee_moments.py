"""What holds a gait's knee on its extension stop, over the gait cycle (session 19).

The right knee's mean angle over the cycle, the torque of its range-of-motion stop (the kernel's limit law,
:func:`cpgwalk.sim.model.knee_limit_torque`; negative: the stop pushes towards flexion) and the knee torques of
its five muscles (recorded tension times the constant knee moment arm, eq. 1; Sect. 2.1's sign: positive extends
the knee), with the activations of VA, RF, BFS and GC and the right foot's vertical GRF, every 5 % of the cycle
(cycles from right heel contact, from ``--transient`` on; :func:`cpgwalk.plots.leg_cycles`). Compare Winter's
knee (column ``winter``, App. A) which flexes from 45 % on, before toe-off.

    python docs/gait/knee_moments.py tuned > docs/gait/knee_moments.txt

The walk starts from the shipped initial state at the config's step in ``--mode`` (default none).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))

KNEE_MUSCLES = ("VA", "RF", "BFS", "BFL", "GC")
SHOWN_ACTIVATIONS = ("VA", "RF", "BFS", "GC")


def knee_profile(traj, cfg, params: np.ndarray, transient: float) -> dict[str, np.ndarray]:
    """Mean over the right leg's cycles, on the 0-100 % grid (101,): ``knee`` [rad], ``stop`` and each of
    :data:`KNEE_MUSCLES` [N m], ``a_<muscle>`` for :data:`SHOWN_ACTIVATIONS`, ``grf_y`` [N], and ``pct``."""
    from cpgwalk.config import MUSCLES
    from cpgwalk.plots import leg_cycles
    from cpgwalk.sim.model import knee_limit_torque

    cyc = leg_cycles(traj, transient, 0)
    knee = traj.joint("knee", 0)
    cols = {"knee": knee, "stop": knee_limit_torque(knee, traj.qd[:, 4], params)}
    for m in KNEE_MUSCLES:
        cols[m] = traj.force[:, MUSCLES.index(m)] * getattr(cfg.body.muscles, m).moment_arm_m[1]
    for m in SHOWN_ACTIVATIONS:
        cols[f"a_{m}"] = traj.act[:, MUSCLES.index(m)]
    cols["grf_y"] = traj.grf[:, 0, 1]
    out = {k: cyc.stack(traj.t, v).mean(axis=0) for k, v in cols.items()}
    out["pct"] = cyc.pct
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("config", help="config name or file")
    ap.add_argument("--mode", default="none", choices=("none", "off", "contact", "both"))
    ap.add_argument("--seconds", type=float, default=12.0)
    ap.add_argument("--transient", type=float, default=3.0)
    a = ap.parse_args(argv)
    if not 0.0 <= a.transient < a.seconds - 2.0:
        print("knee_moments: error: --transient must lie in [0, --seconds - 2)", file=sys.stderr)
        return 2
    from cpgwalk import Simulator, load_config
    from cpgwalk.config import ConfigError
    from cpgwalk.reference import winter_cycle

    try:
        cfg = load_config(a.config, {"nervous.phase_reset.mode": a.mode})
    except (ConfigError, OSError) as exc:
        print(f"knee_moments: error: {exc}", file=sys.stderr)
        return 2
    sim = Simulator(cfg)
    traj = sim.rollout(a.seconds)
    if traj.status != "walking":
        print(f"knee_moments: error: {a.config} {traj.status} at {traj.end_time:.2f} s", file=sys.stderr)
        return 1
    p = knee_profile(traj, cfg, sim.P, a.transient)
    ref = winter_cycle()
    print(f"{a.config}, mode {a.mode}, {a.seconds:g} s from the shipped initial state, cycles from {a.transient:g} s; "
          f"right leg; torques [N m] (+ extends the knee), knee angle [rad] (Aoi signs: flexion negative)")
    cols = ["knee", "winter", "stop", *KNEE_MUSCLES, *(f"a_{m}" for m in SHOWN_ACTIVATIONS), "grf_y"]
    print("  %  " + " ".join(f"{c:>7s}" for c in cols))
    for i in range(0, 101, 5):
        row = {**{k: p[k][i] for k in p}, "winter": float(np.interp(p["pct"][i], ref["pct"], ref["knee"]))}
        print(f"{p['pct'][i]:4.0f} " + " ".join(f"{row[c]:7.2f}" for c in cols))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

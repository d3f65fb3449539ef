"""Where a gait's RMS error against Winter App. A comes from (issue 14's kinematics bounds), per joint:

* ``rms``: the measure of the status table (mean right-leg cycle, Winter's 1 % grid);
* ``stance_share`` / ``swing_share``: the share of the squared error in Winter's stance (0-61 %, his toe-off)
  and swing, so ``rms^2 = (stance_share + swing_share) rms^2``;
* ``offset``: the mean error (sim - Winter) over the cycle; ``rms_without_offset``: the RMS left when that
  constant is removed;
* ``best_shift_pct`` / ``rms_at_best_shift``: the circular shift of the simulated cycle (in % of the cycle, -20
  to +20) that minimises the RMS, and that RMS: how much of the error is timing;
* ``range_sim`` / ``range_winter``: peak-to-peak range [rad].

    python docs/gait/rms_breakdown.py tuned tuned_stiff > docs/gait/rms_breakdown.txt

Each config walks 20 s at its own step in its own reset mode from the shipped initial state; cycles from 3 s on.
"""

from __future__ import annotations

import argparse
import sys

import numpy as np

WINTER_TO_PCT = 61  # Winter's toe-off in % of the stride (the dotted line of docs/gait/fig5a_joint_angles.png)


def breakdown(sim: np.ndarray, ref: np.ndarray) -> dict[str, float]:
    """The error measures above for one joint, ``sim`` and ``ref`` (101,) on the 0-100 % grid [rad]."""
    d = sim - ref
    sq = d ** 2
    total = float(np.sum(sq))
    shifts = range(-20, 21)
    per = [float(np.sqrt(np.mean((np.roll(sim[:-1], s) - ref[:-1]) ** 2))) for s in shifts]
    k = int(np.argmin(per))
    return {"rms": float(np.sqrt(np.mean(sq))),
            "stance_share": float(np.sum(sq[:WINTER_TO_PCT]) / total),
            "swing_share": float(np.sum(sq[WINTER_TO_PCT:]) / total),
            "offset": float(np.mean(d)), "rms_without_offset": float(np.sqrt(np.mean((d - d.mean()) ** 2))),
            "best_shift_pct": float(list(shifts)[k]), "rms_at_best_shift": per[k],
            "range_sim": float(np.ptp(sim)), "range_winter": float(np.ptp(ref))}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("configs", nargs="+", help="config names or files")
    ap.add_argument("--seconds", type=float, default=20.0)
    a = ap.parse_args(argv)
    from cpgwalk import Simulator, load_config
    from cpgwalk.config import ConfigError
    from cpgwalk.plots import mean_joint_cycle
    from cpgwalk.reference import winter_cycle

    try:
        cfgs = [load_config(c) for c in a.configs]
    except ConfigError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    ref = winter_cycle()
    print("config joint   rms  stance swing offset rms-offset shift% rms@shift range(sim/Winter)")
    for name, cfg in zip(a.configs, cfgs, strict=True):
        traj = Simulator(cfg).rollout(a.seconds)
        cyc = mean_joint_cycle(traj, 3.0)
        for j in ("hip", "knee", "ankle"):
            b = breakdown(np.interp(ref["pct"], cyc["pct"], cyc[j]), ref[j])
            print(f"{name} {j:5s} {b['rms']:.3f}  {b['stance_share']:5.0%} {b['swing_share']:5.0%} {b['offset']:+.3f}"
                  f"  {b['rms_without_offset']:.3f}      {b['best_shift_pct']:+3.0f}    {b['rms_at_best_shift']:.3f}"
                  f"    {b['range_sim']:.2f} / {b['range_winter']:.2f}")
        print(f"{name}: {traj.status}, {float(traj.t[-1]):.1f} s, {cyc['n_cycles']} cycles (mode "
              f"{cfg.nervous.phase_reset.mode}, dt {cfg.integrator.dt_s:g} s)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

"""Where a gait's RMS error against Winter App. A comes from (issue 14's kinematics bounds), per joint:

* ``rms``: the measure of the status table (mean right-leg cycle, Winter's 1 % grid);
* ``stance_share`` / ``swing_share``: the share of the squared error in Winter's stance (before his toe-off,
  ``cpgwalk.plots.WINTER_TO_PCT``, 60.9 %) and swing; they add up to 1;
* ``offset``: the mean error (sim - Winter) over the cycle; ``rms_without_offset``: the RMS left when that
  constant is removed;
* ``lag_pct`` / ``rms_at_best_lag``: how late the simulated cycle runs against Winter's (in % of the cycle,
  searched over the whole circle, -50 to +49; positive: the simulation is late) where the RMS is least, and that
  RMS: how much of the error is timing (over the 100 distinct samples 0-99 %, since 100 % is 0 % again);
* ``range_sim`` / ``range_winter``: peak-to-peak range [rad].

    python docs/gait/rms_breakdown.py tuned tuned_heel tuned_stiff > docs/gait/rms_breakdown.txt

Each config walks 20 s at its own step in its own reset mode from the shipped initial state; cycles from 3 s on.
"""

from __future__ import annotations

import argparse
import sys

import numpy as np


def breakdown(sim: np.ndarray, ref: np.ndarray, pct: np.ndarray, toe_off_pct: float) -> dict[str, float]:
    """The error measures above for one joint but ``rms`` (the status table's, ``cpgwalk.plots.rms_vs_winter``):
    ``sim`` and ``ref`` (101,) [rad] on ``pct`` (101,), the 0-100 % grid; ``toe_off_pct`` splits stance from
    swing [%]."""
    d = sim - ref
    sq = d ** 2
    total = float(np.sum(sq))
    stance = pct < toe_off_pct
    lags = np.arange(-50, 50)
    per = [float(np.sqrt(np.mean((np.roll(sim[:-1], -lag) - ref[:-1]) ** 2))) for lag in lags]  # sim[i + lag]
    k = int(np.argmin(per))
    return {"stance_share": float(np.sum(sq[stance]) / total), "swing_share": float(np.sum(sq[~stance]) / total),
            "offset": float(np.mean(d)), "rms_without_offset": float(np.sqrt(np.mean((d - d.mean()) ** 2))),
            "lag_pct": float(lags[k]), "rms_at_best_lag": per[k],
            "range_sim": float(np.ptp(sim)), "range_winter": float(np.ptp(ref))}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("configs", nargs="+", help="config names or files")
    ap.add_argument("--seconds", type=float, default=20.0)
    a = ap.parse_args(argv)
    from cpgwalk import Simulator, load_config
    from cpgwalk.config import ConfigError
    from cpgwalk.plots import WINTER_TO_PCT, mean_joint_cycle, rms_vs_winter
    from cpgwalk.reference import winter_cycle

    try:
        cfgs = [load_config(c) for c in a.configs]
    except ConfigError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    ref = winter_cycle()
    print("config joint   rms  stance swing offset rms-offset lag% rms@lag range(sim/Winter)")
    for name, cfg in zip(a.configs, cfgs, strict=True):
        traj = Simulator(cfg).rollout(a.seconds)
        cyc = mean_joint_cycle(traj, 3.0)
        rms = rms_vs_winter(cyc)
        for j in ("hip", "knee", "ankle"):
            b = {"rms": rms[j], **breakdown(np.interp(ref["pct"], cyc["pct"], cyc[j]), ref[j], ref["pct"],
                                            WINTER_TO_PCT)}
            print(f"{name} {j:5s} {b['rms']:.3f}  {b['stance_share']:5.0%} {b['swing_share']:5.0%} {b['offset']:+.3f}"
                  f"  {b['rms_without_offset']:.3f}      {b['lag_pct']:+3.0f}  {b['rms_at_best_lag']:.3f}"
                  f"    {b['range_sim']:.2f} / {b['range_winter']:.2f}")
        print(f"{name}: {traj.status}, {float(traj.t[-1]):.1f} s, {cyc['n_cycles']} cycles (mode "
              f"{cfg.nervous.phase_reset.mode}, dt {cfg.integrator.dt_s:g} s)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

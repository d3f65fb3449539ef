"""Where a gait's effort goes: per muscle (right leg) the mean activation, the mean a^2 and its share of the leg's
sum, the share of time its input u = Mov + Pos (eq. 3, before the clip to [0, 1]) is saturated, and the mean
posture input Pos (eq. 8-10); then the right knee in stance: how much of stance it rests on its extension stop,
the mean torque the stop carries (:func:`cpgwalk.measures.knee_stop`, the paper's limit law, Sect. 2.1) and the
mean knee torques of its extensors (VA, RF) and flexors (BFS, BFL, GC) from the recorded tensions and the
constant moment arms (eq. 1: F_m times the constant moment arm, summed per group; the sign convention of Sect. 2.1:
positive extends the knee); and the drive before the clip, mean sum_m max(0, Mov_m + Pos_m)^2 over the 18 muscles
(:func:`cpgwalk.measures.mean_drive_sq`), beside the effort, mean sum_m a_m^2.

    python docs/gait/effort_breakdown.py configs/tuned.yaml [--mode both] [--seconds 12]

The walk starts from the shipped initial state at the config's step (0.1 ms for the shipped gaits). Our choices:
the measures start at 2 s (``T_FROM``, after the start transient) and stance is where the right foot's vertical
GRF is positive (as in :func:`cpgwalk.measures.knee_stop`). Output of record: ``docs/gait/effort_breakdown.txt``.
"""

from __future__ import annotations

import argparse
import sys

from cpgwalk import Simulator, load_config
from cpgwalk.config import MUSCLES, ConfigError
from cpgwalk.measures import knee_stop, mean_drive_sq, summarize

T_FROM = 2.0  # s, our choice: after the start transient


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("config", help="config file or shipped name")
    ap.add_argument("--mode", default="both", choices=("none", "off", "contact", "both"))
    ap.add_argument("--seconds", type=float, default=12.0, help="walk length [s] (> 2)")
    a = ap.parse_args(argv)
    if not a.seconds > T_FROM:
        ap.error(f"--seconds {a.seconds}: must be above {T_FROM} s")
    path, mode, seconds = a.config, a.mode, a.seconds
    try:
        cfg = load_config(path, {"nervous.phase_reset.mode": mode})
    except ConfigError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    traj = Simulator(cfg).rollout(seconds)
    s = summarize(traj, transient_s=T_FROM)
    sel = traj.t >= T_FROM
    a, u, pos = traj.act[sel, :9], (traj.mov + traj.pos)[sel, :9], traj.pos[sel, :9]
    a2 = (a ** 2).mean(axis=0)
    print(f"{path}, mode {mode}, {seconds:g} s: {s['status']}, mean sum of a^2 over the 18 muscles "
          f"{s['mean_activation_sq']:.2f}, drive before the clip (mean sum of max(0, u)^2) {mean_drive_sq(traj):.2f}")
    print("muscle  mean a  mean a^2  share of leg  time u >= 1  mean Pos")
    for i, name in enumerate(MUSCLES):
        print(f"{name:6s} {a[:, i].mean():7.3f} {a2[i]:9.3f} {100 * a2[i] / a2.sum():10.1f} % "
              f"{100 * (u[:, i] >= 1.0).mean():10.1f} % {pos[:, i].mean():9.3f}")
    k = knee_stop(traj, cfg, T_FROM)
    stance = sel & (traj.grf[:, 0, 1] > 0.0)
    arm = {m: getattr(cfg.body.muscles, m).moment_arm_m[1] for m in MUSCLES}  # knee moment arms [m]
    ext = sum(traj.force[stance, MUSCLES.index(m)] * arm[m] for m in ("VA", "RF")).mean()
    flex = sum(traj.force[stance, MUSCLES.index(m)] * arm[m] for m in ("BFS", "BFL", "GC")).mean()
    print(f"right knee in stance: on its {cfg.body.joints.knee_range_rad[1]:g} rad stop "
          f"{100 * k['stance_fraction_on_stop']:.0f} % of stance, stop torque {k['stance_stop_torque_Nm']:.1f} N m; "
          f"extensors (VA, RF) {ext:.1f} N m, flexors (BFS, BFL, GC) {flex:.1f} N m")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))

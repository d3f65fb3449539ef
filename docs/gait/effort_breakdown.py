"""Where a gait's effort goes: per muscle (right leg) the mean activation, the mean a^2 and its share of the leg's
sum, the share of time its input u = Mov + Pos (eq. 3, before the clip to [0, 1]) is saturated, and the mean
posture input Pos (eq. 8-10); then the right knee in stance: how much of stance it rests on its extension stop,
the mean torque the stop carries (:func:`cpgwalk.measures.knee_stop`, the paper's limit law, Sect. 2.1) and the
mean knee torques of its extensors (VA, RF) and flexors (BFS, BFL, GC) from the recorded tensions and the
constant moment arms.

    python docs/gait/effort_breakdown.py configs/tuned.yaml [MODE] [SECONDS]

12 s at the config's step (0.1 ms for the shipped gaits) from the shipped initial state, measured from 2 s.
"""

from __future__ import annotations

import sys

from cpgwalk import Simulator, load_config
from cpgwalk.config import MUSCLES
from cpgwalk.measures import knee_stop, summarize

T_FROM = 2.0


def main(argv: list[str]) -> None:
    path = argv[0]
    mode = argv[1] if len(argv) > 1 else "both"
    seconds = float(argv[2]) if len(argv) > 2 else 12.0
    cfg = load_config(path, {"nervous.phase_reset.mode": mode})
    traj = Simulator(cfg).rollout(seconds)
    s = summarize(traj, transient_s=T_FROM)
    sel = traj.t >= T_FROM
    a, u, pos = traj.act[sel, :9], (traj.mov + traj.pos)[sel, :9], traj.pos[sel, :9]
    a2 = (a ** 2).mean(axis=0)
    print(f"{path}, mode {mode}, {seconds:g} s: {s['status']}, mean sum of a^2 over the 18 muscles "
          f"{s['mean_activation_sq']:.2f}")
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


if __name__ == "__main__":
    main(sys.argv[1:])

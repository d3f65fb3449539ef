"""The README status table of a gait: 60 s from the shipped initial state at the config's step, in every reset
mode, one JSON line per mode (speed, cycle, stance, pitch, RMS vs Winter, effort, swing knee, reset jumps,
posture shares of eq. 11).

    python docs/gait/measure_status.py configs/tuned.yaml > docs/gait/status_60s.jsonl
"""

from __future__ import annotations

import json
import math
import sys

from cpgwalk import load_config
from cpgwalk.sim.batch import map_jobs

MODES = ("both", "none", "off", "contact")


def walk(args: tuple[str, str]) -> dict:
    from cpgwalk.experiments.neutral import reset_jumps
    from cpgwalk.measures import posture_share, summarize
    from cpgwalk.plots import mean_joint_cycle, rms_vs_winter
    from cpgwalk.sim.simulator import Simulator

    path, mode = args
    cfg = load_config(path, {"nervous.phase_reset.mode": mode})
    t = Simulator(cfg).rollout(60.0)
    s = summarize(t, 3.0)
    pr = cfg.nervous.phase_reset
    j = reset_jumps(t, pr.phi_off_rad, pr.phi_contact_rad, t_from=3.0)
    late = t.t >= 3.0
    return {"mode": mode, "status": s["status"], "walked": s["time_walked_s"], "dist": s["distance_m"],
            "speed": s["mean_speed_mps"], "cycle": s["gait_cycle_s"], "cycle_sd": s["gait_cycle_std_s"],
            "stance": s["stance_fraction"], "pitch": s["trunk_pitch_max_abs_rad"],
            "rms": rms_vs_winter(mean_joint_cycle(t, 3.0)), "effort": s["mean_activation_sq"],
            "knee_min": float(t.q[late, 4].min()) if late.any() else math.nan, "jump": j["mean_abs_rad"],
            "jump_off": j["off"]["mean_rad"], "jump_contact": j["contact"]["mean_rad"],
            "posture_share": posture_share(t)}


if __name__ == "__main__":
    for r in map_jobs(walk, [(sys.argv[1], m) for m in MODES], workers=2):
        print(json.dumps(r))

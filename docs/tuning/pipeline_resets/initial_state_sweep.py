"""Probe behind configs/pipeline_resets.yaml (issue 14): does configs/tuned_ankle.yaml walk with resets from t = 0
(mode both) when only the shipped initial state's speed and trunk pitch change? 20 s at 0.25 ms per start; one
JSON line per start (status, time walked, mean |phase jump| of the resets after 5 s).

    python docs/tuning/pipeline_resets/initial_state_sweep.py > docs/tuning/pipeline_resets/initial_state_sweep.jsonl
"""

from __future__ import annotations

import itertools
import json

from cpgwalk import Simulator, load_config
from cpgwalk.experiments.neutral import reset_jumps
from cpgwalk.sim.batch import map_jobs

SPEEDS = (0.9, 1.0, 1.1, 1.2, 1.3, 1.4)  # scenario.initial_speed_m_s [m/s]
PITCHES = (-0.012, -0.1, -0.19, -0.25)  # scenario.initial_trunk_pitch_rad [rad]


def walk(start: tuple[float, float]) -> dict:
    v, pitch = start
    cfg = load_config("configs/tuned_ankle.yaml", {
        "nervous.phase_reset.mode": "both", "scenario.initial_speed_m_s": v,
        "scenario.initial_trunk_pitch_rad": pitch, "integrator.dt_s": 2.5e-4})
    traj = Simulator(cfg).rollout(20.0)
    pr = cfg.nervous.phase_reset
    jump = reset_jumps(traj, pr.phi_off_rad, pr.phi_contact_rad, t_from=5.0)["mean_abs_rad"]
    return {"initial_speed_m_s": v, "initial_trunk_pitch_rad": pitch, "status": traj.status,
            "walked_s": round(float(traj.t[-1]), 3), "mean_abs_jump_rad": jump}


if __name__ == "__main__":
    for row in map_jobs(walk, list(itertools.product(SPEEDS, PITCHES)), workers=2):
        print(json.dumps(row))

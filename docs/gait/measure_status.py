import sys, json, math
from cpgwalk import load_config
from cpgwalk.sim.batch import map_jobs
CFG = sys.argv[1]
def walk(mode):
    from cpgwalk.sim.simulator import Simulator
    from cpgwalk.measures import summarize, posture_share
    from cpgwalk.plots import mean_joint_cycle, rms_vs_winter
    from cpgwalk.experiments.neutral import reset_jumps
    cfg = load_config(CFG, {"nervous.phase_reset.mode": mode})
    t = Simulator(cfg).rollout(60.0)
    s = summarize(t, 3.0)
    r = rms_vs_winter(mean_joint_cycle(t, 3.0))
    pr = cfg.nervous.phase_reset
    j = reset_jumps(t, pr.phi_off_rad, pr.phi_contact_rad, t_from=3.0)
    late = t.t >= 3.0
    ps = posture_share(t)
    import numpy as np
    # vertical GRF peaks over right stance normalised by body weight
    return {"mode": mode, "status": s["status"], "walked": s["time_walked_s"], "dist": s["distance_m"], "speed": s["mean_speed_mps"],
            "cycle": s["gait_cycle_s"], "cycle_sd": s["gait_cycle_std_s"], "stance": s["stance_fraction"], "pitch": s["trunk_pitch_max_abs_rad"],
            "rms": r, "effort": s["mean_activation_sq"], "knee_min": float(t.q[late, 4].min()) if late.any() else math.nan,
            "jump": j["mean_abs_rad"], "jump_off": j["off"]["mean_rad"], "jump_contact": j["contact"]["mean_rad"], "posture_share": ps}
res = map_jobs(walk, ["both", "none", "off", "contact"], workers=2)
for r in res: print(json.dumps(r))

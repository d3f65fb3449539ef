"""The README status table of a gait: 60 s from the shipped initial state at the config's step, in every reset
mode, one JSON line per mode (speed, cycle, stance, pitch, RMS vs Winter, effort, swing knee, reset jumps,
posture shares of eq. 11), and what a gait scientist looks at first: the swing knee's peak flexion, the ankle
at heel contact, the vertical GRF of the right foot over stance (first peak, valley, second peak, in body
weights; Winter: about 1.1 / 0.75 / 1.1), the right heel's height above the ground in mid-stance (15-35 % of
the stride; Winter's foot is flat then), and how much of stance the right knee spends on its -0.1 rad extension
stop with the mean torque the stop carries (the paper's own gait reaches that stop, Sect. 3.1). Since session 19
also the left leg's RMS vs Winter (``rms_left``; ``rms`` is the right leg's) and the legs' symmetry over the
walk's second half (``asymmetry``: :func:`cpgwalk.experiments.neutral.leg_asymmetry`, right-minus-left
oscillator phase at contact and foot-off [rad] and the step-time asymmetry). Since session 21 also the right
leg's segment RMS (``rms_segments``, :func:`cpgwalk.plots.segment_rms_vs_winter`: the thigh and the trunk against
Winter's Table A.3, and the hip against the hip a left-right symmetric body can have; ``docs/gait/hip_floor.py``).

    python docs/gait/measure_status.py configs/tuned.yaml > docs/gait/status_60s.jsonl
    python docs/gait/measure_status.py configs/tuned_stiff.yaml > docs/gait_stiff/status_60s.jsonl
    python docs/gait/measure_status.py configs/tuned_ankle.yaml 8 > docs/gait_ankle/status_60s.jsonl

An optional second argument S switches the resets on only after S seconds of reset-free walking
(``walk_with_resets_on``, the robustness protocol's resets_on_s); everything is then measured from S + 3 s.
"""

from __future__ import annotations

import json
import math
import sys

from cpgwalk import load_config
from cpgwalk.sim.batch import map_jobs

MODES = ("both", "none", "off", "contact")


def stance_profile(t, cfg, t_from: float = 3.0) -> dict:
    """Right foot, steady cycles after ``t_from``: peak swing knee flexion [rad] (most negative knee angle
    between foot off and the next contact), ankle angle at heel contact [rad], and the mean vertical GRF over
    stance (normalised to 0..100 % of stance) as (first peak in 0-50 %, valley between the peaks, second
    peak in 50-100 %) in body weights."""
    import numpy as np

    from cpgwalk.measures import steps, swing_knee_peaks
    from cpgwalk.params import total_mass

    c, o = steps(t, 0)
    w = total_mass(cfg) * cfg.body.gravity_m_s2
    c = c[c >= t_from]
    ankle, prof = [], []
    for a, b in zip(c[:-1], c[1:], strict=True):
        off = o[(o > a) & (o < b)]
        if len(off) == 0:
            continue
        ankle.append(float(np.interp(a, t.t, t.q[:, 5])))
        st = (t.t >= a) & (t.t < off[0])
        if st.sum() > 10:
            u = np.linspace(0.0, 1.0, 101)
            prof.append(np.interp(u, np.linspace(0.0, 1.0, int(st.sum())), t.grf[st, 0, 1]) / w)
    if not prof:
        return {"swing_knee_peak": math.nan, "ankle_contact": math.nan, "grf_peak1": math.nan,
                "grf_valley": math.nan, "grf_peak2": math.nan, "heel_midstance_mm": math.nan,
                "knee_on_stop_pct": math.nan, "knee_stop_torque_Nm": math.nan}
    m = np.mean(prof, axis=0)
    i1 = int(np.argmax(m[:50]))
    i2 = 50 + int(np.argmax(m[50:]))
    return {"swing_knee_peak": float(np.mean(swing_knee_peaks(t, 0, t_from))), "ankle_contact": float(np.mean(ankle)),
            "grf_peak1": float(m[i1]), "grf_valley": float(m[i1:i2 + 1].min()), "grf_peak2": float(m[i2]),
            "heel_midstance_mm": heel_midstance_mm(t, cfg, c), **knee_stop_fields(t, cfg, c)}


def knee_stop_fields(t, cfg, contacts) -> dict:
    """The right knee on its extension stop in stance (:func:`cpgwalk.measures.knee_stop`, the paper's limit
    law): share of stance samples [%] and mean stop torque [N m], from the first of ``contacts`` on."""
    from cpgwalk.measures import knee_stop

    k = knee_stop(t, cfg, contacts[0]) if len(contacts) else {"stance_fraction_on_stop": math.nan,
                                                                "stance_stop_torque_Nm": math.nan}
    return {"knee_on_stop_pct": 100.0 * k["stance_fraction_on_stop"], "knee_stop_torque_Nm": k["stance_stop_torque_Nm"]}


def heel_midstance_mm(t, cfg, contacts) -> float:
    """Mean height [mm] of the right heel point above the ground at 15-35 % of the right strides from the first
    of ``contacts`` on (:func:`cpgwalk.measures.heel_midstance`; Winter's foot is flat then: about 0)."""
    from cpgwalk.measures import heel_midstance
    from cpgwalk.params import build_params

    return 1000.0 * heel_midstance(t, build_params(cfg), contacts[0]) if len(contacts) else math.nan


def walk(args: tuple[str, str, float]) -> dict:
    from cpgwalk.experiments.neutral import leg_asymmetry, reset_jumps, walk_with_resets_on
    from cpgwalk.measures import posture_share, summarize
    from cpgwalk.plots import mean_joint_cycle, rms_vs_winter, segment_rms_vs_winter

    path, mode, resets_on = args
    cfg = load_config(path, {"nervous.phase_reset.mode": mode})
    t = walk_with_resets_on(cfg, 60.0, resets_on)
    t0 = 3.0 + resets_on
    s = summarize(t, t0)
    pr = cfg.nervous.phase_reset
    j = reset_jumps(t, pr.phi_off_rad, pr.phi_contact_rad, t_from=t0)
    late = t.t >= t0
    right = mean_joint_cycle(t, t0)
    return {"mode": mode, "status": s["status"], "walked": s["time_walked_s"], "dist": s["distance_m"],
            "speed": s["mean_speed_mps"], "cycle": s["gait_cycle_s"], "cycle_sd": s["gait_cycle_std_s"],
            "stance": s["stance_fraction"], "pitch": s["trunk_pitch_max_abs_rad"],
            "rms": rms_vs_winter(right), "effort": s["mean_activation_sq"],
            "rms_segments": segment_rms_vs_winter(right),
            "rms_left": rms_vs_winter(mean_joint_cycle(t, t0, leg=1)),
            "asymmetry": leg_asymmetry(t, cfg, max(t0, 30.0)) if s["status"] == "walking" else None,
            "knee_min": float(t.q[late, 4].min()) if late.any() else math.nan, "jump": j["mean_abs_rad"],
            "jump_off": j["off"]["mean_rad"], "jump_contact": j["contact"]["mean_rad"],
            "posture_share": posture_share(t), "resets_on_s": resets_on, **stance_profile(t, cfg, t0)}


def main(argv: list[str]) -> int:
    """``CONFIG [RESETS_ON_S]``: print one JSON line per mode; a bad argument is one line on stderr (exit 2)."""
    from cpgwalk.config import ConfigError

    if not 1 <= len(argv) <= 2 or argv[0].startswith("-"):
        print("usage: python docs/gait/measure_status.py CONFIG [RESETS_ON_S]", file=sys.stderr)
        return 2
    try:
        load_config(argv[0])
        try:
            resets_on = float(argv[1]) if len(argv) > 1 else 0.0
        except ValueError:
            resets_on = math.nan
        if not 0.0 <= resets_on < 57.0:
            raise ConfigError(f"RESETS_ON_S {argv[1]}: expected a number of seconds in [0, 57)")
    except ConfigError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    for r in map_jobs(walk, [(argv[0], m, resets_on) for m in MODES], workers=2):
        print(json.dumps(r))
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))

# The default configs/tuned.yaml since session 11: the previous default (configs/tuned_heel.yaml, from
# configs/pipeline_heel.yaml) with its co-contraction lowered by the homotopy of optimize.cocontraction (README:
# tuning pipeline, step 11). No CMA-ES: round by round, the least-effort activations that produce the gait's own
# joint moments (static optimisation, cpgwalk.sim.statics) are fitted to its own pulses (NNLS), and each muscle's
# weights move towards that target as far as the gait still walks 20 s at 0.25 ms in modes both and none, with
# calibrated neutral resets, speed 1.31-1.5 m/s (1.31: our margin over issue 14's 1.3), |pitch| <= 0.3 rad, and
# each joint's RMS against Winter at most 0.01 rad above the start's. Then the last kept gait that walks 60 s at
# 0.1 ms in all four modes in the same box is handed on. Run by
#   python -m optimize.pipeline configs/pipeline_cocontraction.yaml --out runs/pipeline_cocontraction --workers 2
# then cp runs/pipeline_cocontraction/tuned.yaml configs/tuned.yaml (the finalize stage writes into runs/, as the
# other stage files do).
stages:
  - name: lower
    kind: cocontraction
    base: configs/tuned_heel.yaml
    speed: [1.31, 1.5]
    rms_slack: 0.01
  - name: finalize
    kind: finalize
    out: runs/pipeline_cocontraction/tuned.yaml
    set: {nervous.phase_reset.mode: both, name: tuned}

# Session 15: the default's co-contraction lowered, configs/tuned_effort.yaml (not the default; README says why).
# Run by
#   python -m optimize.pipeline configs/pipeline_effort.yaml --out runs/pipeline_effort --workers 2
# then cp runs/pipeline_effort/tuned_effort.yaml configs/tuned_effort.yaml (and its fast step set to its fidelity
# study's choice, 0.1 ms; the config's header says so). Not a link of configs/pipeline_paper.yaml, which makes
# the default.
# Why: the default (session 14) spends 4.28-4.30 (sum over the 18 muscles of a^2) where its own joint
# moments could be made with 1.82 (static optimisation, docs/gait/effort_floor.txt): most of its effort is
# co-contraction. optimize.cocontraction (the homotopy of session 11, configs/pipeline_cocontraction.yaml) moves
# each muscle's weights part of the way towards the least-effort activations of the gait's own moments, and keeps
# a step only if the gait still walks 20 s at 0.25 ms in all four reset modes (calibrated phases, resets from
# t = 0) at 1.3-1.5 m/s (issue 14's speed bound), |pitch| <= 0.3 rad, mean |phase jump| <= 0.05 rad, and no
# joint's RMS against Winter more than 0.01 rad above the start's; then 60 s at 0.1 ms in all four modes.
# No CMA-ES, nothing random; push robustness stays out. Options are our choices (README: tuning pipeline, step 15).
stages:
  - name: lower
    kind: cocontraction
    base: configs/tuned.yaml
    speed: [1.3, 1.5]
    rms_slack: 0.01
    modes: [both, none, "off", contact]
  - name: finalize
    kind: finalize
    out: runs/pipeline_effort/tuned_effort.yaml
    set: {nervous.phase_reset.mode: both, name: tuned_effort}

# Session 13: the default's steady cycle fitted to Winter's (optimize.fit, Levenberg-Marquardt), alternating with
# a short CMA-ES stage that makes the fitted gait walk from the initial state again. Run by
#   python -m optimize.pipeline configs/pipeline_fit.yaml --out runs/pipeline_fit --workers 2
# then cp runs/pipeline_fit/tuned.yaml configs/tuned.yaml (session 13; now configs/tuned_fit.yaml). It is the ninth
# link of configs/pipeline_paper.yaml.
# 1. fit1: optimize.fit from tuned_vmax (the session-12 default); every step is checked 30 s without resets and
#    30 s in mode both with the resets switched on at 8 s (its steady reset loop; from the initial state almost
#    every step falls, README "The fit to Winter's cycle"); 8 candidate steps per iteration; the last accepted
#    gait that walks 30 s without resets at 0.1 ms is handed on.
# 2. start1: 30 CMA-ES generations (sigma 0.01, seed 91) of the ankle stage's objective (kinematics weight 100,
#    joints 1/2/3, walking from the initial state in modes both and none with calibrated resets) so that the
#    fitted gait walks from the initial state again; verify1: the first of its 16 best that walks 60 s at
#    0.1 ms in all four modes with calibrated resets, 1.3-1.5 m/s, |pitch| <= 0.3 rad.
# A second round (fit2 from verify1) does not start: verify1's gait walks 60 s with resets from t = 0, but with
# its resets switched on at 8 s, as the fit's check asks, it falls at 19.8 s (README, tuning pipeline step 13).
# Options, generations and seeds are our choices (README: tuning pipeline, step 13).
stages:
  - name: fit1
    kind: fit
    base: configs/tuned_vmax.yaml
    resets_on: 8
    iterations: 25
    min_radius: 1.0e-4
    fractions: [1, 0.75, 0.5, 0.35, 0.25, 0.18, 0.125, 0.06]
    final_modes: [none]
    final_seconds: 30
  - name: start1
    kind: tune
    tune_config: configs/tune_ankle.yaml
    tune_set: {objective.resets_on_s: 0.0, cma.sigma0: 0.01, objective.terms.heel.weight: 20.0,
               objective.terms.heel.tol: 0.02, objective.terms.speed.weight: 60.0,
               objective.terms.effort.weight: 20.0, objective.terms.kinematics.weight: 100.0,
               objective.kinematics_joints: {hip: 1.0, knee: 2.0, ankle: 3.0}}
    generations: 30
    popsize: 24
    seed: 91
  - name: verify1
    kind: verify
    top: 16
    seconds: 60
    modes: [both, none, "off", contact]
    calibrate: true
    speed: [1.3, 1.5]
    pitch: 0.3
    first: true
  - name: finalize
    kind: finalize
    out: runs/pipeline_fit/tuned.yaml
    set: {nervous.phase_reset.mode: both}

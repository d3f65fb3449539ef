# Session 14: the default's resetting gait moved away from the edge of its reset-phase window. Run by
#   python -m optimize.pipeline configs/pipeline_window.yaml --out runs/pipeline_window --workers 2
# then cp runs/pipeline_window/tuned.yaml configs/tuned.yaml. It is the tenth link of configs/pipeline_paper.yaml.
# Why: the session-13 default (tuned_fit) walks in mode both only while its reset phases stay within -0.013 ..
# +0.0006 rad of their calibrated values (cpgwalk reset-window; README, Known limitations): 0.0006 rad (0.1 ms of
# the pattern) later and it speeds up step by step and falls. That edge is what stopped optimize.fit and CMA-ES
# (their steps fell in mode both). objective.phase_offsets walks every candidate again with both reset phases
# shifted by each offset, so that a gait that exists only in a narrow window costs more (our choice).
# 1. win1: 40 CMA-ES generations of the ankle stage's objective as start1 of pipeline_fit (kinematics weight 100,
#    joints 1/2/3, walking from the initial state in modes both and none with calibrated resets), plus a walk with
#    the phases shifted by +0.004 rad; verify1: the first of its 16 best that walks 60 s at 0.1 ms in all four
#    modes with calibrated resets, 1.3-1.5 m/s, |pitch| <= 0.3 rad.
# 2. win2: the same from verify1's gait with shifts of -0.02 and +0.02 rad, seed 92; verify2 as verify1.
# Push robustness stays out of the objective; the shifted walks are walks of mode both only (mode none has no
# reset phases), which may favour the reset modes in the later comparison (README says so).
# Options, generations and seeds are our choices (README: tuning pipeline, step 14).
stages:
  - name: win1
    kind: tune
    base: configs/tuned_fit.yaml
    tune_config: configs/tune_ankle.yaml
    tune_set: {objective.resets_on_s: 0.0, cma.sigma0: 0.01, objective.terms.heel.weight: 20.0,
               objective.terms.heel.tol: 0.02, objective.terms.speed.weight: 60.0,
               objective.terms.effort.weight: 20.0, objective.terms.kinematics.weight: 100.0,
               objective.kinematics_joints: {hip: 1.0, knee: 2.0, ankle: 3.0}, objective.phase_offsets: [0.004]}
    generations: 40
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
  - name: win2
    kind: tune
    tune_config: configs/tune_ankle.yaml
    tune_set: {objective.resets_on_s: 0.0, cma.sigma0: 0.01, objective.terms.heel.weight: 20.0,
               objective.terms.heel.tol: 0.02, objective.terms.speed.weight: 60.0,
               objective.terms.effort.weight: 20.0, objective.terms.kinematics.weight: 100.0,
               objective.kinematics_joints: {hip: 1.0, knee: 2.0, ankle: 3.0},
               objective.phase_offsets: [-0.02, 0.02]}
    generations: 40
    popsize: 24
    seed: 92
  - name: verify2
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
    out: runs/pipeline_window/tuned.yaml
    set: {nervous.phase_reset.mode: both}

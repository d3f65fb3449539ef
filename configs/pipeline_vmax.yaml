# The default configs/tuned.yaml of session 12 (since session 13 configs/tuned_vmax.yaml): tuned_cocontraction (the default of session 11, from
# configs/pipeline_cocontraction.yaml) on the body preset body/winter_h0918_vmax20.yaml (SO's and GC's
# v_max 20 l_opt/s instead of 10, so that Winter's push-off is within reach; the preset's header says why), re-tuned
# for Winter's kinematics. Run by
#   python -m optimize.pipeline configs/pipeline_vmax.yaml --out runs/pipeline_vmax --workers 2
# then cp runs/pipeline_vmax/tuned.yaml configs/tuned.yaml (as it was then; it is now tuned_vmax.yaml).
# 1. vmax12 ... vmax20: the start falls after 3.5 s when SO's and GC's v_max is doubled at once (cpgwalk simulate
#    tuned_cocontraction --set body=body/winter_h0918_vmax20.yaml; with all nine muscles doubled, 0 of 960 CMA-ES
#    candidates walked, docs/tuning/cocontraction_probes), so v_max rises in five steps of 2 l_opt/s, each a
#    short CMA-ES re-tune (8 generations) from the step before with the heel pipeline's `speed` stage settings; the
#    last step loads the preset itself (the same numbers as the two keys, and its labels).
# 2. settle: 30 more generations at v_max 20.
# 3. kinematics: the kinematics term at weight 100 (knee and ankle counted twice), heel off, speed 40, effort 20,
#    wider CMA (sigma 0.05); then verify_kinematics: the first of its 6 best that walks 20 s at 0.1 ms in modes
#    both and none with calibrated resets, 1.0-1.6 m/s, |pitch| <= 0.4 rad (a start for the next stage).
# 4. ankle: the ankle counted three times, the heel term back at 20, speed 60; 200 generations; verify_ankle as
#    verify_kinematics.
# 5. lower: the co-contraction homotopy (optimize.cocontraction), speed box 1.30-1.5 m/s, with its 60 s check at
#    0.1 ms in all four modes.
# Weights, step sizes, generations and seeds are our choices (README: tuning pipeline, step 12).
stages:
  - name: vmax12
    kind: tune
    base: configs/tuned_cocontraction.yaml
    tune_config: configs/tune_ankle.yaml
    set: {body.muscles.SO.v_max_lopt_per_s: 12.0, body.muscles.GC.v_max_lopt_per_s: 12.0}
    tune_set: {objective.resets_on_s: 0.0, cma.sigma0: 0.03, objective.terms.heel.weight: 40.0, objective.terms.heel.tol: 0.02, objective.terms.speed.weight: 80.0, objective.terms.effort.weight: 100.0}
    generations: 8
    popsize: 24
    seed: 60
  - name: vmax14
    kind: tune
    tune_config: configs/tune_ankle.yaml
    set: {body.muscles.SO.v_max_lopt_per_s: 14.0, body.muscles.GC.v_max_lopt_per_s: 14.0}
    tune_set: {objective.resets_on_s: 0.0, cma.sigma0: 0.03, objective.terms.heel.weight: 40.0, objective.terms.heel.tol: 0.02, objective.terms.speed.weight: 80.0, objective.terms.effort.weight: 100.0}
    generations: 8
    popsize: 24
    seed: 61
  - name: vmax16
    kind: tune
    tune_config: configs/tune_ankle.yaml
    set: {body.muscles.SO.v_max_lopt_per_s: 16.0, body.muscles.GC.v_max_lopt_per_s: 16.0}
    tune_set: {objective.resets_on_s: 0.0, cma.sigma0: 0.03, objective.terms.heel.weight: 40.0, objective.terms.heel.tol: 0.02, objective.terms.speed.weight: 80.0, objective.terms.effort.weight: 100.0}
    generations: 8
    popsize: 24
    seed: 62
  - name: vmax18
    kind: tune
    tune_config: configs/tune_ankle.yaml
    set: {body.muscles.SO.v_max_lopt_per_s: 18.0, body.muscles.GC.v_max_lopt_per_s: 18.0}
    tune_set: {objective.resets_on_s: 0.0, cma.sigma0: 0.03, objective.terms.heel.weight: 40.0, objective.terms.heel.tol: 0.02, objective.terms.speed.weight: 80.0, objective.terms.effort.weight: 100.0}
    generations: 8
    popsize: 24
    seed: 63
  - name: vmax20
    kind: tune
    tune_config: configs/tune_ankle.yaml
    set: {body: body/winter_h0918_vmax20.yaml}
    tune_set: {objective.resets_on_s: 0.0, cma.sigma0: 0.03, objective.terms.heel.weight: 40.0, objective.terms.heel.tol: 0.02, objective.terms.speed.weight: 80.0, objective.terms.effort.weight: 100.0}
    generations: 8
    popsize: 24
    seed: 64
  - name: settle
    kind: tune
    tune_config: configs/tune_ankle.yaml
    tune_set: {objective.resets_on_s: 0.0, cma.sigma0: 0.03, objective.terms.heel.weight: 40.0, objective.terms.heel.tol: 0.02, objective.terms.speed.weight: 80.0, objective.terms.effort.weight: 100.0}
    generations: 30
    popsize: 24
    seed: 66
  - name: kinematics
    kind: tune
    tune_config: configs/tune_ankle.yaml
    tune_set: {objective.resets_on_s: 0.0, cma.sigma0: 0.05, objective.terms.heel.weight: 0.0,
               objective.terms.speed.weight: 40.0, objective.terms.effort.weight: 20.0,
               objective.terms.kinematics.weight: 100.0, objective.kinematics_joints: {hip: 1.0, knee: 2.0, ankle: 2.0}}
    generations: 40
    popsize: 24
    seed: 71
  - name: verify_kinematics
    kind: verify
    first: true
    top: 6
    seconds: 20
    modes: [both, none]
    calibrate: true
    speed: [1.0, 1.6]
    pitch: 0.4
  - name: ankle
    kind: tune
    tune_config: configs/tune_ankle.yaml
    tune_set: {objective.resets_on_s: 0.0, cma.sigma0: 0.03, objective.terms.heel.weight: 20.0,
               objective.terms.heel.tol: 0.02, objective.terms.speed.weight: 60.0, objective.terms.effort.weight: 20.0,
               objective.terms.kinematics.weight: 100.0, objective.kinematics_joints: {hip: 1.0, knee: 2.0, ankle: 3.0}}
    generations: 200
    popsize: 24
    seed: 73
  - name: verify_ankle
    kind: verify
    first: true
    top: 6
    seconds: 20
    modes: [both, none]
    calibrate: true
    speed: [1.0, 1.6]
    pitch: 0.4
  - name: lower
    kind: cocontraction
    speed: [1.30, 1.5]
    rms_slack: 0.01
  - name: finalize
    kind: finalize
    out: runs/pipeline_vmax/tuned.yaml
    set: {nervous.phase_reset.mode: both, name: tuned}

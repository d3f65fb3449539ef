# Resets-from-the-start pipeline (issue 14, session 8): configs/tuned_ankle.yaml walks with neutral resets only
# when they are switched on after 8 s of reset-free walking; with resets from t = 0 it falls after 3.35 s. Here
# CMA-ES re-tunes it with calibrated resets (App. A.2, in every evaluation) on from t = 0 in mode both, walking
# also required in mode none (configs/tune_ankle.yaml, objective.resets_on_s = 0), then raises the speed. Run by
#   python -m optimize.pipeline configs/pipeline_resets.yaml --out runs/pipeline_resets --workers 2
# Stage wall times on 2 cores are in the shipped config's header (configs/tuned_resets.yaml).
stages:
  - name: resets0               # resets from t = 0; the small step (sigma 0.015) stays in tuned_ankle's basin
    kind: tune
    base: configs/tuned_ankle.yaml
    set: {nervous.phase_reset.mode: both}
    tune_config: configs/tune_ankle.yaml
    tune_set: {objective.resets_on_s: 0.0, cma.sigma0: 0.015}
    generations: 40
    popsize: 24
    seed: 41
  - name: verify0               # 60 s at 0.1 ms in every mode, resets calibrated and on from t = 0
    kind: verify
    first: true                 # stop at the first candidate that passes (optimize.verify --first: the same
                                #  candidate is written as by the full table, which ends there)
    top: 12
    seconds: 60
    modes: [both, none, 'off', contact]
    calibrate: true
    speed: [1.0, 1.6]
    pitch: 0.3                  # its candidates walk with |trunk pitch| up to 0.22-0.26 rad
  - name: speed                 # the same, with the speed term (target 1.4 m/s) and effort weighted more
    kind: tune
    tune_config: configs/tune_ankle.yaml
    tune_set: {objective.resets_on_s: 0.0, cma.sigma0: 0.015, objective.terms.speed.weight: 40.0,
               objective.terms.effort.weight: 20.0}
    generations: 40
    popsize: 24
    seed: 42
  - name: verify_speed
    kind: verify
    first: true                 # stop at the first candidate that passes (optimize.verify --first: the same
                                #  candidate is written as by the full table, which ends there)
    top: 12
    seconds: 60
    modes: [both, none, 'off', contact]
    calibrate: true
    speed: [1.0, 1.6]
    pitch: 0.3
  - name: finalize
    kind: finalize
    out: runs/pipeline_resets/tuned_resets.yaml
    set: {nervous.phase_reset.mode: both}

# Heel-strike pipeline (issue 14, session 9): every gait of ours walked on its forefoot (heel 73-77 mm above the
# ground in mid-stance for configs/tuned_resets.yaml, cpgwalk.measures.heel_midstance). Here CMA-ES re-tunes
# tuned_resets with its calibrated resets on from t = 0 in mode both (walking also required in mode none) and
# the objective term `heel` on. Run by
#   python -m optimize.pipeline configs/pipeline_heel.yaml --out runs/pipeline_heel --workers 2
# Stage wall times on 2 cores are in the shipped config's header. The term weights, tolerances, sigmas and seeds are
# our choices (README: tuning pipeline), not the paper's.
stages:
  - name: heel                  # the heel term at weight 40 (tol 20 mm), speed 40, effort 20; sigma 0.03
    kind: tune
    base: configs/tuned_resets.yaml
    tune_config: configs/tune_ankle.yaml
    tune_set: {objective.resets_on_s: 0.0, cma.sigma0: 0.03, objective.terms.heel.weight: 40.0,
               objective.terms.heel.tol: 0.02, objective.terms.speed.weight: 40.0,
               objective.terms.effort.weight: 20.0}
    generations: 40
    popsize: 24
    seed: 44
  - name: verify_heel           # 60 s at 0.1 ms in every mode, resets calibrated and on from t = 0
    kind: verify
    first: true                 # stop at the first candidate that passes (optimize.verify --first: the same
                                #  candidate is written as by the full table, which ends there)
    top: 12
    seconds: 60
    modes: [both, none, 'off', contact]
    calibrate: true
    speed: [1.0, 1.6]
    pitch: 0.3
  - name: speed                 # the speed term at weight 80 (target 1.4 m/s) and effort at 100: the speed rises
    kind: tune                  # to 1.30-1.35 m/s; the effort does not move (5.0 at weight 100 as at 20)
    tune_config: configs/tune_ankle.yaml
    tune_set: {objective.resets_on_s: 0.0, cma.sigma0: 0.03, objective.terms.heel.weight: 40.0,
               objective.terms.heel.tol: 0.02, objective.terms.speed.weight: 80.0,
               objective.terms.effort.weight: 100.0}
    generations: 40
    popsize: 24
    seed: 45
  - name: verify_speed          # as verify_heel, and the issue's speed bound (1.3-1.5 m/s) in every mode
    kind: verify
    first: true                 # stop at the first candidate that passes (optimize.verify --first: the same
                                #  candidate is written as by the full table, which ends there)
    top: 12
    seconds: 60
    modes: [both, none, 'off', contact]
    calibrate: true
    speed: [1.3, 1.5]
    pitch: 0.3
  - name: finalize
    kind: finalize
    out: runs/pipeline_heel/tuned.yaml
    set: {nervous.phase_reset.mode: both}
    note:
      - 'the chain from configs/paper.yaml: tuned_nonneutral (26.4 min), tuned_stiff (pipeline_neutral, 21.8 min), tuned_knee (pipeline_human, 21.3 min), tuned_ankle (pipeline_ankle, 38.9 min), tuned_resets (pipeline_resets, 11.5 min), then this pipeline'

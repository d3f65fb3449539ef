# Tuning pipeline of the neutral-reset gait (issues 14, 15), run by
#   python -m optimize.pipeline configs/pipeline_neutral.yaml --out runs/pipeline_neutral --workers 2
# It starts from configs/tuned_nonneutral.yaml (the stiff gait, itself from configs/paper.yaml by the 8 stages in
# its header) and ends with configs/tuned_stiff.yaml (the shipped default configs/tuned.yaml up to session 8).
stages:
  - name: human                 # Winter kinematics + effort, resets neutral (calibrated) in mode both
    kind: tune
    base: configs/tuned_nonneutral.yaml
    set: {nervous.posture.K_com_SO: 0.0, nervous.phase_reset.mode: both}   # start inside the paper's sign of K_com_SO
    tune_config: configs/tune_gait_human.yaml
    generations: 33
    popsize: 24
    seed: 1
  - name: neutral               # walking in every reset mode with calibrated (neutral) resets
    kind: tune
    set: {nervous.phase_reset.mode: both}
    tune_config: configs/tune_gait_neutral.yaml
    generations: 80
    popsize: 24
    seed: 1
  - name: verify                # 60 s at 0.1 ms in every mode, phases calibrated at 0.1 ms, jumps <= 0.05 rad
    kind: verify
    first: true                 # stop at the first candidate that passes (optimize.verify --first: the same
                                #  candidate is written as by the full table, which ends there)
    top: 12
    seconds: 60
    modes: [both, none, 'off', contact]
    calibrate: true
  - name: finalize
    kind: finalize
    out: configs/tuned_stiff.yaml
    set: {nervous.phase_reset.mode: both}
    note:
      - "the first stage starts from configs/tuned_nonneutral.yaml, made from configs/paper.yaml by the 8 stages in its header (26.4 min of tuning)"
      - "reset phases: App. A.2 calibration of the verified candidate at 0.1 ms (optimize.verify --calibrate); every mode walks 60 s with them, mean |phase jump| <= 0.05 rad" 

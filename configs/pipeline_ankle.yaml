# Ankle pipeline (issue 14): the harness homotopy of configs/pipeline_human.yaml run again from
# configs/tuned_knee.yaml, against its toe-walking. Run by
#   python -m optimize.pipeline configs/pipeline_ankle.yaml --out runs/pipeline_ankle --workers 2
# Start: tuned_knee with SO's and GC's late-swing pulse (pulse 5, which plantarflexes the foot before heel
# contact) cut and TA's swing pulse lowered from 1.31 to 0.6; without help that start falls within 1 s, in the
# harness at 50 % it walks with the ankle dorsiflexed at contact. The kinematics term counts the ankle twice
# (objective.kinematics_joints, our choice); the harness is lowered 50 -> 20 % -> 20 % weaning -> off.
# NEGATIVE RESULT (issue 14, session 6; README "Against tuned_knee's toe-walking"). Stage wall times on 2 cores:
# harness50 198 s, harness20 42 s, wean 186 s, wean2 162 s, alone 5 s, alone_none 177 s. The reset-free stage
# alone_none reaches ankle RMS 0.21 rad, but a stage 'unassisted' (calibrated resets from t = 0, mode both)
# found no walking candidate in 13 generations (312 evaluations). Session 7: the stage 'regular' (phase_spread
# term, 338 s) makes the foot-event phases repeat (circular std 0.28 -> 0.010 / 0.015 rad at 0.1 ms), but
# 'unassisted' from it again found no walker (0 of 1440 in 60 generations, 404 s): the jumps of its
# resets grow step by step (an unstable reset map; README). That stage is replaced by 'resets_late'.
stages:
  - name: harness50
    kind: tune
    base: configs/tuned_knee.yaml
    set: {nervous.phase_reset.mode: none,
          nervous.weights.SO: [0.1455, 1.1242, 0.333, 0.0, 0.0], nervous.weights.GC: [0.883, 0.708, 0.576, 0.0057, 0.0],
          nervous.weights.TA: [0.0003, 0.372, 0.414, 0.6, 0.29],
          nervous.tracking.support.damping_x_N_s_m: 150.0, nervous.tracking.support.speed_m_s: 1.4,
          nervous.tracking.support.stiffness_y_N_m: 5000.0, nervous.tracking.support.damping_y_N_s_m: 500.0,
          nervous.tracking.support.height_m: 0.92, nervous.tracking.support.stiffness_pitch_N_m_rad: 150.0,
          nervous.tracking.support.damping_pitch_N_m_s_rad: 15.0}
    tune_config: configs/tune_harness_fine.yaml
    tune_set: {objective.kinematics_joints.ankle: 2.0}
    generations: 30
    popsize: 24
    seed: 31
  - name: harness20
    kind: tune
    set: {nervous.tracking.support.damping_x_N_s_m: 60.0, nervous.tracking.support.stiffness_y_N_m: 2000.0,
          nervous.tracking.support.damping_y_N_s_m: 200.0, nervous.tracking.support.stiffness_pitch_N_m_rad: 60.0,
          nervous.tracking.support.damping_pitch_N_m_s_rad: 6.0}
    tune_config: configs/tune_harness_fine.yaml
    tune_set: {objective.kinematics_joints.ankle: 2.0}
    generations: 30
    popsize: 24
    seed: 32
  - name: wean
    kind: tune
    tune_config: configs/tune_harness_wean.yaml
    tune_set: {objective.kinematics_joints.ankle: 2.0}
    generations: 30
    popsize: 24
    seed: 33
  - name: wean2                 # the first 30 weaning generations gave 4 of 720 candidates that walk 10 s alone,
    kind: tune                  #  all in the last three; 30 more
    tune_config: configs/tune_harness_wean.yaml
    tune_set: {objective.kinematics_joints.ankle: 2.0}
    generations: 30
    popsize: 24
    seed: 35
  - name: alone                 # the weaning candidates that walked the whole 10 s without the harness, checked
    kind: verify                #  for 12 s without it (from wean2's best.yaml, which falls alone, the last stage
    top: 12                     #  had 0 of 432 candidates walking)
    first: true                 # stop at the first candidate that passes (optimize.verify --first: the same
                                #  candidate is written as by the full table, which ends there)
    seconds: 12
    modes: [none]
    unassisted: true
    speed: [0.9, 1.6]           # a start for the next stage, not a result: slower and more pitched than the
    pitch: 0.4                  #  shipped box allows (the candidates walk with |pitch| 0.34-0.39 rad)
  - name: alone_none
    kind: tune
    set: {nervous.phase_reset.mode: none, nervous.tracking.support.damping_x_N_s_m: 0.0,
          nervous.tracking.support.stiffness_y_N_m: 0.0, nervous.tracking.support.damping_y_N_s_m: 0.0,
          nervous.tracking.support.stiffness_pitch_N_m_rad: 0.0, nervous.tracking.support.damping_pitch_N_m_s_rad: 0.0}
    tune_config: configs/tune_ankle_none.yaml
    generations: 50
    popsize: 24
    seed: 36
  - name: regular               # the reset-free gait again, now also scored on how repeatable the oscillator
    kind: tune                  #  phase is at foot-off / foot-contact + tau (objective.terms.phase_spread): the
    set: {nervous.phase_reset.mode: none}  # alone_none best scatters its foot-off phases (circular std 0.28 rad
    tune_config: configs/tune_ankle_none.yaml  #  vs tuned_knee's 0.13), so no fixed reset phase is neutral
    tune_set: {objective.terms.phase_spread.weight: 10.0, objective.terms.phase_spread.tol: 0.05}
    generations: 60
    popsize: 24
    seed: 37
  - name: resets_late           # resets on, calibrated in every evaluation (App. A.2), but switched on only
    kind: tune                  #  after 8 s of reset-free walking (objective.resets_on_s, the robustness
    set: {nervous.phase_reset.mode: both, nervous.posture.K_com_SO: 0.3}  # protocol's resets_on_s); K_com_SO
    tune_config: configs/tune_ankle.yaml  #  starts at 0.3 (regular's 0.0015 gives growing jumps)
    tune_set: {objective.resets_on_s: 8.0, objective.seconds: 20.0, objective.transient_s: 9.0}
    generations: 40
    popsize: 24
    seed: 38
  - name: verify
    kind: verify
    first: true                 # stop at the first candidate that passes (optimize.verify --first: the same
                                #  candidate is written as by the full table, which ends there)
    top: 12
    seconds: 60
    modes: [both, none, 'off', contact]
    calibrate: true
    resets_on: 8.0
    speed: [1.0, 1.6]
    pitch: 0.3                  # its candidates walk with |trunk pitch| up to 0.25-0.35 rad
  - name: finalize
    kind: finalize
    out: runs/pipeline_ankle/tuned_ankle.yaml
    set: {nervous.phase_reset.mode: both}

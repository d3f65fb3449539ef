# Human-like gait pipeline (issue 14): the paper's Sect. 2.4 step 2 with a body-weight-support scaffold lowered
# to zero while CMA-ES re-tunes weights, pulses and posture gains against Winter's kinematics. Run by
#   python -m optimize.pipeline configs/pipeline_human.yaml --out runs/pipeline_human --workers 2
# It starts from configs/tuned_stiff.yaml (the neutral stiff-kneed gait) with RF's late-swing pulses cut (the knee
# then flexes to about -0.9 rad and the gait falls after 4 s without help); the harness
# (nervous.tracking.support: a hip lift below 0.92 m, a horizontal damper towards 1.4 m/s and a trunk-pitch
# spring-damper) carries what the pattern cannot yet, and its gains are halved stage by stage to 0.
stages:
  - name: harness1
    kind: tune
    base: configs/tuned_stiff.yaml
    set: {nervous.phase_reset.mode: none, nervous.weights.RF: [0.015046, 0.047519, 1.269227, 0.176289, 0.064262],
          nervous.tracking.support.damping_x_N_s_m: 300.0, nervous.tracking.support.speed_m_s: 1.4,
          nervous.tracking.support.stiffness_y_N_m: 10000.0, nervous.tracking.support.damping_y_N_s_m: 1000.0,
          nervous.tracking.support.height_m: 0.92, nervous.tracking.support.stiffness_pitch_N_m_rad: 300.0,
          nervous.tracking.support.damping_pitch_N_m_s_rad: 30.0}
    tune_config: configs/tune_harness.yaml
    generations: 40
    popsize: 24
    seed: 1
  - name: harness2
    kind: tune
    set: {nervous.tracking.support.damping_x_N_s_m: 150.0, nervous.tracking.support.stiffness_y_N_m: 5000.0,
          nervous.tracking.support.damping_y_N_s_m: 500.0, nervous.tracking.support.stiffness_pitch_N_m_rad: 150.0,
          nervous.tracking.support.damping_pitch_N_m_s_rad: 15.0}
    tune_config: configs/tune_harness_fine.yaml
    generations: 30
    popsize: 24
    seed: 2
  - name: harness3
    kind: tune
    set: {nervous.tracking.support.damping_x_N_s_m: 60.0, nervous.tracking.support.stiffness_y_N_m: 2000.0,
          nervous.tracking.support.damping_y_N_s_m: 200.0, nervous.tracking.support.stiffness_pitch_N_m_rad: 60.0,
          nervous.tracking.support.damping_pitch_N_m_s_rad: 6.0}
    tune_config: configs/tune_harness_fine.yaml
    generations: 30
    popsize: 24
    seed: 3
  - name: wean1                 # harness at 20 %; the walk without it counts half (lower harness levels
                                #  with it, 10 % and 5 %, did not improve in 30 generations: most samples fell)
    kind: tune
    set: {nervous.tracking.support.damping_x_N_s_m: 60, nervous.tracking.support.stiffness_y_N_m: 2000,
          nervous.tracking.support.damping_y_N_s_m: 200, nervous.tracking.support.stiffness_pitch_N_m_rad: 60,
          nervous.tracking.support.damping_pitch_N_m_s_rad: 6}
    tune_config: configs/tune_harness_wean.yaml
    generations: 30
    popsize: 24
    seed: 11
  - name: unassisted
    kind: tune
    set: {nervous.phase_reset.mode: both, nervous.tracking.support.damping_x_N_s_m: 0.0,
          nervous.tracking.support.stiffness_y_N_m: 0.0, nervous.tracking.support.damping_y_N_s_m: 0.0,
          nervous.tracking.support.stiffness_pitch_N_m_rad: 0.0, nervous.tracking.support.damping_pitch_N_m_s_rad: 0.0}
    tune_config: configs/tune_unassisted.yaml
    generations: 60
    popsize: 24
    seed: 4
  - name: verify
    kind: verify
    first: true                 # stop at the first candidate that passes (optimize.verify --first: the same
                                #  candidate is written as by the full table, which ends there)
    top: 12
    seconds: 60
    modes: [both, none, 'off', contact]
    calibrate: true
    speed: [1.0, 1.6]             # the tuned speed is about 1.1 m/s (the goal of 1.3-1.5 is not reached)
  - name: finalize
    kind: finalize
    out: configs/tuned_knee.yaml
    set: {nervous.phase_reset.mode: both}

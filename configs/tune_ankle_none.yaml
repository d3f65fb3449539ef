# Ankle stage of the human-like gait pipeline (issue 14), reset-free: as tune_ankle.yaml but the candidate walks
# in mode none only (the weaned patterns fall within 2.3 s with calibrated resets, so a stage that requires
# mode both finds no walker); the next stage (tune_ankle.yaml) adds the resets back.
space:
  include: [K_phi, pulses, weights45, posture]
  exclude: []
  defaults:
    K_phi:       {lo: 0.5, hi: 8.0, scale: linear}     # rad/s; paper 1.7 (both)
    pulse_start: {delta: 0.6, scale: linear}           # rad around the start config's phi_i^Start
    pulse_width: {lo: 0.2, hi: 2.5, scale: linear}     # rad; paper 0.70-1.07
    weight:      {lo: 0.0, hi: 2.0, scale: linear}     # w_mi >= 0 (eq. 6)
    reset_phase: {delta: 0.8, scale: linear}           # not tuned here: calibrated in every evaluation
    theta_ref:   {lo: -0.2, hi: 0.2, scale: linear}    # rad; paper -0.012
    v_ref:       {lo: 1.0, hi: 2.0, scale: linear}     # m/s; paper 1.4
    K_trunk:     {lo: -5.0, hi: 5.0, scale: linear}
    D_trunk:     {lo: -1.5, hi: 1.5, scale: linear}
    K_com:       {lo: -2.0, hi: 2.0, scale: linear}
  bounds:                 # the paper's signs of the posture gains (App. A.3): IL -, GM +, TA -, SO +
    posture.K_trunk_IL: {lo: -5.0, hi: 0.0}
    posture.K_trunk_GM: {lo: 0.0, hi: 5.0}
    posture.D_trunk_IL: {lo: -1.5, hi: 0.0}
    posture.D_trunk_GM: {lo: 0.0, hi: 1.5}
    posture.K_com_TA:   {lo: -2.0, hi: 0.0}
    posture.K_com_SO:   {lo: 0.0, hi: 2.0}
    weights45: {step: 0.025}
    pulses: {step: 0.05}
    posture: {step: 0.05}
    K_phi: {step: 0.15}

objective:
  seconds: 12.0
  transient_s: 2.0
  fallen_terms: measured
  terms:
    survive:    {weight: 100.0, cap: 1.0}
    fall:       {weight: 10.0, cap: 1.0}
    progress:   {weight: 60.0, target: 1.4, cap: 1.0}
    speed:      {weight: 15.0, target: 1.4, tol: 0.1, cap: 25.0}
    cycle:      {weight: 8.0, target: 1.0, tol: 0.05, cap: 25.0}
    pitch:      {weight: 10.0, target: 0.0, tol: 0.1, cap: 25.0}
    effort:     {weight: 8.0, target: 2.0, tol: 1.0, cap: 25.0}      # mean sum_m a_m^2 above 2.0, linear
    kinematics: {weight: 25.0, target: 0.0, tol: 0.1, cap: 25.0}     # (mean RMS vs Winter / 0.1 rad)^2
    reset_neutrality: {weight: 0.0, target: 0.0, tol: 0.05, cap: 25.0}
    assist:     {weight: 0.0, target: 0.0, tol: 0.05, cap: 25.0}    # (mean harness load / 0.05 body weights)^2
    robustness: {weight: 0.0, cap: 1.0}
  kinematics_joints: {hip: 1.0, knee: 1.0, ankle: 2.0}
  also_mode: ""
  calibrate_resets: false
  calibrated_modes: []
  push_seconds: 0.0
  pushes: {}

cma:
  sigma0: 0.025
  options:
    tolflatfitness: 10

run:
  generations: 40
  popsize: 24
  seed: 1
  dt_s: 2.5e-4
  retries: 2
  plot_every: 10
  stop_on_cma_termination: false

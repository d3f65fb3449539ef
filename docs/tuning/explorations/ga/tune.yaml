space:
  include:
  - K_phi
  - pulses
  - weights45
  - posture
  exclude: []
  defaults:
    K_phi:
      lo: 0.5
      hi: 8.0
      scale: linear
    pulse_start:
      delta: 0.6
      scale: linear
    pulse_width:
      lo: 0.2
      hi: 2.5
      scale: linear
    weight:
      lo: 0.0
      hi: 2.0
      scale: linear
    reset_phase:
      delta: 0.8
      scale: linear
    theta_ref:
      lo: -0.2
      hi: 0.2
      scale: linear
    v_ref:
      lo: 1.0
      hi: 2.0
      scale: linear
    K_trunk:
      lo: -5.0
      hi: 5.0
      scale: linear
    D_trunk:
      lo: -1.5
      hi: 1.5
      scale: linear
    K_com:
      lo: -2.0
      hi: 2.0
      scale: linear
  bounds:
    posture.K_trunk_IL:
      lo: -5.0
      hi: 0.0
      scale: ''
    posture.K_trunk_GM:
      lo: 0.0
      hi: 5.0
      scale: ''
    posture.D_trunk_IL:
      lo: -1.5
      hi: 0.0
      scale: ''
    posture.D_trunk_GM:
      lo: 0.0
      hi: 1.5
      scale: ''
    posture.K_com_TA:
      lo: -2.0
      hi: 0.0
      scale: ''
    posture.K_com_SO:
      lo: 0.0
      hi: 2.0
      scale: ''
    weights45:
      scale: ''
      step: 0.05
    pulses:
      scale: ''
      step: 0.1
    posture:
      scale: ''
      step: 0.1
    K_phi:
      scale: ''
      step: 0.3
objective:
  seconds: 12.0
  transient_s: 2.0
  min_swing_s: 0.1
  fallen_terms: measured
  terms:
    survive:
      weight: 60.0
      target: 0.0
      tol: 1.0
      cap: 1.0
    fall:
      weight: 10.0
      target: 0.0
      tol: 1.0
      cap: 1.0
    progress:
      weight: 60.0
      target: 1.4
      tol: 1.0
      cap: 1.0
    speed:
      weight: 8.0
      target: 1.4
      tol: 0.1
      cap: 25.0
    cycle:
      weight: 8.0
      target: 1.0
      tol: 0.05
      cap: 25.0
    pitch:
      weight: 10.0
      target: 0.0
      tol: 0.1
      cap: 25.0
    effort:
      weight: 6.0
      target: 2.0
      tol: 1.0
      cap: 25.0
    robustness:
      weight: 0.0
      target: 0.0
      tol: 1.0
      cap: 1.0
    kinematics:
      weight: 25.0
      target: 0.0
      tol: 0.1
      cap: 25.0
    reset_neutrality:
      weight: 0.0
      target: 0.0
      tol: 0.05
      cap: 25.0
  also_mode: ''
  calibrate_resets: false
  push_seconds: 0.0
  pushes: {}
cma:
  sigma0: 0.08
  options:
    tolflatfitness: 10
run:
  generations: 200
  popsize: 32
  seed: 1
  dt_s: 0.00025
  retries: 2
  plot_every: 10
  stop_on_cma_termination: true

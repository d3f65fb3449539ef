space:
  include:
  - K_phi
  - pulses
  - weights45
  - posture
  exclude: []
  defaults:
    K_phi:
      lo: 0.0
      hi: 8.0
      scale: linear
    pulse_start:
      delta: 0.5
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
      lo: 0.8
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
    weights45:
      step: 0.1
    weights12:
      step: 0.4
objective:
  seconds: 10.0
  transient_s: 2.0
  fallen_terms: measured
  terms:
    survive:
      weight: 30.0
      cap: 1.0
    fall:
      weight: 0.0
      cap: 1.0
    progress:
      weight: 150.0
      target: 1.4
      cap: 1.0
    speed:
      weight: 2.0
      target: 1.4
      tol: 0.2
      cap: 25.0
    cycle:
      weight: 2.0
      target: 1.0
      tol: 0.1
      cap: 25.0
    pitch:
      weight: 2.0
      target: 0.0
      tol: 0.1
      cap: 25.0
    effort:
      weight: 5.0
      target: 2.0
      tol: 1.0
      cap: 25.0
    robustness:
      weight: 0.0
      cap: 1.0
    kinematics:
      weight: 25.0
      target: 0.0
      tol: 0.1
      cap: 25.0
  push_seconds: 0.0
  pushes:
    forward_small:
      force_N: 100.0
      start_s: 4.0
      duration_s: 0.1
    backward_small:
      force_N: -100.0
      start_s: 4.0
      duration_s: 0.1
  kinematics_joints:
    hip: 1.0
    knee: 1.0
    ankle: 1.0
cma:
  sigma0: 0.1
  options:
    tolflatfitness: 10
run:
  generations: 100
  popsize: 0
  seed: 1
  dt_s: 0.0005
  retries: 2
  plot_every: 10
  stop_on_cma_termination: false

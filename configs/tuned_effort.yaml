# Produced by optimize.cocontraction from configs/tuned.yaml, in these stages (README: tuning pipeline):
# runs/pipeline_effort/lower: co-contraction homotopy, 42 kept steps, 535 s wall, shipped step step_042.yaml
#   command: python -m optimize.cocontraction configs/tuned.yaml --out runs/pipeline_effort/lower --write runs/pipeline_effort/lower.yaml --workers 2 --modes both none off contact --speed 1.3 1.5 --rms-slack 0.01
# total tuning wall time: 535 s (8.9 min) on this 2-core machine
# then: python -m optimize.finalize runs/pipeline_effort/lower --out runs/pipeline_effort/tuned_effort.yaml --config runs/pipeline_effort/lower.yaml --set nervous.phase_reset.mode=both --set name=tuned_effort --note 'pipeline stage lower (cocontraction): 536 s wall' --note 'pipeline: python -m optimize.pipeline configs/pipeline_effort.yaml --out runs/pipeline_effort; 8.9 min before this stage'
# pipeline stage lower (cocontraction): 536 s wall
# pipeline: python -m optimize.pipeline configs/pipeline_effort.yaml --out runs/pipeline_effort; 8.9 min before this stage
# then copied to configs/tuned_effort.yaml, and integrator.fast_dt_s set to 0.1 ms (the default's is 0.25 ms), the
# choice of its own fidelity study (python bench/fidelity.py --json docs/fidelity/fidelity_tuned.json --config
# configs/tuned.yaml --workers 2 --work runs/fidelity_tuned_s15, 175 s, run while this gait was briefly shipped as
# configs/tuned.yaml; now docs/fidelity/fidelity_effort.json): at 0.25 ms its gait measures are within 0.93 % of
# 0.1 ms but only 89.0 % of the Fig. 7 cells agree (gate 97 %), at 0.2 ms 87.5 %; so no step coarser than the
# reference passes, and --fast runs at 0.1 ms for this gait. Not the default (README: tuned_effort).
name: tuned_effort
body: body/winter_h0918_vmax20.yaml
nervous:
  omega_rad_s: 6.283185307179586
  K_phi: 3.8829826408973336
  pulses:
    start_rad:
    - 6.0376652844546115
    - 2.226567055735842
    - 1.7675369083589212
    - 3.1728700724221723
    - 5.120718651884088
    width_rad:
    - 1.0444427336994222
    - 0.20525980170093966
    - 1.2473066387501919
    - 1.5070412444594135
    - 2.441285450018853
  weights:
    IL:
    - 0.012464849203996497
    - 0.531513009171895
    - 0.5560851000260785
    - 1.046720969319837
    - 0.19185525519147753
    GM:
    - 0.8174608538241711
    - 0.3862656807802843
    - 0.7030292285145371
    - 0.03611254489244042
    - 1.0921765177888045
    VA:
    - 0.5133174580274238
    - 0.6247974342588964
    - 0.30194629799853157
    - 4.744801060102326e-05
    - 0.4528049099082473
    BFS:
    - 0.03857300385856203
    - 0.12192068590861078
    - 0.3442793189671351
    - 0.44659293154007046
    - 0.07959738453170195
    TA:
    - 0.09123088921686952
    - 0.11923748349159516
    - 0.4734787163913652
    - 0.638390124630779
    - 0.06969672499103982
    SO:
    - 0.466695759996548
    - 0.9778402729529159
    - 0.5908406639455521
    - 0.05255324327322644
    - 0.11627574469718506
    RF:
    - 0.2841336888366016
    - 0.618551324418158
    - 0.8841960330650805
    - 0.21180963200035063
    - 0.6284438596733888
    BFL:
    - 0.15808689457273473
    - 0.0028622504101043804
    - 0.0002619528554091269
    - 0.0427284203548387
    - 0.5739808544348398
    GC:
    - 0.7227754153665269
    - 0.3527937091729772
    - 0.6482715665839581
    - 0.011441534050412646
    - 0.0005742830680742548
  phase_reset:
    mode: both
    phi_off_rad: 3.9456628546814914
    phi_contact_rad: 0.5208192509115044
    tau_tactile_s: 0.05
    min_swing_s: 0.1
    min_stance_s: 0.1
  posture:
    theta_trunk_ref_rad: -0.19982833277726716
    v_com_ref_m_s: 1.9685331336519103
    K_trunk_IL: -4.008687521772767
    K_trunk_GM: 2.2362041451901895
    D_trunk_IL: -0.7356107351721118
    D_trunk_GM: 0.5527365285830106
    K_com_TA: -0.6225666242614214
    K_com_SO: 0.008471320906708171
    delay_s: 0.08
    trunk_enabled: true
    com_enabled: true
  tracking:
    kp_per_m: 0.0
    kd_s_per_m: 0.0
    stance: trunk
    reference: appendixA
    support:
      damping_x_N_s_m: 0.0
      speed_m_s: 1.4
      stiffness_y_N_m: 0.0
      damping_y_N_s_m: 0.0
      height_m: 0.92
      stiffness_pitch_N_m_rad: 0.0
      damping_pitch_N_m_s_rad: 0.0
integrator:
  method: rk4
  dt_s: 0.0001
  record_dt_s: 0.001
  fast_dt_s: 0.0001                   # bench/fidelity.py choice.per_config (docs/fidelity/fidelity_effort.json)
scenario:
  duration_s: 10.0
  initial_state: winter_heel_contact
  initial_speed_m_s: 1.4
  initial_trunk_pitch_rad: -0.012
  ground:
    slope_start_m: 1000000000.0
    slope_deg: 0.0
  push:
    force_N: 0.0
    start_s: 0.0
    duration_s: 0.0
  mass:
    delta_kg: 0.0
    time_s: 1000000000.0
  fall:
    hip_height_m: 0.6
    pitch_rad: 0.8

# Produced by optimize.cocontraction from configs/tuned.yaml, in these stages (README: tuning pipeline):
# runs/pipeline_window_effort/lower: co-contraction homotopy, 38 kept steps, 437 s wall, shipped step step_034.yaml
#   command: python -m optimize.cocontraction configs/tuned.yaml --out runs/pipeline_window_effort/lower --write runs/pipeline_window_effort/lower.yaml --workers 2 --modes both none off contact --speed 1.3 1.5 --rms-slack 0.01 --phase-offsets -0.02 0.015
# total tuning wall time: 437 s (7.3 min) on this 2-core machine
# then: python -m optimize.finalize runs/pipeline_window_effort/lower --out runs/pipeline_window_effort/tuned_window_effort.yaml --config runs/pipeline_window_effort/lower.yaml --set nervous.phase_reset.mode=both --set name=tuned_window_effort --note 'pipeline stage lower (cocontraction): 437 s wall' --note 'pipeline: python -m optimize.pipeline configs/pipeline_window_effort.yaml --out runs/pipeline_window_effort; 7.3 min before this stage'
# pipeline stage lower (cocontraction): 437 s wall
# pipeline: python -m optimize.pipeline configs/pipeline_window_effort.yaml --out runs/pipeline_window_effort; 7.3 min before this stage
# then copied to configs/tuned_window_effort.yaml, and integrator.fast_dt_s set to 0.1 ms (the default's is 0.25 ms),
# the choice of its own fidelity study (python bench/fidelity.py --json docs/fidelity/fidelity_window_effort.json
# --config configs/tuned_window_effort.yaml --workers 2 --work runs/s16/fidelity_we, 165 s): at 0.25 ms its gait
# measures are within 2.01 % of 0.1 ms (gate 1 %) and 86.5 % of the Fig. 7 cells agree (gate 97 %), at 0.2 ms
# 94.0 %; so no step coarser than the reference passes, and --fast runs at 0.1 ms for this gait. Not the default:
# configs/pipeline_window_effort.yaml's rule, set before the run, asks for a 0.25 ms fast step (README).
name: tuned_window_effort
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
    - 0.013120893898943681
    - 0.5249860772773838
    - 0.5815747330441499
    - 1.0829465659771127
    - 0.20195290020155532
    GM:
    - 0.8174608538241711
    - 0.3862656807802843
    - 0.7030292285145371
    - 0.03611254489244042
    - 1.0921765177888045
    VA:
    - 0.5556221298611439
    - 0.5541407699666485
    - 0.30870975684795987
    - 0.0002108800471156589
    - 0.4135746406299332
    BFS:
    - 0.03383596829698423
    - 0.10694797009527263
    - 0.3019994026027501
    - 0.4251729009005368
    - 0.0698222671330719
    TA:
    - 0.15365202394420133
    - 0.20082102482794975
    - 0.45066161845589464
    - 0.7192028801711382
    - 0.054465682562897993
    SO:
    - 0.4049695549898157
    - 0.9846064110816739
    - 0.6126523836540714
    - 0.08218202651780267
    - 0.1331244301150234
    RF:
    - 0.25598539476281
    - 0.5566961919763421
    - 0.8461281214298081
    - 0.20607374482088855
    - 0.5655994737060499
    BFL:
    - 0.15808689457273473
    - 0.0028622504101043804
    - 0.0002619528554091269
    - 0.0427284203548387
    - 0.5739808544348398
    GC:
    - 0.7350863417656314
    - 0.372393359682587
    - 0.6576881745766329
    - 0.010135207826732957
    - 0.0006061876829672689
  phase_reset:
    mode: both
    phi_off_rad: 3.930887453801307
    phi_contact_rad: 0.5208780970061045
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
  fast_dt_s: 0.0001                   # bench/fidelity.py choice.per_config (docs/fidelity/fidelity_window_effort.json)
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

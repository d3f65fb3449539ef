# The default's knee freed by a compass search (session 19; not the default); it limps without resets.
# Produced by optimize.fit from runs/s19/tuned_steady.yaml, in these stages (README: tuning pipeline):
# runs/s19/compassB: compass-search fit to Winter's cycle, 8 accepted iterations, 1096 s wall, shipped iter_008.yaml
#   command: python -m optimize.fit runs/s19/tuned_steady.yaml --out runs/s19/compassB --write runs/s19/compassB.yaml --workers 2 --method compass --radius 0.05 --min-radius 0.005 --max-radius 0.05 --iterations 8 --moves 12 --check-seconds 20 --resets-on 0 --check-modes off contact both
# total tuning wall time: 1096 s (18.3 min) on this 2-core machine
# then: python -m optimize.finalize runs/s19/compassB --config runs/s19/compassB.yaml --out configs/tuned_compass.yaml --set scenario.initial_state=tuned_compass_start.npz --set nervous.phase_reset.mode=both --note 'session 19, not the default: the default (configs/tuned.yaml) with scenario.initial_state its own reset-free walk'"'"'s state at 6 s (tuned_compass_start.npz, beside this file; the start state of docs/gait/param_region.py), then the compass search of python -m optimize.fit --method compass (optimize/compass.py; README, tuning pipeline step 17); logs in docs/tuning/compass/' --note 'It walks 60 s in every mode from tuned_compass_start.npz; from Winter'"'"'s pose (winter_heel_contact) it falls in modes both and off. Without resets its legs differ (a limp); with resets they agree (README, Known limitations, session 19).'
# session 19, not the default: the default (configs/tuned.yaml) with scenario.initial_state its own reset-free walk's state at 6 s (tuned_compass_start.npz, beside this file; the start state of docs/gait/param_region.py), then the compass search of python -m optimize.fit --method compass (optimize/compass.py; README, tuning pipeline step 17); logs in docs/tuning/compass/
# It walks 60 s in every mode from tuned_compass_start.npz; from Winter's pose (winter_heel_contact) it falls in modes both and off. Without resets its legs differ (a limp); with resets they agree (README, Known limitations, session 19).
name: tuned_compass
body: body/winter_h0918_vmax20.yaml
nervous:
  omega_rad_s: 6.283185307179586
  K_phi: 3.8829826408973336
  pulses:
    start_rad:
    - 6.0376652844546115
    - 2.106567055735842
    - 1.7951758483589213
    - 3.1728700724221723
    - 5.106312651884088
    width_rad:
    - 1.0444427336994222
    - 0.2
    - 1.2473066387501919
    - 1.5070412444594135
    - 2.326285450018853
  weights:
    IL:
    - 0.0
    - 0.5116967198689285
    - 0.6527743875307876
    - 1.1979326307397407
    - 0.23569547184488562
    GM:
    - 0.8710785624778832
    - 0.3279952141609799
    - 0.7560511945750348
    - 0.009711327586883752
    - 1.1528450056294353
    VA:
    - 0.8286652228857646
    - 0.19826113118105237
    - 0.15199970702396992
    - 0.003551663951421624
    - 0.8968973374787474
    BFS:
    - 0.2266284917426627
    - 0.18531162243062183
    - 0.6618824823092918
    - 0.4968630253252254
    - 0.0
    TA:
    - 0.34694806899174424
    - 0.28345622523203834
    - 0.31455975780615836
    - 1.0590546203148161
    - 0.00046798801398573593
    SO:
    - 0.31794324895129267
    - 1.1988444611927818
    - 0.6211321216316155
    - 0.15822111812442455
    - 0.1502208987815178
    RF:
    - 0.34946762687971455
    - 0.7615282541313118
    - 0.9646922264856636
    - 0.22337711931347065
    - 0.7654719995763481
    BFL:
    - 0.2218763432599786
    - 0.0
    - 0.0
    - 0.058674627600164155
    - 0.6294065875793097
    GC:
    - 0.8111973540515643
    - 0.48260142836835573
    - 0.8217531793622744
    - 0.0
    - 0.0
  phase_reset:
    mode: both
    phi_off_rad: 3.904443253652567
    phi_contact_rad: 0.5210250535761831
    tau_tactile_s: 0.05
    min_swing_s: 0.1
    min_stance_s: 0.1
  posture:
    theta_trunk_ref_rad: -0.2
    v_com_ref_m_s: 1.9090331336519102
    K_trunk_IL: -3.8042752717727675
    K_trunk_GM: 2.3639716451901895
    D_trunk_IL: -0.8773607351721118
    D_trunk_GM: 0.6566865285830106
    K_com_TA: -0.5882666242614214
    K_com_SO: 0.0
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
  fast_dt_s: 0.00025
scenario:
  duration_s: 10.0
  initial_state: tuned_compass_start.npz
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

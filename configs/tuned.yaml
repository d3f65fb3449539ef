# Produced by cpgwalk tune (CMA-ES) from configs/tuned_fit.yaml, in these stages (README: tuning pipeline):
# runs/pipeline_window/win1: 64 parameters, popsize 24, seed 91, dt 0.00025 s; 40 generations, 960 evaluations, 330 s wall, best cost 643.9
#   command: cpgwalk tune configs/tuned_fit.yaml --tune-config configs/tune_ankle.yaml --out runs/pipeline_window/win1 --tune-set objective.resets_on_s=0.0 --tune-set cma.sigma0=0.01 --tune-set objective.terms.heel.weight=20.0 --tune-set objective.terms.heel.tol=0.02 --tune-set objective.terms.speed.weight=60.0 --tune-set objective.terms.effort.weight=20.0 --tune-set objective.terms.kinematics.weight=100.0 --tune-set objective.kinematics_joints={"hip": 1.0, "knee": 2.0, "ankle": 3.0} --tune-set objective.phase_offsets=[0.004] --workers 2 --generations 40 --popsize 24 --seed 91
# runs/pipeline_window/win2: 64 parameters, popsize 24, seed 92, dt 0.00025 s; 40 generations, 960 evaluations, 430 s wall, best cost 684.1
#   command: cpgwalk tune runs/pipeline_window/verify1.yaml --tune-config configs/tune_ankle.yaml --out runs/pipeline_window/win2 --tune-set objective.resets_on_s=0.0 --tune-set cma.sigma0=0.01 --tune-set objective.terms.heel.weight=20.0 --tune-set objective.terms.heel.tol=0.02 --tune-set objective.terms.speed.weight=60.0 --tune-set objective.terms.effort.weight=20.0 --tune-set objective.terms.kinematics.weight=100.0 --tune-set objective.kinematics_joints={"hip": 1.0, "knee": 2.0, "ankle": 3.0} --tune-set objective.phase_offsets=[-0.02, 0.02] --workers 2 --generations 40 --popsize 24 --seed 92
# total tuning wall time: 760 s (12.7 min) on this 2-core machine
# then: python -m optimize.finalize runs/pipeline_window/win1 runs/pipeline_window/win2 --out runs/pipeline_window/tuned.yaml --config runs/pipeline_window/verify2.yaml --set nervous.phase_reset.mode=both --note 'pipeline stage win1 (tune): 336 s wall' --note 'pipeline stage verify1 (verify): 33 s wall' --note 'pipeline stage win2 (tune): 437 s wall' --note 'pipeline stage verify2 (verify): 35 s wall' --note 'pipeline: python -m optimize.pipeline configs/pipeline_window.yaml --out runs/pipeline_window; 14.0 min before this stage'
# pipeline stage win1 (tune): 336 s wall
# pipeline stage verify1 (verify): 33 s wall
# pipeline stage win2 (tune): 437 s wall
# pipeline stage verify2 (verify): 35 s wall
# pipeline: python -m optimize.pipeline configs/pipeline_window.yaml --out runs/pipeline_window; 14.0 min before this stage
# then copied to configs/tuned.yaml; integrator.fast_dt_s stays 0.25 ms (inherited from tuned_fit), the choice of
# its own fidelity study (python bench/fidelity.py --json docs/fidelity/fidelity_tuned.json --config
# configs/tuned.yaml --workers 2 --work runs/fidelity_tuned_s14, 203 s): at 0.25 ms its gait measures are within
# 0.33 % of 0.1 ms and 100 % of the Fig. 7 cells agree; at 0.5 ms, 1.44 % (over the 1 % gate) and 99.5 %
name: tuned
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
    - 0.015328503430779522
    - 0.5116967198689285
    - 0.6527743875307876
    - 1.1979326307397407
    - 0.23569547184488562
    GM:
    - 0.8710785624778832
    - 0.42799521416097985
    - 0.7560511945750348
    - 0.009711327586883752
    - 1.1528450056294353
    VA:
    - 0.8286652228857646
    - 0.41526113118105235
    - 0.29199970702396993
    - 0.003551663951421624
    - 0.2968973374787475
    BFS:
    - 0.058628491742662735
    - 0.18531162243062183
    - 0.5232824823092919
    - 0.5311630253252254
    - 0.12098291900900479
    TA:
    - 0.34694806899174424
    - 0.4534562252320384
    - 0.36355975780615835
    - 0.9590546203148161
    - 0.00046798801398573593
    SO:
    - 0.31794324895129267
    - 1.1988444611927818
    - 0.5971221216316155
    - 0.15822111812442455
    - 0.1502208987815178
    RF:
    - 0.34946762687971455
    - 0.7615282541313118
    - 0.9646922264856636
    - 0.22337711931347065
    - 0.7737074295763482
    BFL:
    - 0.2218763432599786
    - 0.004017193558041236
    - 0.00036765313039877464
    - 0.058674627600164155
    - 0.6294065875793097
    GC:
    - 0.8111973540515643
    - 0.48260142836835573
    - 0.7217531793622745
    - 0.0009560978718520714
    - 0.0007855860853927768
  phase_reset:
    mode: both
    phi_off_rad: 3.9108584556727854
    phi_contact_rad: 0.4860296433842869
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
  fast_dt_s: 0.00025                  # bench/fidelity.py choice.per_config (docs/fidelity/fidelity_tuned.json)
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

# The gait shipped as configs/tuned.yaml until the neutral-reset gait replaced it (issues 14, 15): stiff-kneed,
# with reset phases that are not neutral (jumps of +0.13 / -0.33 rad); with resets at contact alone it falls.
# Produced by cpgwalk tune (CMA-ES) from configs/paper.yaml, in these stages (README: tuning pipeline):
# docs/tuning/tune_walk: 64 parameters, popsize 32, seed 1, dt 0.0005 s; 294 generations, 9408 evaluations, 244 s wall, best cost 12.11
#   command: cpgwalk tune configs/paper.yaml --out runs/tune_walk --tune-config configs/tune_walk.yaml --config-set nervous.phase_reset.mode=none --generations 400 --popsize 32 --seed 1 --workers 2
# docs/tuning/tune_walk2: 64 parameters, popsize 24, seed 2, dt 0.00025 s; 40 generations, 960 evaluations, 185 s wall, best cost 13.03
#   command: cpgwalk tune runs/tune_walk/best.yaml --out runs/tune_walk2 --tune-config configs/tune_walk_refine.yaml --generations 40 --popsize 24 --seed 2 --workers 2
# docs/tuning/tune_walk3: 64 parameters, popsize 24, seed 3, dt 0.00025 s; 40 generations, 960 evaluations, 166 s wall, best cost 42.75
#   command: cpgwalk tune runs/tune_walk2/best.yaml --out runs/tune_walk3 --tune-config configs/tune_walk_upright.yaml --generations 40 --popsize 24 --seed 3 --workers 2
# docs/tuning/tune_walk3b: 64 parameters, popsize 24, seed 4, dt 0.00025 s; 30 generations, 720 evaluations, 133 s wall, best cost 48.01
#   command: cpgwalk tune runs/tune_walk3/best.yaml --out runs/tune_walk3b --tune-config configs/tune_walk_upright.yaml --generations 30 --popsize 24 --seed 4 --workers 2
# docs/tuning/tune_walk3c: 64 parameters, popsize 24, seed 6, dt 0.00025 s; 20 generations, 480 evaluations, 165 s wall, best cost 36.91
#   command: cpgwalk tune runs/tune_walk3b/best.yaml --out runs/tune_walk3c --tune-config configs/tune_walk_long.yaml --generations 20 --popsize 24 --seed 6 --workers 2
# docs/tuning/tune_reset1: 33 parameters, popsize 24, seed 11, dt 0.00025 s; 80 generations, 1920 evaluations, 408 s wall, best cost 55.47
#   command: cpgwalk tune runs/calibrated.yaml --out runs/tune_reset1 --tune-config configs/tune_walk_reset.yaml --set nervous.phase_reset.mode=both --generations 80 --popsize 24 --seed 11 --workers 2
# docs/tuning/tune_reset2: 33 parameters, popsize 24, seed 12, dt 0.00025 s; 40 generations, 960 evaluations, 164 s wall, best cost 63.68
#   command: cpgwalk tune runs/tune_reset1/best.yaml --out runs/tune_reset2 --tune-config configs/tune_walk_reset2.yaml --set nervous.phase_reset.mode=both --generations 40 --popsize 24 --seed 12 --workers 2
# docs/tuning/tune_reset3: 11 parameters, popsize 16, seed 13, dt 0.00025 s; 30 generations, 480 evaluations, 116 s wall, best cost 80.31
#   command: cpgwalk tune runs/tune_reset2/best.yaml --out runs/tune_reset3 --tune-config configs/tune_walk_reset3.yaml --set nervous.phase_reset.mode=both --generations 30 --popsize 16 --seed 13 --workers 2
# total tuning wall time: 1582 s (26.4 min) on this 2-core machine
# then: python -m optimize.finalize docs/tuning/tune_walk docs/tuning/tune_walk2 docs/tuning/tune_walk3 docs/tuning/tune_walk3b docs/tuning/tune_walk3c docs/tuning/tune_reset1 docs/tuning/tune_reset2 docs/tuning/tune_reset3 --out configs/tuned.yaml --dt 0.0001 --config runs/verified3.yaml --set nervous.phase_reset.mode=both
# stages 1-3c tuned without reset; their folders' commands name runs/ (the logs are copied to docs/tuning/)
# before stage 5: cpgwalk calibrate-reset configs/tuned.yaml(stage 3c, finalized) --out runs/calibrated.yaml --mode both --seconds 20 (App. A.2; 6 s wall; docs/tuning/calibrated_stage5_start.yaml)
# stages 5, 5b, 5c (tune_reset*) tuned with resets at foot off and contact AND without reset (objective.also_mode)
# after 5c: python -m optimize.verify runs/tune_reset3 --top 16 --write runs/verified3.yaml (48 s wall; 60 s at dt 1e-4 in modes none and both; the lowest-cost passing candidate, evaluation 30/2)
# shipped with phase_reset.mode: both (the paper's model); walks 60 s with none and both, also with off; with contact alone it falls (3.7 s)
name: tuned_nonneutral
body:
  preset: winter_h0918
  source: 'SUBSTITUTE preset (body_params.md recommendation): segments c1, sole points c5 (gait2d scaled), muscles
    b1 + c3'
  gravity_m_s2: 9.81
  segments:
    source: 'SUBSTITUTE: Winter (2004) Table 4.1 / Fig. 4.1 fractions applied to M = 75 kg, H = 1.80 m (body_params.md
      c1); foot COM from csu-hmc/gait2d example_constants.yml (b5)'
    hat:
      mass_kg: 50.85
      inertia_kgm2: 3.3619
      com_x_m: 0.0
      com_y_m: 0.3245
    thigh:
      mass_kg: 7.5
      inertia_kgm2: 0.1522
      length_m: 0.441
      com_m: 0.191
    shank:
      mass_kg: 3.4875
      inertia_kgm2: 0.0624
      length_m: 0.4428
      com_m: 0.1917
    foot:
      mass_kg: 1.0875
      inertia_kgm2: 0.0184
      com_x_m: 0.0768
      com_y_m: -0.0351
  contact:
    source: 'Spring-damper coefficients: Aoi et al. 2010 Sect. 2.1. Sole points: SUBSTITUTE, gait2d heel/toe scaled
      to H = 1.80 m (body_params.md c5)'
    heel_m:
    - -0.06
    - -0.07
    heel_inner_m:
    - -0.02
    - -0.07
    toe_inner_m:
    - 0.11
    - -0.07
    toe_m:
    - 0.15
    - -0.07
    k_vertical_N_per_m: 25000.0
    c_vertical_Ns_per_m: 500.0
    k_horizontal_N_per_m: 5000.0
    c_horizontal_Ns_per_m: 100.0
    friction_mu: 1.0
  joints:
    source: Aoi et al. 2010 Sect. 2.1 (viscosity from Davy & Audu 1987); neutral angles Sect. 2.2. All values from
      the paper.
    viscosity_Nms_per_rad:
      hip: 1.09
      knee: 3.17
      ankle: 0.943
    neutral_rad:
      hip: 0.0
      knee: -0.52
      ankle: 0.0
    knee_range_rad:
    - -2.8
    - -0.1
    ankle_range_rad:
    - -1.0
    - 0.54
    knee_limit_stiffness_Nm_per_rad: 2000.0
    knee_limit_damping_Nms_per_rad: 300.0
    ankle_limit_stiffness_Nm_per_rad: 200.0
    ankle_limit_damping_Nms_per_rad: 30.0
  muscles:
    source: 'SUBSTITUTE: F_max and l_opt from SCONE H0918 (opensim-org/SCONE@f46029f, scenarios/Examples/data/H0918.hfd,
      body_params.md b1); constant moment arms and MTU lengths at neutral derived from H0918 geometry (c3). v_max
      = 10 l_opt/s: SUBSTITUTE, OpenSim gait10dof18musc convention (b2). c_PD and k_PE: UNKNOWN in every source
      (body_params.md ''Still missing''); cpgwalk default c_PD = 0.1 F_max / v_max [N s/m], k_PE = 0.01 F_max [N]
      (a project choice, documented in README; tune or override)'
    length_model: fibre
    passive_length_unit: m
    rho_rad_s: 30.0
    IL:
      f_max_N: 2342.0
      l_opt_m: 0.1
      l_mtu_neutral_m: 0.2646
      v_max_lopt_per_s: 10.0
      c_pd_Ns_per_m: 234.2
      k_pe_N: 23.42
      moment_arm_m:
      - 0.0356
      - 0.0
      - 0.0
    GM:
      f_max_N: 1944.0
      l_opt_m: 0.147
      l_mtu_neutral_m: 0.2095
      v_max_lopt_per_s: 10.0
      c_pd_Ns_per_m: 132.2
      k_pe_N: 19.44
      moment_arm_m:
      - -0.0557
      - 0.0
      - 0.0
    VA:
      f_max_N: 4530.0
      l_opt_m: 0.087
      l_mtu_neutral_m: 0.205
      v_max_lopt_per_s: 10.0
      c_pd_Ns_per_m: 520.7
      k_pe_N: 45.3
      moment_arm_m:
      - 0.0
      - 0.0467
      - 0.0
    BFS:
      f_max_N: 804.0
      l_opt_m: 0.173
      l_mtu_neutral_m: 0.2142
      v_max_lopt_per_s: 10.0
      c_pd_Ns_per_m: 46.5
      k_pe_N: 8.04
      moment_arm_m:
      - 0.0
      - -0.0328
      - 0.0
    TA:
      f_max_N: 1759.0
      l_opt_m: 0.098
      l_mtu_neutral_m: 0.3038
      v_max_lopt_per_s: 10.0
      c_pd_Ns_per_m: 179.5
      k_pe_N: 17.59
      moment_arm_m:
      - 0.0
      - 0.0
      - 0.046
    SO:
      f_max_N: 3549.0
      l_opt_m: 0.05
      l_mtu_neutral_m: 0.2914
      v_max_lopt_per_s: 10.0
      c_pd_Ns_per_m: 709.8
      k_pe_N: 35.49
      moment_arm_m:
      - 0.0
      - 0.0
      - -0.0464
    RF:
      f_max_N: 1169.0
      l_opt_m: 0.114
      l_mtu_neutral_m: 0.4294
      v_max_lopt_per_s: 10.0
      c_pd_Ns_per_m: 102.5
      k_pe_N: 11.69
      moment_arm_m:
      - 0.0417
      - 0.0471
      - 0.0
    BFL:
      f_max_N: 2594.0
      l_opt_m: 0.109
      l_mtu_neutral_m: 0.3879
      v_max_lopt_per_s: 10.0
      c_pd_Ns_per_m: 238.0
      k_pe_N: 25.94
      moment_arm_m:
      - -0.0569
      - -0.0341
      - 0.0
    GC:
      f_max_N: 2241.0
      l_opt_m: 0.06
      l_mtu_neutral_m: 0.4413
      v_max_lopt_per_s: 10.0
      c_pd_Ns_per_m: 373.5
      k_pe_N: 22.41
      moment_arm_m:
      - 0.0
      - -0.0222
      - -0.0479
nervous:
  omega_rad_s: 6.283185307179586
  K_phi: 3.0614389988167905
  pulses:
    start_rad:
    - 0.2816815310754364
    - 1.3065682872128601
    - 2.119231365039302
    - 3.2593913476753875
    - 5.0038303154483055
    width_rad:
    - 1.035302233871693
    - 0.37572371643881075
    - 1.1157573462923611
    - 2.1666089910744675
    - 1.95875738010987
  weights:
    IL:
    - 0.18062404012281483
    - 0.4775330805451686
    - 0.9056614066005837
    - 0.9084872954457001
    - 0.0004994711276513712
    GM:
    - 0.06622933679829127
    - 0.4419431882230599
    - 0.45709425269280995
    - 0.12586409310054394
    - 0.9693187606442327
    VA:
    - 1.5148549399480764
    - 0.7000380488607116
    - 0.05584213241892129
    - 0.2015323655344239
    - 0.02228117459092019
    BFS:
    - 0.20474080357078195
    - 0.037568066553439694
    - 1.5736342012294875
    - 0.17102791772690226
    - 0.9677114816240976
    TA:
    - 0.19035495055248353
    - 0.5756212342929361
    - 0.18730189793157065
    - 1.1816408514711483
    - 0.00550382991034291
    SO:
    - 0.43028957350271696
    - 1.2403673225401108
    - 0.28270554303704715
    - 0.015473093422902442
    - 0.6521599941702848
    RF:
    - 0.015045917464833984
    - 0.0475187327441767
    - 1.2692267816711233
    - 0.5876289814226112
    - 0.2142079517291305
    BFL:
    - 0.36335011092699465
    - 0.0384593971457248
    - 0.22243853585371892
    - 0.20193323705837984
    - 0.5851075325187516
    GC:
    - 0.7786864838340647
    - 0.656375914000018
    - 0.4680019033866584
    - 0.007301962938642153
    - 0.9337067922223342
  phase_reset:
    mode: both
    phi_off_rad: 3.5689777709861312
    phi_contact_rad: 0.29075360986241916
    tau_tactile_s: 0.05
    min_swing_s: 0.1
    min_stance_s: 0.1
  posture:
    theta_trunk_ref_rad: -0.14928891744284103
    v_com_ref_m_s: 1.5516542296092601
    K_trunk_IL: -4.9996536525882
    K_trunk_GM: 1.7381861303535011
    D_trunk_IL: -0.616384191328371
    D_trunk_GM: 0.41297650871947056
    K_com_TA: -1.3287538216118902
    K_com_SO: -0.2005752996405934
    delay_s: 0.08
    trunk_enabled: true
    com_enabled: true
integrator:
  method: rk4
  dt_s: 0.0001
  record_dt_s: 0.001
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

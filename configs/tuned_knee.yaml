# Produced by cpgwalk tune (CMA-ES) from configs/tuned.yaml, in these stages (README: tuning pipeline):
# runs/pipeline_human/harness1: 64 parameters, popsize 24, seed 1, dt 0.00025 s; 40 generations, 960 evaluations, 180 s wall, best cost 228.4
#   command: cpgwalk tune configs/tuned.yaml --out runs/pipeline_human/harness1 --tune-config configs/tune_gait_assist.yaml --set nervous.phase_reset.mode=none --set nervous.weights.RF=[0.015046, 0.047519, 1.269227, 0.176289, 0.064262] --set nervous.tracking.support.damping_x_N_s_m=300.0 --set nervous.tracking.support.speed_m_s=1.4 --set nervous.tracking.support.stiffness_y_N_m=10000.0 --set nervous.tracking.support.damping_y_N_s_m=1000.0 --set nervous.tracking.support.height_m=0.92 --set nervous.tracking.support.stiffness_pitch_N_m_rad=300.0 --set nervous.tracking.support.damping_pitch_N_m_s_rad=30.0 --generations 40 --popsize 24 --seed 1 --workers 2 --confirm-top 8
# runs/pipeline_human/harness2: 64 parameters, popsize 24, seed 2, dt 0.00025 s; 30 generations, 720 evaluations, 256 s wall, best cost 168.4
#   command: cpgwalk tune runs/pipeline_human/harness1/best.yaml --out runs/pipeline_human/harness2 --tune-config configs/tune_gait_assist_fine.yaml --set nervous.tracking.support.damping_x_N_s_m=150.0 --set nervous.tracking.support.stiffness_y_N_m=5000.0 --set nervous.tracking.support.damping_y_N_s_m=500.0 --set nervous.tracking.support.stiffness_pitch_N_m_rad=150.0 --set nervous.tracking.support.damping_pitch_N_m_s_rad=15.0 --generations 30 --popsize 24 --seed 2 --workers 2 --confirm-top 8
# runs/pipeline_human/harness3: 64 parameters, popsize 24, seed 3, dt 0.00025 s; 30 generations, 720 evaluations, 174 s wall, best cost 178.4
#   command: cpgwalk tune runs/pipeline_human/harness2/best.yaml --out runs/pipeline_human/harness3 --tune-config configs/tune_gait_assist_fine.yaml --set nervous.tracking.support.damping_x_N_s_m=60.0 --set nervous.tracking.support.stiffness_y_N_m=2000.0 --set nervous.tracking.support.damping_y_N_s_m=200.0 --set nervous.tracking.support.stiffness_pitch_N_m_rad=60.0 --set nervous.tracking.support.damping_pitch_N_m_s_rad=6.0 --generations 30 --popsize 24 --seed 3 --workers 2 --confirm-top 8
# runs/pipeline_human/wean1: 64 parameters, popsize 24, seed 11, dt 0.00025 s; 30 generations, 720 evaluations, 180 s wall, best cost 249.1
#   command: cpgwalk tune runs/pipeline_human/harness3/best.yaml --out runs/pipeline_human/wean1 --tune-config configs/tune_harness_wean.yaml --set nervous.tracking.support.damping_x_N_s_m=60 --set nervous.tracking.support.stiffness_y_N_m=2000 --set nervous.tracking.support.damping_y_N_s_m=200 --set nervous.tracking.support.stiffness_pitch_N_m_rad=60 --set nervous.tracking.support.damping_pitch_N_m_s_rad=6 --generations 30 --popsize 24 --seed 11 --workers 2 --confirm-top 8
# runs/pipeline_human/unassisted: 64 parameters, popsize 24, seed 4, dt 0.00025 s; 60 generations, 1440 evaluations, 518 s wall, best cost 288.6
#   command: cpgwalk tune runs/pipeline_human/wean1/best.yaml --out runs/pipeline_human/unassisted --tune-config configs/tune_unassisted.yaml --set nervous.phase_reset.mode=both --set nervous.tracking.support.damping_x_N_s_m=0.0 --set nervous.tracking.support.stiffness_y_N_m=0.0 --set nervous.tracking.support.damping_y_N_s_m=0.0 --set nervous.tracking.support.stiffness_pitch_N_m_rad=0.0 --set nervous.tracking.support.damping_pitch_N_m_s_rad=0.0 --generations 60 --popsize 24 --seed 4 --workers 2 --confirm-top 8
# total tuning wall time: 1307 s (21.8 min) on this 2-core machine
# then: python -m optimize.finalize runs/pipeline_human/harness1 runs/pipeline_human/harness2 runs/pipeline_human/harness3 runs/pipeline_human/wean1 runs/pipeline_human/unassisted --out configs/tuned_human.yaml --dt 0.0001 --config runs/pipeline_human/verify.yaml --set nervous.phase_reset.mode=both
# pipeline stage harness1 (tune): 186 s wall
# pipeline stage harness2 (tune): 263 s wall
# pipeline stage harness3 (tune): 182 s wall
# pipeline stage wean1 (tune): 186 s wall
# pipeline stage unassisted (tune): 528 s wall
# pipeline stage verify (verify): 332 s wall
# pipeline: python -m optimize.pipeline configs/pipeline_human.yaml --out runs/pipeline_human; 28.0 min before this stage
name: tuned_knee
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
  K_phi: 4.845138756872481
  pulses:
    start_rad:
    - 0.3282331258725435
    - 2.2153547112159657
    - 1.8607874188663036
    - 3.4498072176037464
    - 5.28077648752945
    width_rad:
    - 1.592037328143855
    - 0.2667984382622183
    - 1.5624730348774607
    - 1.5256598235584304
    - 1.9578894493729369
  weights:
    IL:
    - 0.030344222464745493
    - 0.6268223619397542
    - 0.7455655312146832
    - 1.2059334010189418
    - 0.519210386341604
    GM:
    - 0.46247173797678476
    - 0.3869360593814721
    - 0.6352387693872936
    - 0.032992657349640596
    - 1.1038151180619942
    VA:
    - 1.5571711361666332
    - 0.998524502400663
    - 0.1580915025693949
    - 0.11035751537902874
    - 0.41572159176507434
    BFS:
    - 0.3084231394954256
    - 0.46820942495082707
    - 1.5750700633894632
    - 0.222024451317748
    - 1.0838930697437728
    TA:
    - 0.0003087136851880358
    - 0.37204906461752363
    - 0.4144473245557202
    - 1.3077969659080728
    - 0.28954269953621703
    SO:
    - 0.14553502110808025
    - 1.1241881591205687
    - 0.3330340804833707
    - 3.548959320412247e-05
    - 1.142134280958179
    RF:
    - 0.18136404190897065
    - 0.3781462801029514
    - 1.228485576362263
    - 0.3859009869879358
    - 0.1859729856787991
    BFL:
    - 0.36409886001056696
    - 0.010419226502748655
    - 0.14947111900083324
    - 0.19505292048388617
    - 0.40797503101464605
    GC:
    - 0.8831234336432747
    - 0.7078185979787643
    - 0.5763434639778953
    - 0.005686265190679395
    - 1.0596294883286277
  phase_reset:
    mode: both
    phi_off_rad: 4.238959547981431
    phi_contact_rad: 0.7376431149496022
    tau_tactile_s: 0.05
    min_swing_s: 0.1
    min_stance_s: 0.1
  posture:
    theta_trunk_ref_rad: -0.19808626694045184
    v_com_ref_m_s: 1.4616835154383239
    K_trunk_IL: -4.303695776727794
    K_trunk_GM: 2.1874875108912053
    D_trunk_IL: -0.4319695934419987
    D_trunk_GM: 0.47131742430965795
    K_com_TA: -0.7933133574700906
    K_com_SO: 0.0050693759219794824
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

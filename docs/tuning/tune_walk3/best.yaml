# cpgwalk tune: best parameters of run runs/tune_walk3
# command: cpgwalk tune runs/tune_walk2/best.yaml --out runs/tune_walk3 --tune-config configs/tune_walk_upright.yaml --generations 40 --popsize 24 --seed 3 --workers 2
# generation 38, evaluation 2: cost 42.7538 (walking)
# terms: survive 0, fall 0, progress 0.05571, speed 0.1482, cycle 0.0001752, pitch 1.137, effort 1.033, robustness 0
# wall time: 156.3 s of tuning; written 2026-12-13T09:11:03+00:00
# run seed 3, popsize 24; tuned: K_phi, pulses.start_rad[0], pulses.start_rad[1], pulses.start_rad[2], pulses.start_rad[3], pulses.start_rad[4], pulses.width_rad[0], pulses.width_rad[1], pulses.width_rad[2], pulses.width_rad[3], pulses.width_rad[4], weights.IL[0], weights.IL[1], weights.IL[2], weights.IL[3], weights.IL[4], weights.GM[0], weights.GM[1], weights.GM[2], weights.GM[3], weights.GM[4], weights.VA[0], weights.VA[1], weights.VA[2], weights.VA[3], weights.VA[4], weights.BFS[0], weights.BFS[1], weights.BFS[2], weights.BFS[3], weights.BFS[4], weights.TA[0], weights.TA[1], weights.TA[2], weights.TA[3], weights.TA[4], weights.SO[0], weights.SO[1], weights.SO[2], weights.SO[3], weights.SO[4], weights.RF[0], weights.RF[1], weights.RF[2], weights.RF[3], weights.RF[4], weights.BFL[0], weights.BFL[1], weights.BFL[2], weights.BFL[3], weights.BFL[4], weights.GC[0], weights.GC[1], weights.GC[2], weights.GC[3], weights.GC[4], posture.theta_trunk_ref_rad, posture.v_com_ref_m_s, posture.K_trunk_IL, posture.K_trunk_GM, posture.D_trunk_IL, posture.D_trunk_GM, posture.K_com_TA, posture.K_com_SO
name: paper_tuned_tuned_tuned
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
  K_phi: 1.9775206991269505
  pulses:
    start_rad:
    - 0.1312729079189217
    - 1.3584032493372789
    - 1.9466095695352195
    - 3.1899696749470463
    - 4.875186056972408
    width_rad:
    - 0.7043447844363424
    - 0.2003477407288581
    - 0.9467908651955188
    - 2.226899386776502
    - 1.925847490577952
  weights:
    IL:
    - 0.1729744737489337
    - 0.43922649631927757
    - 1.0439908972388736
    - 0.9254889177961618
    - 0.001577542700796638
    GM:
    - 0.06748132187227156
    - 0.3815092462749556
    - 0.38935792329674646
    - 0.13482182381908145
    - 0.8703663875971824
    VA:
    - 1.4114232689397965
    - 0.6645333682531651
    - 0.026778595383775902
    - 0.3809372771932003
    - 0.004069870012203263
    BFS:
    - 0.140510494643205
    - 0.03709731540433527
    - 1.592816435145481
    - 0.22137188328491733
    - 1.1464193074965683
    TA:
    - 0.04340131199094561
    - 0.5076038957788248
    - 0.11071849865595665
    - 1.5124244344799467
    - 0.003240265297596666
    SO:
    - 0.36445237705417705
    - 1.1208010683789884
    - 0.27486188069550554
    - 0.0019884504225949574
    - 0.6403035139814413
    RF:
    - 0.03212033828262727
    - 0.061891564408199456
    - 1.2385370351694203
    - 0.4543779674740025
    - 0.23465944336460365
    BFL:
    - 0.3635314956111085
    - 0.06630276463119081
    - 0.2779223195114598
    - 0.12581845826968915
    - 0.8815974344567462
    GC:
    - 0.8226056911888423
    - 0.49158969635486155
    - 0.5186657524524378
    - 0.001379869328382678
    - 0.9187703425346485
  phase_reset:
    mode: none
    phi_off_rad: 3.55
    phi_contact_rad: 0.31
    tau_tactile_s: 0.05
  posture:
    theta_trunk_ref_rad: -0.16576503800729755
    v_com_ref_m_s: 1.4525371709935468
    K_trunk_IL: -4.918001406622367
    K_trunk_GM: 0.8569072553256714
    D_trunk_IL: -0.3235701909913442
    D_trunk_GM: 0.7165514389453325
    K_com_TA: -1.1264068984678761
    K_com_SO: 0.11038494268083143
    delay_s: 0.08
    trunk_enabled: true
    com_enabled: true
integrator:
  method: rk4
  dt_s: 0.00025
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

# cpgwalk calibrate-reset (paper App. A.2) of configs/tuned.yaml
# command: cpgwalk calibrate-reset configs/tuned.yaml --out /tmp/cal.yaml --seconds 20.0 --transient 3.0 --fall-margin 1.0 --min-events 2 --mode both
# walk without phase reset: walking, 20.00 s; events used from 3.00 to 20.00 s
#   phi_off     = 3.7115 rad  (circular mean of 34 events; circular std 0.1413 rad, max |dev| 0.5460 rad; right 3.6889, left 3.7342)
#   phi_contact = 0.0294 rad  (circular mean of 34 events; circular std 0.0936 rad, max |dev| 0.2117 rad; right 0.0337, left 0.0252)
# phase_reset.mode: both
name: tuned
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
  K_phi: 1.992359814430323
  pulses:
    start_rad:
    - 0.26652981515816904
    - 1.2918015481098473
    - 1.9945653271621255
    - 3.1800910218586145
    - 4.910049846243341
    width_rad:
    - 0.8381176591878177
    - 0.3807882417380617
    - 0.9754098357718259
    - 2.170750973632051
    - 2.0656933357299176
  weights:
    IL:
    - 0.18062404012281483
    - 0.4775330805451686
    - 0.9639598978020739
    - 0.9084872954457001
    - 0.0004994711276513712
    GM:
    - 0.06622933679829127
    - 0.4419431882230599
    - 0.45709425269280995
    - 0.12586409310054394
    - 0.8817413232964135
    VA:
    - 1.4069132797653132
    - 0.7000380488607116
    - 0.05584213241892129
    - 0.23628280214192562
    - 0.02228117459092019
    BFS:
    - 0.20474080357078195
    - 0.037568066553439694
    - 1.6678584224051498
    - 0.17102791772690226
    - 1.0545677489586807
    TA:
    - 0.1258785510241363
    - 0.5756212342929361
    - 0.18730189793157065
    - 1.2848749327039761
    - 0.00550382991034291
    SO:
    - 0.43028957350271696
    - 1.2083147876636322
    - 0.28270554303704715
    - 0.015473093422902442
    - 0.6521599941702848
    RF:
    - 0.015045917464833984
    - 0.0475187327441767
    - 1.2448179670397894
    - 0.5876289814226112
    - 0.2142079517291305
    BFL:
    - 0.36335011092699465
    - 0.0384593971457248
    - 0.22243853585371892
    - 0.20193323705837984
    - 0.6018378358338956
    GC:
    - 0.7786864838340647
    - 0.610379250960283
    - 0.4680019033866584
    - 0.007301962938642153
    - 0.9337067922223342
  phase_reset:
    mode: both
    phi_off_rad: 3.7115153790479547
    phi_contact_rad: 0.02944466093627091
    tau_tactile_s: 0.05
    min_swing_s: 0.1
    min_stance_s: 0.1
  posture:
    theta_trunk_ref_rad: -0.14703816857480997
    v_com_ref_m_s: 1.536571628903252
    K_trunk_IL: -4.925365194799535
    K_trunk_GM: 1.4222776319436168
    D_trunk_IL: -0.6036728460480858
    D_trunk_GM: 0.48314567252993834
    K_com_TA: -1.4664592185060576
    K_com_SO: 0.07690658504710646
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

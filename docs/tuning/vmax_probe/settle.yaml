# runs/pipeline_vmax/settle: evaluation 28/1 (tuning cost 1026.84), verified by python -m optimize.verify at dt = 0.0001 s for 20 s in modes both none
name: tuned_tuned_tuned_tuned_tuned_tuned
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
      v_max_lopt_per_s: 20.0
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
      v_max_lopt_per_s: 20.0
      c_pd_Ns_per_m: 373.5
      k_pe_N: 22.41
      moment_arm_m:
      - 0.0
      - -0.0222
      - -0.0479
nervous:
  omega_rad_s: 6.283185307179586
  K_phi: 4.030128859176735
  pulses:
    start_rad:
    - 5.596957499603327
    - 2.0800056449594124
    - 1.870192596451302
    - 3.220213964880761
    - 5.260699803447306
    width_rad:
    - 1.6384513830711813
    - 0.46603573988965763
    - 1.1035679063571564
    - 1.3910701861969494
    - 2.203123405553856
  weights:
    IL:
    - 0.0021574611219295275
    - 0.4340008730486539
    - 0.7352449779564209
    - 1.1444858587011932
    - 0.3596872782465996
    GM:
    - 0.82904140861961
    - 0.601528243701354
    - 0.7584183438796711
    - 0.008853806937117235
    - 0.8542704468498197
    VA:
    - 0.8967848092988486
    - 0.6677766714939776
    - 0.17528693835818543
    - 4.0994767731037036e-05
    - 0.3286187014354936
    BFS:
    - 0.18558838347934656
    - 0.26777251863532386
    - 0.6193564998099579
    - 0.3282631073937684
    - 0.3172136693474532
    TA:
    - 0.07118619187895897
    - 0.34119519963667616
    - 0.33288158327676065
    - 0.8611178179068819
    - 0.06312448078647263
    SO:
    - 0.4431981736121604
    - 1.2001893951388785
    - 0.4527514891539242
    - 1.5164824133912242e-06
    - 0.04741039562135505
    RF:
    - 0.1384043142984364
    - 0.5501137311362269
    - 1.079774182441025
    - 0.29355816623423475
    - 0.3616208837239201
    BFL:
    - 0.12124108452260852
    - 0.00813197017283535
    - 0.0210118490139047
    - 0.13285696323590077
    - 0.4993815352109867
    GC:
    - 0.9496717174158834
    - 0.5742007762885065
    - 0.7773515017161796
    - 0.00017120134736472564
    - 0.008057586359512767
  phase_reset:
    mode: both
    phi_off_rad: 3.91000571947093
    phi_contact_rad: 0.6164342507002091
    tau_tactile_s: 0.05
    min_swing_s: 0.1
    min_stance_s: 0.1
  posture:
    theta_trunk_ref_rad: -0.1795110026918497
    v_com_ref_m_s: 1.9973612590744327
    K_trunk_IL: -3.939331346321439
    K_trunk_GM: 1.9141127956300663
    D_trunk_IL: -0.8906760050613123
    D_trunk_GM: 0.3227942907058162
    K_com_TA: -0.4571206873100133
    K_com_SO: 0.0091348331253402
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
  fast_dt_s: 0.0005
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

# runs/kin100_vmax: evaluation 30/5 (tuning cost 938.269), verified by python -m optimize.verify at dt = 0.0001 s for 20 s in modes both none
name: tuned_tuned_tuned_tuned_tuned_tuned_tuned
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
  K_phi: 4.221924813368272
  pulses:
    start_rad:
    - 5.688838772032
    - 1.9858329619680593
    - 1.8917956761965389
    - 3.2697410222225107
    - 5.261281190390403
    width_rad:
    - 1.5597724931184416
    - 0.4738131124092812
    - 1.1360921371685002
    - 1.4223015151053977
    - 2.255035099447832
  weights:
    IL:
    - 0.002690065414591474
    - 0.49310639353322333
    - 0.6488371382994235
    - 1.1402128316202325
    - 0.42107829237995453
    GM:
    - 0.7404242382135982
    - 0.5743892420748428
    - 0.784297935804907
    - 0.0030500522192871736
    - 0.8833981281490132
    VA:
    - 0.8816729254270996
    - 0.6943098667954194
    - 0.22487057285675488
    - 0.005368185672065243
    - 0.28870643029768334
    BFS:
    - 0.22741304187390762
    - 0.2353772731618715
    - 0.5665397755921405
    - 0.3158610077701899
    - 0.2773556657278137
    TA:
    - 0.09127527082474478
    - 0.33577082368262934
    - 0.31147030734436326
    - 0.8461462576447394
    - 0.036481399946593066
    SO:
    - 0.4525144260471723
    - 1.1803606020727608
    - 0.514718494837337
    - 0.000489446557812276
    - 0.058521447279718294
    RF:
    - 0.12296805653593325
    - 0.5792325762289758
    - 1.105497224611701
    - 0.30307312889777077
    - 0.38432112365028565
    BFL:
    - 0.12188155696816591
    - 0.0005808826857892972
    - 0.0022657613161567855
    - 0.15845483146213585
    - 0.5107320703140195
    GC:
    - 0.929171776214735
    - 0.5326076198820353
    - 0.7562945626055978
    - 0.018631105435847495
    - 0.008589648411610059
  phase_reset:
    mode: both
    phi_off_rad: 3.9630637408972453
    phi_contact_rad: 0.6429362356059101
    tau_tactile_s: 0.05
    min_swing_s: 0.1
    min_stance_s: 0.1
  posture:
    theta_trunk_ref_rad: -0.1813790793827225
    v_com_ref_m_s: 1.9887004044703587
    K_trunk_IL: -4.009791285888423
    K_trunk_GM: 1.963999813964063
    D_trunk_IL: -0.9635911948759064
    D_trunk_GM: 0.421082238064427
    K_com_TA: -0.3342366177110081
    K_com_SO: 2.4465459758254986e-05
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

# Produced by cpgwalk tune (CMA-ES) from configs/paper.yaml, in these stages (README: tuning pipeline):
# runs/pipeline_neutral/human: 64 parameters, popsize 24, seed 1, dt 0.00025 s; 33 generations, 792 evaluations, 217 s wall, best cost 354
#   command: cpgwalk tune configs/tuned_nonneutral.yaml --out runs/pipeline_neutral/human --tune-config configs/tune_gait_human.yaml --set nervous.posture.K_com_SO=0.0 --set nervous.phase_reset.mode=both --generations 33 --popsize 24 --seed 1 --workers 2 --confirm-top 8
# runs/pipeline_neutral/neutral: 64 parameters, popsize 24, seed 1, dt 0.00025 s; 80 generations, 1920 evaluations, 898 s wall, best cost 244.9
#   command: cpgwalk tune runs/pipeline_neutral/human/best.yaml --out runs/pipeline_neutral/neutral --tune-config configs/tune_gait_neutral.yaml --set nervous.phase_reset.mode=both --generations 80 --popsize 24 --seed 1 --workers 2 --confirm-top 8
# total tuning wall time: 1115 s (18.6 min) on this 2-core machine
# then: python -m optimize.finalize runs/pipeline_neutral/human runs/pipeline_neutral/neutral --out configs/tuned.yaml --dt 0.0001 --config runs/pipeline_neutral/verify.yaml --set nervous.phase_reset.mode=both
# the first stage starts from configs/tuned_nonneutral.yaml, made from configs/paper.yaml by the 8 stages in its header (26.4 min of tuning)
# reset phases: App. A.2 calibration of the verified candidate at 0.1 ms (optimize.verify --calibrate); every mode walks 60 s with them, mean |phase jump| <= 0.05 rad
# pipeline stage human (tune): 227 s wall
# pipeline stage neutral (tune): 907 s wall
# pipeline stage verify (verify): 173 s wall
# pipeline: python -m optimize.pipeline configs/pipeline_neutral.yaml --out runs/pipeline_neutral; 21.8 min before this stage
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
  K_phi: 3.0021646374406217
  pulses:
    start_rad:
    - 0.19967530679253237
    - 1.1932152871637958
    - 2.2463772016095955
    - 2.9769922080105244
    - 5.139267829073702
    width_rad:
    - 1.1652543005367337
    - 0.20953685632902952
    - 0.9791816769537665
    - 2.208826342948188
    - 2.0494047931969437
  weights:
    IL:
    - 0.16674931125639136
    - 0.6508198149092282
    - 0.8963263069685351
    - 0.9861192814207872
    - 0.03808329187715129
    GM:
    - 0.07885636563049074
    - 0.36239957541886
    - 0.4946348071401679
    - 0.10027857779048917
    - 0.901639947318255
    VA:
    - 1.4217867430667717
    - 0.7000915991805724
    - 0.2037358207095135
    - 0.2525529877232112
    - 0.031539784470840604
    BFS:
    - 0.13943955819492257
    - 0.04545661755044728
    - 1.4338566589696158
    - 0.15243799581755918
    - 1.1067074203048584
    TA:
    - 0.270487253639529
    - 0.5715594541116193
    - 0.2784470537465951
    - 1.0711651819547465
    - 0.014532735578304656
    SO:
    - 0.31795735551784476
    - 1.2525652031104626
    - 0.4254926358880511
    - 2.232999883069336e-05
    - 0.7231009750533253
    RF:
    - 6.820577076379612e-05
    - 0.013716871164935883
    - 1.281020239388318
    - 0.5696694724236072
    - 0.23358339140932383
    BFL:
    - 0.306254997022141
    - 0.0132923448480144
    - 0.1929866403714412
    - 0.20787570880706452
    - 0.6589017181083693
    GC:
    - 0.682515411407978
    - 0.6850164990946149
    - 0.5569548789011038
    - 0.011343402420930473
    - 1.0473351672785578
  phase_reset:
    mode: both
    phi_off_rad: 3.864969194035681
    phi_contact_rad: 0.1237120220324977
    tau_tactile_s: 0.05
    min_swing_s: 0.1
    min_stance_s: 0.1
  posture:
    theta_trunk_ref_rad: -0.1842588817583228
    v_com_ref_m_s: 1.4636377170616737
    K_trunk_IL: -4.992285510850911
    K_trunk_GM: 1.6943508067976434
    D_trunk_IL: -0.6666150769123813
    D_trunk_GM: 0.33004520034244844
    K_com_TA: -1.095996177480132
    K_com_SO: 0.15809832315606842
    delay_s: 0.08
    trunk_enabled: true
    com_enabled: true
  tracking:
    kp_per_m: 0.0
    kd_s_per_m: 0.0
    stance: trunk
    reference: appendixA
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

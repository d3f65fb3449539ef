# Alternative body preset: gait2d (van den Bogert) segments for 75 kg / 1.8 m and Gerritsen et al. (1998) muscles.
# gait2d has no BFS: BFS is taken from SCONE H0918. Moment arms: H0918-derived constants (c3). All SUBSTITUTES.
preset: gait2d
source: "SUBSTITUTE preset: csu-hmc/gait2d@44bb269 data/example_constants.yml (body_params.md b5); BFS and all moment arms from H0918 (b1, c3)"
gravity_m_s2: 9.81
segments:
  source: "SUBSTITUTE: csu-hmc/gait2d example_constants.yml, Winter segments for 75 kg / 1.8 m (b5)"
  hat: {mass_kg: 50.85, inertia_kgm2: 3.1777, com_x_m: 0.0, com_y_m: 0.3155}
  thigh: {mass_kg: 7.5, inertia_kgm2: 0.1522, length_m: 0.441, com_m: 0.191}
  shank: {mass_kg: 3.4875, inertia_kgm2: 0.0624, length_m: 0.4428, com_m: 0.1917}
  foot: {mass_kg: 1.0875, inertia_kgm2: 0.0184, com_x_m: 0.0768, com_y_m: -0.0351}
contact:
  source: "Spring-damper coefficients: Aoi et al. 2010 Sect. 2.1. Sole points: SUBSTITUTE, gait2d heel (-0.06, -0.07) and toe (0.15, -0.07) relative to the ankle (b5, c5)"
  heel_m: [-0.06, -0.07]
  heel_inner_m: [-0.02, -0.07]        # 4.0 cm inside from the heel (paper Sect. 2.1)
  toe_inner_m: [0.11, -0.07]         # 4.0 cm inside from the toe (paper Sect. 2.1)
  toe_m: [0.15, -0.07]
  k_vertical_N_per_m: 2.5e4      # paper Sect. 2.1
  c_vertical_Ns_per_m: 5.0e2     # paper Sect. 2.1
  k_horizontal_N_per_m: 5.0e3    # paper Sect. 2.1
  c_horizontal_Ns_per_m: 1.0e2   # paper Sect. 2.1
  friction_mu: 1.0               # SUBSTITUTE: the paper states no friction limit; mu = 1.0 as gait2d (csu-hmc/gait2d example_constants.yml)
joints:
  source: "Aoi et al. 2010 Sect. 2.1 (viscosity from Davy & Audu 1987); neutral angles Sect. 2.2. All values from the paper."
  viscosity_Nms_per_rad: {hip: 1.09, knee: 3.17, ankle: 0.943}   # paper Sect. 2.1
  neutral_rad: {hip: 0.0, knee: -0.52, ankle: 0.0}                # paper Sect. 2.2 (muscles at optimal length)
  knee_range_rad: [-2.8, -0.1]                                    # paper Sect. 2.1
  ankle_range_rad: [-1.0, 0.54]                                   # paper Sect. 2.1
  knee_limit_stiffness_Nm_per_rad: 2.0e3                          # paper Sect. 2.1
  knee_limit_damping_Nms_per_rad: 3.0e2                           # paper Sect. 2.1
  ankle_limit_stiffness_Nm_per_rad: 2.0e2                         # paper Sect. 2.1
  ankle_limit_damping_Nms_per_rad: 30.0                           # paper Sect. 2.1
muscles:
  source: "SUBSTITUTE: F_max, l_opt from gait2d / Gerritsen 1998 (b5), l_mtu_neutral = l_opt + l_slack; BFS from SCONE H0918 (b1); moment arms from H0918 (c3). v_max = 10 l_opt/s: SUBSTITUTE, OpenSim convention (b2). c_PD and k_PE: UNKNOWN in every source (body_params.md 'Still missing'); cpgwalk default c_PD = 0.1 F_max / v_max [N s/m], k_PE = 0.01 F_max [N] (a project choice, documented in README; tune or override)"
  length_model: fibre          # project choice: L, Lbar are fibre lengths, rigid tendon (Lbar = l_opt); 'mtu' is the alternative
  passive_length_unit: m       # project choice: (L - Lbar) in eq. 1's exp(15 (L - Lbar)) is in metres; 'normalized' divides by Lbar
  rho_rad_s: 30.0              # paper eq. 2
  IL: {f_max_N: 821, l_opt_m: 0.102, l_mtu_neutral_m: 0.244, v_max_lopt_per_s: 10, c_pd_Ns_per_m: 80.5, k_pe_N: 8.21, moment_arm_m: [0.0356, 0, 0]}
  GM: {f_max_N: 1705, l_opt_m: 0.2, l_mtu_neutral_m: 0.357, v_max_lopt_per_s: 10, c_pd_Ns_per_m: 85.2, k_pe_N: 17.05, moment_arm_m: [-0.0557, 0, 0]}
  VA: {f_max_N: 7403, l_opt_m: 0.093, l_mtu_neutral_m: 0.316, v_max_lopt_per_s: 10, c_pd_Ns_per_m: 796.0, k_pe_N: 74.03, moment_arm_m: [0, 0.0467, 0]}
  BFS: {f_max_N: 804, l_opt_m: 0.173, l_mtu_neutral_m: 0.2142, v_max_lopt_per_s: 10, c_pd_Ns_per_m: 46.5, k_pe_N: 8.04, moment_arm_m: [0, -0.0328, 0]}
  TA: {f_max_N: 1528, l_opt_m: 0.082, l_mtu_neutral_m: 0.399, v_max_lopt_per_s: 10, c_pd_Ns_per_m: 186.3, k_pe_N: 15.28, moment_arm_m: [0, 0, 0.046]}
  SO: {f_max_N: 3883, l_opt_m: 0.055, l_mtu_neutral_m: 0.3, v_max_lopt_per_s: 10, c_pd_Ns_per_m: 706.0, k_pe_N: 38.83, moment_arm_m: [0, 0, -0.0464]}
  RF: {f_max_N: 663, l_opt_m: 0.081, l_mtu_neutral_m: 0.479, v_max_lopt_per_s: 10, c_pd_Ns_per_m: 81.9, k_pe_N: 6.63, moment_arm_m: [0.0417, 0.0471, 0]}
  BFL: {f_max_N: 1770, l_opt_m: 0.104, l_mtu_neutral_m: 0.438, v_max_lopt_per_s: 10, c_pd_Ns_per_m: 170.2, k_pe_N: 17.7, moment_arm_m: [-0.0569, -0.0341, 0]}
  GC: {f_max_N: 1639, l_opt_m: 0.055, l_mtu_neutral_m: 0.475, v_max_lopt_per_s: 10, c_pd_Ns_per_m: 298.0, k_pe_N: 16.39, moment_arm_m: [0, -0.0222, -0.0479]}

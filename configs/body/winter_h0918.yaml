# Default body preset: Winter segments for 75 kg / 1.80 m, SCONE H0918 muscle forces, constant moment arms
# derived from H0918 geometry at Aoi's neutral posture. EVERY value that is not from Aoi et al. (2010) is a
# SUBSTITUTE: Aoi's own tables (Aoi 2008; Ogihara & Yamazaki 2001) could not be obtained.
# Source document for all numbers: shared/reference/body/body_params.md (sections named below).
preset: winter_h0918
source: "SUBSTITUTE preset (body_params.md recommendation): segments c1, sole points c5 (gait2d scaled), muscles b1 + c3"
gravity_m_s2: 9.81
segments:
  source: "SUBSTITUTE: Winter (2004) Table 4.1 / Fig. 4.1 fractions applied to M = 75 kg, H = 1.80 m (body_params.md c1); foot COM from csu-hmc/gait2d example_constants.yml (b5)"
  hat: {mass_kg: 50.85, inertia_kgm2: 3.3619, com_x_m: 0.0, com_y_m: 0.3245}     # c1
  thigh: {mass_kg: 7.5, inertia_kgm2: 0.1522, length_m: 0.441, com_m: 0.191}     # c1 (= gait2d)
  shank: {mass_kg: 3.4875, inertia_kgm2: 0.0624, length_m: 0.4428, com_m: 0.1917} # c1 (= gait2d)
  foot: {mass_kg: 1.0875, inertia_kgm2: 0.0184, com_x_m: 0.0768, com_y_m: -0.0351}  # c1 mass/inertia, gait2d COM
contact:
  source: "Spring-damper coefficients: Aoi et al. 2010 Sect. 2.1. Sole points: SUBSTITUTE, gait2d heel/toe scaled to H = 1.80 m (body_params.md c5)"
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
  source: "SUBSTITUTE: F_max and l_opt from SCONE H0918 (opensim-org/SCONE@f46029f, scenarios/Examples/data/H0918.hfd, body_params.md b1); constant moment arms and MTU lengths at neutral derived from H0918 geometry (c3). v_max = 10 l_opt/s: SUBSTITUTE, OpenSim gait10dof18musc convention (b2). c_PD and k_PE: UNKNOWN in every source (body_params.md 'Still missing'); cpgwalk default c_PD = 0.1 F_max / v_max [N s/m], k_PE = 0.01 F_max [N] (a project choice, documented in README; tune or override)"
  length_model: fibre          # project choice: L, Lbar are fibre lengths, rigid tendon (Lbar = l_opt); 'mtu' is the alternative
  passive_length_unit: m       # project choice: (L - Lbar) in eq. 1's exp(15 (L - Lbar)) is in metres; 'normalized' divides by Lbar
  rho_rad_s: 30.0              # paper eq. 2
  IL: {f_max_N: 2342, l_opt_m: 0.1, l_mtu_neutral_m: 0.2646, v_max_lopt_per_s: 10, c_pd_Ns_per_m: 234.2, k_pe_N: 23.42, moment_arm_m: [0.0356, 0, 0]}
  GM: {f_max_N: 1944, l_opt_m: 0.147, l_mtu_neutral_m: 0.2095, v_max_lopt_per_s: 10, c_pd_Ns_per_m: 132.2, k_pe_N: 19.44, moment_arm_m: [-0.0557, 0, 0]}
  VA: {f_max_N: 4530, l_opt_m: 0.087, l_mtu_neutral_m: 0.205, v_max_lopt_per_s: 10, c_pd_Ns_per_m: 520.7, k_pe_N: 45.3, moment_arm_m: [0, 0.0467, 0]}
  BFS: {f_max_N: 804, l_opt_m: 0.173, l_mtu_neutral_m: 0.2142, v_max_lopt_per_s: 10, c_pd_Ns_per_m: 46.5, k_pe_N: 8.04, moment_arm_m: [0, -0.0328, 0]}
  TA: {f_max_N: 1759, l_opt_m: 0.098, l_mtu_neutral_m: 0.3038, v_max_lopt_per_s: 10, c_pd_Ns_per_m: 179.5, k_pe_N: 17.59, moment_arm_m: [0, 0, 0.046]}
  SO: {f_max_N: 3549, l_opt_m: 0.05, l_mtu_neutral_m: 0.2914, v_max_lopt_per_s: 10, c_pd_Ns_per_m: 709.8, k_pe_N: 35.49, moment_arm_m: [0, 0, -0.0464]}
  RF: {f_max_N: 1169, l_opt_m: 0.114, l_mtu_neutral_m: 0.4294, v_max_lopt_per_s: 10, c_pd_Ns_per_m: 102.5, k_pe_N: 11.69, moment_arm_m: [0.0417, 0.0471, 0]}
  BFL: {f_max_N: 2594, l_opt_m: 0.109, l_mtu_neutral_m: 0.3879, v_max_lopt_per_s: 10, c_pd_Ns_per_m: 238.0, k_pe_N: 25.94, moment_arm_m: [-0.0569, -0.0341, 0]}
  GC: {f_max_N: 2241, l_opt_m: 0.06, l_mtu_neutral_m: 0.4413, v_max_lopt_per_s: 10, c_pd_Ns_per_m: 373.5, k_pe_N: 22.41, moment_arm_m: [0, -0.0222, -0.0479]}

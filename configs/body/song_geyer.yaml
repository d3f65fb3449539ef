# Alternative body preset: Song & Geyer (2015) segments and muscles (nms_MechInit.m), levers evaluated at Aoi's
# neutral posture (body_params.md c4). All SUBSTITUTES, for sensitivity checks.
preset: song_geyer
source: "SUBSTITUTE preset: Song & Geyer 2015 nms_MechInit.m (fluitr/Gait_simulation@41f9c2e, Model/nms_MechInit.m), body_params.md b3 + c4"
gravity_m_s2: 9.81
segments:
  source: "SUBSTITUTE: Song & Geyer 2015 segments (body_params.md b3); foot COM height (ankle_height/2) is a project assumption"
  hat: {mass_kg: 53.5, inertia_kgm2: 2.5, com_x_m: 0.0, com_y_m: 0.35}
  thigh: {mass_kg: 8.5, inertia_kgm2: 0.15, length_m: 0.46, com_m: 0.18}
  shank: {mass_kg: 3.5, inertia_kgm2: 0.05, length_m: 0.46, com_m: 0.18}
  foot: {mass_kg: 1.25, inertia_kgm2: 0.005, com_x_m: 0.02, com_y_m: -0.04}
contact:
  source: "Spring-damper coefficients: Aoi et al. 2010 Sect. 2.1. Sole points: SUBSTITUTE, Song & Geyer foot: ball 0.16 m ahead of the ankle, heel 0.20 m behind the ball, ankle height 0.08 m (b3)"
  heel_m: [-0.04, -0.08]
  heel_inner_m: [0.0, -0.08]        # 4.0 cm inside from the heel (paper Sect. 2.1)
  toe_inner_m: [0.12, -0.08]         # 4.0 cm inside from the toe (paper Sect. 2.1)
  toe_m: [0.16, -0.08]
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
  source: "SUBSTITUTE: Song & Geyer 2015 F_max, l_opt, v_max, l_slack (b3); constant moment arms = Song levers at Aoi neutral (c4); l_mtu_neutral = l_opt + l_slack. v_max from Song & Geyer (12 l_opt/s, soleus 6). c_PD and k_PE: UNKNOWN in every source (body_params.md 'Still missing'); cpgwalk default c_PD = 0.1 F_max / v_max [N s/m], k_PE = 0.01 F_max [N] (a project choice, documented in README; tune or override)"
  length_model: fibre          # project choice: L, Lbar are fibre lengths, rigid tendon (Lbar = l_opt); 'mtu' is the alternative
  passive_length_unit: m       # project choice: (L - Lbar) in eq. 1's exp(15 (L - Lbar)) is in metres; 'normalized' divides by Lbar
  rho_rad_s: 30.0              # paper eq. 2
  IL: {f_max_N: 2000, l_opt_m: 0.11, l_mtu_neutral_m: 0.21000000000000002, v_max_lopt_per_s: 12, c_pd_Ns_per_m: 151.5, k_pe_N: 20.0, moment_arm_m: [0.08, 0, 0]}
  GM: {f_max_N: 1500, l_opt_m: 0.11, l_mtu_neutral_m: 0.24, v_max_lopt_per_s: 12, c_pd_Ns_per_m: 113.6, k_pe_N: 15.0, moment_arm_m: [-0.08, 0, 0]}
  VA: {f_max_N: 6000, l_opt_m: 0.08, l_mtu_neutral_m: 0.31, v_max_lopt_per_s: 12, c_pd_Ns_per_m: 625.0, k_pe_N: 60.0, moment_arm_m: [0, 0.0597, 0]}
  BFS: {f_max_N: 350, l_opt_m: 0.12, l_mtu_neutral_m: 0.22, v_max_lopt_per_s: 12, c_pd_Ns_per_m: 24.3, k_pe_N: 3.5, moment_arm_m: [0, -0.04, 0]}
  TA: {f_max_N: 800, l_opt_m: 0.06, l_mtu_neutral_m: 0.3, v_max_lopt_per_s: 12, c_pd_Ns_per_m: 111.1, k_pe_N: 8.0, moment_arm_m: [0, 0, 0.0397]}
  SO: {f_max_N: 4000, l_opt_m: 0.04, l_mtu_neutral_m: 0.3, v_max_lopt_per_s: 6, c_pd_Ns_per_m: 1666.7, k_pe_N: 40.0, moment_arm_m: [0, 0, -0.0593]}
  RF: {f_max_N: 1200, l_opt_m: 0.08, l_mtu_neutral_m: 0.43, v_max_lopt_per_s: 12, c_pd_Ns_per_m: 125.0, k_pe_N: 12.0, moment_arm_m: [0.08, 0.0597, 0]}
  BFL: {f_max_N: 3000, l_opt_m: 0.1, l_mtu_neutral_m: 0.41000000000000003, v_max_lopt_per_s: 12, c_pd_Ns_per_m: 250.0, k_pe_N: 30.0, moment_arm_m: [-0.08, -0.05, 0]}
  GC: {f_max_N: 1500, l_opt_m: 0.05, l_mtu_neutral_m: 0.45, v_max_lopt_per_s: 12, c_pd_Ns_per_m: 250.0, k_pe_N: 15.0, moment_arm_m: [0, -0.0496, -0.0593]}

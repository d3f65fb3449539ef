# Aoi, Ogihara, Funato, Sugimoto & Tsuchiya (2010), Biol. Cybern. 102:373-387 -- baseline configuration.
# All 66 nervous-system parameters are the paper's Appendix A values (K_phi 1 per reset mode + pulse starts 5 +
# widths 5 + weights 45 + reset phases 2 + posture 8 = 66; K_phi without reset is our choice, see below). The body is a SUBSTITUTE preset (see configs/body/).
name: paper
body: body/winter_h0918.yaml
nervous:
  omega_rad_s: 6.283185307179586      # eq. 4: omega = 2 pi rad/s (gait cycle 1.0 s)
  K_phi:                              # eq. 4, App. A.1: the paper tuned K_phi per phase-reset mode; the kernel gets the active mode's
    none: 1.7                         # NOT from the paper (our choice): the paper gives no K_phi without reset; we use the value of
                                      # `both` (the paper's model), so that switching the resets off changes nothing else
    'off': 4.0                        # App. A.1: foot off only (quoted: YAML 1.1 reads off as false)
    contact: 2.0                      # App. A.1: foot contact only
    both: 1.7                         # App. A.1: foot off and contact
  pulses:                             # eq. 5, App. A.1 (phi = 0 at heel contact)
    start_rad: [6.10, 1.45, 2.53, 3.48, 5.35]
    width_rad: [0.70, 0.90, 0.90, 1.07, 0.96]
  weights:                            # eq. 6 w_mi, App. A.1; columns are pulses 1..5
    IL:  [0.00, 0.00, 1.04, 0.00, 0.00]
    GM:  [0.00, 0.00, 0.00, 0.00, 0.61]
    VA:  [0.42, 0.00, 0.00, 0.17, 0.00]
    BFS: [0.00, 0.00, 1.09, 0.00, 0.20]
    TA:  [0.56, 0.00, 0.00, 0.21, 0.00]
    SO:  [0.00, 1.26, 0.00, 0.00, 0.00]
    RF:  [0.00, 0.00, 0.20, 0.00, 0.00]
    BFL: [0.00, 0.00, 0.00, 0.00, 0.20]
    GC:  [0.00, 0.87, 0.00, 0.00, 0.00]
  phase_reset:                        # eq. 7, App. A.2
    mode: both                        # none | off | contact | both
    phi_off_rad: 3.55
    phi_contact_rad: 0.31
    tau_tactile_s: 0.05               # Sect. 2.3.2
    min_swing_s: 0.1                  # NOT from the paper (our choice, README "Modelling choices"): a contact is
    min_stance_s: 0.1                 # an event after >= 0.1 s off the ground, a foot-off after >= 0.1 s on it
  posture:                            # eq. 8-10, App. A.3
    theta_trunk_ref_rad: -0.012
    v_com_ref_m_s: 1.4
    K_trunk_IL: -1.0
    K_trunk_GM: 2.0
    D_trunk_IL: -0.2
    D_trunk_GM: 0.4
    K_com_TA: -0.4
    K_com_SO: 0.12
    delay_s: 0.08                     # tau_Somato + tau_Descend, Sect. 2.3.3
    trunk_enabled: true               # Fig. 6 ablations switch these off
    com_enabled: true
integrator:
  method: rk4                         # Sect. 2.1: fourth-order Runge-Kutta
  dt_s: 1.0e-4                        # Sect. 2.1: 0.1 ms (the reference)
  record_dt_s: 1.0e-3
  fast_dt_s: 2.5e-4                   # our choice: the first study's step (docs/fidelity/fidelity_tuned_nonneutral.json); this config does not walk, so it has no study of its own
scenario:
  duration_s: 10.0
  initial_state: winter_heel_contact
  initial_speed_m_s: 1.4              # Sect. 3.1: COM velocity 1.4 m/s
  initial_trunk_pitch_rad: -0.012     # App. A.3 reference pitch (kept fixed when the reference is tuned)
  ground: {slope_start_m: 1.0e9, slope_deg: 0.0}
  push: {force_N: 0.0, start_s: 0.0, duration_s: 0.0}
  mass: {delta_kg: 0.0, time_s: 1.0e9}
  fall: {hip_height_m: 0.6, pitch_rad: 0.8}

# Produced by cpgwalk tune (CMA-ES) from configs/paper.yaml, in these stages (README: tuning pipeline):
# runs/pipeline_paper/nonneutral/walk: 64 parameters, popsize 32, seed 1, dt 0.0005 s; 400 generations, 12800 evaluations, 533 s wall, best cost 12.1
#   command: cpgwalk tune configs/paper.yaml --tune-config configs/tune_walk.yaml --out runs/pipeline_paper/nonneutral/walk --set nervous.phase_reset.mode=none --workers 2 --generations 400 --popsize 32 --seed 1
# runs/pipeline_paper/nonneutral/walk2: 64 parameters, popsize 24, seed 2, dt 0.00025 s; 40 generations, 960 evaluations, 315 s wall, best cost 15.7
#   command: cpgwalk tune runs/pipeline_paper/nonneutral/walk/best.yaml --tune-config configs/tune_walk_refine.yaml --out runs/pipeline_paper/nonneutral/walk2 --workers 2 --generations 40 --popsize 24 --seed 2
# runs/pipeline_paper/nonneutral/walk3: 64 parameters, popsize 24, seed 3, dt 0.00025 s; 40 generations, 960 evaluations, 212 s wall, best cost 33.99
#   command: cpgwalk tune runs/pipeline_paper/nonneutral/walk2/best.yaml --tune-config configs/tune_walk_upright.yaml --out runs/pipeline_paper/nonneutral/walk3 --tune-set objective.terms.pitch.weight=30.0 --workers 2 --generations 40 --popsize 24 --seed 3
# runs/pipeline_paper/nonneutral/walk3b: 64 parameters, popsize 24, seed 4, dt 0.00025 s; 30 generations, 720 evaluations, 189 s wall, best cost 24.59
#   command: cpgwalk tune runs/pipeline_paper/nonneutral/walk3/best.yaml --tune-config configs/tune_walk_upright.yaml --out runs/pipeline_paper/nonneutral/walk3b --workers 2 --generations 30 --popsize 24 --seed 4
#   command: cpgwalk tune --resume runs/pipeline_paper/nonneutral/walk3b --workers 2
# runs/pipeline_paper/nonneutral/walk3c: 64 parameters, popsize 24, seed 6, dt 0.00025 s; 20 generations, 480 evaluations, 288 s wall, best cost 18.95
#   command: cpgwalk tune runs/pipeline_paper/nonneutral/walk3b/best.yaml --tune-config configs/tune_walk_long.yaml --out runs/pipeline_paper/nonneutral/walk3c --workers 2 --generations 20 --popsize 24 --seed 6
# runs/pipeline_paper/nonneutral/reset1: 33 parameters, popsize 24, seed 11, dt 0.00025 s; 80 generations, 1920 evaluations, 985 s wall, best cost 39.84
#   command: cpgwalk tune runs/pipeline_paper/nonneutral/calibrate.yaml --tune-config configs/tune_walk_reset.yaml --out runs/pipeline_paper/nonneutral/reset1 --set nervous.phase_reset.mode=both --workers 2 --generations 80 --popsize 24 --seed 11
# runs/pipeline_paper/nonneutral/reset2: 33 parameters, popsize 24, seed 12, dt 0.00025 s; 40 generations, 960 evaluations, 525 s wall, best cost 60.13
#   command: cpgwalk tune runs/pipeline_paper/nonneutral/reset1/best.yaml --tune-config configs/tune_walk_reset2.yaml --out runs/pipeline_paper/nonneutral/reset2 --set nervous.phase_reset.mode=both --workers 2 --generations 40 --popsize 24 --seed 12
# runs/pipeline_paper/nonneutral/reset3: 11 parameters, popsize 16, seed 13, dt 0.00025 s; 30 generations, 480 evaluations, 261 s wall, best cost 99.07
#   command: cpgwalk tune runs/pipeline_paper/nonneutral/reset2/best.yaml --tune-config configs/tune_walk_reset3.yaml --out runs/pipeline_paper/nonneutral/reset3 --set nervous.phase_reset.mode=both --workers 2 --generations 30 --popsize 16 --seed 13
# total tuning wall time: 3307 s (55.1 min) on this 2-core machine
# then: python -m optimize.finalize runs/pipeline_paper/nonneutral/walk runs/pipeline_paper/nonneutral/walk2 runs/pipeline_paper/nonneutral/walk3 runs/pipeline_paper/nonneutral/walk3b runs/pipeline_paper/nonneutral/walk3c runs/pipeline_paper/nonneutral/reset1 runs/pipeline_paper/nonneutral/reset2 runs/pipeline_paper/nonneutral/reset3 --out runs/pipeline_paper/nonneutral.yaml --config runs/pipeline_paper/nonneutral/verify.yaml --set nervous.phase_reset.mode=both --note 'pipeline stage walk (tune): 564 s wall' --note 'pipeline stage walk2 (tune): 323 s wall' --note 'pipeline stage walk3 (tune): 219 s wall' --note 'pipeline stage walk3b (tune): 189 s wall' --note 'pipeline stage walk3c (tune): 294 s wall' --note 'pipeline stage calibrate (calibrate): 3 s wall' --note 'pipeline stage reset1 (tune): 996 s wall' --note 'pipeline stage reset2 (tune): 533 s wall' --note 'pipeline stage reset3 (tune): 269 s wall' --note 'pipeline stage verify (verify): 19 s wall' --note 'pipeline: python -m optimize.pipeline configs/pipeline_nonneutral.yaml --out runs/pipeline_paper/nonneutral --base configs/paper.yaml --final runs/pipeline_paper/nonneutral.yaml; 56.8 min before this stage'
# pipeline stage walk (tune): 564 s wall
# pipeline stage walk2 (tune): 323 s wall
# pipeline stage walk3 (tune): 219 s wall
# pipeline stage walk3b (tune): 189 s wall
# pipeline stage walk3c (tune): 294 s wall
# pipeline stage calibrate (calibrate): 3 s wall
# pipeline stage reset1 (tune): 996 s wall
# pipeline stage reset2 (tune): 533 s wall
# pipeline stage reset3 (tune): 269 s wall
# pipeline stage verify (verify): 19 s wall
# pipeline: python -m optimize.pipeline configs/pipeline_nonneutral.yaml --out runs/pipeline_paper/nonneutral --base configs/paper.yaml --final runs/pipeline_paper/nonneutral.yaml; 56.8 min before this stage
name: nonneutral
body: body/winter_h0918.yaml
nervous:
  omega_rad_s: 6.283185307179586
  K_phi:
    none: 1.6422237668785258
    'off': 4.0
    contact: 2.0
    both: 2.356033014449507
  pulses:
    start_rad:
    - 5.7124472955077925
    - 1.310429397062055
    - 2.1625720955516083
    - 3.2703217890438245
    - 4.983055700977483
    width_rad:
    - 2.4748753455057138
    - 1.6228853625024113
    - 0.43053716985496826
    - 1.832032565733984
    - 1.9914188245987925
  weights:
    IL:
    - 1.5479868784050098e-05
    - 0.24009889542022603
    - 1.2330927563170508
    - 0.4956784435734752
    - 0.25151491534040793
    GM:
    - 0.2510877341637589
    - 0.16726194659506674
    - 0.3758705965971675
    - 0.09767323722864538
    - 1.4615953379429985
    VA:
    - 1.8383552180513953
    - 0.6866825834268625
    - 0.0002764179270858506
    - 0.030252763984078317
    - 0.0037416723813974524
    BFS:
    - 0.0619493452456178
    - 0.08061714047664566
    - 1.8983407868242437
    - 2.703905691867413e-05
    - 0.0025978775834305692
    TA:
    - 0.06144224986219207
    - 0.38329200171351774
    - 0.19221887616109773
    - 1.510129306925165
    - 0.001050581631795525
    SO:
    - 0.24746543075647467
    - 1.9801036077668148
    - 0.00012445179747908527
    - 0.033975295759949606
    - 0.5469543889451703
    RF:
    - 0.3308615907146237
    - 0.22113060644427807
    - 0.05133273022003071
    - 0.4716613396989533
    - 0.3363340273271952
    BFL:
    - 0.2926078747057517
    - 0.013952484308286215
    - 0.003183234949942669
    - 0.1236491468766513
    - 0.2605963344781778
    GC:
    - 0.7505434262428354
    - 0.4279890979898838
    - 0.5619782362629181
    - 0.012195786416782246
    - 0.8216510474845096
  phase_reset:
    mode: both
    phi_off_rad: 4.037749409732032
    phi_contact_rad: 0.2550668446210591
    tau_tactile_s: 0.05
    min_swing_s: 0.1
    min_stance_s: 0.1
  posture:
    theta_trunk_ref_rad: -0.19809626242494074
    v_com_ref_m_s: 1.8322837750565213
    K_trunk_IL: -4.302787986676266
    K_trunk_GM: 1.787332307231912
    D_trunk_IL: -0.9248321570452388
    D_trunk_GM: 0.42819118754550667
    K_com_TA: -0.8049309140722032
    K_com_SO: -0.11532404936779694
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
      speed_m_s: 1.3
      stiffness_y_N_m: 0.0
      damping_y_N_s_m: 0.0
      height_m: 0.9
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

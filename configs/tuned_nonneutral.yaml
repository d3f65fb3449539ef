# The gait shipped as configs/tuned.yaml until the neutral-reset gait (now configs/tuned_stiff.yaml) replaced it
# (issues 14, 15): stiff-kneed, with reset phases that are not neutral (jumps of +0.13 / -0.33 rad); with resets at
# contact alone it falls.
# Produced by cpgwalk tune (CMA-ES) from configs/paper.yaml, in these stages (README: tuning pipeline):
# docs/tuning/tune_walk: 64 parameters, popsize 32, seed 1, dt 0.0005 s; 294 generations, 9408 evaluations, 244 s wall, best cost 12.11
#   command: cpgwalk tune configs/paper.yaml --out runs/tune_walk --tune-config configs/tune_walk.yaml --set nervous.phase_reset.mode=none --generations 400 --popsize 32 --seed 1 --workers 2
# docs/tuning/tune_walk2: 64 parameters, popsize 24, seed 2, dt 0.00025 s; 40 generations, 960 evaluations, 185 s wall, best cost 13.03
#   command: cpgwalk tune runs/tune_walk/best.yaml --out runs/tune_walk2 --tune-config configs/tune_walk_refine.yaml --generations 40 --popsize 24 --seed 2 --workers 2
# docs/tuning/tune_walk3: 64 parameters, popsize 24, seed 3, dt 0.00025 s; 40 generations, 960 evaluations, 166 s wall, best cost 42.75
#   command: cpgwalk tune runs/tune_walk2/best.yaml --out runs/tune_walk3 --tune-config configs/tune_walk_upright.yaml --generations 40 --popsize 24 --seed 3 --workers 2
# docs/tuning/tune_walk3b: 64 parameters, popsize 24, seed 4, dt 0.00025 s; 30 generations, 720 evaluations, 133 s wall, best cost 48.01
#   command: cpgwalk tune runs/tune_walk3/best.yaml --out runs/tune_walk3b --tune-config configs/tune_walk_upright.yaml --generations 30 --popsize 24 --seed 4 --workers 2
# docs/tuning/tune_walk3c: 64 parameters, popsize 24, seed 6, dt 0.00025 s; 20 generations, 480 evaluations, 165 s wall, best cost 36.91
#   command: cpgwalk tune runs/tune_walk3b/best.yaml --out runs/tune_walk3c --tune-config configs/tune_walk_long.yaml --generations 20 --popsize 24 --seed 6 --workers 2
# docs/tuning/tune_reset1: 33 parameters, popsize 24, seed 11, dt 0.00025 s; 80 generations, 1920 evaluations, 408 s wall, best cost 55.47
#   command: cpgwalk tune runs/calibrated.yaml --out runs/tune_reset1 --tune-config configs/tune_walk_reset.yaml --set nervous.phase_reset.mode=both --generations 80 --popsize 24 --seed 11 --workers 2
# docs/tuning/tune_reset2: 33 parameters, popsize 24, seed 12, dt 0.00025 s; 40 generations, 960 evaluations, 164 s wall, best cost 63.68
#   command: cpgwalk tune runs/tune_reset1/best.yaml --out runs/tune_reset2 --tune-config configs/tune_walk_reset2.yaml --set nervous.phase_reset.mode=both --generations 40 --popsize 24 --seed 12 --workers 2
# docs/tuning/tune_reset3: 11 parameters, popsize 16, seed 13, dt 0.00025 s; 30 generations, 480 evaluations, 116 s wall, best cost 80.31
#   command: cpgwalk tune runs/tune_reset2/best.yaml --out runs/tune_reset3 --tune-config configs/tune_walk_reset3.yaml --set nervous.phase_reset.mode=both --generations 30 --popsize 16 --seed 13 --workers 2
# total tuning wall time: 1582 s (26.4 min) on this 2-core machine
# then: python -m optimize.finalize docs/tuning/tune_walk docs/tuning/tune_walk2 docs/tuning/tune_walk3 docs/tuning/tune_walk3b docs/tuning/tune_walk3c docs/tuning/tune_reset1 docs/tuning/tune_reset2 docs/tuning/tune_reset3 --out configs/tuned.yaml --dt 0.0001 --config runs/verified3.yaml --set nervous.phase_reset.mode=both
# stages 1-3c tuned without reset; their folders' commands name runs/ (the logs are copied to docs/tuning/)
# before stage 5: cpgwalk calibrate-reset configs/tuned.yaml(stage 3c, finalized) --out runs/calibrated.yaml --mode both --seconds 20 (App. A.2; 6 s wall; docs/tuning/calibrated_stage5_start.yaml)
# stages 5, 5b, 5c (tune_reset*) tuned with resets at foot off and contact AND without reset (objective.also_mode)
# after 5c: python -m optimize.verify runs/tune_reset3 --top 16 --write runs/verified3.yaml (48 s wall; 60 s at dt 1e-4 in modes none and both; the lowest-cost passing candidate, evaluation 30/2)
# shipped with phase_reset.mode: both (the paper's model); walks 60 s with none and both, also with off; with contact alone it falls (3.7 s)
name: tuned_nonneutral
body: body/winter_h0918.yaml  # the shipped body preset (configs/body/), referenced, not inlined
nervous:
  omega_rad_s: 6.283185307179586
  K_phi: 3.0614389988167905
  pulses:
    start_rad:
    - 0.2816815310754364
    - 1.3065682872128601
    - 2.119231365039302
    - 3.2593913476753875
    - 5.0038303154483055
    width_rad:
    - 1.035302233871693
    - 0.37572371643881075
    - 1.1157573462923611
    - 2.1666089910744675
    - 1.95875738010987
  weights:
    IL:
    - 0.18062404012281483
    - 0.4775330805451686
    - 0.9056614066005837
    - 0.9084872954457001
    - 0.0004994711276513712
    GM:
    - 0.06622933679829127
    - 0.4419431882230599
    - 0.45709425269280995
    - 0.12586409310054394
    - 0.9693187606442327
    VA:
    - 1.5148549399480764
    - 0.7000380488607116
    - 0.05584213241892129
    - 0.2015323655344239
    - 0.02228117459092019
    BFS:
    - 0.20474080357078195
    - 0.037568066553439694
    - 1.5736342012294875
    - 0.17102791772690226
    - 0.9677114816240976
    TA:
    - 0.19035495055248353
    - 0.5756212342929361
    - 0.18730189793157065
    - 1.1816408514711483
    - 0.00550382991034291
    SO:
    - 0.43028957350271696
    - 1.2403673225401108
    - 0.28270554303704715
    - 0.015473093422902442
    - 0.6521599941702848
    RF:
    - 0.015045917464833984
    - 0.0475187327441767
    - 1.2692267816711233
    - 0.5876289814226112
    - 0.2142079517291305
    BFL:
    - 0.36335011092699465
    - 0.0384593971457248
    - 0.22243853585371892
    - 0.20193323705837984
    - 0.5851075325187516
    GC:
    - 0.7786864838340647
    - 0.656375914000018
    - 0.4680019033866584
    - 0.007301962938642153
    - 0.9337067922223342
  phase_reset:
    mode: both
    phi_off_rad: 3.5689777709861312
    phi_contact_rad: 0.29075360986241916
    tau_tactile_s: 0.05
    min_swing_s: 0.1
    min_stance_s: 0.1
  posture:
    theta_trunk_ref_rad: -0.14928891744284103
    v_com_ref_m_s: 1.5516542296092601
    K_trunk_IL: -4.9996536525882
    K_trunk_GM: 1.7381861303535011
    D_trunk_IL: -0.616384191328371
    D_trunk_GM: 0.41297650871947056
    K_com_TA: -1.3287538216118902
    K_com_SO: -0.2005752996405934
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

# Produced by cpgwalk tune (CMA-ES) from runs/pipeline_paper/nonneutral.yaml, in these stages (README: tuning pipeline):
# runs/pipeline_paper/stiff/human: 64 parameters, popsize 24, seed 1, dt 0.00025 s; 33 generations, 792 evaluations, 152 s wall, best cost 458.1
#   command: cpgwalk tune runs/pipeline_paper/nonneutral.yaml --tune-config configs/tune_gait_human.yaml --out runs/pipeline_paper/stiff/human --set nervous.posture.K_com_SO=0.0 --set nervous.phase_reset.mode=both --workers 2 --generations 33 --popsize 24 --seed 1
# runs/pipeline_paper/stiff/neutral: 64 parameters, popsize 24, seed 1, dt 0.00025 s; 80 generations, 1920 evaluations, 708 s wall, best cost 265.6
#   command: cpgwalk tune runs/pipeline_paper/stiff/human/best.yaml --tune-config configs/tune_gait_neutral.yaml --out runs/pipeline_paper/stiff/neutral --set nervous.phase_reset.mode=both --workers 2 --generations 80 --popsize 24 --seed 1
# total tuning wall time: 861 s (14.3 min) on this 2-core machine
# then: python -m optimize.finalize runs/pipeline_paper/stiff/human runs/pipeline_paper/stiff/neutral --out runs/pipeline_paper/stiff.yaml --config runs/pipeline_paper/stiff/verify.yaml --set nervous.phase_reset.mode=both --note 'the first stage starts from configs/tuned_nonneutral.yaml, made from configs/paper.yaml by the 8 stages in its header (26.4 min of tuning)' --note 'reset phases: App. A.2 calibration of the verified candidate at 0.1 ms (optimize.verify --calibrate); every mode walks 60 s with them, mean |phase jump| <= 0.05 rad' --note 'pipeline stage human (tune): 158 s wall' --note 'pipeline stage neutral (tune): 717 s wall' --note 'pipeline stage verify (verify): 79 s wall' --note 'pipeline: python -m optimize.pipeline configs/pipeline_neutral.yaml --out runs/pipeline_paper/stiff --base runs/pipeline_paper/nonneutral.yaml --final runs/pipeline_paper/stiff.yaml; 15.9 min before this stage'
# the first stage starts from configs/tuned_nonneutral.yaml, made from configs/paper.yaml by the 8 stages in its header (26.4 min of tuning)
# reset phases: App. A.2 calibration of the verified candidate at 0.1 ms (optimize.verify --calibrate); every mode walks 60 s with them, mean |phase jump| <= 0.05 rad
# pipeline stage human (tune): 158 s wall
# pipeline stage neutral (tune): 717 s wall
# pipeline stage verify (verify): 79 s wall
# pipeline: python -m optimize.pipeline configs/pipeline_neutral.yaml --out runs/pipeline_paper/stiff --base runs/pipeline_paper/nonneutral.yaml --final runs/pipeline_paper/stiff.yaml; 15.9 min before this stage
name: stiff
body: body/winter_h0918.yaml
nervous:
  omega_rad_s: 6.283185307179586
  K_phi:
    none: 1.6422237668785258
    'off': 4.0
    contact: 2.0
    both: 1.8321970536090877
  pulses:
    start_rad:
    - 5.747276629232551
    - 1.5261227723535042
    - 2.225336141673004
    - 3.0682583892006887
    - 5.0981104815256595
    width_rad:
    - 2.4233411509125298
    - 1.4804693376210158
    - 0.3973017521506872
    - 1.6994136527282844
    - 1.8059059610025496
  weights:
    IL:
    - 0.03353902201783873
    - 0.47449099943452944
    - 1.2184420179181552
    - 0.6538309219764842
    - 0.11130577262576194
    GM:
    - 0.257089658549235
    - 0.11431141027156816
    - 0.3460633343109264
    - 0.028462656667266436
    - 1.5322983387140339
    VA:
    - 1.9487813524661783
    - 0.5009726895963441
    - 0.009678842905865714
    - 0.19427598382496672
    - 0.015864575693302824
    BFS:
    - 0.04448966972758527
    - 0.03250119938746961
    - 1.9504425865595596
    - 0.00782319968500406
    - 0.041777953575108606
    TA:
    - 0.01834628620304669
    - 0.2958956856768023
    - 0.2895372363386877
    - 1.586839576282681
    - 0.02116393616427871
    SO:
    - 0.105557494056278
    - 1.901387443085277
    - 0.016406756245758793
    - 0.03896642758037977
    - 0.4374827458387142
    RF:
    - 0.30108976569731755
    - 0.1877801487670092
    - 0.03479565346699744
    - 0.6408591709165733
    - 0.34667700797150636
    BFL:
    - 0.3291429830922093
    - 0.013387824997185473
    - 0.030827714381131896
    - 0.2092837826542113
    - 0.15867115027609158
    GC:
    - 0.6293950495863652
    - 0.6206342743789124
    - 0.5597451471205316
    - 0.024016029559792956
    - 0.8031778563208067
  phase_reset:
    mode: both
    phi_off_rad: 3.8345454014604434
    phi_contact_rad: 0.40483113009591215
    tau_tactile_s: 0.05
    min_swing_s: 0.1
    min_stance_s: 0.1
  posture:
    theta_trunk_ref_rad: -0.19379379224510493
    v_com_ref_m_s: 1.5164653455390358
    K_trunk_IL: -4.283197827821896
    K_trunk_GM: 1.2792035685217076
    D_trunk_IL: -0.7738278974726549
    D_trunk_GM: 0.5004703842034349
    K_com_TA: -0.7672422670905865
    K_com_SO: 0.12188424179465769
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

# Produced by cpgwalk tune (CMA-ES) from runs/pipeline_paper/stiff.yaml, in these stages (README: tuning pipeline):
# runs/pipeline_paper/knee/harness1: 64 parameters, popsize 24, seed 1, dt 0.00025 s; 40 generations, 960 evaluations, 236 s wall, best cost 514.6
#   command: cpgwalk tune runs/pipeline_paper/stiff.yaml --tune-config configs/tune_harness.yaml --out runs/pipeline_paper/knee/harness1 --set nervous.phase_reset.mode=none --set nervous.weights.RF=[0.015046, 0.047519, 1.269227, 0.176289, 0.064262] --set nervous.tracking.support.damping_x_N_s_m=300.0 --set nervous.tracking.support.speed_m_s=1.4 --set nervous.tracking.support.stiffness_y_N_m=10000.0 --set nervous.tracking.support.damping_y_N_s_m=1000.0 --set nervous.tracking.support.height_m=0.92 --set nervous.tracking.support.stiffness_pitch_N_m_rad=300.0 --set nervous.tracking.support.damping_pitch_N_m_s_rad=30.0 --workers 2 --generations 40 --popsize 24 --seed 1
# runs/pipeline_paper/knee/harness2: 64 parameters, popsize 24, seed 2, dt 0.00025 s; 30 generations, 720 evaluations, 179 s wall, best cost 231.8
#   command: cpgwalk tune runs/pipeline_paper/knee/harness1/best.yaml --tune-config configs/tune_harness_fine.yaml --out runs/pipeline_paper/knee/harness2 --set nervous.tracking.support.damping_x_N_s_m=150.0 --set nervous.tracking.support.stiffness_y_N_m=5000.0 --set nervous.tracking.support.damping_y_N_s_m=500.0 --set nervous.tracking.support.stiffness_pitch_N_m_rad=150.0 --set nervous.tracking.support.damping_pitch_N_m_s_rad=15.0 --workers 2 --generations 30 --popsize 24 --seed 2
# runs/pipeline_paper/knee/harness3: 64 parameters, popsize 24, seed 3, dt 0.00025 s; 30 generations, 720 evaluations, 87 s wall, best cost 235.9
#   command: cpgwalk tune runs/pipeline_paper/knee/harness2/best.yaml --tune-config configs/tune_harness_fine.yaml --out runs/pipeline_paper/knee/harness3 --set nervous.tracking.support.damping_x_N_s_m=60.0 --set nervous.tracking.support.stiffness_y_N_m=2000.0 --set nervous.tracking.support.damping_y_N_s_m=200.0 --set nervous.tracking.support.stiffness_pitch_N_m_rad=60.0 --set nervous.tracking.support.damping_pitch_N_m_s_rad=6.0 --workers 2 --generations 30 --popsize 24 --seed 3
# runs/pipeline_paper/knee/wean1: 64 parameters, popsize 24, seed 11, dt 0.00025 s; 30 generations, 720 evaluations, 106 s wall, best cost 257.9
#   command: cpgwalk tune runs/pipeline_paper/knee/harness3/best.yaml --tune-config configs/tune_harness_wean.yaml --out runs/pipeline_paper/knee/wean1 --set nervous.tracking.support.damping_x_N_s_m=60 --set nervous.tracking.support.stiffness_y_N_m=2000 --set nervous.tracking.support.damping_y_N_s_m=200 --set nervous.tracking.support.stiffness_pitch_N_m_rad=60 --set nervous.tracking.support.damping_pitch_N_m_s_rad=6 --workers 2 --generations 30 --popsize 24 --seed 11
# runs/pipeline_paper/knee/unassisted: 64 parameters, popsize 24, seed 4, dt 0.00025 s; 60 generations, 1440 evaluations, 183 s wall, best cost 295.8
#   command: cpgwalk tune runs/pipeline_paper/knee/wean1/best.yaml --tune-config configs/tune_unassisted.yaml --out runs/pipeline_paper/knee/unassisted --set nervous.phase_reset.mode=both --set nervous.tracking.support.damping_x_N_s_m=0.0 --set nervous.tracking.support.stiffness_y_N_m=0.0 --set nervous.tracking.support.damping_y_N_s_m=0.0 --set nervous.tracking.support.stiffness_pitch_N_m_rad=0.0 --set nervous.tracking.support.damping_pitch_N_m_s_rad=0.0 --workers 2 --generations 60 --popsize 24 --seed 4
# total tuning wall time: 792 s (13.2 min) on this 2-core machine
# then: python -m optimize.finalize runs/pipeline_paper/knee/harness1 runs/pipeline_paper/knee/harness2 runs/pipeline_paper/knee/harness3 runs/pipeline_paper/knee/wean1 runs/pipeline_paper/knee/unassisted --out runs/pipeline_paper/knee.yaml --config runs/pipeline_paper/knee/verify.yaml --set nervous.phase_reset.mode=both --note 'pipeline stage harness1 (tune): 244 s wall' --note 'pipeline stage harness2 (tune): 186 s wall' --note 'pipeline stage harness3 (tune): 94 s wall' --note 'pipeline stage wean1 (tune): 111 s wall' --note 'pipeline stage unassisted (tune): 190 s wall' --note 'pipeline stage verify (verify): 26 s wall' --note 'pipeline: python -m optimize.pipeline configs/pipeline_human.yaml --out runs/pipeline_paper/knee --base runs/pipeline_paper/stiff.yaml --final runs/pipeline_paper/knee.yaml; 14.2 min before this stage'
# pipeline stage harness1 (tune): 244 s wall
# pipeline stage harness2 (tune): 186 s wall
# pipeline stage harness3 (tune): 94 s wall
# pipeline stage wean1 (tune): 111 s wall
# pipeline stage unassisted (tune): 190 s wall
# pipeline stage verify (verify): 26 s wall
# pipeline: python -m optimize.pipeline configs/pipeline_human.yaml --out runs/pipeline_paper/knee --base runs/pipeline_paper/stiff.yaml --final runs/pipeline_paper/knee.yaml; 14.2 min before this stage
name: knee
body: body/winter_h0918.yaml
nervous:
  omega_rad_s: 6.283185307179586
  K_phi:
    none: 2.3350838710048567
    'off': 4.0
    contact: 2.0
    both: 1.5786961744224768
  pulses:
    start_rad:
    - 6.092092172425529
    - 1.5503700738816804
    - 2.208756551039729
    - 3.5144148479421276
    - 5.159866166342206
    width_rad:
    - 2.465004359968587
    - 1.3893104503534282
    - 0.9135416974370103
    - 1.3125234933881966
    - 1.9469331394545266
  weights:
    IL:
    - 0.00237230045985509
    - 0.19213891840168848
    - 1.1874160578819066
    - 1.0470351174558659
    - 0.09178538409116103
    GM:
    - 0.11890250266442573
    - 0.20613809118708518
    - 0.34750637595692596
    - 0.0013312553297802434
    - 1.1867711807256243
    VA:
    - 1.7814235578088042
    - 0.7362763132110521
    - 0.04216061082585999
    - 0.012419888541405166
    - 0.4102525430949462
    BFS:
    - 0.12677212077829023
    - 0.1330890264687894
    - 1.9978421886513427
    - 0.06809003424840965
    - 0.015324039412418009
    TA:
    - 0.027355609257611352
    - 0.36279343722457114
    - 0.14213566949149245
    - 1.561885872707872
    - 0.2447957274928116
    SO:
    - 0.23591190968692324
    - 1.8110668306927256
    - 0.1161306391945478
    - 0.02148681438497209
    - 0.44402421677150383
    RF:
    - 0.0071354514671339575
    - 0.11637230558828043
    - 1.172820755281214
    - 0.3739255792461868
    - 0.4413660513652057
    BFL:
    - 0.21504158082649205
    - 0.05057071255072961
    - 0.005592107479553924
    - 0.2063240597414854
    - 0.33897352650002177
    GC:
    - 0.7705493845198023
    - 0.8809896193389616
    - 0.5742314547395517
    - 0.014365034028638158
    - 0.6138275108811064
  phase_reset:
    mode: both
    phi_off_rad: 4.024123923464295
    phi_contact_rad: 0.5608330486561842
    tau_tactile_s: 0.05
    min_swing_s: 0.1
    min_stance_s: 0.1
  posture:
    theta_trunk_ref_rad: -0.1979249313142259
    v_com_ref_m_s: 1.7084688692194476
    K_trunk_IL: -3.9428651242585557
    K_trunk_GM: 1.370055361365286
    D_trunk_IL: -0.8421845667977305
    D_trunk_GM: 0.5475772957350666
    K_com_TA: -0.7407275008210588
    K_com_SO: 0.07340563793750543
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

# Produced by cpgwalk tune (CMA-ES) from configs/tuned_stiff.yaml, in these stages (README: tuning pipeline):
# runs/pipeline_human_repro/harness1: 64 parameters, popsize 24, seed 1, dt 0.00025 s; 40 generations, 960 evaluations, 313 s wall, best cost 228.4
#   command: cpgwalk tune configs/tuned_stiff.yaml --tune-config configs/tune_harness.yaml --out runs/pipeline_human_repro/harness1 --set nervous.phase_reset.mode=none --set nervous.weights.RF=[0.015046, 0.047519, 1.269227, 0.176289, 0.064262] --set nervous.tracking.support.damping_x_N_s_m=300.0 --set nervous.tracking.support.speed_m_s=1.4 --set nervous.tracking.support.stiffness_y_N_m=10000.0 --set nervous.tracking.support.damping_y_N_s_m=1000.0 --set nervous.tracking.support.height_m=0.92 --set nervous.tracking.support.stiffness_pitch_N_m_rad=300.0 --set nervous.tracking.support.damping_pitch_N_m_s_rad=30.0 --workers 2 --generations 40 --popsize 24 --seed 1
# runs/pipeline_human_repro/harness2: 64 parameters, popsize 24, seed 2, dt 0.00025 s; 30 generations, 720 evaluations, 215 s wall, best cost 168.4
#   command: cpgwalk tune runs/pipeline_human_repro/harness1/best.yaml --tune-config configs/tune_harness_fine.yaml --out runs/pipeline_human_repro/harness2 --set nervous.tracking.support.damping_x_N_s_m=150.0 --set nervous.tracking.support.stiffness_y_N_m=5000.0 --set nervous.tracking.support.damping_y_N_s_m=500.0 --set nervous.tracking.support.stiffness_pitch_N_m_rad=150.0 --set nervous.tracking.support.damping_pitch_N_m_s_rad=15.0 --workers 2 --generations 30 --popsize 24 --seed 2
# runs/pipeline_human_repro/harness3: 64 parameters, popsize 24, seed 3, dt 0.00025 s; 30 generations, 720 evaluations, 97 s wall, best cost 178.4
#   command: cpgwalk tune runs/pipeline_human_repro/harness2/best.yaml --tune-config configs/tune_harness_fine.yaml --out runs/pipeline_human_repro/harness3 --set nervous.tracking.support.damping_x_N_s_m=60.0 --set nervous.tracking.support.stiffness_y_N_m=2000.0 --set nervous.tracking.support.damping_y_N_s_m=200.0 --set nervous.tracking.support.stiffness_pitch_N_m_rad=60.0 --set nervous.tracking.support.damping_pitch_N_m_s_rad=6.0 --workers 2 --generations 30 --popsize 24 --seed 3
# runs/pipeline_human_repro/wean1: 64 parameters, popsize 24, seed 11, dt 0.00025 s; 30 generations, 720 evaluations, 150 s wall, best cost 249.1
#   command: cpgwalk tune runs/pipeline_human_repro/harness3/best.yaml --tune-config configs/tune_harness_wean.yaml --out runs/pipeline_human_repro/wean1 --set nervous.tracking.support.damping_x_N_s_m=60 --set nervous.tracking.support.stiffness_y_N_m=2000 --set nervous.tracking.support.damping_y_N_s_m=200 --set nervous.tracking.support.stiffness_pitch_N_m_rad=60 --set nervous.tracking.support.damping_pitch_N_m_s_rad=6 --workers 2 --generations 30 --popsize 24 --seed 11
# runs/pipeline_human_repro/unassisted: 64 parameters, popsize 24, seed 4, dt 0.00025 s; 60 generations, 1440 evaluations, 265 s wall, best cost 288.6
#   command: cpgwalk tune runs/pipeline_human_repro/wean1/best.yaml --tune-config configs/tune_unassisted.yaml --out runs/pipeline_human_repro/unassisted --set nervous.phase_reset.mode=both --set nervous.tracking.support.damping_x_N_s_m=0.0 --set nervous.tracking.support.stiffness_y_N_m=0.0 --set nervous.tracking.support.damping_y_N_s_m=0.0 --set nervous.tracking.support.stiffness_pitch_N_m_rad=0.0 --set nervous.tracking.support.damping_pitch_N_m_s_rad=0.0 --workers 2 --generations 60 --popsize 24 --seed 4
# total tuning wall time: 1040 s (17.3 min) on this 2-core machine
# then: python -m optimize.finalize runs/pipeline_human_repro/harness1 runs/pipeline_human_repro/harness2 runs/pipeline_human_repro/harness3 runs/pipeline_human_repro/wean1 runs/pipeline_human_repro/unassisted --out configs/tuned_knee.yaml --config runs/pipeline_human_repro/verify.yaml --set nervous.phase_reset.mode=both --note 'pipeline stage harness1 (tune): 321 s wall' --note 'pipeline stage harness2 (tune): 223 s wall' --note 'pipeline stage harness3 (tune): 103 s wall' --note 'pipeline stage wean1 (tune): 156 s wall' --note 'pipeline stage unassisted (tune): 272 s wall' --note 'pipeline stage verify (verify): 204 s wall' --note 'pipeline: python -m optimize.pipeline configs/pipeline_human.yaml --out runs/pipeline_human_repro; 21.3 min before this stage'
# pipeline stage harness1 (tune): 321 s wall
# pipeline stage harness2 (tune): 223 s wall
# pipeline stage harness3 (tune): 103 s wall
# pipeline stage wean1 (tune): 156 s wall
# pipeline stage unassisted (tune): 272 s wall
# pipeline stage verify (verify): 204 s wall
# pipeline: python -m optimize.pipeline configs/pipeline_human.yaml --out runs/pipeline_human_repro; 21.3 min before this stage
name: tuned_knee
body: body/winter_h0918.yaml
nervous:
  omega_rad_s: 6.283185307179586
  K_phi: 4.845138756872481
  pulses:
    start_rad:
    - 0.3282331258725435
    - 2.2153547112159657
    - 1.8607874188663036
    - 3.4498072176037464
    - 5.28077648752945
    width_rad:
    - 1.592037328143855
    - 0.2667984382622183
    - 1.5624730348774607
    - 1.5256598235584304
    - 1.9578894493729369
  weights:
    IL:
    - 0.030344222464745493
    - 0.6268223619397542
    - 0.7455655312146832
    - 1.2059334010189418
    - 0.519210386341604
    GM:
    - 0.46247173797678476
    - 0.3869360593814721
    - 0.6352387693872936
    - 0.032992657349640596
    - 1.1038151180619942
    VA:
    - 1.5571711361666332
    - 0.998524502400663
    - 0.1580915025693949
    - 0.11035751537902874
    - 0.41572159176507434
    BFS:
    - 0.3084231394954256
    - 0.46820942495082707
    - 1.5750700633894632
    - 0.222024451317748
    - 1.0838930697437728
    TA:
    - 0.0003087136851880358
    - 0.37204906461752363
    - 0.4144473245557202
    - 1.3077969659080728
    - 0.28954269953621703
    SO:
    - 0.14553502110808025
    - 1.1241881591205687
    - 0.3330340804833707
    - 3.548959320412247e-05
    - 1.142134280958179
    RF:
    - 0.18136404190897065
    - 0.3781462801029514
    - 1.228485576362263
    - 0.3859009869879358
    - 0.1859729856787991
    BFL:
    - 0.36409886001056696
    - 0.010419226502748655
    - 0.14947111900083324
    - 0.19505292048388617
    - 0.40797503101464605
    GC:
    - 0.8831234336432747
    - 0.7078185979787643
    - 0.5763434639778953
    - 0.005686265190679395
    - 1.0596294883286277
  phase_reset:
    mode: both
    phi_off_rad: 4.238959547981431
    phi_contact_rad: 0.7376431149496022
    tau_tactile_s: 0.05
    min_swing_s: 0.1
    min_stance_s: 0.1
  posture:
    theta_trunk_ref_rad: -0.19808626694045184
    v_com_ref_m_s: 1.4616835154383239
    K_trunk_IL: -4.303695776727794
    K_trunk_GM: 2.1874875108912053
    D_trunk_IL: -0.4319695934419987
    D_trunk_GM: 0.47131742430965795
    K_com_TA: -0.7933133574700906
    K_com_SO: 0.0050693759219794824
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
  fast_dt_s: 0.0002                   # bench/fidelity.py choice.per_config (docs/fidelity/fidelity.json)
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

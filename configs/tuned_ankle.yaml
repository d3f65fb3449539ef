# Produced by cpgwalk tune (CMA-ES) from configs/tuned_knee.yaml, in these stages (README: tuning pipeline):
# runs/pipeline_ankle/harness50: 64 parameters, popsize 24, seed 31, dt 0.00025 s; 30 generations, 720 evaluations, 192 s wall, best cost 603.7
#   command: cpgwalk tune configs/tuned_knee.yaml --tune-config configs/tune_harness_fine.yaml --out runs/pipeline_ankle/harness50 --set nervous.phase_reset.mode=none --set nervous.weights.SO=[0.1455, 1.1242, 0.333, 0.0, 0.0] --set nervous.weights.GC=[0.883, 0.708, 0.576, 0.0057, 0.0] --set nervous.weights.TA=[0.0003, 0.372, 0.414, 0.6, 0.29] --set nervous.tracking.support.damping_x_N_s_m=150.0 --set nervous.tracking.support.speed_m_s=1.4 --set nervous.tracking.support.stiffness_y_N_m=5000.0 --set nervous.tracking.support.damping_y_N_s_m=500.0 --set nervous.tracking.support.height_m=0.92 --set nervous.tracking.support.stiffness_pitch_N_m_rad=150.0 --set nervous.tracking.support.damping_pitch_N_m_s_rad=15.0 --tune-set objective.kinematics_joints.ankle=2.0 --workers 2 --generations 30 --popsize 24 --seed 31
# runs/pipeline_ankle/harness20: 64 parameters, popsize 24, seed 32, dt 0.00025 s; 30 generations, 720 evaluations, 37 s wall, best cost 365.3
#   command: cpgwalk tune runs/pipeline_ankle/harness50/best.yaml --tune-config configs/tune_harness_fine.yaml --out runs/pipeline_ankle/harness20 --set nervous.tracking.support.damping_x_N_s_m=60.0 --set nervous.tracking.support.stiffness_y_N_m=2000.0 --set nervous.tracking.support.damping_y_N_s_m=200.0 --set nervous.tracking.support.stiffness_pitch_N_m_rad=60.0 --set nervous.tracking.support.damping_pitch_N_m_s_rad=6.0 --tune-set objective.kinematics_joints.ankle=2.0 --workers 2 --generations 30 --popsize 24 --seed 32
# runs/pipeline_ankle/wean: 64 parameters, popsize 24, seed 33, dt 0.00025 s; 30 generations, 720 evaluations, 179 s wall, best cost 323
#   command: cpgwalk tune runs/pipeline_ankle/harness20/best.yaml --tune-config configs/tune_harness_wean.yaml --out runs/pipeline_ankle/wean --tune-set objective.kinematics_joints.ankle=2.0 --workers 2 --generations 30 --popsize 24 --seed 33
# runs/pipeline_ankle/wean2: 64 parameters, popsize 24, seed 35, dt 0.00025 s; 30 generations, 720 evaluations, 155 s wall, best cost 306.2
#   command: cpgwalk tune runs/pipeline_ankle/wean/best.yaml --tune-config configs/tune_harness_wean.yaml --out runs/pipeline_ankle/wean2 --tune-set objective.kinematics_joints.ankle=2.0 --workers 2 --generations 30 --popsize 24 --seed 35
# runs/pipeline_ankle/alone_none: 64 parameters, popsize 24, seed 36, dt 0.00025 s; 50 generations, 1200 evaluations, 170 s wall, best cost 249.1
#   command: cpgwalk tune runs/pipeline_ankle/alone.yaml --tune-config configs/tune_ankle_none.yaml --out runs/pipeline_ankle/alone_none --set nervous.phase_reset.mode=none --set nervous.tracking.support.damping_x_N_s_m=0.0 --set nervous.tracking.support.stiffness_y_N_m=0.0 --set nervous.tracking.support.damping_y_N_s_m=0.0 --set nervous.tracking.support.stiffness_pitch_N_m_rad=0.0 --set nervous.tracking.support.damping_pitch_N_m_s_rad=0.0 --workers 2 --generations 50 --popsize 24 --seed 36
# runs/pipeline_ankle/regular: 64 parameters, popsize 24, seed 37, dt 0.00025 s; 60 generations, 1440 evaluations, 325 s wall, best cost 280.8
#   command: cpgwalk tune runs/pipeline_ankle/alone_none/best.yaml --tune-config configs/tune_ankle_none.yaml --out runs/pipeline_ankle/regular --set nervous.phase_reset.mode=none --tune-set objective.terms.phase_spread.weight=10.0 --tune-set objective.terms.phase_spread.tol=0.05 --workers 2 --generations 60 --popsize 24 --seed 37
# runs/pipeline_ankle/resets_late: 64 parameters, popsize 24, seed 38, dt 0.00025 s; 40 generations, 960 evaluations, 806 s wall, best cost 335
#   command: cpgwalk tune runs/pipeline_ankle/regular/best.yaml --tune-config configs/tune_ankle.yaml --out runs/pipeline_ankle/resets_late --set nervous.phase_reset.mode=both --set nervous.posture.K_com_SO=0.3 --tune-set objective.resets_on_s=8.0 --tune-set objective.seconds=20.0 --tune-set objective.transient_s=9.0 --workers 2 --generations 40 --popsize 24 --seed 38
# total tuning wall time: 1863 s (31.0 min) on this 2-core machine
# then: python -m optimize.finalize runs/pipeline_ankle/harness50 runs/pipeline_ankle/harness20 runs/pipeline_ankle/wean runs/pipeline_ankle/wean2 runs/pipeline_ankle/alone_none runs/pipeline_ankle/regular runs/pipeline_ankle/resets_late --out configs/tuned_ankle.yaml --config runs/pipeline_ankle/verify.yaml --set nervous.phase_reset.mode=none --note 'pipeline stage harness50 (tune): 198 s wall' --note 'pipeline stage harness20 (tune): 42 s wall' --note 'pipeline stage wean (tune): 186 s wall' --note 'pipeline stage wean2 (tune): 162 s wall' --note 'pipeline stage alone (verify): 5 s wall' --note 'pipeline stage alone_none (tune): 177 s wall' --note 'pipeline stage regular (tune): 338 s wall' --note 'pipeline stage resets_late (tune): 815 s wall' --note 'pipeline stage verify (verify): 411 s wall' --note 'pipeline: python -m optimize.pipeline configs/pipeline_ankle.yaml --out runs/pipeline_ankle; 38.9 min before this stage' --note 'shipped in mode none: from the shipped initial state with resets at t = 0 it falls after 3.35 s; every reset mode walks 60 s at 0.1 ms with neutral resets when the resets are switched on after 8 s of reset-free walking (the robustness protocol'"'"'s resets_on_s; optimize.verify --resets-on 8; README, issue 14)'
# pipeline stage harness50 (tune): 198 s wall
# pipeline stage harness20 (tune): 42 s wall
# pipeline stage wean (tune): 186 s wall
# pipeline stage wean2 (tune): 162 s wall
# pipeline stage alone (verify): 5 s wall
# pipeline stage alone_none (tune): 177 s wall
# pipeline stage regular (tune): 338 s wall
# pipeline stage resets_late (tune): 815 s wall
# pipeline stage verify (verify): 411 s wall
# pipeline: python -m optimize.pipeline configs/pipeline_ankle.yaml --out runs/pipeline_ankle; 38.9 min before this stage
# shipped in mode none: from the shipped initial state with resets at t = 0 it falls after 3.35 s; every reset mode walks 60 s at 0.1 ms with neutral resets when the resets are switched on after 8 s of reset-free walking (the robustness protocol's resets_on_s; optimize.verify --resets-on 8; README, issue 14)
name: tuned_ankle
body: body/winter_h0918.yaml
nervous:
  omega_rad_s: 6.283185307179586
  K_phi: 4.793790954311067
  pulses:
    start_rad:
    - 5.897312037425877
    - 2.1831339342275964
    - 1.9685000521094502
    - 3.357476033721588
    - 5.0401355076159415
    width_rad:
    - 1.701575107525347
    - 0.3321709483966882
    - 1.2892710608294569
    - 1.4051026802546993
    - 1.922647078095528
  weights:
    IL:
    - 0.0034322400063715674
    - 0.4768934287816566
    - 0.7391618851106582
    - 1.1255754251897685
    - 0.42289654766511925
    GM:
    - 0.5880244318535736
    - 0.5218909148135649
    - 0.8679509392310027
    - 0.0017877013516373467
    - 1.0874176909141655
    VA:
    - 1.3620817681550865
    - 1.3705330136101814
    - 0.1259424449906804
    - 0.002527117821977585
    - 0.6324268779028442
    BFS:
    - 0.4417809691204052
    - 0.4923156277014338
    - 1.4985391935174335
    - 0.33604801856263067
    - 0.8711647896229268
    TA:
    - 0.06345797231621533
    - 0.5250657932202905
    - 0.593656747013532
    - 0.6954763424069068
    - 0.014214371772618396
    SO:
    - 0.21611102221767903
    - 0.9074846508972785
    - 0.25985401408409686
    - 0.006022429290939076
    - 0.08839821786858863
    RF:
    - 0.25722258292709155
    - 0.7286532254969876
    - 1.3695172763573278
    - 0.3566871323135561
    - 0.3534622537350866
    BFL:
    - 0.26726884568585496
    - 0.01222021900169937
    - 0.1701994000889816
    - 0.10834282214246028
    - 0.5228776976007373
    GC:
    - 0.8843778799100162
    - 0.4606386905395675
    - 0.6089348183977475
    - 0.017408154584867712
    - 0.07989876013390199
  phase_reset:
    mode: none
    phi_off_rad: 3.9182274282855056
    phi_contact_rad: 0.3906763384553055
    tau_tactile_s: 0.05
    min_swing_s: 0.1
    min_stance_s: 0.1
  posture:
    theta_trunk_ref_rad: -0.18939367213902422
    v_com_ref_m_s: 1.7004689126800012
    K_trunk_IL: -3.960366943660302
    K_trunk_GM: 2.220765164551799
    D_trunk_IL: -0.6246310056312001
    D_trunk_GM: 0.2285102632244154
    K_com_TA: -0.8364207855421488
    K_com_SO: 0.2494279260625234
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

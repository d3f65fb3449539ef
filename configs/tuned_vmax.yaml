# The default configs/tuned.yaml of session 12; since session 13 configs/tuned_vmax.yaml (named for the faster
# plantarflexors of its body preset; the same parameter vector), the start of configs/pipeline_fit.yaml.
# Produced by cpgwalk tune (CMA-ES) and optimize.cocontraction from configs/tuned_cocontraction.yaml, in these stages (README: tuning pipeline):
# runs/pipeline_vmax/vmax12: 64 parameters, popsize 24, seed 60, dt 0.00025 s; 8 generations, 192 evaluations, 65 s wall, best cost 830.9
#   command: cpgwalk tune configs/tuned_cocontraction.yaml --tune-config configs/tune_ankle.yaml --out runs/pipeline_vmax/vmax12 --set body.muscles.SO.v_max_lopt_per_s=12.0 --set body.muscles.GC.v_max_lopt_per_s=12.0 --tune-set objective.resets_on_s=0.0 --tune-set cma.sigma0=0.03 --tune-set objective.terms.heel.weight=40.0 --tune-set objective.terms.heel.tol=0.02 --tune-set objective.terms.speed.weight=80.0 --tune-set objective.terms.effort.weight=100.0 --workers 2 --generations 8 --popsize 24 --seed 60
# runs/pipeline_vmax/vmax14: 64 parameters, popsize 24, seed 61, dt 0.00025 s; 8 generations, 192 evaluations, 31 s wall, best cost 857.3
#   command: cpgwalk tune runs/pipeline_vmax/vmax12/best.yaml --tune-config configs/tune_ankle.yaml --out runs/pipeline_vmax/vmax14 --set body.muscles.SO.v_max_lopt_per_s=14.0 --set body.muscles.GC.v_max_lopt_per_s=14.0 --tune-set objective.resets_on_s=0.0 --tune-set cma.sigma0=0.03 --tune-set objective.terms.heel.weight=40.0 --tune-set objective.terms.heel.tol=0.02 --tune-set objective.terms.speed.weight=80.0 --tune-set objective.terms.effort.weight=100.0 --workers 2 --generations 8 --popsize 24 --seed 61
# runs/pipeline_vmax/vmax16: 64 parameters, popsize 24, seed 62, dt 0.00025 s; 8 generations, 192 evaluations, 32 s wall, best cost 767.4
#   command: cpgwalk tune runs/pipeline_vmax/vmax14/best.yaml --tune-config configs/tune_ankle.yaml --out runs/pipeline_vmax/vmax16 --set body.muscles.SO.v_max_lopt_per_s=16.0 --set body.muscles.GC.v_max_lopt_per_s=16.0 --tune-set objective.resets_on_s=0.0 --tune-set cma.sigma0=0.03 --tune-set objective.terms.heel.weight=40.0 --tune-set objective.terms.heel.tol=0.02 --tune-set objective.terms.speed.weight=80.0 --tune-set objective.terms.effort.weight=100.0 --workers 2 --generations 8 --popsize 24 --seed 62
# runs/pipeline_vmax/vmax18: 64 parameters, popsize 24, seed 63, dt 0.00025 s; 8 generations, 192 evaluations, 25 s wall, best cost 796.5
#   command: cpgwalk tune runs/pipeline_vmax/vmax16/best.yaml --tune-config configs/tune_ankle.yaml --out runs/pipeline_vmax/vmax18 --set body.muscles.SO.v_max_lopt_per_s=18.0 --set body.muscles.GC.v_max_lopt_per_s=18.0 --tune-set objective.resets_on_s=0.0 --tune-set cma.sigma0=0.03 --tune-set objective.terms.heel.weight=40.0 --tune-set objective.terms.heel.tol=0.02 --tune-set objective.terms.speed.weight=80.0 --tune-set objective.terms.effort.weight=100.0 --workers 2 --generations 8 --popsize 24 --seed 63
# runs/pipeline_vmax/vmax20: 64 parameters, popsize 24, seed 64, dt 0.00025 s; 8 generations, 192 evaluations, 25 s wall, best cost 1249
#   command: cpgwalk tune runs/pipeline_vmax/vmax18/best.yaml --tune-config configs/tune_ankle.yaml --out runs/pipeline_vmax/vmax20 --set body=body/winter_h0918_vmax20.yaml --tune-set objective.resets_on_s=0.0 --tune-set cma.sigma0=0.03 --tune-set objective.terms.heel.weight=40.0 --tune-set objective.terms.heel.tol=0.02 --tune-set objective.terms.speed.weight=80.0 --tune-set objective.terms.effort.weight=100.0 --workers 2 --generations 8 --popsize 24 --seed 64
# runs/pipeline_vmax/settle: 64 parameters, popsize 24, seed 66, dt 0.00025 s; 30 generations, 720 evaluations, 136 s wall, best cost 1027
#   command: cpgwalk tune runs/pipeline_vmax/vmax20/best.yaml --tune-config configs/tune_ankle.yaml --out runs/pipeline_vmax/settle --tune-set objective.resets_on_s=0.0 --tune-set cma.sigma0=0.03 --tune-set objective.terms.heel.weight=40.0 --tune-set objective.terms.heel.tol=0.02 --tune-set objective.terms.speed.weight=80.0 --tune-set objective.terms.effort.weight=100.0 --workers 2 --generations 30 --popsize 24 --seed 66
# runs/pipeline_vmax/kinematics: 64 parameters, popsize 24, seed 71, dt 0.00025 s; 40 generations, 960 evaluations, 164 s wall, best cost 938.3
#   command: cpgwalk tune runs/pipeline_vmax/settle/best.yaml --tune-config configs/tune_ankle.yaml --out runs/pipeline_vmax/kinematics --tune-set objective.resets_on_s=0.0 --tune-set cma.sigma0=0.05 --tune-set objective.terms.heel.weight=0.0 --tune-set objective.terms.speed.weight=40.0 --tune-set objective.terms.effort.weight=20.0 --tune-set objective.terms.kinematics.weight=100.0 --tune-set objective.kinematics_joints={"hip": 1.0, "knee": 2.0, "ankle": 2.0} --workers 2 --generations 40 --popsize 24 --seed 71
# runs/pipeline_vmax/ankle: 64 parameters, popsize 24, seed 73, dt 0.00025 s; 200 generations, 4800 evaluations, 992 s wall, best cost 609
#   command: cpgwalk tune runs/pipeline_vmax/verify_kinematics.yaml --tune-config configs/tune_ankle.yaml --out runs/pipeline_vmax/ankle --tune-set objective.resets_on_s=0.0 --tune-set cma.sigma0=0.03 --tune-set objective.terms.heel.weight=20.0 --tune-set objective.terms.heel.tol=0.02 --tune-set objective.terms.speed.weight=60.0 --tune-set objective.terms.effort.weight=20.0 --tune-set objective.terms.kinematics.weight=100.0 --tune-set objective.kinematics_joints={"hip": 1.0, "knee": 2.0, "ankle": 3.0} --workers 2 --generations 200 --popsize 24 --seed 73
# runs/pipeline_vmax/lower: co-contraction homotopy, 5 kept steps, 203 s wall, shipped step step_001.yaml
#   command: python -m optimize.cocontraction runs/pipeline_vmax/verify_ankle.yaml --out runs/pipeline_vmax/lower --write runs/pipeline_vmax/lower.yaml --workers 2 --speed 1.3 1.5 --rms-slack 0.01
# total tuning wall time: 1673 s (27.9 min) on this 2-core machine
# then: python -m optimize.finalize runs/pipeline_vmax/vmax12 runs/pipeline_vmax/vmax14 runs/pipeline_vmax/vmax16 runs/pipeline_vmax/vmax18 runs/pipeline_vmax/vmax20 runs/pipeline_vmax/settle runs/pipeline_vmax/kinematics runs/pipeline_vmax/ankle runs/pipeline_vmax/lower --out runs/pipeline_vmax/tuned.yaml --config runs/pipeline_vmax/lower.yaml --set nervous.phase_reset.mode=both --set name=tuned --note 'pipeline stage vmax12 (tune): 71 s wall' --note 'pipeline stage vmax14 (tune): 34 s wall' --note 'pipeline stage vmax16 (tune): 35 s wall' --note 'pipeline stage vmax18 (tune): 29 s wall' --note 'pipeline stage vmax20 (tune): 29 s wall' --note 'pipeline stage settle (tune): 141 s wall' --note 'pipeline stage kinematics (tune): 169 s wall' --note 'pipeline stage verify_kinematics (verify): 5 s wall' --note 'pipeline stage ankle (tune): 1006 s wall' --note 'pipeline stage verify_ankle (verify): 10 s wall' --note 'pipeline stage lower (cocontraction): 203 s wall' --note 'pipeline: python -m optimize.pipeline configs/pipeline_vmax.yaml --out runs/pipeline_vmax; 28.9 min before this stage'
# pipeline stage vmax12 (tune): 71 s wall
# pipeline stage vmax14 (tune): 34 s wall
# pipeline stage vmax16 (tune): 35 s wall
# pipeline stage vmax18 (tune): 29 s wall
# pipeline stage vmax20 (tune): 29 s wall
# pipeline stage settle (tune): 141 s wall
# pipeline stage kinematics (tune): 169 s wall
# pipeline stage verify_kinematics (verify): 5 s wall
# pipeline stage ankle (tune): 1006 s wall
# pipeline stage verify_ankle (verify): 10 s wall
# pipeline stage lower (cocontraction): 203 s wall
# pipeline: python -m optimize.pipeline configs/pipeline_vmax.yaml --out runs/pipeline_vmax; 28.9 min before this stage
# then copied to configs/tuned.yaml, and integrator.fast_dt_s set to 0.1 ms, the choice of its own fidelity study
# (python bench/fidelity.py --json docs/fidelity/fidelity_tuned.json --config configs/tuned.yaml, now docs/fidelity/fidelity_vmax.json; 0.5 ms before): at
# 0.25 ms its knee RMS is 4.4 % off in mode both (gate 1 %), though 98.0 % of the Fig. 7 cells agree
name: tuned_vmax
body: body/winter_h0918_vmax20.yaml
nervous:
  omega_rad_s: 6.283185307179586
  K_phi: 3.7077697556811433
  pulses:
    start_rad:
    - 6.022543704394767
    - 2.18296144528675
    - 1.898469135728047
    - 3.237903792074581
    - 5.1085866254743895
    width_rad:
    - 1.156431183473878
    - 0.27067510329911904
    - 1.1425524450148723
    - 1.4129344481198598
    - 2.370779366422875
  weights:
    IL:
    - 0.04552234713344104
    - 0.47150623736972663
    - 0.6560319345902581
    - 1.1548138110750552
    - 0.1543398834039161
    GM:
    - 0.7756047945404071
    - 0.4290977418790381
    - 0.736524791695022
    - 0.01435043694802263
    - 1.1005562646004425
    VA:
    - 0.8921387582501695
    - 0.42403169720422706
    - 0.3432426287062363
    - 9.897903533851551e-05
    - 0.16085106381137929
    BFS:
    - 0.13177142673199882
    - 0.23804497157004573
    - 0.5017867586456796
    - 0.4356967045638693
    - 0.17462424176694816
    TA:
    - 0.28251747534678656
    - 0.3906530107825396
    - 0.29901853169019754
    - 1.06377240563675
    - 0.01190955883726762
    SO:
    - 0.2919811443434689
    - 1.2144258440763644
    - 0.6846938411025764
    - 0.16899420408121324
    - 0.08330533238773533
    RF:
    - 0.12581867379060954
    - 0.7277564416303997
    - 0.9641366820999712
    - 0.25125683617325856
    - 0.6338145672817628
    BFL:
    - 0.1752772795963665
    - 0.0012549445243030034
    - 0.03527834053962753
    - 0.06180592791556805
    - 0.667315373551472
    GC:
    - 0.7857813037337456
    - 0.455142273810762
    - 0.858605907689
    - 0.057874392322610685
    - 0.008539571120066486
  phase_reset:
    mode: both
    phi_off_rad: 3.8600583014542553
    phi_contact_rad: 0.45959839795013135
    tau_tactile_s: 0.05
    min_swing_s: 0.1
    min_stance_s: 0.1
  posture:
    theta_trunk_ref_rad: -0.19641864798231573
    v_com_ref_m_s: 1.7974131873167578
    K_trunk_IL: -4.07905384299236
    K_trunk_GM: 2.2629493360786705
    D_trunk_IL: -0.6889013793616013
    D_trunk_GM: 0.667412408049281
    K_com_TA: -0.6129655561256158
    K_com_SO: 0.01777628133090502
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
  fast_dt_s: 0.0001                   # bench/fidelity.py choice.per_config (docs/fidelity/fidelity_vmax.json): no faster step passes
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

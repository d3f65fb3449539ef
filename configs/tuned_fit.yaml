# The default configs/tuned.yaml of session 13; since session 14 configs/tuned_fit.yaml (named for the fit to
# Winter's cycle that made it; parameters unchanged, only these two lines, the name and the study file's name in
# the fast_dt_s comment are new: its study, made as docs/fidelity/fidelity_tuned.json, is now fidelity_fit.json).
# Produced by cpgwalk tune (CMA-ES) and optimize.fit from configs/tuned_vmax.yaml, in these stages (README: tuning pipeline):
# runs/pipeline_fit/fit1: Levenberg-Marquardt fit to Winter's cycle, 7 accepted iterations, 263 s wall, shipped iter_007.yaml
#   command: python -m optimize.fit configs/tuned_vmax.yaml --out runs/pipeline_fit/fit1 --write runs/pipeline_fit/fit1.yaml --workers 2 --min-radius 0.0001 --iterations 25 --resets-on 8 --fractions 1 0.75 0.5 0.35 0.25 0.18 0.125 0.06 --final-seconds 30 --final-modes none
# runs/pipeline_fit/start1: 64 parameters, popsize 24, seed 91, dt 0.00025 s; 30 generations, 720 evaluations, 131 s wall, best cost 621.5
#   command: cpgwalk tune runs/pipeline_fit/fit1.yaml --tune-config configs/tune_ankle.yaml --out runs/pipeline_fit/start1 --tune-set objective.resets_on_s=0.0 --tune-set cma.sigma0=0.01 --tune-set objective.terms.heel.weight=20.0 --tune-set objective.terms.heel.tol=0.02 --tune-set objective.terms.speed.weight=60.0 --tune-set objective.terms.effort.weight=20.0 --tune-set objective.terms.kinematics.weight=100.0 --tune-set objective.kinematics_joints={"hip": 1.0, "knee": 2.0, "ankle": 3.0} --workers 2 --generations 30 --popsize 24 --seed 91
# total tuning wall time: 395 s (6.6 min) on this 2-core machine
# then: python -m optimize.finalize runs/pipeline_fit/fit1 runs/pipeline_fit/start1 --out runs/pipeline_fit/tuned.yaml --config runs/pipeline_fit/verify1.yaml --set nervous.phase_reset.mode=both --note 'pipeline stage fit1 (fit): 265 s wall' --note 'pipeline stage start1 (tune): 136 s wall' --note 'pipeline stage verify1 (verify): 16 s wall' --note 'pipeline: python -m optimize.pipeline configs/pipeline_fit.yaml --out runs/pipeline_fit; 7.0 min before this stage'
# pipeline stage fit1 (fit): 265 s wall
# pipeline stage start1 (tune): 136 s wall
# pipeline stage verify1 (verify): 16 s wall
# pipeline: python -m optimize.pipeline configs/pipeline_fit.yaml --out runs/pipeline_fit; 7.0 min before this stage
# then copied to configs/tuned.yaml, and integrator.fast_dt_s set to 0.25 ms, the choice of its own fidelity study
# (python bench/fidelity.py --json docs/fidelity/fidelity_tuned.json --config configs/tuned.yaml --workers 2 --work
# runs/fidelity_tuned_s13; 0.1 ms before): at 0.25 ms its gait measures are within 0.69 % of 0.1 ms and 98.0 % of
# the Fig. 7 cells agree; at 0.5 ms, 2.43 % and 95.0 %
name: tuned_fit
body: body/winter_h0918_vmax20.yaml
nervous:
  omega_rad_s: 6.283185307179586
  K_phi: 3.511457139262083
  pulses:
    start_rad:
    - 6.114887828242903
    - 2.2263971710975006
    - 1.8562007989445075
    - 3.2185551103718337
    - 5.152071770567913
    width_rad:
    - 1.048238180326379
    - 0.2909699466789175
    - 1.1006626962567752
    - 1.5953506203624792
    - 2.3754803232890853
  weights:
    IL:
    - 0.030268099249237755
    - 0.5067026255632077
    - 0.7124518809647709
    - 1.1837548697252516
    - 0.13353691424432748
    GM:
    - 0.8325576571087668
    - 0.4347884970450415
    - 0.7639369844112397
    - 0.002631391462608073
    - 1.1290000283677015
    VA:
    - 0.8305274664034864
    - 0.40439894159195655
    - 0.3362245964140987
    - 0.0020313952253749146
    - 0.2352347060433742
    BFS:
    - 0.12099197988099498
    - 0.1784664502024811
    - 0.5167239208021228
    - 0.5014913752344721
    - 0.1676285995072184
    TA:
    - 0.29848641721138713
    - 0.3895718149614303
    - 0.35690358555038165
    - 1.0180559503317828
    - 0.0045778232253905855
    SO:
    - 0.33232758285920794
    - 1.2167687796558628
    - 0.6583463721109019
    - 0.13023757351368992
    - 0.10699287840677216
    RF:
    - 0.2032075891441994
    - 0.6990913958208348
    - 0.9892510674812743
    - 0.21388797686551758
    - 0.7245839534084029
    BFL:
    - 0.14658314582094753
    - 2.266621124857883e-05
    - 0.009890308058075928
    - 0.06791668288434694
    - 0.6192432980556536
    GC:
    - 0.7622427898359139
    - 0.4677233449342674
    - 0.798222176893858
    - 0.0746883025299636
    - 0.006526971246576139
  phase_reset:
    mode: both
    phi_off_rad: 3.9156535318060275
    phi_contact_rad: 0.5808145245140716
    tau_tactile_s: 0.05
    min_swing_s: 0.1
    min_stance_s: 0.1
  posture:
    theta_trunk_ref_rad: -0.19572371500115157
    v_com_ref_m_s: 1.822916656011646
    K_trunk_IL: -4.040255548535471
    K_trunk_GM: 2.324435338066517
    D_trunk_IL: -0.6801572820318635
    D_trunk_GM: 0.5231394565634776
    K_com_TA: -0.7486314294823206
    K_com_SO: 0.049506253955341514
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
  fast_dt_s: 0.00025                  # bench/fidelity.py choice.per_config (docs/fidelity/fidelity_fit.json)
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

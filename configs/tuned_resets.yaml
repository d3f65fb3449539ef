# Produced by cpgwalk tune (CMA-ES) from configs/tuned_ankle.yaml, in these stages (README: tuning pipeline):
# runs/pipeline_resets/resets0: 64 parameters, popsize 24, seed 41, dt 0.00025 s; 40 generations, 960 evaluations, 195 s wall, best cost 301.4
#   command: cpgwalk tune configs/tuned_ankle.yaml --tune-config configs/tune_ankle.yaml --out runs/pipeline_resets/resets0 --set nervous.phase_reset.mode=both --tune-set objective.resets_on_s=0.0 --tune-set cma.sigma0=0.015 --workers 2 --generations 40 --popsize 24 --seed 41
# runs/pipeline_resets/speed: 64 parameters, popsize 24, seed 42, dt 0.00025 s; 40 generations, 960 evaluations, 230 s wall, best cost 347.3
#   command: cpgwalk tune runs/pipeline_resets/verify0.yaml --tune-config configs/tune_ankle.yaml --out runs/pipeline_resets/speed --tune-set objective.resets_on_s=0.0 --tune-set cma.sigma0=0.015 --tune-set objective.terms.speed.weight=40.0 --tune-set objective.terms.effort.weight=20.0 --workers 2 --generations 40 --popsize 24 --seed 42
# total tuning wall time: 425 s (7.1 min) on this 2-core machine
# then: python -m optimize.finalize runs/pipeline_resets/resets0 runs/pipeline_resets/speed --out runs/pipeline_resets/tuned_resets.yaml --config runs/pipeline_resets/verify_speed.yaml --set nervous.phase_reset.mode=both --note 'pipeline stage resets0 (tune): 201 s wall' --note 'pipeline stage verify0 (verify): 122 s wall' --note 'pipeline stage speed (tune): 236 s wall' --note 'pipeline stage verify_speed (verify): 128 s wall' --note 'pipeline: python -m optimize.pipeline configs/pipeline_resets.yaml --out runs/pipeline_resets; 11.5 min before this stage'
# pipeline stage resets0 (tune): 201 s wall
# pipeline stage verify0 (verify): 122 s wall
# pipeline stage speed (tune): 236 s wall
# pipeline stage verify_speed (verify): 128 s wall
# pipeline: python -m optimize.pipeline configs/pipeline_resets.yaml --out runs/pipeline_resets; 11.5 min before this stage
name: tuned_resets
body: body/winter_h0918.yaml
nervous:
  omega_rad_s: 6.283185307179586
  K_phi: 4.814039031366562
  pulses:
    start_rad:
    - 5.777430690725025
    - 2.162018815890173
    - 1.933217280535949
    - 3.33180476572814
    - 5.0197044569976645
    width_rad:
    - 1.6163124504456734
    - 0.34628519737734154
    - 1.3661145360229345
    - 1.3023912339593327
    - 2.0587675807963732
  weights:
    IL:
    - 0.006687733900334125
    - 0.4836131502306829
    - 0.7226681545222251
    - 1.148662240377238
    - 0.3977307208478834
    GM:
    - 0.6202259184900563
    - 0.5233335257096838
    - 0.8485558293834056
    - 9.327037143015953e-05
    - 1.0476816497247032
    VA:
    - 1.412956861499841
    - 1.4178993068359682
    - 0.12534978561273655
    - 0.0009313528008236033
    - 0.6263555627542896
    BFS:
    - 0.44124167815501186
    - 0.4282501523181535
    - 1.5404206354516794
    - 0.3501219627935006
    - 0.8390649964016554
    TA:
    - 0.07857770894708346
    - 0.5044954461288946
    - 0.48247179512410987
    - 0.7859658185861338
    - 0.025564509238396645
    SO:
    - 0.22089360611837947
    - 0.8745056184797768
    - 0.22903551018618915
    - 3.006704548137793e-05
    - 0.12448426748073822
    RF:
    - 0.3116413602442346
    - 0.7297113406241552
    - 1.4330553042814815
    - 0.3217446795822232
    - 0.3367413558096486
    BFL:
    - 0.26176582116129765
    - 5.803506720830621e-06
    - 0.05769232509069308
    - 0.07737057046610228
    - 0.5772223911902526
    GC:
    - 0.917226731262783
    - 0.5666519258846657
    - 0.7773742935430991
    - 3.095258699295943e-05
    - 0.06901429495084725
  phase_reset:
    mode: both
    phi_off_rad: 3.8930724810025685
    phi_contact_rad: 0.37557974258777416
    tau_tactile_s: 0.05
    min_swing_s: 0.1
    min_stance_s: 0.1
  posture:
    theta_trunk_ref_rad: -0.1939105278158412
    v_com_ref_m_s: 1.9991842949872387
    K_trunk_IL: -3.9258555602020535
    K_trunk_GM: 2.139533730617436
    D_trunk_IL: -0.725463570110563
    D_trunk_GM: 0.21310737585133713
    K_com_TA: -0.6412384642822442
    K_com_SO: 0.053895209074003185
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
  fast_dt_s: 0.00025                  # bench/fidelity.py choice.per_config (docs/fidelity/fidelity_resets.json)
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

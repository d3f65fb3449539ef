# The default configs/tuned.yaml of session 11; since session 12 configs/tuned_cocontraction.yaml (named for the
# co-contraction homotopy that made it; the same parameter vector), the start of configs/pipeline_vmax.yaml.
# Produced by optimize.cocontraction from configs/tuned_heel.yaml, in these stages (README: tuning pipeline):
# runs/pipeline_cocontraction/lower: co-contraction homotopy, 31 kept steps, 210 s wall, shipped step step_031.yaml
#   command: python -m optimize.cocontraction configs/tuned_heel.yaml --out runs/pipeline_cocontraction/lower --write runs/pipeline_cocontraction/lower.yaml --workers 2 --speed 1.31 1.5 --rms-slack 0.01
# total tuning wall time: 210 s (3.5 min) on this 2-core machine
# then: python -m optimize.finalize runs/pipeline_cocontraction/lower --out runs/pipeline_cocontraction/tuned.yaml --config runs/pipeline_cocontraction/lower.yaml --set nervous.phase_reset.mode=both --set name=tuned --note 'pipeline stage lower (cocontraction): 211 s wall' --note 'pipeline: python -m optimize.pipeline configs/pipeline_cocontraction.yaml --out runs/pipeline_cocontraction; 3.5 min before this stage'
# pipeline stage lower (cocontraction): 211 s wall
# pipeline: python -m optimize.pipeline configs/pipeline_cocontraction.yaml --out runs/pipeline_cocontraction; 3.5 min before this stage
# then copied to configs/tuned.yaml, and integrator.fast_dt_s set to 0.5 ms, the choice of its own fidelity study
# (python bench/fidelity.py --json docs/fidelity/fidelity_tuned.json --config configs/tuned.yaml, now docs/fidelity/fidelity_cocontraction.json; 0.25 ms before)
name: tuned_cocontraction
body: body/winter_h0918.yaml
nervous:
  omega_rad_s: 6.283185307179586
  K_phi: 4.305511885320115
  pulses:
    start_rad:
    - 5.548202873097687
    - 2.1692783347823896
    - 1.8272014903028078
    - 3.226004084875071
    - 5.098526978441084
    width_rad:
    - 1.6025138777629075
    - 0.2139752522493228
    - 1.3631799494774592
    - 1.320804194431568
    - 2.2783917379139043
  weights:
    IL:
    - 0.0037274008012914087
    - 0.48440467325449366
    - 0.7885295169350225
    - 1.1934705959279999
    - 0.35229680239540706
    GM:
    - 0.677214697033126
    - 0.4867577696399458
    - 0.7789916016443572
    - 0.00019139469235263568
    - 1.0106787200707985
    VA:
    - 0.7553128117417036
    - 0.8305793798529314
    - 0.21285056874832625
    - 0.0005483265354578071
    - 0.23774269114194158
    BFS:
    - 0.1781239078744479
    - 0.153197625632579
    - 0.6427491994008199
    - 0.2844494402983172
    - 0.34861635143303504
    TA:
    - 0.028126106782046363
    - 0.2790739317119985
    - 0.40729873150759766
    - 0.8237576242411807
    - 0.023763349744380716
    SO:
    - 0.54954042611066
    - 1.2177027952273614
    - 0.35369413812602823
    - 0.0011421219401550697
    - 0.017109199352353117
    RF:
    - 0.21372486749773534
    - 0.47543523362783136
    - 1.0776377372587582
    - 0.271804904931803
    - 0.21066878052494553
    BFL:
    - 0.16961352805012359
    - 0.010761154364844903
    - 0.03135093126020973
    - 0.05858317899562103
    - 0.5150809845810875
    GC:
    - 0.8673470105707609
    - 0.5446877718114366
    - 0.7428333925267683
    - 0.0021307684635653184
    - 0.03325821497638602
  phase_reset:
    mode: both
    phi_off_rad: 3.8842392299637147
    phi_contact_rad: 0.41494588534469595
    tau_tactile_s: 0.05
    min_swing_s: 0.1
    min_stance_s: 0.1
  posture:
    theta_trunk_ref_rad: -0.1978522580000657
    v_com_ref_m_s: 1.9786423319596498
    K_trunk_IL: -3.8180401192976667
    K_trunk_GM: 1.958096586592455
    D_trunk_IL: -0.7134898921948163
    D_trunk_GM: 0.31544631165568376
    K_com_TA: -0.637357207932089
    K_com_SO: 0.05906787199129208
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
  fast_dt_s: 0.0005                   # bench/fidelity.py choice.per_config (docs/fidelity/fidelity_cocontraction.json)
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

# The default configs/tuned.yaml of sessions 9-10; since session 11 configs/tuned_heel.yaml (named for its pipeline,
# configs/pipeline_heel.yaml), the start of configs/pipeline_cocontraction.yaml, which made the new default.
# Produced by cpgwalk tune (CMA-ES) from configs/tuned_resets.yaml, in these stages (README: tuning pipeline):
# runs/pipeline_heel/heel: 64 parameters, popsize 24, seed 44, dt 0.00025 s; 40 generations, 960 evaluations, 321 s wall, best cost 667.3
#   command: cpgwalk tune configs/tuned_resets.yaml --tune-config configs/tune_ankle.yaml --out runs/pipeline_heel/heel --tune-set objective.resets_on_s=0.0 --tune-set cma.sigma0=0.03 --tune-set objective.terms.heel.weight=40.0 --tune-set objective.terms.heel.tol=0.02 --tune-set objective.terms.speed.weight=40.0 --tune-set objective.terms.effort.weight=20.0 --workers 2 --generations 40 --popsize 24 --seed 44
# runs/pipeline_heel/speed: 64 parameters, popsize 24, seed 45, dt 0.00025 s; 40 generations, 960 evaluations, 415 s wall, best cost 880.8
#   command: cpgwalk tune runs/pipeline_heel/verify_heel.yaml --tune-config configs/tune_ankle.yaml --out runs/pipeline_heel/speed --tune-set objective.resets_on_s=0.0 --tune-set cma.sigma0=0.03 --tune-set objective.terms.heel.weight=40.0 --tune-set objective.terms.heel.tol=0.02 --tune-set objective.terms.speed.weight=80.0 --tune-set objective.terms.effort.weight=100.0 --workers 2 --generations 40 --popsize 24 --seed 45
# total tuning wall time: 736 s (12.3 min) on this 2-core machine
# then: python -m optimize.finalize runs/pipeline_heel/heel runs/pipeline_heel/speed --out runs/pipeline_heel/tuned.yaml --config runs/pipeline_heel/verify_speed.yaml --set nervous.phase_reset.mode=both --note 'the chain from configs/paper.yaml: tuned_nonneutral (26.4 min), tuned_stiff (pipeline_neutral, 21.8 min), tuned_knee (pipeline_human, 21.3 min), tuned_ankle (pipeline_ankle, 38.9 min), tuned_resets (pipeline_resets, 11.5 min), then this pipeline' --note 'pipeline stage heel (tune): 327 s wall' --note 'pipeline stage verify_heel (verify): 147 s wall' --note 'pipeline stage speed (tune): 421 s wall' --note 'pipeline stage verify_speed (verify): 194 s wall' --note 'pipeline: python -m optimize.pipeline configs/pipeline_heel.yaml --out runs/pipeline_heel; 18.2 min before this stage'
# the chain from configs/paper.yaml: tuned_nonneutral (26.4 min), tuned_stiff (pipeline_neutral, 21.8 min), tuned_knee (pipeline_human, 21.3 min), tuned_ankle (pipeline_ankle, 38.9 min), tuned_resets (pipeline_resets, 11.5 min), then this pipeline
# pipeline stage heel (tune): 327 s wall
# pipeline stage verify_heel (verify): 147 s wall
# pipeline stage speed (tune): 421 s wall
# pipeline stage verify_speed (verify): 194 s wall
# pipeline: python -m optimize.pipeline configs/pipeline_heel.yaml --out runs/pipeline_heel; 18.2 min before this stage
name: tuned_heel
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
    - 1.5050171050438605
    - 1.3783262531228275
    - 0.19722686780942666
    - 0.003240341483776515
    - 0.5486899627667109
    BFS:
    - 0.4331790637941652
    - 0.3725609034683058
    - 1.563100090118991
    - 0.34209909435389274
    - 0.8477991895593417
    TA:
    - 0.03655114591558982
    - 0.3131916271523936
    - 0.38942269182291905
    - 0.8973653312875414
    - 0.0008635402675601631
    SO:
    - 0.1694693603966876
    - 0.8638367588910556
    - 0.36277376521887306
    - 0.008912763806727567
    - 0.13351486158214898
    RF:
    - 0.34289520611866825
    - 0.7627772300882107
    - 1.4946331749800186
    - 0.32625129975007183
    - 0.3379920912648834
    BFL:
    - 0.1983783953802615
    - 0.012586145455958951
    - 0.03642363376325909
    - 0.06818514904950922
    - 0.5316674493418918
    GC:
    - 0.907567292321785
    - 0.6352970075071428
    - 0.7831216240224189
    - 0.0024852234594725975
    - 0.029616837242600495
  phase_reset:
    mode: both
    phi_off_rad: 3.8754853183762026
    phi_contact_rad: 0.40257596227177195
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
  fast_dt_s: 0.00025                  # bench/fidelity.py choice.per_config (docs/fidelity/fidelity_heel.json, run as "tuned")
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

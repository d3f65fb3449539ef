# The default configs/tuned.yaml up to session 8 (a stiff-knee gait, pipeline_neutral), renamed tuned_stiff when issue 14's gait became the default.
# Produced by cpgwalk tune (CMA-ES) from configs/paper.yaml, in these stages (README: tuning pipeline):
# runs/pipeline_neutral/human: 64 parameters, popsize 24, seed 1, dt 0.00025 s; 33 generations, 792 evaluations, 217 s wall, best cost 354
#   command: cpgwalk tune configs/tuned_nonneutral.yaml --out runs/pipeline_neutral/human --tune-config configs/tune_gait_human.yaml --set nervous.posture.K_com_SO=0.0 --set nervous.phase_reset.mode=both --generations 33 --popsize 24 --seed 1 --workers 2 --confirm-top 8
# runs/pipeline_neutral/neutral: 64 parameters, popsize 24, seed 1, dt 0.00025 s; 80 generations, 1920 evaluations, 898 s wall, best cost 244.9
#   command: cpgwalk tune runs/pipeline_neutral/human/best.yaml --out runs/pipeline_neutral/neutral --tune-config configs/tune_gait_neutral.yaml --set nervous.phase_reset.mode=both --generations 80 --popsize 24 --seed 1 --workers 2 --confirm-top 8
# total tuning wall time: 1115 s (18.6 min) on this 2-core machine
# then: python -m optimize.finalize runs/pipeline_neutral/human runs/pipeline_neutral/neutral --out configs/tuned.yaml --dt 0.0001 --config runs/pipeline_neutral/verify.yaml --set nervous.phase_reset.mode=both
# the first stage starts from configs/tuned_nonneutral.yaml, made from configs/paper.yaml by the 8 stages in its header (26.4 min of tuning)
# reset phases: App. A.2 calibration of the verified candidate at 0.1 ms (optimize.verify --calibrate); every mode walks 60 s with them, mean |phase jump| <= 0.05 rad
# pipeline stage human (tune): 227 s wall
# pipeline stage neutral (tune): 907 s wall
# pipeline stage verify (verify): 173 s wall
# pipeline: python -m optimize.pipeline configs/pipeline_neutral.yaml --out runs/pipeline_neutral; 21.8 min before this stage
name: tuned_stiff
body: body/winter_h0918.yaml  # the shipped body preset (configs/body/), referenced, not inlined
nervous:
  omega_rad_s: 6.283185307179586
  K_phi: 3.0021646374406217
  pulses:
    start_rad:
    - 0.19967530679253237
    - 1.1932152871637958
    - 2.2463772016095955
    - 2.9769922080105244
    - 5.139267829073702
    width_rad:
    - 1.1652543005367337
    - 0.20953685632902952
    - 0.9791816769537665
    - 2.208826342948188
    - 2.0494047931969437
  weights:
    IL:
    - 0.16674931125639136
    - 0.6508198149092282
    - 0.8963263069685351
    - 0.9861192814207872
    - 0.03808329187715129
    GM:
    - 0.07885636563049074
    - 0.36239957541886
    - 0.4946348071401679
    - 0.10027857779048917
    - 0.901639947318255
    VA:
    - 1.4217867430667717
    - 0.7000915991805724
    - 0.2037358207095135
    - 0.2525529877232112
    - 0.031539784470840604
    BFS:
    - 0.13943955819492257
    - 0.04545661755044728
    - 1.4338566589696158
    - 0.15243799581755918
    - 1.1067074203048584
    TA:
    - 0.270487253639529
    - 0.5715594541116193
    - 0.2784470537465951
    - 1.0711651819547465
    - 0.014532735578304656
    SO:
    - 0.31795735551784476
    - 1.2525652031104626
    - 0.4254926358880511
    - 2.232999883069336e-05
    - 0.7231009750533253
    RF:
    - 6.820577076379612e-05
    - 0.013716871164935883
    - 1.281020239388318
    - 0.5696694724236072
    - 0.23358339140932383
    BFL:
    - 0.306254997022141
    - 0.0132923448480144
    - 0.1929866403714412
    - 0.20787570880706452
    - 0.6589017181083693
    GC:
    - 0.682515411407978
    - 0.6850164990946149
    - 0.5569548789011038
    - 0.011343402420930473
    - 1.0473351672785578
  phase_reset:
    mode: both
    phi_off_rad: 3.864969194035681
    phi_contact_rad: 0.1237120220324977
    tau_tactile_s: 0.05
    min_swing_s: 0.1
    min_stance_s: 0.1
  posture:
    theta_trunk_ref_rad: -0.1842588817583228
    v_com_ref_m_s: 1.4636377170616737
    K_trunk_IL: -4.992285510850911
    K_trunk_GM: 1.6943508067976434
    D_trunk_IL: -0.6666150769123813
    D_trunk_GM: 0.33004520034244844
    K_com_TA: -1.095996177480132
    K_com_SO: 0.15809832315606842
    delay_s: 0.08
    trunk_enabled: true
    com_enabled: true
  tracking:
    kp_per_m: 0.0
    kd_s_per_m: 0.0
    stance: trunk
    reference: appendixA
integrator:
  method: rk4
  dt_s: 0.0001
  record_dt_s: 0.001
  fast_dt_s: 0.0005                   # bench/fidelity.py choice.per_config (docs/fidelity/fidelity.json)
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

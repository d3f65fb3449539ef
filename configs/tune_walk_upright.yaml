# Stage-3 refinement used for configs/tuned.yaml of that time (now configs/tuned_nonneutral.yaml): starts from the stage-2 best (runs/tune_walk2/best.yaml; run
# runs/tune_walk3 used pitch weight 30, then runs/tune_walk3b continued from its best with 60) and
# brings the trunk upright (strong pitch term) with the posture parameters and the weights. Otherwise as
# configs/tune_walk_refine.yaml (stage 2).
space:
  # Groups: K_phi, pulses (= pulse_starts + pulse_widths), weights12 (the 12 weights the paper leaves
  # non-zero), weights45 (all), reset (phi_off, phi_contact), posture (= posture_refs + posture_gains), all (66).
  # Single parameters by name (0-based list indices, as in the YAML lists): K_phi, pulses.start_rad[0],
  # pulses.width_rad[4], weights.SO[1] (= the paper's w_SO,2), phase_reset.phi_off_rad, posture.K_trunk_GM, ...
  # The paper's second step tuned the weights and the six posture gains by hand (Sect. 2.4): the default.
  include: [K_phi, pulses, weights45, posture]
  exclude: []
  # Bounds policy per kind. Give lo and hi (absolute, in the parameter's unit), or delta (x0 +- delta around
  # the base config's value). scale: linear or log (log needs lo > 0). step: initial CMA standard deviation in
  # the parameter's unit (default: cma.sigma0 * (hi - lo)). Phases (pulse_start, reset_phase) are periodic:
  # bounds may leave [0, 2 pi) and values are wrapped. The paper's values lie inside every default range.
  defaults:
    K_phi:       {lo: 0.0, hi: 8.0, scale: linear}     # rad/s; paper 1.7 (both), 4.0 (off), 2.0 (contact)
    pulse_start: {delta: 0.5, scale: linear}           # rad around phi_i^Start
    pulse_width: {lo: 0.2, hi: 2.5, scale: linear}     # rad; paper 0.70-1.07
    weight:      {lo: 0.0, hi: 2.0, scale: linear}     # w_mi >= 0; paper 0.17-1.26; u = Mov + Pos is clipped to 1
    reset_phase: {delta: 0.8, scale: linear}           # rad around phi^Off, phi^Contact
    theta_ref:   {lo: -0.2, hi: 0.2, scale: linear}    # rad; paper -0.012
    v_ref:       {lo: 0.8, hi: 2.0, scale: linear}     # m/s; paper 1.4
    K_trunk:     {lo: -5.0, hi: 5.0, scale: linear}    # 1/rad; paper IL -1.0, GM 2.0
    D_trunk:     {lo: -1.5, hi: 1.5, scale: linear}    # s/rad; paper IL -0.2, GM 0.4
    K_com:       {lo: -2.0, hi: 2.0, scale: linear}    # s/m; paper TA -0.4, SO 0.12
  # Overrides for a group or a single parameter (field by field; the most specific wins), e.g.
  #   weights.SO[1]: {hi: 3.0}
  #   posture_gains: {step: 0.2}
  bounds:                 # the 33 weights the paper leaves at 0 start still and explore in small steps
    weights45: {step: 0.02}
    weights12: {step: 0.05}

objective:
  seconds: 20.0           # rollout length T [s]: "survive" = 1 - t_walked / T
  transient_s: 2.0        # gait measures (speed, cycle, pitch) use t >= transient_s
  fallen_terms: measured  # a fallen run is scored on the part it walked (tune.yaml: cap)
  # cost = sum of weight * value; values lie in [0, cap] (survive, fall, robustness in [0, 1]), so the cost
  # is always finite; an undefined measure (no gait cycle yet) costs its cap. See optimize/objective.py.
  terms:
    survive:    {weight: 30.0, cap: 1.0}                      # part of T not walked
    fall:       {weight: 0.0, cap: 1.0}                       # 1 if fell or diverged
    progress:   {weight: 150.0, target: 1.4, cap: 1.0}         # part of the distance at 1.4 m/s not covered
    speed:      {weight: 2.0, target: 1.4, tol: 0.2, cap: 25.0}    # ((v_com - 1.4 m/s) / tol)^2 (Sect. 3.1)
    cycle:      {weight: 2.0, target: 1.0, tol: 0.1, cap: 25.0}   # ((T_cycle - 1.0 s) / tol)^2 (Sect. 2.3.1)
    pitch:      {weight: 60.0, target: 0.0, tol: 0.1, cap: 25.0}    # (rms(theta_trunk - 0) / tol)^2: near vertical
    effort:     {weight: 0.0, target: 0.0, tol: 5.0, cap: 25.0}     # mean sum_m a_m^2 above target, / tol
    robustness: {weight: 0.0, cap: 1.0}                       # mean over pushes of 1 - t_walked / T_push
  # Push set of the robustness term (only used with robustness.weight > 0): the same rollout with
  # scenario.push set (force on the HAT COM, paper Sect. 3.3.1); only runs that walked the whole T are pushed.
  push_seconds: 0.0       # push rollout length [s]; 0: objective.seconds
  pushes:
    forward_small:  {force_N: 100.0, start_s: 4.0, duration_s: 0.1}
    backward_small: {force_N: -100.0, start_s: 4.0, duration_s: 0.1}

cma:
  sigma0: 0.03            # initial step in the normalised space u in [0, 1]^n (0.2 = a fifth of each range)
  # Extra pycma options, checked against cma.CMAOptions() (unknown ones are an error). The tuner itself sets
  # bounds, BoundaryHandler, CMA_stds, popsize, randn, seed and the verbosity options.
  options:
    tolflatfitness: 10    # a generation where every run falls at the same step is flat: do not stop at once

run:                      # defaults of the command-line options
  generations: 100
  popsize: 0              # 0: pycma's default 4 + 3 ln n
  seed: 1                 # all CMA sampling derives from this (np.random.SeedSequence)
  dt_s: 2.5e-4            # integration step for tuning [s]; 0: the config's (e.g. 5.0e-4 for coarse tuning)
  retries: 2              # re-submissions of an evaluation whose worker failed, before it gets the penalty
  plot_every: 10          # convergence.png every k generations (and at the end)
  stop_on_cma_termination: true

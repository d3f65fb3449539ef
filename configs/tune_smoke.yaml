# A seconds-long smoke test of the tuner (not a real tuning setup): 1 s rollouts at a coarse step, a small
# space, 3 generations of 4. Everything not given here takes the built-in default (= configs/tune.yaml).
#   cpgwalk tune configs/paper.yaml --tune-config configs/tune_smoke.yaml --out runs/smoke
space:
  include: [K_phi, weights12]
objective:
  seconds: 1.0
  transient_s: 0.2
run:
  generations: 3
  popsize: 4
  seed: 1
  dt_s: 5.0e-4            # 0.05 s and 0.08 s delays = 100 and 160 steps
  plot_every: 0

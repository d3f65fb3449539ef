# The push-recovery task of examples/ppo_residual.py (shared by training, validation and held-out evaluation).
# Not an RL Zoo file: the Zoo's per-algorithm hyper-parameters are in ppo.yml and sac.yml.
env_id: cpgwalk/CPGWalk-v0
env_kwargs:                  # keywords of gym.make (see help(cpgwalk.envs.walk.CPGWalkEnv))
  config: tuned_stiff        # pinned: the gait docs/rl/ was trained on (the default configs/tuned.yaml up to session 8)
  action_mode: residual
  frame_skip: 100            # 10 ms control period
  residual_scale: 0.2        # residual muscle input per unit action (env default)
  reset_noise_scale: 0.0002  # the env default 5e-3 alone makes this gait fall in 9 of 16 starts (1e-3: 7 of 16;
                             # docs/gait/start_noise.txt)
  reward_weights: {}         # env defaults: forward 1, alive 1, effort 0.1, action 0.1, fall 0
episode_seconds: 6.0         # TimeLimit; success = 6 s without a fall
push:                        # one horizontal push on the HAT per episode, uniform in these ranges
  force_N: [60.0, 160.0]     # magnitude [N]; the zero residual survives about 57 % of these pushes
  direction: both            # forward (+) or backward (-), each with probability 1/2
  start_s: [1.5, 3.0]        # [s] after the reset (>= 3 s of walking after the push)
  duration_s: [0.1, 0.1]     # [s] (the paper's 0.1 s)
curriculum:                  # training only: the push magnitude range is scaled by the level
  start_level: 0.6           # level at step 0 (36-96 N: the zero residual survives almost all)
  ramp_fraction: 0.3         # reaches 1.0 after this fraction of the training steps
validation:                  # held-out pushes during training (seed distinct from any evaluation seed you pass)
  episodes: 24
  every_steps: 300000
  seed: 987654321

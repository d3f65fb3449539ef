# RL Zoo format (rl-baselines3-zoo hyperparams/sac.yml): env id -> hyper-parameters of sb3.SAC.
# n_envs, n_timesteps, policy, normalize are the Zoo's keys for the runner; the rest go to SAC(...).
# The task (pushes, curriculum, episode length) is in task.yml. The actor's last layers start at a zero
# residual with std 0.1 (examples/ppo_residual.py, residual_init), so exploration does not knock the walker over.
cpgwalk/CPGWalk-v0:
  n_envs: 4
  n_timesteps: !!float 5e5
  policy: MlpPolicy
  normalize: "{'norm_obs': True, 'norm_reward': False}"
  learning_rate: !!float 3e-4
  buffer_size: 500000
  batch_size: 256
  learning_starts: 2000
  train_freq: 2
  gradient_steps: 1
  gamma: 0.99
  tau: 0.005
  ent_coef: auto_0.01
  policy_kwargs: "dict(net_arch=[128, 128])"

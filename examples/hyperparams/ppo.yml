# RL Zoo format (rl-baselines3-zoo hyperparams/ppo.yml): env id -> hyper-parameters of sb3.PPO.
# n_envs, n_timesteps, policy, normalize are the Zoo's keys for the runner; the rest go to PPO(...).
# The task (pushes, curriculum, episode length) is in task.yml.
cpgwalk/CPGWalk-v0:
  n_envs: 4
  n_timesteps: !!float 2e6
  policy: MlpPolicy
  normalize: "{'norm_obs': True, 'norm_reward': True, 'gamma': 0.995}"
  n_steps: 1024
  batch_size: 512
  n_epochs: 10
  learning_rate: !!float 3e-4
  gamma: 0.995
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
  vf_coef: 0.5
  max_grad_norm: 0.5
  target_kl: 0.03
  policy_kwargs: "dict(log_std_init=-1.6, ortho_init=True, activation_fn=nn.Tanh, net_arch=dict(pi=[64, 64], vf=[128, 128]))"

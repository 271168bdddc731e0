algo: td3
backend: sb3
env_id: sb3_vic/Hopper-VariableGain-v0
seed: 2
conf_file: /work/main/sb3_vic/zoo_configs/td3.yml
env_kwargs:
  action_filter: 0.3
env_defaults:
  kp_range:
  - 0.5
  - 10.0
hyperparams:
  n_timesteps: 60000
  policy: MlpPolicy
  learning_rate: 0.001
  buffer_size: 200000
  learning_starts: 5000
  batch_size: 256
  gamma: 0.98
  train_freq: 1
  gradient_steps: 1
  noise_type: normal
  noise_std: 0.3
  policy_kwargs: dict(net_arch=[64, 64])
sb3_vic_version: 0.1.0

algo: td3
backend: sb3
env_id: sb3_vic/Hopper-Torque-v0
seed: 1
conf_file: sweeps/tuning/hopper/tuned.yml
env_kwargs: {}
env_defaults: {}
hyperparams:
  n_timesteps: 30000
  policy: MlpPolicy
  learning_rate: 0.0018571470500322541
  buffer_size: 200000
  learning_starts: 5000
  batch_size: 256
  gamma: 0.98
  train_freq: 4
  gradient_steps: -1
  noise_type: normal
  noise_std: 0.3115579679011618
  policy_kwargs: dict(net_arch=[128, 128])
sb3_vic_version: 0.1.0

# written by python -m sb3_vic.tune; the evidence is tuning.md
sb3_vic/Hopper-Torque-v0:
  n_timesteps: 60000.0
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
sb3_vic/Hopper-FixedGain-v0:
  n_timesteps: 60000.0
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
sb3_vic/Hopper-VariableGain-v0:
  n_timesteps: 60000.0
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

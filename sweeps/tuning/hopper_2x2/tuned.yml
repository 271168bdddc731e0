# written by python -m sb3_vic.tune; the evidence is tuning.md
sb3_vic/Hopper-VariableGain-v0:
  n_timesteps: 150000
  policy: MlpPolicy
  learning_rate: 0.00271766559804893
  buffer_size: 200000
  learning_starts: 5000
  batch_size: 256
  gamma: 0.98
  train_freq: 4
  gradient_steps: -1
  noise_type: normal
  noise_std: 0.2155946338217541
  policy_kwargs: dict(net_arch=[128, 128])
sb3_vic/Hopper-FixedGain-v0:
  n_timesteps: 150000
  policy: MlpPolicy
  learning_rate: 0.0023055015973596237
  buffer_size: 200000
  learning_starts: 5000
  batch_size: 256
  gamma: 0.98
  train_freq: 1
  gradient_steps: -1
  noise_type: normal
  noise_std: 0.33627138199254714
  policy_kwargs: dict(net_arch=[128, 128])

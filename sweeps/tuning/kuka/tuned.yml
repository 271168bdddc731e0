# written by python -m sb3_vic.tune; the evidence is tuning.md
sb3_vic/KukaCircleHeight-FixedGain-v0:
  n_timesteps: 100000.0
  policy: MlpPolicy
  learning_rate: 0.0010615360772719654
  buffer_size: 200000
  learning_starts: 5000
  batch_size: 256
  gamma: 0.98
  train_freq: 4
  gradient_steps: 1
  noise_type: normal
  noise_std: 0.22879734159310489
  policy_kwargs: dict(net_arch=[64, 64])
sb3_vic/KukaCircleHeight-VariableGain-v0:
  n_timesteps: 100000.0
  policy: MlpPolicy
  learning_rate: 0.0018571470500322541
  buffer_size: 200000
  learning_starts: 5000
  batch_size: 256
  gamma: 0.98
  train_freq: 4
  gradient_steps: -1
  noise_type: normal
  noise_std: 0.1822237299382261
  policy_kwargs: dict(net_arch=[128, 128])

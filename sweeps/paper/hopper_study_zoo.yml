# The hopper study's entries (sweeps/paper/hopper_study.yml): sweeps/tuning/hopper/tuned.yml (python -m sb3_vic.tune,
# 6 trials per arm at 30k steps, seed 0), each tracking id given its base id's entry; n_timesteps 150k.
sb3_vic/Hopper-Torque-v0:
  n_timesteps: 150000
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
  n_timesteps: 150000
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
sb3_vic/Hopper-FixedGain-Tracking-v0:
  n_timesteps: 150000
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
  n_timesteps: 150000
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
sb3_vic/Hopper-VariableGain-Tracking-v0:
  n_timesteps: 150000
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
# The Cartesian ids (issue 41) take their joint-space counterpart's entry, so that only the command space differs.
sb3_vic/Hopper-CartesianFixedGain-v0:
  n_timesteps: 150000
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
sb3_vic/Hopper-CartesianVariableGain-v0:
  n_timesteps: 150000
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

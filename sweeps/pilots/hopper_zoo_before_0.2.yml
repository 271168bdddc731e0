# The packaged TD3 hopper entries before 0.2 (60k steps, [64, 64] for every parametrisation), with which
# hopper_reduced.yml and hopper_packaged_check.yml ran; pinned here so that they resume as they ran.
sb3_vic/Hopper-Torque-v0: &hopper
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
sb3_vic/Hopper-FixedGain-v0: *hopper
sb3_vic/Hopper-FixedGain-Tracking-v0: *hopper
sb3_vic/Hopper-VariableGain-v0: *hopper
sb3_vic/Hopper-VariableGain-Tracking-v0: *hopper

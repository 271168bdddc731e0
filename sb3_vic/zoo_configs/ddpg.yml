# rl_zoo3-style hyperparameters for DDPG on the sb3_vic ids (see README, "Learning results").
# Every hopper id shares one entry; the evidence these values were tuned on is in the README.

sb3_vic/Hopper-Torque-v0: &hopper
  n_timesteps: !!float 6e4
  policy: 'MlpPolicy'
  learning_rate: !!float 1e-3
  buffer_size: 200000
  learning_starts: 5000
  batch_size: 256
  gamma: 0.98
  train_freq: 1
  gradient_steps: 1
  noise_type: 'normal'
  noise_std: 0.3
  policy_kwargs: "dict(net_arch=[64, 64])"

sb3_vic/Hopper-FixedGain-v0: *hopper

sb3_vic/Hopper-FixedGain-Tracking-v0: *hopper

sb3_vic/Hopper-VariableGain-v0: *hopper

sb3_vic/Hopper-VariableGain-Tracking-v0: *hopper

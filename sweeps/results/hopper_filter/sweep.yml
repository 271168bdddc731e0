out: sweeps/results/hopper_filter
algo: td3
n_timesteps: 60000
seeds:
- 0
- 1
- 2
eval_freq: 10000
eval_episodes: 5
arms:
- env: sb3_vic/Hopper-VariableGain-v0
  env_kwargs:
    action_filter: 0.3
    target_smoothness_weight: 0.1
    gain_smoothness_weight: 0.003
- env: sb3_vic/Hopper-VariableGain-v0
  env_kwargs:
    action_filter: 0.15

out: sweeps/results/hopper_impact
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
    impact_shape: over_passive
- env: sb3_vic/Hopper-VariableGain-v0
  env_kwargs:
    impact_shape: above_limit

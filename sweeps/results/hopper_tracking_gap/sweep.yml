out: sweeps/results/hopper_tracking_gap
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
- env: sb3_vic/Hopper-VariableGain-Tracking-v0
- env: sb3_vic/Hopper-VariableGain-Tracking-v0
  env_kwargs:
    k: 0.1

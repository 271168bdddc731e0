out: sweeps/results/hopper_observe_filter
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
    observe_filter: true

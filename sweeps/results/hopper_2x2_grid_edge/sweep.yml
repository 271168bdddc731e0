out: sweeps/results/hopper_2x2_grid_edge
backend: sbx
seeds_per_process: 3
conf_file: sweeps/tuning/hopper_2x2/tuned.yml
n_timesteps: 150000
eval_freq: 10000
eval_episodes: 5
solved_threshold: 100
seeds:
- 0
- 1
- 2
arms:
- env: sb3_vic/Hopper-FixedGain-v0
  algo: td3
  env_kwargs:
    kp: 3.0
    action_filter: 1.0
- env: sb3_vic/Hopper-FixedGain-v0
  algo: ddpg
  env_kwargs:
    kp: 3.0
    action_filter: 1.0

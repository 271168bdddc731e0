out: sweeps/results/hopper_grid_edge
algo: td3
backend: sbx
seeds_per_process: 3
conf_file: sweeps/paper/hopper_study_zoo.yml
n_timesteps: 150000
eval_freq: 10000
eval_episodes: 5
solved_threshold: 100
seeds:
- 0
- 1
- 2
arms:
- env: sb3_vic/Hopper-VariableGain-v0
  env_kwargs:
    kp_range:
    - - 0.5
      - 20.0
- env: sb3_vic/Hopper-FixedGain-v0
  env_kwargs:
    kp: 20.0
- env: sb3_vic/Hopper-FixedGain-v0
  env_kwargs:
    kp: 15.0

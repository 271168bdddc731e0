out: /work/main/sweeps/results/hopper_cartesian_stiff
algo: td3
conf_file: sweeps/paper/hopper_study_zoo.yml
n_timesteps: 150000
eval_freq: 10000
eval_episodes: 5
solved_threshold: 100
seeds:
- 0
- 1
arms:
- env: sb3_vic/Hopper-CartesianFixedGain-v0
  env_kwargs:
    kx:
    - - 600.0
      - 3000.0
- env: sb3_vic/Hopper-CartesianVariableGain-v0
  env_kwargs:
    kx_range:
    - - - 15.0
        - 75.0
      - - 600.0
        - 3000.0

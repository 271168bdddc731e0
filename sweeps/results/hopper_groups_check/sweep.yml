out: /work/main/sweeps/results/hopper_groups_check
algo: td3
backend: sbx
seeds_per_process: 5
conf_file: sweeps/paper/hopper_study_zoo.yml
n_timesteps: 150000
eval_freq: 10000
eval_episodes: 5
solved_threshold: 100
seeds:
- 0
- 1
- 2
- 3
- 4
- 5
- 6
- 7
- 8
- 9
arms:
- env: sb3_vic/Hopper-FixedGain-v0
  env_kwargs:
    kp: 10.0

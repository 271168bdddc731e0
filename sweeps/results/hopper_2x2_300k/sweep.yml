out: /work/main/sweeps/results/hopper_2x2_300k
backend: sbx
seeds_per_process: 5
conf_file: sweeps/tuning/hopper_2x2/tuned.yml
n_timesteps: 300000
eval_freq: 10000
eval_episodes: 5
solved_threshold: 100
seeds:
- 0
- 1
- 2
- 3
- 4
arms:
- env: sb3_vic/Hopper-VariableGain-v0
  algo: ddpg
  env_kwargs:
    action_filter: 1.0
- env: sb3_vic/Hopper-FixedGain-v0
  algo: ddpg
  env_kwargs:
    kp: 5.0
    action_filter: 1.0
- env: sb3_vic/Hopper-VariableGain-v0
  algo: ddpg
  env_kwargs:
    action_filter: 0.15
- env: sb3_vic/Hopper-FixedGain-v0
  algo: ddpg
  env_kwargs:
    kp: 10.0
    action_filter: 0.15

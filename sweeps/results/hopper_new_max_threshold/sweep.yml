out: sweeps/results/hopper_new_max_threshold
algo: td3
conf_file: sweeps/hopper_study_zoo.yml
n_timesteps: 150000
eval_freq: 10000
eval_episodes: 5
solved_threshold: 100
seeds:
- 0
arms:
- env: sb3_vic/Hopper-VariableGain-v0
  env_kwargs:
    height_reward: new_max
    impact_threshold: 25.0
- env: sb3_vic/Hopper-FixedGain-v0
  env_kwargs:
    kp: 5.0
    height_reward: new_max
    impact_threshold: 25.0

out: sweeps/results/hopper_study_300k
algo: td3
conf_file: sweeps/hopper_study_zoo.yml
n_timesteps: 300000
eval_freq: 10000
eval_episodes: 5
solved_threshold: 100
seeds:
- 0
- 1
- 2
arms:
- env: sb3_vic/Hopper-VariableGain-v0
- env: sb3_vic/Hopper-FixedGain-v0
  env_kwargs:
    kp: 10.0

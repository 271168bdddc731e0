out: /work/main/sweeps/results/hopper_study_30
algo: td3
backend: sbx
seeds_per_process: 5
conf_file: sweeps/paper/hopper_study_zoo.yml
n_timesteps: 150000
eval_freq: 10000
eval_episodes: 5
solved_threshold: 100
seeds:
- 10
- 11
- 12
- 13
- 14
arms:
- env: sb3_vic/Hopper-VariableGain-v0
- env: sb3_vic/Hopper-FixedGain-v0
  env_kwargs:
    kp: 10.0
- env: sb3_vic/Hopper-VariableGain-v0
  seeds:
  - 15
  - 16
  - 17
  - 18
  - 19
- env: sb3_vic/Hopper-FixedGain-v0
  env_kwargs:
    kp: 10.0
  seeds:
  - 15
  - 16
  - 17
  - 18
  - 19
- env: sb3_vic/Hopper-VariableGain-v0
  seeds:
  - 20
  - 21
  - 22
  - 23
  - 24
- env: sb3_vic/Hopper-FixedGain-v0
  env_kwargs:
    kp: 10.0
  seeds:
  - 20
  - 21
  - 22
  - 23
  - 24
- env: sb3_vic/Hopper-VariableGain-v0
  seeds:
  - 25
  - 26
  - 27
  - 28
  - 29
- env: sb3_vic/Hopper-FixedGain-v0
  env_kwargs:
    kp: 10.0
  seeds:
  - 25
  - 26
  - 27
  - 28
  - 29

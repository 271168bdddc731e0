out: sweeps/results/hopper_study
algo: td3
conf_file: sweeps/hopper_study_zoo.yml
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
arms:
- env: sb3_vic/Hopper-Torque-v0
- env: sb3_vic/Hopper-FixedGain-v0
  env_kwargs:
    kp: 5.0
- env: sb3_vic/Hopper-VariableGain-v0
- env: sb3_vic/Hopper-FixedGain-v0
  env_kwargs:
    kp:
    - 1.0
    - 3.0
    - 10.0
- env: sb3_vic/Hopper-FixedGain-Tracking-v0
- env: sb3_vic/Hopper-VariableGain-Tracking-v0
- env: sb3_vic/Hopper-Torque-v0
  seeds:
  - 5
  - 6
  - 7
  - 8
  - 9
- env: sb3_vic/Hopper-FixedGain-v0
  env_kwargs:
    kp: 5.0
  seeds:
  - 5
  - 6
  - 7
  - 8
  - 9
- env: sb3_vic/Hopper-VariableGain-v0
  seeds:
  - 5
  - 6
  - 7
  - 8
  - 9
- env: sb3_vic/Hopper-FixedGain-v0
  env_kwargs:
    kp: 10.0
  seeds:
  - 5
  - 6
  - 7
  - 8
  - 9
- env: sb3_vic/Hopper-FixedGain-v0
  env_kwargs:
    kp: 5.0
    height_reward: new_max
  seeds:
  - 0
- env: sb3_vic/Hopper-VariableGain-v0
  env_kwargs:
    height_reward: new_max
  seeds:
  - 0
- env: sb3_vic/Hopper-FixedGain-v0
  env_kwargs:
    kp: 5.0
    height_reward: new_max
  seeds:
  - 1
- env: sb3_vic/Hopper-VariableGain-v0
  env_kwargs:
    height_reward: new_max
  seeds:
  - 1
- env: sb3_vic/Hopper-FixedGain-v0
  env_kwargs:
    kp: 5.0
    height_reward: new_max
  seeds:
  - 2
- env: sb3_vic/Hopper-VariableGain-v0
  env_kwargs:
    height_reward: new_max
  seeds:
  - 2
- env: sb3_vic/Hopper-FixedGain-v0
  env_kwargs:
    kp: 5.0
    height_reward: new_max
  seeds:
  - 3
- env: sb3_vic/Hopper-VariableGain-v0
  env_kwargs:
    height_reward: new_max
  seeds:
  - 3
- env: sb3_vic/Hopper-FixedGain-v0
  env_kwargs:
    kp: 5.0
    height_reward: new_max
  seeds:
  - 4
- env: sb3_vic/Hopper-VariableGain-v0
  env_kwargs:
    height_reward: new_max
  seeds:
  - 4
- env: sb3_vic/Hopper-Torque-v0
  env_kwargs:
    height_reward: new_max

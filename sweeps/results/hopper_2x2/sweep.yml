out: /work/main/sweeps/results/hopper_2x2
backend: sbx
seeds_per_process: 5
conf_file: sweeps/tuning/hopper_2x2/tuned.yml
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
- env: sb3_vic/Hopper-VariableGain-v0
  algo: ddpg
  env_kwargs:
    action_filter: 1.0
  seeds:
  - 0
  - 1
  - 2
  - 3
  - 4
- env: sb3_vic/Hopper-FixedGain-v0
  algo: ddpg
  env_kwargs:
    kp: 10.0
    action_filter: 1.0
  seeds:
  - 0
  - 1
  - 2
  - 3
  - 4
- env: sb3_vic/Hopper-FixedGain-v0
  algo: ddpg
  env_kwargs:
    kp: 5.0
    action_filter: 1.0
  seeds:
  - 0
  - 1
  - 2
  - 3
  - 4
- env: sb3_vic/Hopper-VariableGain-v0
  algo: td3
  env_kwargs:
    action_filter: 1.0
  seeds:
  - 0
  - 1
  - 2
  - 3
  - 4
- env: sb3_vic/Hopper-FixedGain-v0
  algo: td3
  env_kwargs:
    kp: 10.0
    action_filter: 1.0
  seeds:
  - 0
  - 1
  - 2
  - 3
  - 4
- env: sb3_vic/Hopper-FixedGain-v0
  algo: td3
  env_kwargs:
    kp: 5.0
    action_filter: 1.0
  seeds:
  - 0
  - 1
  - 2
  - 3
  - 4
- env: sb3_vic/Hopper-VariableGain-v0
  algo: ddpg
  env_kwargs:
    action_filter: 0.15
  seeds:
  - 0
  - 1
  - 2
  - 3
  - 4
- env: sb3_vic/Hopper-FixedGain-v0
  algo: ddpg
  env_kwargs:
    kp: 10.0
    action_filter: 0.15
  seeds:
  - 0
  - 1
  - 2
  - 3
  - 4
- env: sb3_vic/Hopper-FixedGain-v0
  algo: ddpg
  env_kwargs:
    kp: 5.0
    action_filter: 0.15
  seeds:
  - 0
  - 1
  - 2
  - 3
  - 4
- env: sb3_vic/Hopper-VariableGain-v0
  algo: td3
  env_kwargs:
    action_filter: 0.15
  seeds:
  - 0
  - 1
  - 2
  - 3
  - 4
- env: sb3_vic/Hopper-FixedGain-v0
  algo: td3
  env_kwargs:
    kp: 10.0
    action_filter: 0.15
  seeds:
  - 0
  - 1
  - 2
  - 3
  - 4
- env: sb3_vic/Hopper-FixedGain-v0
  algo: td3
  env_kwargs:
    kp: 5.0
    action_filter: 0.15
  seeds:
  - 0
  - 1
  - 2
  - 3
  - 4
- env: sb3_vic/Hopper-VariableGain-v0
  algo: ddpg
  env_kwargs:
    action_filter: 1.0
  seeds:
  - 5
  - 6
  - 7
  - 8
  - 9
- env: sb3_vic/Hopper-FixedGain-v0
  algo: ddpg
  env_kwargs:
    kp: 10.0
    action_filter: 1.0
  seeds:
  - 5
  - 6
  - 7
  - 8
  - 9
- env: sb3_vic/Hopper-FixedGain-v0
  algo: ddpg
  env_kwargs:
    kp: 5.0
    action_filter: 1.0
  seeds:
  - 5
  - 6
  - 7
  - 8
  - 9
- env: sb3_vic/Hopper-VariableGain-v0
  algo: td3
  env_kwargs:
    action_filter: 1.0
  seeds:
  - 5
  - 6
  - 7
  - 8
  - 9
- env: sb3_vic/Hopper-FixedGain-v0
  algo: td3
  env_kwargs:
    kp: 10.0
    action_filter: 1.0
  seeds:
  - 5
  - 6
  - 7
  - 8
  - 9
- env: sb3_vic/Hopper-FixedGain-v0
  algo: td3
  env_kwargs:
    kp: 5.0
    action_filter: 1.0
  seeds:
  - 5
  - 6
  - 7
  - 8
  - 9
- env: sb3_vic/Hopper-VariableGain-v0
  algo: ddpg
  env_kwargs:
    action_filter: 0.15
  seeds:
  - 5
  - 6
  - 7
  - 8
  - 9
- env: sb3_vic/Hopper-FixedGain-v0
  algo: ddpg
  env_kwargs:
    kp: 10.0
    action_filter: 0.15
  seeds:
  - 5
  - 6
  - 7
  - 8
  - 9
- env: sb3_vic/Hopper-FixedGain-v0
  algo: ddpg
  env_kwargs:
    kp: 5.0
    action_filter: 0.15
  seeds:
  - 5
  - 6
  - 7
  - 8
  - 9
- env: sb3_vic/Hopper-VariableGain-v0
  algo: td3
  env_kwargs:
    action_filter: 0.15
  seeds:
  - 5
  - 6
  - 7
  - 8
  - 9
- env: sb3_vic/Hopper-FixedGain-v0
  algo: td3
  env_kwargs:
    kp: 10.0
    action_filter: 0.15
  seeds:
  - 5
  - 6
  - 7
  - 8
  - 9
- env: sb3_vic/Hopper-FixedGain-v0
  algo: td3
  env_kwargs:
    kp: 5.0
    action_filter: 0.15
  seeds:
  - 5
  - 6
  - 7
  - 8
  - 9

out: /work/main/sweeps/results/hopper_randomized
algo: td3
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
- env: sb3_vic/Hopper-VariableGain-v0
  env_kwargs:
    actuator: randomized
  seeds:
  - 0
- env: sb3_vic/Hopper-FixedGain-v0
  env_kwargs:
    kp: 10.0
    actuator: randomized
  seeds:
  - 0
- env: sb3_vic/Hopper-VariableGain-v0
  seeds:
  - 0
- env: sb3_vic/Hopper-FixedGain-v0
  env_kwargs:
    kp: 10.0
  seeds:
  - 0
- env: sb3_vic/Hopper-VariableGain-v0
  env_kwargs:
    actuator: randomized
  seeds:
  - 1
- env: sb3_vic/Hopper-FixedGain-v0
  env_kwargs:
    kp: 10.0
    actuator: randomized
  seeds:
  - 1
- env: sb3_vic/Hopper-VariableGain-v0
  seeds:
  - 1
- env: sb3_vic/Hopper-FixedGain-v0
  env_kwargs:
    kp: 10.0
  seeds:
  - 1
- env: sb3_vic/Hopper-VariableGain-v0
  env_kwargs:
    actuator: randomized
  seeds:
  - 2
- env: sb3_vic/Hopper-FixedGain-v0
  env_kwargs:
    kp: 10.0
    actuator: randomized
  seeds:
  - 2
- env: sb3_vic/Hopper-VariableGain-v0
  seeds:
  - 2
- env: sb3_vic/Hopper-FixedGain-v0
  env_kwargs:
    kp: 10.0
  seeds:
  - 2
- env: sb3_vic/Hopper-VariableGain-v0
  env_kwargs:
    actuator: randomized
  seeds:
  - 3
- env: sb3_vic/Hopper-FixedGain-v0
  env_kwargs:
    kp: 10.0
    actuator: randomized
  seeds:
  - 3
- env: sb3_vic/Hopper-VariableGain-v0
  seeds:
  - 3
- env: sb3_vic/Hopper-FixedGain-v0
  env_kwargs:
    kp: 10.0
  seeds:
  - 3
- env: sb3_vic/Hopper-VariableGain-v0
  env_kwargs:
    actuator: randomized
  seeds:
  - 4
- env: sb3_vic/Hopper-FixedGain-v0
  env_kwargs:
    kp: 10.0
    actuator: randomized
  seeds:
  - 4
- env: sb3_vic/Hopper-VariableGain-v0
  seeds:
  - 4
- env: sb3_vic/Hopper-FixedGain-v0
  env_kwargs:
    kp: 10.0
  seeds:
  - 4
- env: sb3_vic/Hopper-VariableGain-v0
  env_kwargs:
    actuator: randomized
  seeds:
  - 5
- env: sb3_vic/Hopper-FixedGain-v0
  env_kwargs:
    kp: 10.0
    actuator: randomized
  seeds:
  - 5
- env: sb3_vic/Hopper-VariableGain-v0
  seeds:
  - 5
- env: sb3_vic/Hopper-FixedGain-v0
  env_kwargs:
    kp: 10.0
  seeds:
  - 5
- env: sb3_vic/Hopper-VariableGain-v0
  env_kwargs:
    actuator: randomized
  seeds:
  - 6
- env: sb3_vic/Hopper-FixedGain-v0
  env_kwargs:
    kp: 10.0
    actuator: randomized
  seeds:
  - 6
- env: sb3_vic/Hopper-VariableGain-v0
  seeds:
  - 6
- env: sb3_vic/Hopper-FixedGain-v0
  env_kwargs:
    kp: 10.0
  seeds:
  - 6
- env: sb3_vic/Hopper-VariableGain-v0
  env_kwargs:
    actuator: randomized
  seeds:
  - 7
- env: sb3_vic/Hopper-FixedGain-v0
  env_kwargs:
    kp: 10.0
    actuator: randomized
  seeds:
  - 7
- env: sb3_vic/Hopper-VariableGain-v0
  seeds:
  - 7
- env: sb3_vic/Hopper-FixedGain-v0
  env_kwargs:
    kp: 10.0
  seeds:
  - 7
- env: sb3_vic/Hopper-VariableGain-v0
  env_kwargs:
    actuator: randomized
  seeds:
  - 8
- env: sb3_vic/Hopper-FixedGain-v0
  env_kwargs:
    kp: 10.0
    actuator: randomized
  seeds:
  - 8
- env: sb3_vic/Hopper-VariableGain-v0
  seeds:
  - 8
- env: sb3_vic/Hopper-FixedGain-v0
  env_kwargs:
    kp: 10.0
  seeds:
  - 8
- env: sb3_vic/Hopper-VariableGain-v0
  env_kwargs:
    actuator: randomized
  seeds:
  - 9
- env: sb3_vic/Hopper-FixedGain-v0
  env_kwargs:
    kp: 10.0
    actuator: randomized
  seeds:
  - 9
- env: sb3_vic/Hopper-VariableGain-v0
  seeds:
  - 9
- env: sb3_vic/Hopper-FixedGain-v0
  env_kwargs:
    kp: 10.0
  seeds:
  - 9
- env: sb3_vic/Hopper-VariableGain-Tracking-v0
  env_kwargs:
    actuator: randomized
  seeds:
  - 0
- env: sb3_vic/Hopper-FixedGain-Tracking-v0
  env_kwargs:
    kp: 10.0
    actuator: randomized
  seeds:
  - 0
- env: sb3_vic/Hopper-VariableGain-Tracking-v0
  env_kwargs:
    actuator: randomized
  seeds:
  - 1
- env: sb3_vic/Hopper-FixedGain-Tracking-v0
  env_kwargs:
    kp: 10.0
    actuator: randomized
  seeds:
  - 1
- env: sb3_vic/Hopper-VariableGain-Tracking-v0
  env_kwargs:
    actuator: randomized
  seeds:
  - 2
- env: sb3_vic/Hopper-FixedGain-Tracking-v0
  env_kwargs:
    kp: 10.0
    actuator: randomized
  seeds:
  - 2
- env: sb3_vic/Hopper-VariableGain-Tracking-v0
  env_kwargs:
    actuator: randomized
  seeds:
  - 3
- env: sb3_vic/Hopper-FixedGain-Tracking-v0
  env_kwargs:
    kp: 10.0
    actuator: randomized
  seeds:
  - 3
- env: sb3_vic/Hopper-VariableGain-Tracking-v0
  env_kwargs:
    actuator: randomized
  seeds:
  - 4
- env: sb3_vic/Hopper-FixedGain-Tracking-v0
  env_kwargs:
    kp: 10.0
    actuator: randomized
  seeds:
  - 4
- env: sb3_vic/Hopper-VariableGain-Tracking-v0
  env_kwargs:
    actuator: randomized
  seeds:
  - 5
- env: sb3_vic/Hopper-FixedGain-Tracking-v0
  env_kwargs:
    kp: 10.0
    actuator: randomized
  seeds:
  - 5
- env: sb3_vic/Hopper-VariableGain-Tracking-v0
  env_kwargs:
    actuator: randomized
  seeds:
  - 6
- env: sb3_vic/Hopper-FixedGain-Tracking-v0
  env_kwargs:
    kp: 10.0
    actuator: randomized
  seeds:
  - 6
- env: sb3_vic/Hopper-VariableGain-Tracking-v0
  env_kwargs:
    actuator: randomized
  seeds:
  - 7
- env: sb3_vic/Hopper-FixedGain-Tracking-v0
  env_kwargs:
    kp: 10.0
    actuator: randomized
  seeds:
  - 7
- env: sb3_vic/Hopper-VariableGain-Tracking-v0
  env_kwargs:
    actuator: randomized
  seeds:
  - 8
- env: sb3_vic/Hopper-FixedGain-Tracking-v0
  env_kwargs:
    kp: 10.0
    actuator: randomized
  seeds:
  - 8
- env: sb3_vic/Hopper-VariableGain-Tracking-v0
  env_kwargs:
    actuator: randomized
  seeds:
  - 9
- env: sb3_vic/Hopper-FixedGain-Tracking-v0
  env_kwargs:
    kp: 10.0
    actuator: randomized
  seeds:
  - 9

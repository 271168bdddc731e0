out: /work/main/sweeps/results/arm_randomized_height
algo: sac
backend: sbx
n_timesteps: 300000
seeds:
- 0
- 1
- 2
- 3
- 4
eval_freq: 10000
eval_episodes: 5
arms:
- env: sb3_vic/KukaCircleHeight-VariableGain-v0
  env_kwargs:
    circle: &id001
      per_seed:
      - 0
      - 1
      - 2
      - 3
      - 4
      - 5
    actuator: randomized
  seeds:
  - 0
- env: sb3_vic/KukaCircleHeight-FixedGain-v0
  env_kwargs:
    circle: *id001
    kp: &id002
    - - 90.0
      - 90.0
      - 45.0
      - 45.0
      - 15.0
      - 9.0
      - 3.0
    actuator: randomized
  seeds:
  - 0
- env: sb3_vic/KukaCircleHeight-VariableGain-v0
  env_kwargs: &id003
    circle: *id001
  seeds:
  - 0
- env: sb3_vic/KukaCircleHeight-FixedGain-v0
  env_kwargs: &id004
    circle: *id001
    kp: *id002
  seeds:
  - 0
- env: sb3_vic/KukaCircleHeight-Torque-v0
  env_kwargs:
    circle: *id001
    actuator: randomized
  seeds:
  - 0
- env: sb3_vic/KukaCircleHeight-Torque-v0
  env_kwargs: *id003
  seeds:
  - 0
- env: sb3_vic/KukaCircleHeight-VariableGain-v0
  env_kwargs:
    circle: *id001
    actuator: randomized
  seeds:
  - 1
- env: sb3_vic/KukaCircleHeight-FixedGain-v0
  env_kwargs:
    circle: *id001
    kp: *id002
    actuator: randomized
  seeds:
  - 1
- env: sb3_vic/KukaCircleHeight-VariableGain-v0
  env_kwargs: *id003
  seeds:
  - 1
- env: sb3_vic/KukaCircleHeight-FixedGain-v0
  env_kwargs: *id004
  seeds:
  - 1
- env: sb3_vic/KukaCircleHeight-Torque-v0
  env_kwargs:
    circle: *id001
    actuator: randomized
  seeds:
  - 1
- env: sb3_vic/KukaCircleHeight-Torque-v0
  env_kwargs: *id003
  seeds:
  - 1
- env: sb3_vic/KukaCircleHeight-VariableGain-v0
  env_kwargs:
    circle: *id001
    actuator: randomized
  seeds:
  - 2
- env: sb3_vic/KukaCircleHeight-FixedGain-v0
  env_kwargs:
    circle: *id001
    kp: *id002
    actuator: randomized
  seeds:
  - 2
- env: sb3_vic/KukaCircleHeight-VariableGain-v0
  env_kwargs: *id003
  seeds:
  - 2
- env: sb3_vic/KukaCircleHeight-FixedGain-v0
  env_kwargs: *id004
  seeds:
  - 2
- env: sb3_vic/KukaCircleHeight-Torque-v0
  env_kwargs:
    circle: *id001
    actuator: randomized
  seeds:
  - 2
- env: sb3_vic/KukaCircleHeight-Torque-v0
  env_kwargs: *id003
  seeds:
  - 2
- env: sb3_vic/KukaCircleHeight-VariableGain-v0
  env_kwargs:
    circle: *id001
    actuator: randomized
  seeds:
  - 3
- env: sb3_vic/KukaCircleHeight-FixedGain-v0
  env_kwargs:
    circle: *id001
    kp: *id002
    actuator: randomized
  seeds:
  - 3
- env: sb3_vic/KukaCircleHeight-VariableGain-v0
  env_kwargs: *id003
  seeds:
  - 3
- env: sb3_vic/KukaCircleHeight-FixedGain-v0
  env_kwargs: *id004
  seeds:
  - 3
- env: sb3_vic/KukaCircleHeight-Torque-v0
  env_kwargs:
    circle: *id001
    actuator: randomized
  seeds:
  - 3
- env: sb3_vic/KukaCircleHeight-Torque-v0
  env_kwargs: *id003
  seeds:
  - 3
- env: sb3_vic/KukaCircleHeight-VariableGain-v0
  env_kwargs:
    circle: *id001
    actuator: randomized
  seeds:
  - 4
- env: sb3_vic/KukaCircleHeight-FixedGain-v0
  env_kwargs:
    circle: *id001
    kp: *id002
    actuator: randomized
  seeds:
  - 4
- env: sb3_vic/KukaCircleHeight-VariableGain-v0
  env_kwargs: *id003
  seeds:
  - 4
- env: sb3_vic/KukaCircleHeight-FixedGain-v0
  env_kwargs: *id004
  seeds:
  - 4
- env: sb3_vic/KukaCircleHeight-Torque-v0
  env_kwargs:
    circle: *id001
    actuator: randomized
  seeds:
  - 4
- env: sb3_vic/KukaCircleHeight-Torque-v0
  env_kwargs: *id003
  seeds:
  - 4

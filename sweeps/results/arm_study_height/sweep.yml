out: /work/main/sweeps/results/arm_study_height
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
seeds_per_process: 2
arms:
- env: sb3_vic/KukaCircleHeight-VariableGain-v0
  env_kwargs: &id001
    circle: &id002
      per_seed:
      - 0
      - 1
      - 2
      - 3
      - 4
      - 5
  seeds:
  - 0
- env: sb3_vic/KukaCircleHeight-FixedGain-v0
  env_kwargs: *id001
  seeds:
  - 0
- env: sb3_vic/KukaCircleHeight-Torque-v0
  env_kwargs: *id001
  seeds:
  - 0
- env: sb3_vic/KukaCircleHeight-VariableGain-v0
  env_kwargs: *id001
  seeds:
  - 1
- env: sb3_vic/KukaCircleHeight-FixedGain-v0
  env_kwargs: *id001
  seeds:
  - 1
- env: sb3_vic/KukaCircleHeight-Torque-v0
  env_kwargs: *id001
  seeds:
  - 1
- env: sb3_vic/KukaCircleHeight-VariableGain-v0
  env_kwargs: *id001
  seeds:
  - 2
- env: sb3_vic/KukaCircleHeight-FixedGain-v0
  env_kwargs: *id001
  seeds:
  - 2
- env: sb3_vic/KukaCircleHeight-Torque-v0
  env_kwargs: *id001
  seeds:
  - 2
- env: sb3_vic/KukaCircleHeight-VariableGain-v0
  env_kwargs: *id001
  seeds:
  - 3
- env: sb3_vic/KukaCircleHeight-FixedGain-v0
  env_kwargs: *id001
  seeds:
  - 3
- env: sb3_vic/KukaCircleHeight-Torque-v0
  env_kwargs: *id001
  seeds:
  - 3
- env: sb3_vic/KukaCircleHeight-VariableGain-v0
  env_kwargs: *id001
  seeds:
  - 4
- env: sb3_vic/KukaCircleHeight-FixedGain-v0
  env_kwargs: *id001
  seeds:
  - 4
- env: sb3_vic/KukaCircleHeight-Torque-v0
  env_kwargs: *id001
  seeds:
  - 4
- env: sb3_vic/KukaCircleHeight-CartesianVariableGain-v0
  env_kwargs: *id001
  seeds:
  - 0
  - 1
  - 2
  - 3
  - 4
- env: sb3_vic/KukaCircleHeight-CartesianFixedGain-v0
  env_kwargs:
    circle: *id002
    kx:
    - - 150.0
      - 150.0
      - 150.0
  seeds:
  - 0
  - 1
  - 2
  - 3
  - 4
- env: sb3_vic/KukaCircleHeight-FixedGain-v0
  env_kwargs: &id003
    circle: *id002
    kp:
    - - 90.0
      - 90.0
      - 45.0
      - 45.0
      - 15.0
      - 9.0
      - 3.0
  seeds:
  - 0
- env: sb3_vic/KukaCircleHeight-FixedGain-v0
  env_kwargs: *id003
  seeds:
  - 1
- env: sb3_vic/KukaCircleHeight-FixedGain-v0
  env_kwargs: *id003
  seeds:
  - 2
- env: sb3_vic/KukaCircleHeight-FixedGain-v0
  env_kwargs: *id003
  seeds:
  - 3
- env: sb3_vic/KukaCircleHeight-FixedGain-v0
  env_kwargs: *id003
  seeds:
  - 4
- env: sb3_vic/KukaCircleHeight-VariableGain-v0
  env_kwargs: *id001
  seeds:
  - 5
- env: sb3_vic/KukaCircleHeight-FixedGain-v0
  env_kwargs: *id003
  seeds:
  - 5
- env: sb3_vic/KukaCircleHeight-VariableGain-v0
  env_kwargs: *id001
  seeds:
  - 6
- env: sb3_vic/KukaCircleHeight-FixedGain-v0
  env_kwargs: *id003
  seeds:
  - 6
- env: sb3_vic/KukaCircleHeight-VariableGain-v0
  env_kwargs: *id001
  seeds:
  - 7
- env: sb3_vic/KukaCircleHeight-FixedGain-v0
  env_kwargs: *id003
  seeds:
  - 7
- env: sb3_vic/KukaCircleHeight-VariableGain-v0
  env_kwargs: *id001
  seeds:
  - 8
- env: sb3_vic/KukaCircleHeight-FixedGain-v0
  env_kwargs: *id003
  seeds:
  - 8
- env: sb3_vic/KukaCircleHeight-VariableGain-v0
  env_kwargs: *id001
  seeds:
  - 9
- env: sb3_vic/KukaCircleHeight-FixedGain-v0
  env_kwargs: *id003
  seeds:
  - 9

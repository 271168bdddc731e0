out: sweeps/results/arm_study_stiffness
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
- env: sb3_vic/KukaCircleStiffness-VariableGain-v0
  env_kwargs: &id002
    circle: &id001
      per_seed:
      - 0
      - 1
      - 2
      - 3
      - 4
      - 5
  seeds:
  - 0
- env: sb3_vic/KukaCircleStiffness-FixedGain-v0
  env_kwargs: &id003
    circle: *id001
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
- env: sb3_vic/KukaCircleStiffness-Torque-v0
  env_kwargs: *id002
  seeds:
  - 0
- env: sb3_vic/KukaCircleStiffness-VariableGain-v0
  env_kwargs: *id002
  seeds:
  - 1
- env: sb3_vic/KukaCircleStiffness-FixedGain-v0
  env_kwargs: *id003
  seeds:
  - 1
- env: sb3_vic/KukaCircleStiffness-Torque-v0
  env_kwargs: *id002
  seeds:
  - 1
- env: sb3_vic/KukaCircleStiffness-VariableGain-v0
  env_kwargs: *id002
  seeds:
  - 2
- env: sb3_vic/KukaCircleStiffness-FixedGain-v0
  env_kwargs: *id003
  seeds:
  - 2
- env: sb3_vic/KukaCircleStiffness-Torque-v0
  env_kwargs: *id002
  seeds:
  - 2
- env: sb3_vic/KukaCircleStiffness-VariableGain-v0
  env_kwargs: *id002
  seeds:
  - 3
- env: sb3_vic/KukaCircleStiffness-FixedGain-v0
  env_kwargs: *id003
  seeds:
  - 3
- env: sb3_vic/KukaCircleStiffness-Torque-v0
  env_kwargs: *id002
  seeds:
  - 3
- env: sb3_vic/KukaCircleStiffness-VariableGain-v0
  env_kwargs: *id002
  seeds:
  - 4
- env: sb3_vic/KukaCircleStiffness-FixedGain-v0
  env_kwargs: *id003
  seeds:
  - 4
- env: sb3_vic/KukaCircleStiffness-Torque-v0
  env_kwargs: *id002
  seeds:
  - 4

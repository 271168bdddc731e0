out: /work/main/sweeps/results/panda_study_height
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
- env: sb3_vic/PandaCircleHeight-FixedGain-v0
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
  - 1
- env: sb3_vic/PandaCircleHeight-FixedGain-v0
  env_kwargs:
    circle: *id001
    kp:
    - - 180.0
      - 180.0
      - 180.0
      - 180.0
      - 75.0
      - 45.0
      - 15.0
  seeds:
  - 0
  - 1
- env: sb3_vic/PandaCircleHeight-FixedGain-v0
  env_kwargs:
    circle: *id001
    kp:
    - - 60.0
      - 60.0
      - 60.0
      - 60.0
      - 25.0
      - 15.0
      - 5.0
  seeds:
  - 0
  - 1
  - 2
  - 3
  - 4
- env: sb3_vic/PandaCircleHeight-VariableGain-v0
  env_kwargs: *id002
  seeds:
  - 0
  - 1
  - 2
  - 3
  - 4
- env: sb3_vic/PandaCircleHeight-Torque-v0
  env_kwargs: *id002
  seeds:
  - 0
  - 1
  - 2
  - 3
  - 4

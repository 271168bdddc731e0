out: sweeps/results/arm_fixed_kp
algo: sac
backend: sbx
n_timesteps: 300000
seeds:
- 0
- 1
eval_freq: 10000
eval_episodes: 5
arms:
- env: sb3_vic/KukaCircleHeight-FixedGain-v0
  env_kwargs:
    kp:
    - - 30.0
      - 30.0
      - 15.0
      - 15.0
      - 5.0
      - 3.0
      - 1.0
    circle:
      per_seed:
      - 0
      - 1
      - 2
      - 3
      - 4
      - 5
- env: sb3_vic/KukaCircleHeight-FixedGain-v0
  env_kwargs:
    kp:
    - - 90.0
      - 90.0
      - 45.0
      - 45.0
      - 15.0
      - 9.0
      - 3.0
    circle:
      per_seed:
      - 0
      - 1
      - 2
      - 3
      - 4
      - 5

out: /work/main/sweeps/results/arm_cartesian_kx
algo: sac
backend: sbx
n_timesteps: 300000
seeds:
- 0
- 1
eval_freq: 10000
eval_episodes: 5
seeds_per_process: 2
arms:
- env: sb3_vic/KukaCircleHeight-CartesianFixedGain-v0
  env_kwargs:
    circle:
      per_seed:
      - 0
      - 1
      - 2
      - 3
      - 4
      - 5
- env: sb3_vic/KukaCircleHeight-CartesianFixedGain-v0
  env_kwargs:
    kx:
    - - 150.0
      - 150.0
      - 150.0
    circle:
      per_seed:
      - 0
      - 1
      - 2
      - 3
      - 4
      - 5
- env: sb3_vic/KukaCircleHeight-CartesianFixedGain-v0
  env_kwargs:
    kx:
    - - 50.0
      - 50.0
      - 50.0
    circle:
      per_seed:
      - 0
      - 1
      - 2
      - 3
      - 4
      - 5

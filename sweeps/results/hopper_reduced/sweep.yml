out: sweeps/results/hopper_reduced
algo: td3
n_timesteps: 30000
eval_freq: 5000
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
  seeds:
  - 0
  - 1
  - 2
- env: sb3_vic/Hopper-FixedGain-Tracking-v0
  seeds:
  - 0
  - 1
  - 2
- env: sb3_vic/Hopper-VariableGain-Tracking-v0
  seeds:
  - 0
  - 1
  - 2

out: sweeps/results/hopper_packaged_check
algo: td3
n_timesteps: 30000
seeds:
- 1
- 2
- 3
eval_freq: 5000
eval_episodes: 5
arms:
- env: sb3_vic/Hopper-Torque-v0
- env: sb3_vic/Hopper-FixedGain-v0
- env: sb3_vic/Hopper-VariableGain-v0

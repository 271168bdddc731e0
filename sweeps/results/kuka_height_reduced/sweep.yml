out: sweeps/results/kuka_height_reduced
algo: td3
n_timesteps: 20000
eval_freq: 5000
eval_episodes: 5
solved_threshold: 0
seeds:
- 0
- 1
- 2
- 3
- 4
arms:
- env: sb3_vic/KukaCircleHeight-Torque-v0
- env: sb3_vic/KukaCircleHeight-FixedGain-v0
- env: sb3_vic/KukaCircleHeight-VariableGain-v0

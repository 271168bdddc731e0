out: sweeps/results/kuka_td3
algo: td3
backend: sbx
n_timesteps: 300000
seeds:
- 0
- 1
- 2
eval_freq: 10000
eval_episodes: 5
arms:
- env: sb3_vic/KukaCircleHeight-VariableGain-v0

out: sweeps/results/kuka_ablation_tool
algo: sac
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
  env_kwargs:
    circle:
      per_seed:
      - 0
      - 1
      - 2
      - 3
      - 4
      - 5
    tool: flange

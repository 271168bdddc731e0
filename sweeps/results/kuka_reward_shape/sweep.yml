out: sweeps/results/kuka_reward_shape
algo: td3
n_timesteps: 200000
seeds:
- 0
- 1
- 2
eval_freq: 10000
eval_episodes: 5
arms:
- env: sb3_vic/KukaCircleHeight-VariableGain-v0
  env_kwargs:
    reward: kernel
  seeds:
  - 0
- env: sb3_vic/KukaCircleHeight-VariableGain-v0
  env_kwargs:
    reward: linear
  seeds:
  - 0
- env: sb3_vic/KukaCircleHeight-VariableGain-v0
  env_kwargs:
    reward: kernel
    target_map: incremental
    target_span: 0.05
  seeds:
  - 0
- env: sb3_vic/KukaCircleHeight-VariableGain-v0
  env_kwargs:
    reward: linear
    target_map: incremental
    target_span: 0.05
  seeds:
  - 0

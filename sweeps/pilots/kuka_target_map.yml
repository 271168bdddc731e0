# Issue 13, point 1: which target map lets TD3 learn the arm? KukaCircleHeight, variable gains,
# the packaged TD3 entry, 3 seeds, 60k steps (about 5 min per trial, two side by side here).
out: sweeps/results/kuka_target_map
algo: td3
n_timesteps: 60000
seeds: [0, 1, 2]
eval_freq: 10000
eval_episodes: 5
arms:
  - env: sb3_vic/KukaCircleHeight-VariableGain-v0
    env_kwargs: {target_map: range}
  - env: sb3_vic/KukaCircleHeight-VariableGain-v0
    env_kwargs: {target_map: nominal, target_span: 0.5}
  - env: sb3_vic/KukaCircleHeight-VariableGain-v0
    env_kwargs: {target_map: relative, target_span: 0.1}

# Issue 13, point 2: does a bounded kernel reward (after the authors' environment code) let TD3 learn to
# draw the circle, where the linear reward's policies press still on the table? KukaCircleHeight, variable
# gains, the relative target map (the arm's default), the packaged TD3 entry, 200k steps.
# Judged on the robot's solved criteria and circle progress, not the return: the two shapes' returns
# are on different scales.
out: sweeps/results/kuka_reward_shape
algo: td3
n_timesteps: 200000
seeds: [0, 1, 2]
eval_freq: 10000
eval_episodes: 5
arms:
  - env: sb3_vic/KukaCircleHeight-VariableGain-v0
    env_kwargs: {reward: kernel}
    seeds: [0]
  - env: sb3_vic/KukaCircleHeight-VariableGain-v0
    env_kwargs: {reward: linear}
    seeds: [0]
  # round 2: the incremental target map (a = 0 holds the target), under both rewards
  - env: sb3_vic/KukaCircleHeight-VariableGain-v0
    env_kwargs: {reward: kernel, target_map: incremental, target_span: 0.05}
    seeds: [0]
  - env: sb3_vic/KukaCircleHeight-VariableGain-v0
    env_kwargs: {reward: linear, target_map: incremental, target_span: 0.05}
    seeds: [0]

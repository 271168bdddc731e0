# Issue 14, point 2: which impact penalty? Hopper-VariableGain, the packaged TD3 entry, 60k steps, seeds
# 0-2, judged on the landing ratio (peak over a passive leg's for the same fall), hops and jump height.
# The default ("excess": force above 10 body weights) is sweeps/results/hopper_smoothness's first arm,
# same code and seeds. Here: the authors' shape ("above_limit": the whole force once above 10 body
# weights) and "over_passive" (the force above a passive leg's peak for the same fall).
# Rule, written before the results: the default becomes the shape with the lowest median landing ratio
# among those whose seeds hop (solved) about as often as the default's; ties keep the default.
out: sweeps/results/hopper_impact
algo: td3
n_timesteps: 60000
seeds: [0, 1, 2]
eval_freq: 10000
eval_episodes: 5
arms:
  - env: sb3_vic/Hopper-VariableGain-v0
    env_kwargs: {impact_shape: over_passive}
  - env: sb3_vic/Hopper-VariableGain-v0
    env_kwargs: {impact_shape: above_limit}

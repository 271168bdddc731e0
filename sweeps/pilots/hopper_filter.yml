# Issue 14, point 2: the two options the smoothness pilot (sweeps/pilots/hopper_smoothness.yml) left to try,
# at today's defaults (impact_shape "above_limit"). Hopper-VariableGain, the packaged TD3 entry, 60k
# steps, seeds 0-2, as in that pilot. There the action filter alone (alpha 0.3) came closest: gain
# chatter 0.21-0.35, median 0.30, every seed hopping; the low penalty alone halved the chatter (0.40).
# Here: alpha 0.3 with the low penalty, and alpha 0.15 alone (a time constant of about 6 env steps,
# 100 ms; the filtered action moves by alpha times its gap per step, so chatter should roughly halve).
# Baseline: sweeps/results/hopper_impact's "above_limit" arm (same id, entry, seeds and code: that
# shape is today's default and the filter is off by default): gain chatter 0.49, 3.0 hops, every seed
# solved, landing ratio 1.07.
# Rule, written before the results: the default becomes an option whose median gain chatter is below
# 0.2 while every seed still hops (solved, as the baseline's 3 of 3) with a median of at least 2.4 hops
# per episode (0.8x the baseline's 3.0); if both do, the one with the lower median landing ratio; if
# neither, smoothing stays off.
out: sweeps/results/hopper_filter
algo: td3
n_timesteps: 60000
seeds: [0, 1, 2]
eval_freq: 10000
eval_episodes: 5
arms:
  - env: sb3_vic/Hopper-VariableGain-v0
    env_kwargs: {action_filter: 0.3, target_smoothness_weight: 0.1, gain_smoothness_weight: 0.003}
  - env: sb3_vic/Hopper-VariableGain-v0
    env_kwargs: {action_filter: 0.15}

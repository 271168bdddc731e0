# Issue 14, point 2: do the optional smoothness terms on the commands remove the variable-gain
# hopper's chatter, and at what cost in hops and landing ratio? Hopper-VariableGain, the packaged TD3
# entry, 60k steps, seeds 0-2, three levels: off (today's default), low and high. Each level weights
# ||dq_des||^2 (rad^2 per step, about 1.3 today) and ||dKp||^2 ((Nm/rad)^2 per step, about 30 today)
# so that chatter at today's level would cost about 0.1-0.2 (low) and 0.6-0.7 (high) per step, against
# a height reward of about 0.5 per step.
# Rule, written when 5 of the 9 trials had finished (none of the high level): the default becomes the
# lowest level whose median gain chatter is
# below 0.2 (Kp moving by less than a fifth of its mean per step) while its seeds still hop (solved)
# about as often as without the terms; if no level does both, the terms stay off.
out: sweeps/results/hopper_smoothness
algo: td3
n_timesteps: 60000
seeds: [0, 1, 2]
eval_freq: 10000
eval_episodes: 5
arms:
  - env: sb3_vic/Hopper-VariableGain-v0
  - env: sb3_vic/Hopper-VariableGain-v0
    env_kwargs: {target_smoothness_weight: 0.1, gain_smoothness_weight: 0.003}
  - env: sb3_vic/Hopper-VariableGain-v0
    env_kwargs: {target_smoothness_weight: 0.5, gain_smoothness_weight: 0.02}
  # added after the high level's first seed stopped hopping: a middle level
  - env: sb3_vic/Hopper-VariableGain-v0
    env_kwargs: {target_smoothness_weight: 0.25, gain_smoothness_weight: 0.008}
  # added with the high level's results (no seed hops): a first-order low-pass on the action instead of a
  # penalty (alpha 0.3: a time constant of about 2.3 env steps, 37 ms), no smoothness terms
  - env: sb3_vic/Hopper-VariableGain-v0
    env_kwargs: {action_filter: 0.3}

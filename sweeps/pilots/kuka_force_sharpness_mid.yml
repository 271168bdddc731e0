# Issue 13, point 2: a kernel force term between the authors' sharpness above the target and the sharp one.
# Sharpness 0.2 above the target (the authors'): SAC circles on pace within 2.9 cm and presses 11-13 N
# (sweeps/results/kuka_sac_contact, seeds 0 and 1, 200k: force error 6.0 and 8.3 N). Sharpness 2:
# SAC presses within 0.7-1.5 N and mostly stands (sweeps/results/kuka_force_sharpness, progress
# 0.27 and 0.24 at 120k). Sharpness 0.6 is about their geometric mean: 12.5 N keeps 0.20 of the
# term's 0.5 (0.37 at 0.2, 0.025 at 2) and 6.5 N keeps 0.42 (0.47 at 0.2, 0.27 at 2).
# Rule, written before the results (the same as the sharp pilot's): kept (and run on 5 seeds) if the
# final measurement of either seed has a mean force error below 1.5 N with circle progress >= 0.25
# and in contact >= 90 %.
# KukaCircleHeight, variable gains, relative map, SAC packaged entry, seeds 0 and 1, 120k steps.
out: sweeps/results/kuka_force_sharpness_mid
algo: sac
n_timesteps: 120000
seeds: [0, 1]
eval_freq: 10000
eval_episodes: 5
arms:
  - env: sb3_vic/KukaCircleHeight-VariableGain-v0
    env_kwargs: {reward: kernel, velocity_weight: 3.0, velocity_in_contact: true, force_sharpness_above: 0.6}

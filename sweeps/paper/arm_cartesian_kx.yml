# Issue 41, point 5: the arm's best fixed Cartesian gain, chosen the way sweeps/paper/arm_fixed_kp.yml chose the joint
# study's: the id's default stiffness and two softer ones, on the height panel's env, learner, budget and circles,
# seeds 0 and 1.
#   python -m sb3_vic.sweep sweeps/paper/arm_cartesian_kx.yml --max-workers 2
#   python -m sb3_vic.report sweeps/results/arm_cartesian_kx
# KukaCircleHeight-CartesianFixedGain (plain form, the tool point commanded, orientation held at 50/50/10 Nm/rad,
# targets x + a * 5 cm) at kx 500 N/m (the default), 150 (0.3x) and 50 (0.1x) per position axis; SAC on SBX, the
# packaged entry (the same as the joint ids'), 300k steps, seed s on circle s; the two seeds of a gain in one
# process (seeds_per_process 2). 6 trials, about 3 groups of 35-45 minutes, two side by side.
# Rule, written on 2026-12-19 before any trial ran:
# - The gain with the higher median final return over the two seeds is the Cartesian best fixed gain (ties: the
#   stiffer). Its two trials are copied into sweeps/results/arm_study_height (the same config, which the sweep
#   checks when it resumes) and its seeds 2-4 run there, so that one report compares the five arms on the same seeds.
# - Whatever it finds is reported, also if no gain solves: then the panel's Cartesian fixed arm is the default
#   500 N/m and docs/TASK_SPACE.md says that softer gains did not solve either.
# Cost measured on 2026-12-19: the first group (2 seeds) reached 170k steps in 62 minutes beside another group and
# the test suite, so a group takes ~1.8 h rather than the 35-45 minutes estimated above (the benchmark's rate).
# Chosen on 2026-12-19: kx 150 N/m (median final return of seeds 0-1: 1652, against 1412 at 500 N/m and 1216 at
# 50 N/m); groups 2 and 3 ran side by side, 3,317 s and 3,283 s (a group of 2 beside a group of 2: ~55 minutes).
out: sweeps/results/arm_cartesian_kx
algo: sac
backend: sbx
n_timesteps: 300000
seeds: [0, 1]
eval_freq: 10000
eval_episodes: 5
seeds_per_process: 2
arms:
  - {env: sb3_vic/KukaCircleHeight-CartesianFixedGain-v0, env_kwargs: {circle: {per_seed: [0, 1, 2, 3, 4, 5]}}}
  - {env: sb3_vic/KukaCircleHeight-CartesianFixedGain-v0, env_kwargs: {kx: [[150.0, 150.0, 150.0]], circle: {per_seed: [0, 1, 2, 3, 4, 5]}}}
  - {env: sb3_vic/KukaCircleHeight-CartesianFixedGain-v0, env_kwargs: {kx: [[50.0, 50.0, 50.0]], circle: {per_seed: [0, 1, 2, 3, 4, 5]}}}

# Issue 43, point 3: does training in groups learn as well as one seed a process, at a study's scale?
#   python -m sb3_vic.sweep sweeps/paper/hopper_groups_check.yml --max-workers 2
#   python -m sb3_vic.report sweeps/results/hopper_groups_check
# The hopper study's best fixed gain (Kp 10, 10 seeds, its tuned entry in hopper_study_zoo.yml: [128, 128],
# train_freq 4, gradient_steps -1), rerun on SBX in two groups of 5 seeds (seeds_per_process: 5), 150k steps,
# the study's evaluation. Its single-seed trials are sweeps/results/hopper_study's Kp 10 seeds 0-9 (SB3, one
# seed a process): final return 230 [220, 239], 10 of 10 solved.
# Rule, written on 2026-12-18 before any trial ran:
# - The check passes when P(grouped > single) on the final returns (rliable's probability of improvement,
#   stratified bootstrap, as the report computes it) has a 95 % CI that contains 0.5, and both solve at least
#   9 of 10 seeds. It then covers grouping and SBX together, since the single-seed trials ran on SB3.
# - If it fails, the next step is 10 single-seed SBX trials (no group), to tell grouping from the backend
#   (sweeps/pilots/hopper_sbx.yml found SBX's Kp 5 median at 0.88x SB3's over 3 seeds).
# - Extensions of the hopper study that use groups (issue 43, point 5) pool their seeds with the study's only
#   if this check passes; otherwise they are reported apart.
# Result (2026-12-19): final 222.8 [216.6, 229.0], 10 of 10 solved, first solved at a median 25k steps, against the
# study's 230 [220, 239], 10 of 10, 20k; P(grouped > single) = 0.36 [0.13, 0.64]. The interval contains 0.5: the check
# passes, and the extensions pool their grouped seeds with the study's (docs/BENCHMARKS.md, "Seeds in groups").
out: sweeps/results/hopper_groups_check
algo: td3
backend: sbx
seeds_per_process: 5
conf_file: sweeps/paper/hopper_study_zoo.yml
n_timesteps: 150000
eval_freq: 10000
eval_episodes: 5
solved_threshold: 100
seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
arms:
  - env: sb3_vic/Hopper-FixedGain-v0
    env_kwargs: {kp: 10.0}

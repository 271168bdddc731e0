# Issue 73, point 2: does the hopper's best fixed gain lie inside its grid, and inside variable gain's range?
#   python -m sb3_vic.sweep sweeps/paper/hopper_grid_edge.yml --max-workers 1
#   python -m sb3_vic.report sweeps/results/hopper_grid_edge
# The hopper study's grid was Kp 1, 3, 5, 10 and Kp 10 won (sweeps/results/hopper_study_30: 225 [220, 230] at 30
# seeds); Kp 10 is the grid's top and also the top of variable gain's range [0.5, 10]. This screen runs at the
# study's recipe (TD3, hopper_study_zoo.yml's entries, the ids' action filter 0.15, 150k steps, evaluation every 10k
# over 5 episodes) on SBX in groups of 3 seeds, which sweeps/paper/hopper_groups_check.yml licenses to compare with
# the study's SB3 seeds (P(grouped > single) = 0.36 [0.13, 0.64]).
# Written on 2026-12-25, before any trial of it ran. Rules:
# - The screen is seeds 0-2 of three arms, in this order: variable gain with kp_range [0.5, 20], fixed Kp 20, fixed
#   Kp 15. 9 trials in 3 groups, ~40-45 min a group alone on this 2-core machine (the groups check's 66 min for 5
#   seeds with two side by side).
# - The reference for the fixed gains is Kp 10's seeds 0-2 in sweeps/results/hopper_study (SB3, the same seeds),
#   238.5, and beside it its 30-seed mean (224.8).
# - Grid edge: Kp 10 stays the best fixed gain, and the grid {..., 10, 15, 20} has its best value inside it, if
#   Kp 10's mean final score over seeds 0-2 is at least Kp 15's and Kp 20's. If Kp 15 is the best, it is interior:
#   it gets seeds 3-9 next. If Kp 20 is the best, the grid extends to Kp 30 (seeds 0-2) before any full arm.
# - Variable gain's range: the best fixed gain must lie inside it, not at its edge. The rule is: keep the bottom
#   (0.5) and set the top to twice the best fixed gain, so that Kp 10 sits at 81 % of [0.5, 20] on the log scale
#   the gain map uses. The screen runs [0.5, 20] for Kp 10; a different best fixed gain gets its own range by the
#   same rule before its variable-gain trials.
# - The screen decides nothing against the paper: it says which arms get seeds 3-9 (the study's 10) next. The verdict
#   "variable vs best fixed" is re-decided at 10 seeds an arm with the study's rule (P(variable > best fixed) on the
#   final scores, 95 % CI; a side wins where the CI excludes 0.5).
# Started at 13:42 with `kp_range: [0.5, 20.0]`, which the sweep reads as a grid axis (two arms, kp_range 0.5 and
#   kp_range 20.0): both failed at construction, so fixed Kp 20 ran first. Fixed to [[0.5, 20.0]] and their six
#   failed trial folders removed before any variable-gain trial trained; the sweep now checks every arm's env
#   kwargs before it starts (issue 74's bad input). The order of the trials that ran is Kp 20, variable gain, Kp 15.
# Read on 2026-12-25 by the rules above, all 9 trials (mean final score over seeds 0-2; every trial solved):
#   Kp 10 238.5 (the study's seeds, SB3), Kp 15 226.8, Kp 20 226.9; variable gain [0.5, 20] 188.2 (still rising,
#   +6.0 % by the study's rule), against [0.5, 10]'s 167.1 on the same seeds. Kp 10 stays the best fixed gain and
#   is inside the grid {1, 3, 5, 10, 15, 20}: no full arm of Kp 15 or 20. Beyond the rule: on SBX alone the top is
#   flat (Kp 10's SBX seeds 10-29 of hopper_study_30 end at 222, Kp 15 and 20 at 227 here). Next by the rules:
#   variable gain [0.5, 20] at seeds 3-9, then "variable vs best fixed" at 10 seeds an arm.
out: sweeps/results/hopper_grid_edge
algo: td3
backend: sbx
seeds_per_process: 3
conf_file: sweeps/paper/hopper_study_zoo.yml
n_timesteps: 150000
eval_freq: 10000
eval_episodes: 5
solved_threshold: 100
seeds: [0, 1, 2]
arms:
  - env: sb3_vic/Hopper-VariableGain-v0
    env_kwargs: {kp_range: [[0.5, 20.0]]}  # one value that is a list: a bare list is a grid axis
  - env: sb3_vic/Hopper-FixedGain-v0
    env_kwargs: {kp: 20.0}
  - env: sb3_vic/Hopper-FixedGain-v0
    env_kwargs: {kp: 15.0}

# Issue 73, point 2, the 2x2's cells without the action filter: is their best fixed gain (Kp 5, the bottom of the
# cells' grid {5, 10}) inside its grid?
#   python -m sb3_vic.sweep sweeps/paper/hopper_2x2_grid_edge.yml --max-workers 1
#   python -m sb3_vic.report sweeps/results/hopper_2x2_grid_edge
# Written on 2026-12-25, before any trial of it ran. The hopper's study grid was Kp 1, 3, 5, 10 (with the filter);
# the 2x2 (sweeps/paper/hopper_2x2.yml) ran only Kp 5 and Kp 10, and without the filter Kp 5 won in both learners'
# cells (TD3: 206 against 172; DDPG: 197 against 151, 10 seeds each), so the optimum may lie below 5.
# The recipe is the 2x2's: its tuned entries (sweeps/tuning/hopper_2x2/tuned.yml, the FixedGain id's), 150k steps,
# evaluation every 10k over 5 episodes, SBX in groups (3 seeds here, which the groups check licenses).
# Rules:
# - The screen is Kp 3 without the filter, seeds 0-2, TD3 first, then DDPG (2 groups, ~36 min each alone).
# - The reference is each cell's Kp 5 on the same seeds 0-2 in sweeps/results/hopper_2x2: TD3 219.8, DDPG 200.1
#   (Kp 10: 197.5 and 178.5).
# - Grid edge: Kp 5 stays a cell's best fixed gain, inside the grid {3, 5, 10}, if its mean final score over seeds
#   0-2 is at least Kp 3's. Otherwise Kp 3 is the new best and at the grid's bottom: Kp 2 (seeds 0-2) is screened
#   next, before any full arm.
# - Variable gain's range: Kp 5 lies inside [0.5, 10] (at 77 % of its log scale), so these cells' variable gain
#   needs no new range while Kp 5 stays best; a new best fixed gain below 5 lies inside it too, and one at 10 or
#   above gets the range [0.5, 2x the best] of sweeps/paper/hopper_grid_edge.yml's rule.
# - The screen decides nothing against the paper: it fixes which fixed gain the 30-seed cells of issue 73's point 3
#   compare variable gain with.
# Read on 2026-12-25, TD3's group (3 of 6 trials; DDPG's not yet run): Kp 3 without the filter 221.0, 235.7, 212.7,
#   mean 223.1, against Kp 5's 219.8 on the same seeds: by the rule Kp 3 is TD3's new best fixed gain there, at the
#   grid's bottom, so Kp 2 (seeds 0-2) is screened next, before any full arm (the margin, 3.3 points on 3 seeds, is
#   well inside the seeds' spread; the rule, not the margin, decides). Every trial solved.
out: sweeps/results/hopper_2x2_grid_edge
backend: sbx
seeds_per_process: 3
conf_file: sweeps/tuning/hopper_2x2/tuned.yml
n_timesteps: 150000
eval_freq: 10000
eval_episodes: 5
solved_threshold: 100
seeds: [0, 1, 2]
arms:
  - env: sb3_vic/Hopper-FixedGain-v0
    algo: td3
    env_kwargs: {kp: 3.0, action_filter: 1.0}
  - env: sb3_vic/Hopper-FixedGain-v0
    algo: ddpg
    env_kwargs: {kp: 3.0, action_filter: 1.0}

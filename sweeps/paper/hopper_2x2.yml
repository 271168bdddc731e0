# Issue 45, points 1-3 and 5: the hopper verdict under the paper's own setup, learner {DDPG, TD3} x action filter
# {none, 0.15}, each cell holding variable gain, Kp 5 (the paper's best fixed gain) and Kp 10 (the study's).
#   python -m sb3_vic.tune sweeps/paper/tune_hopper_2x2.yml --workers 2     # first: point 4's tuning
#   python -m sb3_vic.sweep sweeps/paper/hopper_2x2.yml --max-workers 2
#   python -m sb3_vic.report sweeps/results/hopper_2x2
# Written on 2026-12-19, before any trial of it or of its tuning ran.
# The cells:
# - TD3 with the filter is the study's (sweeps/results/hopper_study: TD3 on SB3, one seed a process, seeds 0-9 of
#   Kp 5, Kp 10 and variable gain). It is reused, not rerun: copy its 30 trial folders into
#   sweeps/results/hopper_2x2/trials/ (they keep their labels, "td3 Hopper-... kp=..."), unless the tuning changes an
#   entry (its rule, in tune_hopper_2x2.yml); then set conf_file below to sweeps/tuning/hopper_2x2/tuned.yml and add
#   that cell's three arms here with action_filter: 0.15, before any trial runs.
# - The three new cells run on SBX, 5 seeds a process (sb3_vic.groups). Pooling grouped SBX trials with the study's
#   is licensed by sweeps/paper/hopper_groups_check.yml (P(grouped > single) = 0.36 [0.13, 0.64]).
# - "No filter" is action_filter 1.0 (the wrapper's alpha: the action passes unchanged).
# - DDPG takes TD3's entry for the same id. The entries hold only what both learners share (learning rate, network,
#   buffer, batch, gamma, train_freq, gradient_steps, exploration noise), and DDPG is TD3 without its clipped double
#   Q, delayed policy updates and target smoothing, so this changes the learner and nothing else: what the cell asks.
#   Tuning DDPG apart would cost point 4's ~4.5 h again and mix the learner with its tuning.
# - 10 seeds a cell and arm, 150k steps (the study's budget, evaluation and solved threshold); seeds 0-4 of every
#   new cell first, then seeds 5-9, so that a study cut short is balanced. 90 trials in 18 groups of 5; measured in
#   the groups check at ~75 min a group with two side by side: ~11 h on 2 cores.
# Rules for reading each cell (learner x filter), fixed before any trial:
# - Flat: the study's rule, the mean over an arm's seeds of its last three evaluations (130k-150k) within 5 % of the
#   three before. A cell whose variable gain or best fixed gain is not flat reads as provisional, and its two arms get
#   a 300k extension on seeds 0-4 next (as sweeps/paper/hopper_study_300k.yml did for the study).
# - Best fixed gain of a cell: of Kp 5 and Kp 10, the one with the higher mean final score in that cell (picked after
#   its trials, so the margin carries that selection); the cell is read against Kp 5 too (the paper's choice).
# - The cell's verdict, from P(variable > best fixed) on the final scores (rliable, stratified bootstrap, 95 % CI, as
#   the report computes it): variable gain wins when the CI's low end is above 0.5, fixed gain when its high end is
#   below 0.5; otherwise no difference is shown. The study's cell: P(Kp 10 > variable) = 0.96 [0.84, 1.00], fixed wins.
# - Which difference moves the verdict: the learner, if DDPG with the filter reads otherwise than TD3 with it; the
#   filter, if TD3 without it reads otherwise than TD3 with it; the two together, if only DDPG without the filter
#   reads otherwise; neither, if no cell reads otherwise. The paper's claim "appears" in a cell that variable gain wins.
# - Best policies (the paper's count above a score): the fraction of an arm's trials whose final score is at least
#   200, the study's pooled median final score of its three PD arms (208.6, seeds 0-9) rounded down, per cell
#   (the report's solved column under `python -m sb3_vic.report sweeps/results/hopper_2x2 --solved 200`).
# - Also reported per cell, from the report: solved fractions (score >= 100), median first-solved steps, landing
#   ratio, gain chatter and Fig. 4's shape (knee_kp_before_touchdown, knee_kp_at_push_off; the study's trials
#   predate these metrics, so their values come from their saved final episodes: variable gain 1.9 and 3.3 Nm/rad).
# Decided on 2026-12-23 by tune_hopper_2x2.yml's rule, before any trial of this file ran: the tuning CHANGES the
#   variable-gain entry (best trial 8290e284, 194.5 on seeds 0-1 at 60k, against the study's entry's 87.4; see
#   sweeps/tuning/hopper_2x2/tuning.md). So conf_file is that tuning's tuned.yml (both ids' entries, the FixedGain
#   id's from its Kp 10 arm) for every cell, and TD3 with the filter is rerun on SBX groups, not copied from the
#   study, with action_filter 0.15 in its labels: 120 trials in 24 groups of 5, ~15 h on 2 cores at the groups
#   check's pace. The study's own cell stays the reference for what the tuning changed (TD3, filter, its entries).
# The Kp 10 arm ended on 2026-12-23, before any trial of this file ran: its best trial 87eb6f26 (learning rate
#   0.0023, noise 0.34, [128, 128], learning_starts 5000, train_freq 1, gradient_steps -1) scored 225.9 on seeds
#   0-1 at 60k, against the study's entry's 219.1, so the FixedGain id's entry changes too. Every cell's Kp 5 and
#   Kp 10 arms run that entry, its variable-gain arms trial 8290e284's (tuned.yml); DDPG and TD3 alike.
out: sweeps/results/hopper_2x2
backend: sbx
seeds_per_process: 5
conf_file: sweeps/tuning/hopper_2x2/tuned.yml
n_timesteps: 150000
eval_freq: 10000
eval_episodes: 5
solved_threshold: 100
seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
arms:
  - env: sb3_vic/Hopper-VariableGain-v0
    algo: ddpg
    env_kwargs: {action_filter: 1.0}
    seeds: [0, 1, 2, 3, 4]
  - env: sb3_vic/Hopper-FixedGain-v0
    algo: ddpg
    env_kwargs: {kp: 10.0, action_filter: 1.0}
    seeds: [0, 1, 2, 3, 4]
  - env: sb3_vic/Hopper-FixedGain-v0
    algo: ddpg
    env_kwargs: {kp: 5.0, action_filter: 1.0}
    seeds: [0, 1, 2, 3, 4]
  - env: sb3_vic/Hopper-VariableGain-v0
    algo: td3
    env_kwargs: {action_filter: 1.0}
    seeds: [0, 1, 2, 3, 4]
  - env: sb3_vic/Hopper-FixedGain-v0
    algo: td3
    env_kwargs: {kp: 10.0, action_filter: 1.0}
    seeds: [0, 1, 2, 3, 4]
  - env: sb3_vic/Hopper-FixedGain-v0
    algo: td3
    env_kwargs: {kp: 5.0, action_filter: 1.0}
    seeds: [0, 1, 2, 3, 4]
  - env: sb3_vic/Hopper-VariableGain-v0
    algo: ddpg
    env_kwargs: {action_filter: 0.15}
    seeds: [0, 1, 2, 3, 4]
  - env: sb3_vic/Hopper-FixedGain-v0
    algo: ddpg
    env_kwargs: {kp: 10.0, action_filter: 0.15}
    seeds: [0, 1, 2, 3, 4]
  - env: sb3_vic/Hopper-FixedGain-v0
    algo: ddpg
    env_kwargs: {kp: 5.0, action_filter: 0.15}
    seeds: [0, 1, 2, 3, 4]
  - env: sb3_vic/Hopper-VariableGain-v0
    algo: td3
    env_kwargs: {action_filter: 0.15}
    seeds: [0, 1, 2, 3, 4]
  - env: sb3_vic/Hopper-FixedGain-v0
    algo: td3
    env_kwargs: {kp: 10.0, action_filter: 0.15}
    seeds: [0, 1, 2, 3, 4]
  - env: sb3_vic/Hopper-FixedGain-v0
    algo: td3
    env_kwargs: {kp: 5.0, action_filter: 0.15}
    seeds: [0, 1, 2, 3, 4]
  - env: sb3_vic/Hopper-VariableGain-v0
    algo: ddpg
    env_kwargs: {action_filter: 1.0}
    seeds: [5, 6, 7, 8, 9]
  - env: sb3_vic/Hopper-FixedGain-v0
    algo: ddpg
    env_kwargs: {kp: 10.0, action_filter: 1.0}
    seeds: [5, 6, 7, 8, 9]
  - env: sb3_vic/Hopper-FixedGain-v0
    algo: ddpg
    env_kwargs: {kp: 5.0, action_filter: 1.0}
    seeds: [5, 6, 7, 8, 9]
  - env: sb3_vic/Hopper-VariableGain-v0
    algo: td3
    env_kwargs: {action_filter: 1.0}
    seeds: [5, 6, 7, 8, 9]
  - env: sb3_vic/Hopper-FixedGain-v0
    algo: td3
    env_kwargs: {kp: 10.0, action_filter: 1.0}
    seeds: [5, 6, 7, 8, 9]
  - env: sb3_vic/Hopper-FixedGain-v0
    algo: td3
    env_kwargs: {kp: 5.0, action_filter: 1.0}
    seeds: [5, 6, 7, 8, 9]
  - env: sb3_vic/Hopper-VariableGain-v0
    algo: ddpg
    env_kwargs: {action_filter: 0.15}
    seeds: [5, 6, 7, 8, 9]
  - env: sb3_vic/Hopper-FixedGain-v0
    algo: ddpg
    env_kwargs: {kp: 10.0, action_filter: 0.15}
    seeds: [5, 6, 7, 8, 9]
  - env: sb3_vic/Hopper-FixedGain-v0
    algo: ddpg
    env_kwargs: {kp: 5.0, action_filter: 0.15}
    seeds: [5, 6, 7, 8, 9]
  - env: sb3_vic/Hopper-VariableGain-v0
    algo: td3
    env_kwargs: {action_filter: 0.15}
    seeds: [5, 6, 7, 8, 9]
  - env: sb3_vic/Hopper-FixedGain-v0
    algo: td3
    env_kwargs: {kp: 10.0, action_filter: 0.15}
    seeds: [5, 6, 7, 8, 9]
  - env: sb3_vic/Hopper-FixedGain-v0
    algo: td3
    env_kwargs: {kp: 5.0, action_filter: 0.15}
    seeds: [5, 6, 7, 8, 9]

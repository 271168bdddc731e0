# Issue 42, point 3: does the arm's result carry over to a second robot? The KUKA height panel
# (sweeps/paper/arm_study_height.yml) on the Franka Panda: PandaCircleHeight (table height 0.8-1.0 m, drawn each
# episode), variable gain, the best fixed gain and torque, 5 seeds an arm, seed s on circle s (the Panda's six
# circles: the KUKA's moved 15 cm toward the base).
#   python -m sb3_vic.sweep sweeps/paper/panda_study_height.yml --max-workers 2
#   python -m sb3_vic.report sweeps/results/panda_study_height
# The KUKA study's learner and budget: SAC on SBX, the packaged entry (the Panda's ids take the KUKA's), 300k steps,
# evaluation every 10k steps over 5 episodes; an arm's seeds in one process (seeds_per_process 5).
# The fixed gain is chosen the way the KUKA study chose its own (sweeps/paper/arm_fixed_kp.yml): the default
# (franka_ros's joint impedance example, 600/600/600/600/250/150/50 Nm/rad) and 0.3x and 0.1x of it, on seeds 0 and 1.
# About 5 groups (the gain choice's three of 2 seeds, then variable gain and torque of 5), 40-60 minutes each, two
# side by side: about 2.5 h, plus the chosen gain's seeds 2-4.
# Rules, written on 2026-12-19 before any trial ran:
# - The fixed gain with the higher median final return over seeds 0 and 1 is the best (ties: the stiffer); it gets
#   seeds 2-4 (an arm line added then, saying so).
# - The verdict, side by side with the KUKA panel in docs/REPRODUCTION.md: the ordering (solved fractions, IQM with
#   95 % CIs), P(variable > best fixed) on final returns with its CI (a win where the CI lies above 0.5),
#   first-solved steps and the robustness table. "Carries over" where the Panda's ordering and the sign of its
#   verdict are the KUKA's; at 5 seeds the verdict is provisional, with its intervals.
# Grouping changed on 2026-12-19, before any trial ran (an execution setting; the trials, arms and rules are the
# same): seeds_per_process 5 -> 2, and the cost above was the benchmark's rate, not a study's. Measured on the KUKA
# height panel the same day: a group of 5 SAC seeds reached 70k of 300k steps in 62 minutes beside another group
# (~4.5 h, longer than a sitting, which then loses it); a group of 2 reached 170k in those 62 minutes (~1.8 h).
# The fixed-gain choice, run on 2026-12-22 (2,135-2,194 s a group of 2 beside a hopper trial): final measurements
# (the returns the KUKA choice compared, sweeps/paper/arm_fixed_kp.yml) on seeds 0 / 1, median:
#   default 383 / 1332, 857, solved 0 and 0 of 5 final episodes (mean force errors 52 and 66 N);
#   0.3x 1557 / 1399, 1478, solved 0 and 2 of 5 (2.9 and 1.2 N off);
#   0.1x 1341 / 1664, 1502, solved 5 and 5 of 5.
# By the rule 0.1x (60, 60, 60, 60, 25, 15, 5 Nm/rad) is the best fixed gain, and its arm line now runs seeds 2-4 too.
# On the last evaluation (300k steps, the report's "final") the two soft gains' medians are 1515.555 (0.1x) and
# 1515.548 (0.3x): the same order, by a hair; the solved criteria separate them clearly.
out: sweeps/results/panda_study_height
algo: sac
backend: sbx
n_timesteps: 300000
seeds: [0, 1, 2, 3, 4]
eval_freq: 10000
eval_episodes: 5
seeds_per_process: 2
arms:
  - {env: sb3_vic/PandaCircleHeight-FixedGain-v0, env_kwargs: &circles {circle: {per_seed: [0, 1, 2, 3, 4, 5]}}, seeds: [0, 1]}
  - {env: sb3_vic/PandaCircleHeight-FixedGain-v0, env_kwargs: {<<: *circles, kp: [[180.0, 180.0, 180.0, 180.0, 75.0, 45.0, 15.0]]}, seeds: [0, 1]}
  - {env: sb3_vic/PandaCircleHeight-FixedGain-v0, env_kwargs: {<<: *circles, kp: [[60.0, 60.0, 60.0, 60.0, 25.0, 15.0, 5.0]]}, seeds: [0, 1, 2, 3, 4]}  # the best: seeds 2-4 added 2026-12-22
  - {env: sb3_vic/PandaCircleHeight-VariableGain-v0, env_kwargs: *circles, seeds: [0, 1, 2, 3, 4]}
  - {env: sb3_vic/PandaCircleHeight-Torque-v0, env_kwargs: *circles, seeds: [0, 1, 2, 3, 4]}

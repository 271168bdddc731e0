# Issue 13, point 5: the paper's Fig. 6a, KukaCircleHeight (table height 0.8-1.0 m, drawn each episode; the paper's clearest claim, run first).
# One sweep per panel (sweeps/arm_study_{height,friction,stiffness}.yml; each report is one panel).
# The three parametrisations x 5 seeds, on the arm's ids as the package poses them (reward "tuned",
# docs/ARM_TASK.md section 11), SAC's packaged entry for every arm (the same hyperparameters: the arm's
# equal-budget tuning, sweeps/paper/tune_kuka.yml, was TD3's under the old reward), 300k steps (the budget at
# which the tuned reward solved, section 11). Seeds run over the paper's six circles ("each trained 6
# times, each with a different circle"): seed s draws circle s mod 6. Each arm is listed once per seed,
# so the trials run seed by seed and a panel cut short compares its parametrisations on the same seeds.
#   python -m sb3_vic.sweep sweeps/paper/arm_study_height.yml --max-workers 2
#   python -m sb3_vic.report sweeps/results/arm_study_height
# Trained on SBX (pip install ".[sweep,sbx]"), by sweeps/pilots/kuka_sbx.yml's rule (SBX's SAC solved both seeds in
# 0.50x SB3's time). 15 trials, about 22 minutes each two side by side, so about 3 h on 2 workers.
# A fourth arm, added after the 15 ran, by sweeps/paper/arm_fixed_kp.yml's rule: fixed gain at 0.3x KUKA_KP
# (90, 90, 45, 45, 15, 9, 3 Nm/rad), the better of the two softer gains that sweep tried, since the paper
# compares against the best fixed gain. The rule said "its own folder"; it is an arm of this panel instead,
# so that one report compares variable gain with both fixed gains on the same seeds. Its seeds 0 and 1 are
# arm_fixed_kp's trials, copied (the same config, which the sweep checks when it resumes), so they chose the
# gain too; seeds 2-4 are new. About 38 minutes a trial, two side by side.
# Extension (issue 43, point 5), written on 2026-12-18 before any of its trials ran: variable gain and the 0.3x
# fixed gain from 5 to 10 seeds (seeds 5-9, circles 5, 0, 1, 2, 3), trained in groups of 5 seeds
# (seeds_per_process, which leaves the 20 finished single-seed trials as they are), about 35 minutes for the
# two groups side by side. The verdict it can change: today P(0.3x fixed > variable) = 0.12 [0.00, 0.40] at 5
# seeds, so "variable gain wins under height uncertainty" holds only against the wide interval of 5 seeds. At
# 10 seeds it is restated with its CI: variable gain wins if the CI lies below 0.5, "no difference shown" if it
# contains 0.5, fixed gain wins if it lies above. The grouped seeds are pooled with the single ones (the same
# learner, backend and budget; only the grouping differs, checked by sweeps/paper/hopper_groups_check.yml).
# Task space (issue 41, point 5), written on 2026-12-19 before any of its trials ran: Cartesian variable gain
# (KukaCircleHeight-CartesianVariableGain: the tool point's stiffness per axis on 50-1000 N/m, log-mapped, plain
# form, targets x + a * 5 cm, the orientation held) on seeds 0-4, in one group of 5, before the seeds 5-9 extension;
# and the Cartesian best fixed gain on seeds 0-4 once sweeps/paper/arm_cartesian_kx.yml has chosen it (its seeds 0
# and 1 copied from there, seeds 2-4 run here). The panel then holds joint variable gain, joint fixed gain (0.3x,
# the study's best), Cartesian variable gain, Cartesian best fixed gain and torque on the same seeds and circles,
# the same learner (SAC on SBX, the packaged entry), budget (300k) and evaluation. The question is the paper's
# "speedup": the verdict reads first-solved steps as much as final returns (rliable's IQM and probability of
# improvement with CIs, solved fractions, the robustness table), Cartesian against joint per gain schedule:
# - "task space learns faster" where the Cartesian arm's median first-solved step is lower and its solved
#   fraction at least the joint arm's; "better" where P(Cartesian > joint) on final returns has a 95 % CI above
#   0.5, "worse" below, "no difference shown" if the CI contains 0.5;
# - at 5 seeds the verdict is written as provisional, with its intervals.
# Grouping changed on 2026-12-19, with no trial of a group finished (an execution setting; the trials, arms and rules
# are the same): seeds_per_process 5 -> 2. Measured: the Cartesian variable-gain group of 5 reached 70k of its 300k
# steps in 62 minutes beside a group of 2 and the test suite (~4.5 h in all), longer than a sitting, so a sitting
# cut off lost it; a group of 2 (sweeps/paper/arm_cartesian_kx.yml's) reached 170k in the same 62 minutes (~1.8 h).
# The Cartesian best fixed gain, chosen on 2026-12-19 by sweeps/paper/arm_cartesian_kx.yml's rule (the higher median
# final return of seeds 0-1): kx 150 N/m per position axis (1625, 1678; median 1652), over the default 500 N/m (1465,
# 1358; 1412) and 50 N/m (1240, 1191; 1216). Its seeds 0 and 1 are that sweep's trials, copied; seeds 2-4 run here,
# after the Cartesian variable gain's seeds and before the seeds 5-9 extension. Measured the same day: a group of 2
# seeds takes 55 minutes beside another group of 2 (the kx choice's groups 2 and 3: 3,317 s and 3,283 s).
# Read on 2026-12-20 by the rule above, at 5 seeds (provisional; docs/REPRODUCTION.md, "Task space under table-height
# uncertainty"): variable gain, Cartesian "better" (P(Cartesian > joint) = 0.96 [0.76, 1.00]) but not "faster" (median
# first solve 110k against 120k, but 4 of 5 seeds ever solved against 5 of 5); fixed gain, "no difference shown"
# (0.52 [0.12, 0.88]) and not faster (230k against 130k).
# The seeds 5-9 extension, read on 2026-12-20 by its rule above, at 10 seeds an arm (docs/REPRODUCTION.md, Fig. 6a):
# P(0.3x fixed > variable) = 0.23 [0.04, 0.46], a CI below 0.5, so variable gain wins on final scores; both arms
# solved 9 of 10 seeds. The 4 units took 3,969-3,975 s (groups of 2, side by side) and 2,409-2,714 s (groups of 1).
out: sweeps/results/arm_study_height
algo: sac
backend: sbx
n_timesteps: 300000
seeds: [0, 1, 2, 3, 4]
eval_freq: 10000
eval_episodes: 5
seeds_per_process: 2
arms:
  - {env: sb3_vic/KukaCircleHeight-VariableGain-v0, env_kwargs: &circles {circle: {per_seed: [0, 1, 2, 3, 4, 5]}}, seeds: [0]}
  - {env: sb3_vic/KukaCircleHeight-FixedGain-v0, env_kwargs: *circles, seeds: [0]}
  - {env: sb3_vic/KukaCircleHeight-Torque-v0, env_kwargs: *circles, seeds: [0]}
  - {env: sb3_vic/KukaCircleHeight-VariableGain-v0, env_kwargs: *circles, seeds: [1]}
  - {env: sb3_vic/KukaCircleHeight-FixedGain-v0, env_kwargs: *circles, seeds: [1]}
  - {env: sb3_vic/KukaCircleHeight-Torque-v0, env_kwargs: *circles, seeds: [1]}
  - {env: sb3_vic/KukaCircleHeight-VariableGain-v0, env_kwargs: *circles, seeds: [2]}
  - {env: sb3_vic/KukaCircleHeight-FixedGain-v0, env_kwargs: *circles, seeds: [2]}
  - {env: sb3_vic/KukaCircleHeight-Torque-v0, env_kwargs: *circles, seeds: [2]}
  - {env: sb3_vic/KukaCircleHeight-VariableGain-v0, env_kwargs: *circles, seeds: [3]}
  - {env: sb3_vic/KukaCircleHeight-FixedGain-v0, env_kwargs: *circles, seeds: [3]}
  - {env: sb3_vic/KukaCircleHeight-Torque-v0, env_kwargs: *circles, seeds: [3]}
  - {env: sb3_vic/KukaCircleHeight-VariableGain-v0, env_kwargs: *circles, seeds: [4]}
  - {env: sb3_vic/KukaCircleHeight-FixedGain-v0, env_kwargs: *circles, seeds: [4]}
  - {env: sb3_vic/KukaCircleHeight-Torque-v0, env_kwargs: *circles, seeds: [4]}
  - {env: sb3_vic/KukaCircleHeight-CartesianVariableGain-v0, env_kwargs: *circles, seeds: [0, 1, 2, 3, 4]}
  - {env: sb3_vic/KukaCircleHeight-CartesianFixedGain-v0, env_kwargs: {<<: *circles, kx: [[150.0, 150.0, 150.0]]}, seeds: [0, 1, 2, 3, 4]}
  - {env: sb3_vic/KukaCircleHeight-FixedGain-v0, env_kwargs: &soft_fixed_gain {<<: *circles, kp: [[90.0, 90.0, 45.0, 45.0, 15.0, 9.0, 3.0]]}, seeds: [0]}
  - {env: sb3_vic/KukaCircleHeight-FixedGain-v0, env_kwargs: *soft_fixed_gain, seeds: [1]}
  - {env: sb3_vic/KukaCircleHeight-FixedGain-v0, env_kwargs: *soft_fixed_gain, seeds: [2]}
  - {env: sb3_vic/KukaCircleHeight-FixedGain-v0, env_kwargs: *soft_fixed_gain, seeds: [3]}
  - {env: sb3_vic/KukaCircleHeight-FixedGain-v0, env_kwargs: *soft_fixed_gain, seeds: [4]}
  - {env: sb3_vic/KukaCircleHeight-VariableGain-v0, env_kwargs: *circles, seeds: [5]}
  - {env: sb3_vic/KukaCircleHeight-FixedGain-v0, env_kwargs: *soft_fixed_gain, seeds: [5]}
  - {env: sb3_vic/KukaCircleHeight-VariableGain-v0, env_kwargs: *circles, seeds: [6]}
  - {env: sb3_vic/KukaCircleHeight-FixedGain-v0, env_kwargs: *soft_fixed_gain, seeds: [6]}
  - {env: sb3_vic/KukaCircleHeight-VariableGain-v0, env_kwargs: *circles, seeds: [7]}
  - {env: sb3_vic/KukaCircleHeight-FixedGain-v0, env_kwargs: *soft_fixed_gain, seeds: [7]}
  - {env: sb3_vic/KukaCircleHeight-VariableGain-v0, env_kwargs: *circles, seeds: [8]}
  - {env: sb3_vic/KukaCircleHeight-FixedGain-v0, env_kwargs: *soft_fixed_gain, seeds: [8]}
  - {env: sb3_vic/KukaCircleHeight-VariableGain-v0, env_kwargs: *circles, seeds: [9]}
  - {env: sb3_vic/KukaCircleHeight-FixedGain-v0, env_kwargs: *soft_fixed_gain, seeds: [9]}

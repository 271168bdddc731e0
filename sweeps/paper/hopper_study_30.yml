# Issue 43, point 5: the hopper's verdict (fixed Kp 10 beats variable gain) from 10 to 30 seeds an arm, on groups.
#   python -m sb3_vic.sweep sweeps/paper/hopper_study_30.yml --max-workers 2
#   python -m sb3_vic.report sweeps/results/hopper_study_30
# Variable gain and fixed Kp 10, seeds 10-29, the hopper study's entries (hopper_study_zoo.yml) and budget
# (150k steps), trained on SBX in groups of 5 (seeds_per_process: 5); the arms alternate group by group, so
# that a sweep cut short stays balanced. 40 trials.
# Rules, written on 2026-12-18 before any trial ran:
# - Pooling: if sweeps/paper/hopper_groups_check.yml passes, the hopper study's variable-gain and Kp 10 trials
#   (seeds 0-9, SB3) are copied into this folder's trials/ before the report, and the verdict reads all 30
#   seeds an arm; if the check fails, this folder's 20 seeds an arm are reported on their own, beside the
#   study's 10.
# - The verdict the extension can change: today P(Kp 10 > variable gain) = 0.96 [0.84, 1.00] at 10 seeds.
#   With 30 seeds it is restated with its CI: "fixed gain is better" stays if the CI lies above 0.5; "no
#   difference shown" if it contains 0.5; "variable gain is better" if it lies below. The solved fractions
#   and first-solved steps are restated from the same report.
# - Each arm is checked flat by the study's rule (mean of its last three evaluations within 5 % of the three
#   before); an arm that is not is reported as still rising, as the study did.
# Observed on 2026-12-19 after the first group (variable gain, seeds 10-14), the rules above unchanged: its last
# evaluations (184-216, mean 200.9) sit above the study's SB3 variable-gain seeds 0-9 (42-225, mean 152.5;
# P(grouped > study) = 0.84 by the pair count). The groups check that licenses pooling ran Kp 10 only, so the
# verdict pools as the rule says and, beside it, also reports this folder's SBX seeds apart from the study's SB3
# ones, per arm, so that a backend effect on variable gain is visible rather than pooled away.
# Result (2026-12-22, all 40 trials; the study's 20 copied into trials/ by the pooling rule): Kp 10 225 [220, 230],
# 30 of 30 solved, flat (+1.5 %); variable gain 166 [151, 179], 27 of 30, still rising (+14.8 %); P(Kp 10 >
# variable) = 0.96 [0.92, 1.00]: "fixed gain is better" stays. Apart, P(SBX groups > SB3 study) = 0.66 [0.39,
# 0.87] for variable gain and 0.34 [0.15, 0.62] for Kp 10 (python benchmarks/seed_split.py
# sweeps/results/hopper_study_30 --below 10; docs/REPRODUCTION.md, "Thirty seeds an arm").
out: sweeps/results/hopper_study_30
algo: td3
backend: sbx
seeds_per_process: 5
conf_file: sweeps/paper/hopper_study_zoo.yml
n_timesteps: 150000
eval_freq: 10000
eval_episodes: 5
solved_threshold: 100
seeds: [10, 11, 12, 13, 14]
arms:
  - env: sb3_vic/Hopper-VariableGain-v0
  - env: sb3_vic/Hopper-FixedGain-v0
    env_kwargs: {kp: 10.0}
  - env: sb3_vic/Hopper-VariableGain-v0
    seeds: [15, 16, 17, 18, 19]
  - env: sb3_vic/Hopper-FixedGain-v0
    env_kwargs: {kp: 10.0}
    seeds: [15, 16, 17, 18, 19]
  - env: sb3_vic/Hopper-VariableGain-v0
    seeds: [20, 21, 22, 23, 24]
  - env: sb3_vic/Hopper-FixedGain-v0
    env_kwargs: {kp: 10.0}
    seeds: [20, 21, 22, 23, 24]
  - env: sb3_vic/Hopper-VariableGain-v0
    seeds: [25, 26, 27, 28, 29]
  - env: sb3_vic/Hopper-FixedGain-v0
    env_kwargs: {kp: 10.0}
    seeds: [25, 26, 27, 28, 29]

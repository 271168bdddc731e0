# Issue 14, point 3: the paper's hopper study (Fig. 3) at a budget where the best arm's curve flattens.
#   python -m sb3_vic.sweep sweeps/paper/hopper_study.yml --max-workers 2
#   python -m sb3_vic.report sweeps/results/hopper_study
# The env's defaults were fixed before this study ran (docs/REPRODUCTION.md, "choosing the hopper's
# defaults"); each arm takes its entry of the per-arm tuning (sweeps/tuning/hopper/tuned.yml, equal
# budget per arm), copied into hopper_study_zoo.yml with the tracking ids given their base id's entry.
# Seeds 0-4 of every arm come first and seeds 5-9 of the three main arms after them, so that a study cut
# short is balanced; the authors' height reward ("new_max") runs last on the three main arms.
# 70 trials (75 since the rule below) of 150k TD3 steps: measured 24-26 minutes each here for the [128, 128] entries, two side by
# side (about 13-14 h in all). Restarted on 2026-12-13 when the hopper's ids took action_filter 0.15
# (sweeps/pilots/hopper_filter.yml); the torque arm's seeds 0-4 under the unfiltered defaults are in git history
# (sweeps/results/hopper_study at commit e3224d6).
# Rule added on 2026-12-18, after 30 trials (seeds 0-4 of the first four arms) and before any later one:
# - Fixed Kp 10 scored highest of the fixed gains (230 against Kp 5's 210). The paper compares variable gain
#   with the best fixed gain, so Kp 10 gets seeds 5-9 too, after the main arms' seeds 5-9 and before the
#   authors' height reward (75 trials in all). The verdict reports variable gain against Kp 5 (the comparison
#   set before the study) and against Kp 10 (the best fixed gain, picked after seeing its seeds 0-4, so its
#   margin carries that selection). The new_max arms stay at Kp 5, as set before.
# - An arm's curve has flattened when the mean over its seeds of its last three evaluations (130k-150k
#   steps) is within 5 % of the mean of the three before (100k-120k). Judged on all of an arm's seeds: at
#   seeds 0-4 Kp 10 is flat (222 against 218, +1.7 %) and variable gain is not (166 against 147, +13 %).
# - Because variable gain was still rising, sweeps/paper/hopper_study_300k.yml (variable gain and Kp 10, seeds 0-2,
#   300k steps) runs after this study, and the verdict says whether twice the budget changes the ordering.
# Order changed on 2026-12-18 at 60 trials, with the authors' height reward's torque seeds 0-1 running and
# no new_max trial finished: its Kp 5 and variable-gain trials alternate seed by seed and run before its
# torque seeds 2-4, so that a study cut short still compares the two PD arms under that reward. The
# trials are the same 75.
out: sweeps/results/hopper_study
algo: td3
conf_file: sweeps/paper/hopper_study_zoo.yml
n_timesteps: 150000
eval_freq: 10000
eval_episodes: 5
solved_threshold: 100
seeds: [0, 1, 2, 3, 4]
arms:
  - env: sb3_vic/Hopper-Torque-v0
  - env: sb3_vic/Hopper-FixedGain-v0
    env_kwargs: {kp: 5.0}
  - env: sb3_vic/Hopper-VariableGain-v0
  - env: sb3_vic/Hopper-FixedGain-v0
    env_kwargs: {kp: [1.0, 3.0, 10.0]}
  - env: sb3_vic/Hopper-FixedGain-Tracking-v0
  - env: sb3_vic/Hopper-VariableGain-Tracking-v0
  - env: sb3_vic/Hopper-Torque-v0
    seeds: [5, 6, 7, 8, 9]
  - env: sb3_vic/Hopper-FixedGain-v0
    env_kwargs: {kp: 5.0}
    seeds: [5, 6, 7, 8, 9]
  - env: sb3_vic/Hopper-VariableGain-v0
    seeds: [5, 6, 7, 8, 9]
  - env: sb3_vic/Hopper-FixedGain-v0
    env_kwargs: {kp: 10.0}
    seeds: [5, 6, 7, 8, 9]
  - env: sb3_vic/Hopper-FixedGain-v0
    env_kwargs: {kp: 5.0, height_reward: new_max}
    seeds: [0]
  - env: sb3_vic/Hopper-VariableGain-v0
    env_kwargs: {height_reward: new_max}
    seeds: [0]
  - env: sb3_vic/Hopper-FixedGain-v0
    env_kwargs: {kp: 5.0, height_reward: new_max}
    seeds: [1]
  - env: sb3_vic/Hopper-VariableGain-v0
    env_kwargs: {height_reward: new_max}
    seeds: [1]
  - env: sb3_vic/Hopper-FixedGain-v0
    env_kwargs: {kp: 5.0, height_reward: new_max}
    seeds: [2]
  - env: sb3_vic/Hopper-VariableGain-v0
    env_kwargs: {height_reward: new_max}
    seeds: [2]
  - env: sb3_vic/Hopper-FixedGain-v0
    env_kwargs: {kp: 5.0, height_reward: new_max}
    seeds: [3]
  - env: sb3_vic/Hopper-VariableGain-v0
    env_kwargs: {height_reward: new_max}
    seeds: [3]
  - env: sb3_vic/Hopper-FixedGain-v0
    env_kwargs: {kp: 5.0, height_reward: new_max}
    seeds: [4]
  - env: sb3_vic/Hopper-VariableGain-v0
    env_kwargs: {height_reward: new_max}
    seeds: [4]
  - env: sb3_vic/Hopper-Torque-v0
    env_kwargs: {height_reward: new_max}

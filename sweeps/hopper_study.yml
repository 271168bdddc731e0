# Issue 14, point 3: the paper's hopper study (Fig. 3) at a budget where the best arm's curve flattens.
#   python -m sb3_vic.sweep sweeps/hopper_study.yml --max-workers 2
#   python -m sb3_vic.report sweeps/results/hopper_study
# The env's defaults were fixed before this study ran (docs/REPRODUCTION.md, "choosing the hopper's
# defaults"); each arm takes its entry of the per-arm tuning (sweeps/tuning/hopper/tuned.yml, equal
# budget per arm), copied into hopper_study_zoo.yml with the tracking ids given their base id's entry.
# Seeds 0-4 of every arm come first and seeds 5-9 of the three main arms after them, so that a study cut
# short is balanced; the authors' height reward ("new_max") runs last on the three main arms.
# 70 trials of 150k TD3 steps: measured 24-26 minutes each here for the [128, 128] entries, two side by
# side (about 13-14 h in all). Restarted on 2026-12-13 when the hopper's ids took action_filter 0.15
# (sweeps/hopper_filter.yml); the torque arm's seeds 0-4 under the unfiltered defaults are in git history
# (sweeps/results/hopper_study at commit e3224d6).
out: sweeps/results/hopper_study
algo: td3
conf_file: sweeps/hopper_study_zoo.yml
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
  - env: sb3_vic/Hopper-Torque-v0
    env_kwargs: {height_reward: new_max}
  - env: sb3_vic/Hopper-FixedGain-v0
    env_kwargs: {kp: 5.0, height_reward: new_max}
  - env: sb3_vic/Hopper-VariableGain-v0
    env_kwargs: {height_reward: new_max}

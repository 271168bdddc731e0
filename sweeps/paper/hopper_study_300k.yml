# Issue 14, point 3: does twice the study's budget change the hopper's ordering? Set on 2026-12-18 before
# it ran (the rule in sweeps/paper/hopper_study.yml): variable gain's mean curve was still rising at 150k steps
# (+13 % from 100k-120k to 130k-150k, seeds 0-4) while the best fixed gain, Kp 10, was flat (+1.7 %).
# Same arms, tuned entries and evaluation as the study; only the budget differs. Runs after the study.
#   python -m sb3_vic.sweep sweeps/paper/hopper_study_300k.yml --max-workers 2
#   python -m sb3_vic.report sweeps/results/hopper_study_300k
out: sweeps/results/hopper_study_300k
algo: td3
conf_file: sweeps/paper/hopper_study_zoo.yml
n_timesteps: 300000
eval_freq: 10000
eval_episodes: 5
solved_threshold: 100
seeds: [0, 1, 2]
arms:
  - env: sb3_vic/Hopper-VariableGain-v0
  - env: sb3_vic/Hopper-FixedGain-v0
    env_kwargs: {kp: 10.0}

# Issue 45, point 1: the 300k-step extension that sweeps/paper/hopper_2x2.yml's flat rule asks for. Written on
# 2026-12-24, after the DDPG-without-the-filter cell reached its 10 seeds and before any trial of this file ran.
# That cell is not flat at 150k steps (mean of the last three evaluations against the three before, seeds 0-9:
# variable gain +7.0 %, Kp 5, its best fixed gain, +9.4 %; the rule allows 5 %), so it reads provisional and its
# two arms train again at twice the budget on seeds 0-4, as sweeps/paper/hopper_study_300k.yml did for the study.
# Same learner, tuned entries, grouping and evaluation as the 2x2; only the budget differs. The cell's verdict at
# 300k comes from the same P(variable > Kp 5) rule on these trials' final scores.
# A cell read later and found not flat appends its two arms here, with the date, before they run.
#   python -m sb3_vic.sweep sweeps/paper/hopper_2x2_300k.yml --max-workers 2
#   python -m sb3_vic.report sweeps/results/hopper_2x2_300k --solved 200
# Four groups of 5 seeds, two side by side: ~3.5-4 h (a 150k group takes 48-53 min, and the replay grows).
out: sweeps/results/hopper_2x2_300k
backend: sbx
seeds_per_process: 5
conf_file: sweeps/tuning/hopper_2x2/tuned.yml
n_timesteps: 300000
eval_freq: 10000
eval_episodes: 5
solved_threshold: 100
seeds: [0, 1, 2, 3, 4]
arms:
  - env: sb3_vic/Hopper-VariableGain-v0
    algo: ddpg
    env_kwargs: {action_filter: 1.0}
  - env: sb3_vic/Hopper-FixedGain-v0
    algo: ddpg
    env_kwargs: {kp: 5.0, action_filter: 1.0}
  # Appended on 2026-12-24, after the DDPG-with-the-filter cell reached its 10 seeds and before any trial of this
  # file ran: its variable gain is not flat at 150k (+11.4 %; its best fixed gain, Kp 10, 214.0 against Kp 5's
  # 213.7, is +0.8 %), so the cell reads provisional and these two arms train at 300k on seeds 0-4; that cell's
  # verdict at 300k comes from P(variable > Kp 10) on them.
  - env: sb3_vic/Hopper-VariableGain-v0
    algo: ddpg
    env_kwargs: {action_filter: 0.15}
  - env: sb3_vic/Hopper-FixedGain-v0
    algo: ddpg
    env_kwargs: {kp: 10.0, action_filter: 0.15}

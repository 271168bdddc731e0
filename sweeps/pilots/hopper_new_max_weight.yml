# A pilot outside the hopper study (issue 14), labelled as such: under the authors' height reward at
# height_weight 1 no arm of sweeps/paper/hopper_study.yml hops, since an episode pays at most 3.7 for a 0.3 m jump
# while each env step of a landing above 10 BW costs at least 10. Does the shape hop when its payout is ten
# times larger? Seed 0 of the two PD arms, the study's entries and evaluation, 150k steps. Set on 2026-12-18
# before it ran. A hint, not a ranking: one seed an arm, and a weight chosen to make hopping pay.
#   python -m sb3_vic.sweep sweeps/pilots/hopper_new_max_weight.yml --max-workers 2
#   python -m sb3_vic.report sweeps/results/hopper_new_max_weight
out: sweeps/results/hopper_new_max_weight
algo: td3
conf_file: sweeps/paper/hopper_study_zoo.yml
n_timesteps: 150000
eval_freq: 10000
eval_episodes: 5
solved_threshold: 100
seeds: [0]
arms:
  - env: sb3_vic/Hopper-VariableGain-v0
    env_kwargs: {height_reward: new_max, height_weight: 10.0}
  - env: sb3_vic/Hopper-FixedGain-v0
    env_kwargs: {kp: 5.0, height_reward: new_max, height_weight: 10.0}

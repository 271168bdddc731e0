# A second pilot outside the hopper study (issue 14), labelled as such: the height_weight 10 pilot
# (sweeps/pilots/hopper_new_max_weight.yml) hopped only a few cm, landing under the 10 BW impact threshold. Does the
# authors' height reward learn the study's 0.3 m hops when the threshold sits above a passive leg's landing
# from 0.3 m (20 BW)? Seed 0 of the two PD arms, impact_threshold 25 BW, height_weight 1, the study's entries and
# evaluation, 150k steps. Set on 2026-12-18 before it ran. A hint, not a ranking: one seed an arm.
#   python -m sb3_vic.sweep sweeps/pilots/hopper_new_max_threshold.yml --max-workers 2
#   python -m sb3_vic.report sweeps/results/hopper_new_max_threshold
out: sweeps/results/hopper_new_max_threshold
algo: td3
conf_file: sweeps/paper/hopper_study_zoo.yml
n_timesteps: 150000
eval_freq: 10000
eval_episodes: 5
solved_threshold: 100
seeds: [0]
arms:
  - env: sb3_vic/Hopper-VariableGain-v0
    env_kwargs: {height_reward: new_max, impact_threshold: 25.0}
  - env: sb3_vic/Hopper-FixedGain-v0
    env_kwargs: {kp: 5.0, height_reward: new_max, impact_threshold: 25.0}

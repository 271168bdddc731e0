# The paper's hopper study (Fig. 3), at a budget this 2-core machine can run:
#   python -m sb3_vic.sweep sweeps/pilots/hopper_reduced.yml && python -m sb3_vic.report sweeps/results/hopper_reduced
# 30 trials of 30k TD3 steps (about 2 minutes each, two side by side; a median run first hops after 24k).
out: sweeps/results/hopper_reduced
algo: td3
conf_file: sweeps/pilots/hopper_zoo_before_0.2.yml  # the packaged entries it ran with (pinned when 0.2 changed them)
n_timesteps: 30000
eval_freq: 5000
eval_episodes: 5
solved_threshold: 100   # a return of 100 or more: repeated hops (see docs/results.md)
seeds: [0, 1, 2, 3, 4]
arms:
  - env: sb3_vic/Hopper-Torque-v0
  - env: sb3_vic/Hopper-FixedGain-v0
    env_kwargs: {kp: 5.0}
  - env: sb3_vic/Hopper-VariableGain-v0
  - env: sb3_vic/Hopper-FixedGain-v0
    env_kwargs: {kp: [1.0, 3.0, 10.0]}
    seeds: [0, 1, 2]
  - env: sb3_vic/Hopper-FixedGain-Tracking-v0
    seeds: [0, 1, 2]
  - env: sb3_vic/Hopper-VariableGain-Tracking-v0
    seeds: [0, 1, 2]

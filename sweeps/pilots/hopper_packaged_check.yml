# Issue 17, point 3: the packaged entries on the seeds and budget of sweeps/pilots/hopper_tuned_check.yml.
out: sweeps/results/hopper_packaged_check
algo: td3
conf_file: sweeps/pilots/hopper_zoo_before_0.2.yml  # the packaged entries it ran with (pinned when 0.2 changed them)
n_timesteps: 30000
seeds: [1, 2, 3]
eval_freq: 5000
eval_episodes: 5
arms:
  - env: sb3_vic/Hopper-Torque-v0
  - env: sb3_vic/Hopper-FixedGain-v0
  - env: sb3_vic/Hopper-VariableGain-v0

# Issue 17, point 3: did tuning change the ordering? The tuned entries (sweeps/tuning/hopper/tuned.yml,
# chosen on seed 0) on fresh seeds 1-3, at the tuning's 30k steps; sweeps/pilots/hopper_packaged_check.yml runs
# the packaged entries on the same seeds, with the same code.
out: sweeps/results/hopper_tuned_check
algo: td3
conf_file: sweeps/tuning/hopper/tuned.yml
n_timesteps: 30000
seeds: [1, 2, 3]
eval_freq: 5000
eval_episodes: 5
arms:
  - env: sb3_vic/Hopper-Torque-v0
  - env: sb3_vic/Hopper-FixedGain-v0
  - env: sb3_vic/Hopper-VariableGain-v0

# Issue 16, point 4: does the tracking term make hopper policies robust to a reality gap?
# Variable gains with and without the paper's tracking reward, the packaged TD3 entry and budget
# (60k steps), 3 seeds; then `python benchmarks/reality_gap.py sweeps/results/hopper_tracking_gap`.
out: sweeps/results/hopper_tracking_gap
algo: td3
n_timesteps: 60000
seeds: [0, 1, 2]
eval_freq: 10000
eval_episodes: 5
arms:
  - env: sb3_vic/Hopper-VariableGain-v0
  - env: sb3_vic/Hopper-VariableGain-Tracking-v0
  - env: sb3_vic/Hopper-VariableGain-Tracking-v0   # added after k = 1 kept every seed from hopping
    env_kwargs: {k: 0.1}

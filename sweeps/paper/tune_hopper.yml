# Issue 17, point 3: each hopper arm tuned with the same effort. 6 trials per arm, 30k env steps at most,
# ASHA cutting at 10k; the first trial of each arm runs the packaged entry's values.
out: sweeps/tuning/hopper
algo: td3
n_timesteps: 30000
trials: 6
eval_freq: 5000
eval_episodes: 3
grace_period: 10000
seed: 0
arms:
  - env: sb3_vic/Hopper-Torque-v0
  - env: sb3_vic/Hopper-FixedGain-v0
  - env: sb3_vic/Hopper-VariableGain-v0
search:
  learning_rate: {loguniform: [3.0e-4, 3.0e-3]}
  noise_std: {uniform: [0.1, 0.5]}
  net_arch: {choice: [[64, 64], [128, 128]]}
  learning_starts: {choice: [1000, 5000]}
  train_freq: {choice: [1, 4]}
  gradient_steps: {choice: [1, -1]}

# Issue 17, point 3: the arm's two best parametrisations, each tuned with the same effort. 6 trials
# per arm, 40k env steps at most, ASHA cutting at 10k; the first trial of each arm runs the packaged entry's values.
out: sweeps/tuning/kuka
algo: td3
n_timesteps: 40000
trials: 6
eval_freq: 10000
eval_episodes: 3
grace_period: 10000
seed: 0
arms:
  - env: sb3_vic/KukaCircleHeight-FixedGain-v0
  - env: sb3_vic/KukaCircleHeight-VariableGain-v0
search:
  learning_rate: {loguniform: [3.0e-4, 3.0e-3]}
  noise_std: {uniform: [0.05, 0.3]}
  net_arch: {choice: [[64, 64], [128, 128]]}
  learning_starts: {choice: [1000, 5000]}
  train_freq: {choice: [1, 4]}
  gradient_steps: {choice: [1, -1]}

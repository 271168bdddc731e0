# Issue 13, point 5: the paper's Fig. 6a-c. Three uncertainties x three parametrisations, 5 seeds each, on
# the arm's ids as the package poses them (reward "tuned", docs/ARM_TASK.md section 11), SAC's packaged
# entry for every arm (the same hyperparameters: the arm's equal-budget tuning, sweeps/tune_kuka.yml, was
# TD3's under the old reward), 300k steps (the budget at which the tuned reward solved, section 11).
# Seeds run over the paper's six circles ("each trained 6 times, each with a different circle"): seed s
# draws circle s mod 6. Height first (the paper's clearest claim), then friction, then stiffness, so that
# a study cut short is balanced within an uncertainty.
#   python -m sb3_vic.sweep sweeps/arm_study.yml --max-workers 2
#   python -m sb3_vic.report sweeps/results/arm_study
# 45 trials, about 64 minutes each two side by side (kuka_posture), so about 24 h on 2 workers.
out: sweeps/results/arm_study
algo: sac
n_timesteps: 300000
seeds: [0, 1, 2, 3, 4]
eval_freq: 10000
eval_episodes: 5
arms:
  - env: sb3_vic/KukaCircleHeight-VariableGain-v0
    env_kwargs: {circle: {per_seed: [0, 1, 2, 3, 4, 5]}}
  - env: sb3_vic/KukaCircleHeight-FixedGain-v0
    env_kwargs: {circle: {per_seed: [0, 1, 2, 3, 4, 5]}}
  - env: sb3_vic/KukaCircleHeight-Torque-v0
    env_kwargs: {circle: {per_seed: [0, 1, 2, 3, 4, 5]}}
  - env: sb3_vic/KukaCircleFriction-VariableGain-v0
    env_kwargs: {circle: {per_seed: [0, 1, 2, 3, 4, 5]}}
  - env: sb3_vic/KukaCircleFriction-FixedGain-v0
    env_kwargs: {circle: {per_seed: [0, 1, 2, 3, 4, 5]}}
  - env: sb3_vic/KukaCircleFriction-Torque-v0
    env_kwargs: {circle: {per_seed: [0, 1, 2, 3, 4, 5]}}
  - env: sb3_vic/KukaCircleStiffness-VariableGain-v0
    env_kwargs: {circle: {per_seed: [0, 1, 2, 3, 4, 5]}}
  - env: sb3_vic/KukaCircleStiffness-FixedGain-v0
    env_kwargs: {circle: {per_seed: [0, 1, 2, 3, 4, 5]}}
  - env: sb3_vic/KukaCircleStiffness-Torque-v0
    env_kwargs: {circle: {per_seed: [0, 1, 2, 3, 4, 5]}}

# Issue 13, point 5: the paper's Fig. 6b, KukaCircleFriction (table friction 0-1, drawn each episode).
# One sweep per panel (sweeps/arm_study_{height,friction,stiffness}.yml; each report is one panel).
# The three parametrisations x 5 seeds, on the arm's ids as the package poses them (reward "tuned",
# docs/ARM_TASK.md section 11), SAC's packaged entry for every arm (the same hyperparameters: the arm's
# equal-budget tuning, sweeps/paper/tune_kuka.yml, was TD3's under the old reward), 300k steps (the budget at
# which the tuned reward solved, section 11). Seeds run over the paper's six circles ("each trained 6
# times, each with a different circle"): seed s draws circle s mod 6. Each arm is listed once per seed,
# so the trials run seed by seed and a panel cut short compares its parametrisations on the same seeds.
#   python -m sb3_vic.sweep sweeps/paper/arm_study_friction.yml --max-workers 2
#   python -m sb3_vic.report sweeps/results/arm_study_friction
# Trained on SBX (pip install ".[sweep,sbx]"), by sweeps/pilots/kuka_sbx.yml's rule (SBX's SAC solved both seeds in
# 0.50x SB3's time). 15 trials, about 22-38 minutes each two side by side, so 3-5 h on 2 workers.
# The fixed-gain arm runs at 0.3x KUKA_KP (90, 90, 45, 45, 15, 9, 3 Nm/rad), set before any trial ran: on the
# height panel it solved where KUKA_KP and 0.1x did not (sweeps/paper/arm_fixed_kp.yml), and the paper compares
# against the best fixed gain.
out: sweeps/results/arm_study_friction
algo: sac
backend: sbx
n_timesteps: 300000
seeds: [0, 1, 2, 3, 4]
eval_freq: 10000
eval_episodes: 5
arms:
  - {env: sb3_vic/KukaCircleFriction-VariableGain-v0, env_kwargs: &circles {circle: {per_seed: [0, 1, 2, 3, 4, 5]}}, seeds: [0]}
  - {env: sb3_vic/KukaCircleFriction-FixedGain-v0, env_kwargs: &soft_fixed_gain {<<: *circles, kp: [[90.0, 90.0, 45.0, 45.0, 15.0, 9.0, 3.0]]}, seeds: [0]}
  - {env: sb3_vic/KukaCircleFriction-Torque-v0, env_kwargs: *circles, seeds: [0]}
  - {env: sb3_vic/KukaCircleFriction-VariableGain-v0, env_kwargs: *circles, seeds: [1]}
  - {env: sb3_vic/KukaCircleFriction-FixedGain-v0, env_kwargs: *soft_fixed_gain, seeds: [1]}
  - {env: sb3_vic/KukaCircleFriction-Torque-v0, env_kwargs: *circles, seeds: [1]}
  - {env: sb3_vic/KukaCircleFriction-VariableGain-v0, env_kwargs: *circles, seeds: [2]}
  - {env: sb3_vic/KukaCircleFriction-FixedGain-v0, env_kwargs: *soft_fixed_gain, seeds: [2]}
  - {env: sb3_vic/KukaCircleFriction-Torque-v0, env_kwargs: *circles, seeds: [2]}
  - {env: sb3_vic/KukaCircleFriction-VariableGain-v0, env_kwargs: *circles, seeds: [3]}
  - {env: sb3_vic/KukaCircleFriction-FixedGain-v0, env_kwargs: *soft_fixed_gain, seeds: [3]}
  - {env: sb3_vic/KukaCircleFriction-Torque-v0, env_kwargs: *circles, seeds: [3]}
  - {env: sb3_vic/KukaCircleFriction-VariableGain-v0, env_kwargs: *circles, seeds: [4]}
  - {env: sb3_vic/KukaCircleFriction-FixedGain-v0, env_kwargs: *soft_fixed_gain, seeds: [4]}
  - {env: sb3_vic/KukaCircleFriction-Torque-v0, env_kwargs: *circles, seeds: [4]}

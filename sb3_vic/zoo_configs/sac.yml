# rl_zoo3-style hyperparameters for SAC on the sb3_vic ids (see docs/training.md).
# Every hopper id shares one entry, every arm id another: [64, 64] networks as for TD3, so that a step costs about the same; SB3's SAC defaults otherwise.

sb3_vic/Hopper-Torque-v0: &hopper
  n_timesteps: !!float 6e4
  policy: 'MlpPolicy'
  learning_rate: !!float 1e-3
  buffer_size: 200000
  learning_starts: 5000
  batch_size: 256
  gamma: 0.98
  tau: 0.005
  train_freq: 1
  gradient_steps: 1
  ent_coef: 'auto'
  policy_kwargs: "dict(net_arch=[64, 64])"

sb3_vic/Hopper-FixedGain-v0: *hopper

sb3_vic/Hopper-FixedGain-Tracking-v0: *hopper

sb3_vic/Hopper-VariableGain-v0: *hopper

sb3_vic/Hopper-VariableGain-Tracking-v0: *hopper

# The arm studies' budget (sweeps/arm_study_*.yml): 300k steps, at which variable gain solved KukaCircleHeight in
# 5 of 5 seeds; at the earlier 100k a run mostly did not.
sb3_vic/KukaCircle-Torque-v0: &kuka
  n_timesteps: !!float 3e5
  policy: 'MlpPolicy'
  learning_rate: !!float 1e-3
  buffer_size: 200000
  learning_starts: 5000
  batch_size: 256
  gamma: 0.98
  tau: 0.005
  train_freq: 1
  gradient_steps: 1
  ent_coef: 'auto'
  policy_kwargs: "dict(net_arch=[64, 64])"

sb3_vic/KukaCircle-FixedGain-v0: *kuka

sb3_vic/KukaCircle-FixedGain-Tracking-v0: *kuka

sb3_vic/KukaCircle-VariableGain-v0: *kuka

sb3_vic/KukaCircle-VariableGain-Tracking-v0: *kuka

sb3_vic/KukaCircleHeight-Torque-v0: *kuka

sb3_vic/KukaCircleHeight-FixedGain-v0: *kuka

sb3_vic/KukaCircleHeight-VariableGain-v0: *kuka

sb3_vic/KukaCircleFriction-Torque-v0: *kuka

sb3_vic/KukaCircleFriction-FixedGain-v0: *kuka

sb3_vic/KukaCircleFriction-VariableGain-v0: *kuka

sb3_vic/KukaCircleStiffness-Torque-v0: *kuka

sb3_vic/KukaCircleStiffness-FixedGain-v0: *kuka

sb3_vic/KukaCircleStiffness-VariableGain-v0: *kuka

# Any id this file does not list (a robot of your own, docs/adding_a_robot.md): the hopper entry at 100k steps;
# a robot class may declare its own in zoo_entries.
default:
  <<: *hopper
  n_timesteps: !!float 1e5

# Any arm on the circle task that this file does not list (an arm of your own): the KUKA's entry.
default-arm: *kuka

# The Cartesian ids share their joint-space counterpart's entry (CartesianFixedGain the FixedGain one,
# CartesianVariableGain the VariableGain one): untuned for task space, so that a comparison changes only
# the command space (docs/TASK_SPACE.md).
sb3_vic/Hopper-CartesianFixedGain-v0: *hopper

sb3_vic/Hopper-CartesianFixedGain-Tracking-v0: *hopper

sb3_vic/Hopper-CartesianVariableGain-v0: *hopper

sb3_vic/Hopper-CartesianVariableGain-Tracking-v0: *hopper

sb3_vic/KukaCircle-CartesianFixedGain-v0: *kuka

sb3_vic/KukaCircle-CartesianFixedGain-Tracking-v0: *kuka

sb3_vic/KukaCircle-CartesianVariableGain-v0: *kuka

sb3_vic/KukaCircle-CartesianVariableGain-Tracking-v0: *kuka

sb3_vic/KukaCircleHeight-CartesianFixedGain-v0: *kuka

sb3_vic/KukaCircleHeight-CartesianVariableGain-v0: *kuka

sb3_vic/KukaCircleFriction-CartesianFixedGain-v0: *kuka

sb3_vic/KukaCircleFriction-CartesianVariableGain-v0: *kuka

sb3_vic/KukaCircleStiffness-CartesianFixedGain-v0: *kuka

sb3_vic/KukaCircleStiffness-CartesianVariableGain-v0: *kuka

# The Panda's ids take the KUKA's entries (the same task; no tuning on the Panda yet, docs/robots.md).
sb3_vic/PandaCircle-Torque-v0: *kuka

sb3_vic/PandaCircle-FixedGain-v0: *kuka

sb3_vic/PandaCircle-FixedGain-Tracking-v0: *kuka

sb3_vic/PandaCircle-VariableGain-v0: *kuka

sb3_vic/PandaCircle-VariableGain-Tracking-v0: *kuka

sb3_vic/PandaCircleHeight-Torque-v0: *kuka

sb3_vic/PandaCircleHeight-FixedGain-v0: *kuka

sb3_vic/PandaCircleHeight-VariableGain-v0: *kuka

sb3_vic/PandaCircleFriction-Torque-v0: *kuka

sb3_vic/PandaCircleFriction-FixedGain-v0: *kuka

sb3_vic/PandaCircleFriction-VariableGain-v0: *kuka

sb3_vic/PandaCircleStiffness-Torque-v0: *kuka

sb3_vic/PandaCircleStiffness-FixedGain-v0: *kuka

sb3_vic/PandaCircleStiffness-VariableGain-v0: *kuka

sb3_vic/PandaCircle-CartesianFixedGain-v0: *kuka

sb3_vic/PandaCircle-CartesianFixedGain-Tracking-v0: *kuka

sb3_vic/PandaCircle-CartesianVariableGain-v0: *kuka

sb3_vic/PandaCircle-CartesianVariableGain-Tracking-v0: *kuka

sb3_vic/PandaCircleHeight-CartesianFixedGain-v0: *kuka

sb3_vic/PandaCircleHeight-CartesianVariableGain-v0: *kuka

sb3_vic/PandaCircleFriction-CartesianFixedGain-v0: *kuka

sb3_vic/PandaCircleFriction-CartesianVariableGain-v0: *kuka

sb3_vic/PandaCircleStiffness-CartesianFixedGain-v0: *kuka

sb3_vic/PandaCircleStiffness-CartesianVariableGain-v0: *kuka

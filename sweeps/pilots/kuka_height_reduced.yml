# The paper's manipulator study under table-height uncertainty (Fig. 6a), reduced:
#   python -m sb3_vic.sweep sweeps/pilots/kuka_height_reduced.yml && python -m sb3_vic.report sweeps/results/kuka_height_reduced
# 15 trials of 20k TD3 steps (about 1.5 minutes each, two side by side), all on circle 0.
# They ran with the arm's earlier default target map, the whole joint range (docs/TARGET_MAPS.md).
out: sweeps/results/kuka_height_reduced
algo: td3
n_timesteps: 20000
eval_freq: 5000
eval_episodes: 5
solved_threshold: 0   # the scripted controller scores +110 to +170; hovering about -400
seeds: [0, 1, 2, 3, 4]
arms:
  - env: sb3_vic/KukaCircleHeight-Torque-v0
  - env: sb3_vic/KukaCircleHeight-FixedGain-v0
  - env: sb3_vic/KukaCircleHeight-VariableGain-v0

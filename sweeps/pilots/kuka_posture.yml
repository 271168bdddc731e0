# Issue 13, points 2 and 4: the circle error's two levers. With the progress term (sweeps/pilots/kuka_progress.yml)
# SAC circles on pace pressing 0.5-0.8 N off the target in 4 of 4 seeds, but misses the 2 cm circle error
# (2.3-3.3 cm): the final models press the flat tool on its rim, tilted 21-44 deg, which lifts the tip
# 1.2-2.4 cm, and the rest is radial drift (docs/ARM_TASK.md, section 9). The orientation term (weight 1)
# prices that tilt at 0.07-0.26 a step and the distance kernel exp(-d / 2 cm) (weight 1) pays 0.39 a step
# for closing 3 cm to 1 cm. Here orientation_weight 5 (21 deg costs 0.33 a step, 44 deg 1.4) and
# distance_weight 3 (closing 3 cm to 1 cm earns 1.2), both at once; otherwise kuka_progress's env and
# learner (kernel reward, velocity weight 3 paid in contact, sharpness 2 above, force weight 4,
# progress weight 2; SAC's packaged entry), seeds 0 and 1, 300k steps.
# Rule, written before the results: run on 5 seeds at 300k if either seed's final measurement is solved in
# at least 3 of its 5 episodes, or if both seeds' finals have a circle error below 2 cm with a force error
# below 1.5 N, circle progress >= 0.5 and contact >= 90 %. Otherwise the two levers are recorded as not
# enough, and the next pilot is the sphere tool tip.
# Result (seeds 0 and 1): finals solved in 5 of 5 episodes each (circle error 0.8 / 1.4 cm, progress 0.95 /
# 1.35, force error 1.11 / 0.81 N, contact 100 %, tilt 7 / 13 deg) -> the rule holds: seeds 2-4 added.
# Rule for the default, written before seeds 2-4's results: this env becomes the arm ids' default reward if
# the finals of at least 4 of the 5 seeds are solved in at least 3 of their 5 episodes (issue 13's goal).
out: sweeps/results/kuka_posture
algo: sac
n_timesteps: 300000
seeds: [0, 1, 2, 3, 4]
eval_freq: 10000
eval_episodes: 5
arms:
  - env: sb3_vic/KukaCircleHeight-VariableGain-v0
    env_kwargs: {reward: kernel, velocity_weight: 3.0, velocity_in_contact: true, force_sharpness_above: 2.0,
                 force_weight: 4.0, progress_weight: 2.0, orientation_weight: 5.0, distance_weight: 3.0}

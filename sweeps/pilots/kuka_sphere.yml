# Issue 13, point 2: the sphere tool tip. The flat flange pressed on its rim lifts the tool tip off the
# table (sweeps/pilots/kuka_progress.yml: tilted 21-44 deg, lifted 1.2-2.4 cm), and on soft tables each of its up
# to four contact points carries the stiffness and the wrist sinks onto the table at 50-100 N/m
# (docs/ARM_TASK.md, section 10). tool="sphere" (a 1.5 cm sphere on a 12 cm stylus, whose tip is its
# lowest point) touches at one point, so the table is as stiff as set. One change against
# sweeps/pilots/kuka_posture.yml (whose seeds 0 and 1 solved 5 of 5 at 300k): its env and learner (kernel reward,
# velocity weight 3 paid in contact, sharpness 2 above, force weight 4, progress weight 2, orientation
# weight 5, distance weight 3; SAC's packaged entry), seeds 0 and 1, 300k steps, tool="sphere".
# (The circle error no longer counts a tip's depth into a soft table; on KukaCircleHeight's rigid tables
# the scripted controller's numbers are the same to the digit.)
# Rule, written before the results: the sphere becomes the arm's default tool if both seeds' finals are
# solved in at least 3 of their 5 episodes (as learnable as the flange, and honest on soft tables);
# otherwise the flange stays and Fig. 6c reports the soft tables' wrist contact as it is.
# Result (seeds 0 and 1): finals solved in 5 and 4 of 5 episodes (circle error 0.6 / 0.6 cm, progress 1.18 /
# 1.36, force error 0.45 / 1.54 N, contact 100 %) -> the rule holds: the arm's ids take tool="sphere".
# Seed 2 added afterwards, for the three seeds of "after" curves that issue 13 asks for.
out: sweeps/results/kuka_sphere
algo: sac
n_timesteps: 300000
seeds: [0, 1, 2]
eval_freq: 10000
eval_episodes: 5
arms:
  - env: sb3_vic/KukaCircleHeight-VariableGain-v0
    env_kwargs: {reward: kernel, velocity_weight: 3.0, velocity_in_contact: true, force_sharpness_above: 2.0,
                 force_weight: 4.0, progress_weight: 2.0, orientation_weight: 5.0, distance_weight: 3.0,
                 tool: sphere}

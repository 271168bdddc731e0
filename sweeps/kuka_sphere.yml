# Issue 13, point 2: the sphere tool tip. With the progress term (sweeps/kuka_progress.yml) SAC circles on
# pace pressing 0.5-0.8 N off the target in 4 of 4 seeds but misses the 2 cm circle error (2.3-3.3 cm):
# the flat flange pressed on its rim, tilted 21-44 deg, lifts the tool tip 1.2-2.4 cm (docs/ARM_TASK.md,
# section 9). tool="sphere" (a 1.5 cm sphere on a 12 cm stylus, whose tip is its lowest point) does not lift
# when it tilts, and touches the table at one point, so that a soft table is as stiff as set. One change
# against kuka_progress: its env (kernel reward, velocity weight 3 paid in contact, sharpness 2 above, force
# weight 4, progress weight 2) and learner (SAC's packaged entry), seeds 0 and 1, 300k steps, tool="sphere".
# (The circle error no longer counts a tip's depth into a soft table; on KukaCircleHeight's rigid tables
# the scripted controller's numbers are the same to the digit, so kuka_progress is the "before".)
# Rule, written before the results: run on 5 seeds at 300k if either seed's final measurement is solved in
# at least 3 of its 5 episodes, or if both seeds' finals have a circle error below 2 cm with a force error
# below 1.5 N, circle progress >= 0.5 and contact >= 90 %. Otherwise the sphere is recorded as not enough.
out: sweeps/results/kuka_sphere
algo: sac
n_timesteps: 300000
seeds: [0, 1]
eval_freq: 10000
eval_episodes: 5
arms:
  - env: sb3_vic/KukaCircleHeight-VariableGain-v0
    env_kwargs: {reward: kernel, velocity_weight: 3.0, velocity_in_contact: true, force_sharpness_above: 2.0,
                 force_weight: 4.0, progress_weight: 2.0, tool: sphere}

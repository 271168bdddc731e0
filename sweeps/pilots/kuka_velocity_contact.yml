# Issue 13, point 2: the velocity term paid only in contact (docs/ARM_TASK.md, section 6).
# Section 5 found two optima: pressing still on the circle (velocity weight 1) and circling in the air
# (weight 5, where the velocity term is paid at the circle's closest point whatever the distance).
# With velocity_in_contact the air earns nothing from it; at weight 3 a still tool keeps 0.4 a step of
# it and the scripted controller (about half the commanded pace) 1.2, so moving along the table pays.
# Decision rule, written before the results: kept (and run on 3 seeds) if either learner's final
# measurement shows circle progress >= 0.25 with in-contact >= 90 %; otherwise not kept.
# KukaCircleHeight, variable gains, relative map, kernel reward, seed 0, 120k steps; TD3 and SAC, packaged.
out: sweeps/results/kuka_velocity_contact
algo: [td3, sac]
n_timesteps: 120000
seeds: [0]
eval_freq: 10000
eval_episodes: 5
arms:
  - env: sb3_vic/KukaCircleHeight-VariableGain-v0
    env_kwargs: {reward: kernel, velocity_weight: 3.0, velocity_in_contact: true}

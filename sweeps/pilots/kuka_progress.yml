# Issue 13, points 2 and 4: a motion term that pays from standing still. With the force weighted
# (force_weight 4, sweeps/results/kuka_force_weight) the force is right from 70k steps, but the policies
# settle pressing still: the kernel's velocity term 3 exp(-2 e/|v_des|) has at standing still 0.14 of the
# slope it has on pace, so moving earns little until it is nearly on pace. progress_weight 2 adds
# 2 clip(v . v_des / |v_des|^2, -1, 1) in contact: the same slope (2 per unit of pace) from standing
# still to on pace. Per step, pressing still and right earns 3.9 of 8.5, on pace 8.5 (before: 3.9 of
# 6.5). Otherwise kuka_force_weight's env (kernel reward, sharpness 2 above, velocity weight 3 paid in
# contact, force weight 4), SAC's packaged entry, seeds 0 and 1, 300k steps.
# Rule, written before the results: run on 5 seeds at 300k if both seeds' final measurements have a
# force error below 1.5 N with circle progress >= 0.5 and contact >= 90 %, or if either seed's final
# measurement is solved in at least 3 of its 5 episodes.
# Result (seeds 0 and 1): finals 3.3 / 2.5 cm, progress 1.24 / 1.27, force 0.79 / 0.52 N, contact 100 %,
# 0 of 5 solved each (the circle error misses 2 cm) -> the rule's first clause holds: seeds 2-4 added.
# Seeds 2 and 3: 2.3 / 2.8 cm, 1.24 / 1.19, 0.63 / 0.66 N, 0 of 5 solved. Seed 4 not run yet.
out: sweeps/results/kuka_progress
algo: sac
n_timesteps: 300000
seeds: [0, 1, 2, 3, 4]
eval_freq: 10000
eval_episodes: 5
arms:
  - env: sb3_vic/KukaCircleHeight-VariableGain-v0
    env_kwargs: {reward: kernel, velocity_weight: 3.0, velocity_in_contact: true, force_sharpness_above: 2.0,
                 force_weight: 4.0, progress_weight: 2.0}

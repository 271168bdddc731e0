# Issue 13, points 2 and 4: the force weight between the two measured at 300k. Weight 1 (the kernel's
# default; sweeps/results/kuka_force_sharpness_300k, seed 0): circle 1.6 cm, progress 1.55, force error
# 2.58 N. Weight 4 (sweeps/results/kuka_force_weight, seeds 0 and 1): force error 0.23 / 0.38 N, circle
# 1.0 / 1.3 cm, progress 0.15 / 0.10; seed 0 solved all 5 evaluation episodes at 230k and 250k, 1 of 5
# at 300k; seed 1 pressed still. So the weight trades motion for force; 2 lies between. Otherwise the
# same env (sharpness 2 above, velocity weight 3, paid in contact), SAC's packaged entry, seeds 0 and 1.
# Rule, written before the results (weight 4's): run on 5 seeds at 300k if both seeds' final measurements
# have a force error below 1.5 N with circle progress >= 0.5 and contact >= 90 %, or if either seed's
# final measurement is solved in at least 3 of its 5 episodes.
out: sweeps/results/kuka_force_weight_mid
algo: sac
n_timesteps: 300000
seeds: [0, 1]
eval_freq: 10000
eval_episodes: 5
arms:
  - env: sb3_vic/KukaCircleHeight-VariableGain-v0
    env_kwargs: {reward: kernel, velocity_weight: 3.0, velocity_in_contact: true, force_sharpness_above: 2.0,
                 force_weight: 2.0}

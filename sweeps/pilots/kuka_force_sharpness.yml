# Issue 13, point 2: a kernel force term as sharp above the target as below it.
# Under the in-contact velocity term SAC draws the circle on the table on pace within 2-3 cm, but presses
# with 11-13 N for the 5 N target (sweeps/results/kuka_sac_contact, seeds 0 and 1, 200k: force error
# 6.0 and 8.3 N): above the target the authors' kernel has sharpness 0.2, so 12.5 N keeps 0.37 of
# its 0.5, and pressing hard buys a contact that never breaks. With force_sharpness_above=2 (as below
# it) 12.5 N keeps 0.025 and 6.5 N 0.27.
# Rule, written before the results: kept (and run on 5 seeds) if the final measurement of either seed
# has a mean force error below 1.5 N with circle progress >= 0.25 and in contact >= 90 %.
# KukaCircleHeight, variable gains, relative map, SAC packaged entry, seeds 0 and 1, 120k steps.
out: sweeps/results/kuka_force_sharpness
algo: sac
n_timesteps: 120000
seeds: [0, 1]
eval_freq: 10000
eval_episodes: 5
arms:
  - env: sb3_vic/KukaCircleHeight-VariableGain-v0
    env_kwargs: {reward: kernel, velocity_weight: 3.0, velocity_in_contact: true, force_sharpness_above: 2.0}

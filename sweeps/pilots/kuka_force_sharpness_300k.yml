# Issue 13, points 2 and 4: the sharp force kernel at the issue's budget. At 120k steps it pressed
# within 0.7-1.5 N and circled at 0.24-0.27 of the pace (sweeps/results/kuka_force_sharpness); the
# softer kernels trade force for motion (0.2: 6-8 N at 0.64-1.07 of the pace at 200k; 0.6: 3.6-4.9 N at
# 0.47-0.55, sweeps/results/kuka_force_sharpness_mid), so the question is whether more steps buy the
# motion while the force stays. Seed 0 (the first 120k reproduce the pilot's trial), 300k steps.
# Rule, written before the results: run on 5 seeds at 300k if the final measurement has a mean force
# error below 1.5 N with circle progress >= 0.5 and in contact >= 90 % (the pilot's rule with twice
# its progress, since the pilot's trial already had 0.27).
out: sweeps/results/kuka_force_sharpness_300k
algo: sac
n_timesteps: 300000
seeds: [0]
eval_freq: 10000
eval_episodes: 5
arms:
  - env: sb3_vic/KukaCircleHeight-VariableGain-v0
    env_kwargs: {reward: kernel, velocity_weight: 3.0, velocity_in_contact: true, force_sharpness_above: 2.0}

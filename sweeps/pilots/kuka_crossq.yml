# Issue 13, points 3 and 4 (the goal's 30 minutes): CrossQ on the arm as the ids pose it (reward "tuned").
# CrossQ claims UTD-20 sample efficiency at one gradient step per env step, and drew the old task's circle
# by 40k steps in a one-seed hint (shared/reference/FACTS.md), but its packaged networks (pi [256, 256],
# qf [512, 512], BatchRenorm) cost about 5x a SAC step here: measured beside two trainings, SBX's CrossQ
# made 41 learning steps/s, SB3's SAC 148 and SBX's SAC 216. So it beats SAC's wall clock only if it solves
# in about a fifth of SAC's steps (SAC: first solved at a median 210k, sweeps/pilots/kuka_posture.yml).
# SBX's CrossQ (2x sb3_contrib's 20 steps/s), its packaged entry, seeds 0 and 1, 100k steps.
# Rule, written before the results: if both seeds solve an evaluation (5 episodes, solved >= 3 of 5) by
# 100k steps, CrossQ's time to solve is measured on 5 seeds and it becomes the arm's recommended learner
# if its median wall clock to a first solve is below SAC's on the same backend; otherwise SAC stays.
out: sweeps/results/kuka_crossq
algo: crossq
backend: sbx
n_timesteps: 100000
seeds: [0, 1]
eval_freq: 10000
eval_episodes: 5
arms:
  - env: sb3_vic/KukaCircleHeight-VariableGain-v0

# Issue 13, point 3, and issue 14, point 3 ("the fastest learner and backend that give the same result"):
# SAC on SBX (JAX) against SAC on SB3 (PyTorch) on the arm as the ids pose it (reward "tuned", which is
# sweeps/kuka_posture.yml's env), with SAC's packaged entry, seeds 0 and 1, 300k steps, two side by side.
# SB3's side is kuka_posture's seeds 0 and 1: finals solved 5 of 5 each, first solved evaluation at 260k
# and 210k steps, 3818-3963 s for 300k as a pair.
# Rule, written before the results: the arm study (sweeps/arm_study_*.yml) trains on SBX if both seeds' finals
# are solved in at least 3 of their 5 episodes and the pair's 300k took at most 0.75x SB3's (2900 s);
# otherwise it stays on SB3.
out: sweeps/results/kuka_sbx
algo: sac
backend: sbx
n_timesteps: 300000
seeds: [0, 1]
eval_freq: 10000
eval_episodes: 5
arms:
  - env: sb3_vic/KukaCircleHeight-VariableGain-v0

# Issue 13, point 3, and issue 14, point 3 ("the fastest learner and backend that give the same result"):
# SAC on SBX (JAX) against SAC on SB3 (PyTorch) on the arm as the ids pose it (reward "tuned" and, since
# sweeps/pilots/kuka_sphere.yml's rule held, tool "sphere": sweeps/pilots/kuka_sphere.yml's env), with SAC's packaged
# entry, seeds 0 and 1, 300k steps, two side by side. SB3's side is kuka_sphere's seeds 0 and 1: finals
# solved 5 and 4 of 5, first solved evaluation at 130k and 180k steps, 2637-2654 s for 300k as a pair.
# Seed 2 added later for sweeps/pilots/kuka_td3.yml's median of three (issue 13, point 3); the rule below was decided on seeds 0 and 1.
# Rule, written before the results (and amended before any run, when the sphere became the default): the
# arm study (sweeps/arm_study_*.yml) trains on SBX if both seeds' finals are solved in at least 3 of their
# 5 episodes and the pair's 300k took at most 0.75x SB3's (1990 s); otherwise it stays on SB3.
# Result: finals solved 5 of 5 each (circle error 0.4 / 0.5 cm, force error 0.44 / 0.88 N), 300k in 1317 /
# 1316 s (0.50x SB3's), first solved at 120k / 70k steps (534 / 313 s) -> the rule holds: the study trains on SBX.
out: sweeps/results/kuka_sbx
algo: sac
backend: sbx
n_timesteps: 300000
seeds: [0, 1, 2]
eval_freq: 10000
eval_episodes: 5
arms:
  - env: sb3_vic/KukaCircleHeight-VariableGain-v0

# Issue 13, point 3 ("measure env steps and wall-clock to solve on the arm ... the median of at least 3 seeds,
# side by side with TD3"): TD3 on the arm as the ids pose it (reward "tuned", tool "sphere"), its packaged
# entry ([64, 64], noise 0.1), on SBX like SAC's side, seeds 0-2, 300k steps, two side by side.
# SAC's side is sweeps/pilots/kuka_sbx.yml, the same env, backend and budget (seeds 0 and 1 there: first solved at
# 120k / 70k steps, 534 / 313 s; its seed 2 runs with this sweep for a median of three).
# TD3 was last run on the arm under the kernel reward with the flange (docs/ARM_TASK.md, section 4), where
# it pressed the tool still while SAC moved it.
# Rule, written before any run: the arm's recommended learner (README, default_algo) is the one of TD3 and
# SAC with the lower median wall clock to a first solved evaluation over its three seeds (a seed that never
# solves counts as its whole run); SAC stays if they tie within 10 %, since only SAC solved before.
# Result: TD3 first solved at 90k / 130k / 120k steps (821 / 973 / 952 s, this sitting), finals solved 5, 3 and 5
# of 5; SAC at 120k / 70k / 160k (534 / 313 s in an earlier, faster sitting, 2080 s in this one) -> SAC's
# median 534 s against TD3's 952 s: SAC stays (docs/ARM_TASK.md, section 13, on why the wall clock is weak here).
out: sweeps/results/kuka_td3
algo: td3
backend: sbx
n_timesteps: 300000
seeds: [0, 1, 2]
eval_freq: 10000
eval_episodes: 5
arms:
  - env: sb3_vic/KukaCircleHeight-VariableGain-v0

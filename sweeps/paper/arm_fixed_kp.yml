# Issue 13, point 5: is the arm study's fixed-gain arm a fair baseline? The study's fixed gain runs the
# arm's KUKA_KP (300, 300, 150, 150, 50, 30, 10 Nm/rad), which was never swept on the arm; the paper picks
# "the best performing gain value for fixed gains control" from a range (for the hopper) before comparing.
# On seeds 0-2 of sweeps/paper/arm_study_height.yml fixed gain drew the circle within 0.5 cm but pressed 8-17 N
# over the 5 N target: a stiff PD turns a millimetre of target error into newtons. So here: fixed gain at
# 0.1x KUKA_KP (the low end of the variable-gain range) and 0.3x, on the study's env, learner, budget and
# circles, seeds 0 and 1, two side by side.
# Rule, written before any run: if a softer fixed gain solves (the robot's criteria, at least 3 of 5 final
# episodes) on at least one of the two seeds, the height panel's fixed-gain arm is run again at the better
# of the two gains (higher median final return) on seeds 0-4 into its own folder, and docs/REPRODUCTION.md
# compares variable gain with both fixed-gain arms; otherwise KUKA_KP stays the fixed-gain arm and the
# doc says that softer fixed gains did not solve either.
# 0.1x, seeds 0 and 1: returns 1348 / 1352, 1.0 / 0.7 cm, 2.4 / 2.9 N off, 0 of 5 each (1853-1865 s as a pair).
# 0.3x, seeds 0 and 1: returns 1781 / 1751, 0.5 / 0.6 cm, 0.82 / 0.71 N off, solved 5 of 5 each and at all five
# table heights (2283-2324 s as a pair). The rule holds, and 0.3x is the better gain (median 1766 against 1350):
# the height panel's fixed-gain arm runs again at 0.3x KUKA_KP on seeds 0-4 (sweeps/paper/arm_study_height.yml).
out: sweeps/results/arm_fixed_kp
algo: sac
backend: sbx
n_timesteps: 300000
seeds: [0, 1]
eval_freq: 10000
eval_episodes: 5
arms:
  - {env: sb3_vic/KukaCircleHeight-FixedGain-v0, env_kwargs: {kp: [[30.0, 30.0, 15.0, 15.0, 5.0, 3.0, 1.0]], circle: {per_seed: [0, 1, 2, 3, 4, 5]}}}
  - {env: sb3_vic/KukaCircleHeight-FixedGain-v0, env_kwargs: {kp: [[90.0, 90.0, 45.0, 45.0, 15.0, 9.0, 3.0]], circle: {per_seed: [0, 1, 2, 3, 4, 5]}}}

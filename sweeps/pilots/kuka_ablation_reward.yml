# Issue 13, point 2 ("for each change you keep, give its before/after learning curves over at least 3 seeds"):
# the kept reward, ablated from the final task. "After" is sweeps/paper/arm_study_height.yml's variable-gain arm,
# seeds 0-2 (the ids' defaults: reward "tuned", tool "sphere", relative map; SAC on SBX, 300k, circle = seed).
# "Before" is the same trials with the package's first reward, reward "linear", and nothing else changed.
#   python -m sb3_vic.sweep sweeps/pilots/kuka_ablation_reward.yml
#   python benchmarks/arm_task_curves.py sweeps/results/kuka_ablation_reward sweeps/results/kuka_ablation_tool \
#       sweeps/results/arm_study_height docs/arm_ablation_curves.png --arm-contains VariableGain --seeds 0 1 2
# "Solved" is physical (circle, force, contact, progress), so it compares across rewards; returns do not.
# Rule, written before any run: the tuned reward is confirmed as needed if the linear reward solves fewer of
# the 3 seeds' finals (a seed solves when at least 3 of its 5 final episodes do) than the tuned reward's 3;
# if it solves as many, the docs say that the linear reward also learns the task on SBX, and the default
# is revisited on 5 seeds before the friction and stiffness panels run under it.
# Result (2026-12-17): the linear reward solves 0 of 3 seeds' finals (0 of 5 episodes each; all press still on
# the circle, progress -0.00 to 0.04), so the tuned reward is needed. docs/ARM_TASK.md section 14.
out: sweeps/results/kuka_ablation_reward
algo: sac
backend: sbx
n_timesteps: 300000
seeds: [0, 1, 2]
eval_freq: 10000
eval_episodes: 5
arms:
  - env: sb3_vic/KukaCircleHeight-VariableGain-v0
    env_kwargs: {circle: {per_seed: [0, 1, 2, 3, 4, 5]}, reward: linear}

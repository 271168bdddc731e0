# Issue 13, point 2 ("for each change you keep, give its before/after learning curves over at least 3 seeds"):
# the sphere tool, ablated from the final task. "After" is sweeps/paper/arm_study_height.yml's variable-gain arm,
# seeds 0-2 (the ids' defaults: reward "tuned", tool "sphere", relative map; SAC on SBX, 300k, circle = seed).
# "Before" is the same trials with the flat flange, tool "flange", and nothing else changed.
#   python -m sb3_vic.sweep sweeps/pilots/kuka_ablation_tool.yml
#   python benchmarks/time_to_solve.py sweeps/results/kuka_ablation_tool
# The sphere was kept first for the physics (a soft table is as stiff as set, docs/ARM_TASK.md section 10),
# then because SAC solved with it; this run says whether learning needs it.
# Rule, written before any run: the docs state that the sphere speeds learning if the flange's median first
# solved evaluation over the 3 seeds comes at least 30k steps later than the sphere's (a seed that never
# solves counts as 300k), and that it does not otherwise; the sphere stays the default either way, for the
# stiffness panel's physics.
# Result (2026-12-17): the flange first solves at 80k, 190k and never (median 190k against the sphere's 100k), so
# the sphere speeds learning; finals 0, 5 and 3 of 5 episodes, the force missed. docs/ARM_TASK.md section 14.
out: sweeps/results/kuka_ablation_tool
algo: sac
backend: sbx
n_timesteps: 300000
seeds: [0, 1, 2]
eval_freq: 10000
eval_episodes: 5
arms:
  - env: sb3_vic/KukaCircleHeight-VariableGain-v0
    env_kwargs: {circle: {per_seed: [0, 1, 2, 3, 4, 5]}, tool: flange}

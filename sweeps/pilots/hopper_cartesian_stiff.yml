# Issue 41, a pilot outside the hopper's task-space study (sweeps/paper/hopper_task_space.yml): is the Cartesian
# hopper capped by its stiffness range rather than by task space?
#   python -m sb3_vic.sweep sweeps/pilots/hopper_cartesian_stiff.yml --max-workers 2
#   python -m sb3_vic.report sweeps/results/hopper_cartesian_stiff
# Why: in the study the Cartesian fixed gain scores more the stiffer it is (median final returns on seeds 0-3:
# 0.6x kx 39.5, 1x 38, 2x 80.5, the only one of the three that hops), and the scripted crouch-and-push jumps 6, 11 and
# 15 cm at 1x, 2x and 4x (docs/TASK_SPACE.md), against 40 cm for joint Kp 5. The study's range stops at 2x, which
# is also Cartesian variable gain's top stiffness. So: Cartesian fixed gain at 4x kx (600, 3000) N/m, and
# Cartesian variable gain with its range's top raised to the same 4x, on seeds 0 and 1, at the study's recipe
# (TD3, its entries, 150k steps, its evaluation). 4 trials of about 17 minutes, two side by side: about 35 min.
# Written on 2026-12-22, before any trial ran. A hint, not a ranking (2 seeds):
# - if 4x fixed gain's final returns exceed 2x's on the same seeds (51 and 65) on both seeds, the study's gain
#   range, not task space alone, caps the Cartesian hopper, and its verdict says so beside its own numbers;
# - if the raised range lifts Cartesian variable gain above its study arm on both seeds (36 and 27), the same
#   holds for variable gain.
# Either way the study's verdict is read at its own range, as its rules fixed before it ran.
# Ran 2026-12-22, 715-918 s a trial two side by side. Final returns: 4x fixed gain 77 and 144 (2x: 51, 65),
# variable gain with its top at 4x 43 and 33 (study arm: 36, 27; its seed 0 hops, 3.4 hops an episode). Both
# rules hold: the study's range caps the Cartesian hopper in part (docs/REPRODUCTION.md, task space on the hopper).
out: sweeps/results/hopper_cartesian_stiff
algo: td3
conf_file: sweeps/paper/hopper_study_zoo.yml
n_timesteps: 150000
eval_freq: 10000
eval_episodes: 5
solved_threshold: 100
seeds: [0, 1]
arms:
  - {env: sb3_vic/Hopper-CartesianFixedGain-v0, env_kwargs: {kx: [[600.0, 3000.0]]}}
  - {env: sb3_vic/Hopper-CartesianVariableGain-v0, env_kwargs: {kx_range: [[[15.0, 75.0], [600.0, 3000.0]]]}}

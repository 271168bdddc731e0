# Issue 41, point 5: does task space learn the hopper faster, or better, than joint space?
#   python -m sb3_vic.sweep sweeps/paper/hopper_task_space.yml --max-workers 2
#   python -m sb3_vic.report sweeps/results/hopper_task_space
# The hopper study's recipe (sweeps/paper/hopper_study.yml): TD3 on SB3, its tuned entries (hopper_study_zoo.yml; a
# Cartesian id takes its joint-space counterpart's entry), 150k steps, the study's evaluation, 10 seeds an arm.
# Cartesian variable gain (Hopper-CartesianVariableGain: the foot relative to the hip, plain form, stiffness per axis
# log-mapped on 15-300 N/m fore-aft and 75-1500 N/m vertical, targets over the leg's task workspace) and
# Cartesian fixed gain, against the study's variable gain and its best fixed gain (Kp 10), whose 20 trials are
# copied here from sweeps/results/hopper_study (the same configs, which the sweep checks when it resumes), so that
# one report compares the four arms on the same seeds.
# The fixed gain is chosen as the study chose its own: the study swept Kp 1, 3, 5 and 10 on seeds 0-4 and gave the
# best seeds 5-9. Here kx at 0.6x, 1x and 2x of the default (150, 750) N/m, the counterparts of Kp 3, 5 and 10
# (the default is what Kp 5 gives at the foot in the nominal stance), on seeds 0-4; Kp 1 was the study's worst
# and is left out to save 5 trials. Trials run seed by seed, so a sweep cut short stays balanced.
# 25 trials of about 25-30 minutes, two side by side: about 6 h.
# 2026-12-20, after two trials: the ids' first target map, a box of +-(0.12, 0.055) m around the nominal foot
# point, capped the crouch, and neither trial hopped (final returns 31 and 31; a scripted crouch and push did not
# leave the ground at any stiffness, benchmarks/hopper_push.py). The ids' default became the task workspace
# (target_map "range", the counterpart of the joint ids' range map) before any trial with it ran; the two trials
# moved to sweeps/results/hopper_task_space_old_box and the study restarted. The rules below are unchanged.
# 2026-12-22, after seeds 0-2 of every Cartesian arm (final returns: variable 36, 27, 32; fixed default 39, 37, 35;
# 0.6x 39, 40, 40; 2x 51, 65, 96): the best fixed gain is decided before seeds 3-4, because 2x kx's median over
# seeds 0-4 is at least 51 whatever those give, and the default's and 0.6x's at most 39 and 40. So 2x kx gets
# seeds 5-9 now, beside Cartesian variable gain's, and the two others' seed 4 runs last. These trials ran at
# 890-1070 s, two side by side with nothing else on the machine; the earlier 1400-2270 s ran beside the arm panel.
# Rules, written on 2026-12-19 before any trial ran:
# - The Cartesian fixed gain with the highest median final return over seeds 0-4 is the best; it gets seeds 5-9
#   (an arm line added then, saying so). The verdict compares Cartesian variable gain with it and with Kp 10.
# - "Task space learns faster": the Cartesian arm's median first-solved step is lower than its joint counterpart's
#   (variable with variable, best fixed with best fixed) and its solved fraction is at least the joint arm's.
#   "Better": P(Cartesian > joint) on final returns (rliable, stratified bootstrap) has a 95 % CI above 0.5;
#   "worse" below; "no difference shown" where it contains 0.5. At fewer than 10 seeds an arm, provisional.
# - Whichever way it goes, the verdict goes into docs/REPRODUCTION.md and the README.
out: sweeps/results/hopper_task_space
algo: td3
conf_file: sweeps/paper/hopper_study_zoo.yml
n_timesteps: 150000
eval_freq: 10000
eval_episodes: 5
solved_threshold: 100
seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]  # every arm names its seeds below
arms:
  - {env: sb3_vic/Hopper-VariableGain-v0, seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]}  # copied from hopper_study
  - {env: sb3_vic/Hopper-FixedGain-v0, env_kwargs: {kp: 10.0}, seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]}  # copied
  - {env: sb3_vic/Hopper-CartesianVariableGain-v0, seeds: [0]}
  - {env: sb3_vic/Hopper-CartesianFixedGain-v0, seeds: [0]}
  - {env: sb3_vic/Hopper-CartesianFixedGain-v0, env_kwargs: {kx: [[90.0, 450.0], [300.0, 1500.0]]}, seeds: [0]}
  - {env: sb3_vic/Hopper-CartesianVariableGain-v0, seeds: [1]}
  - {env: sb3_vic/Hopper-CartesianFixedGain-v0, seeds: [1]}
  - {env: sb3_vic/Hopper-CartesianFixedGain-v0, env_kwargs: {kx: [[90.0, 450.0], [300.0, 1500.0]]}, seeds: [1]}
  - {env: sb3_vic/Hopper-CartesianVariableGain-v0, seeds: [2]}
  - {env: sb3_vic/Hopper-CartesianFixedGain-v0, seeds: [2]}
  - {env: sb3_vic/Hopper-CartesianFixedGain-v0, env_kwargs: {kx: [[90.0, 450.0], [300.0, 1500.0]]}, seeds: [2]}
  - {env: sb3_vic/Hopper-CartesianVariableGain-v0, seeds: [3]}
  - {env: sb3_vic/Hopper-CartesianFixedGain-v0, seeds: [3]}
  - {env: sb3_vic/Hopper-CartesianFixedGain-v0, env_kwargs: {kx: [[90.0, 450.0], [300.0, 1500.0]]}, seeds: [3]}
  - {env: sb3_vic/Hopper-CartesianVariableGain-v0, seeds: [4]}
  - {env: sb3_vic/Hopper-CartesianFixedGain-v0, env_kwargs: {kx: [[300.0, 1500.0]]}, seeds: [4]}
  # The best Cartesian fixed gain, 2x kx (decided 2026-12-22, see above), gets seeds 5-9, seed by seed beside
  # Cartesian variable gain's.
  - {env: sb3_vic/Hopper-CartesianVariableGain-v0, seeds: [5]}
  - {env: sb3_vic/Hopper-CartesianFixedGain-v0, env_kwargs: {kx: [[300.0, 1500.0]]}, seeds: [5]}
  - {env: sb3_vic/Hopper-CartesianVariableGain-v0, seeds: [6]}
  - {env: sb3_vic/Hopper-CartesianFixedGain-v0, env_kwargs: {kx: [[300.0, 1500.0]]}, seeds: [6]}
  - {env: sb3_vic/Hopper-CartesianVariableGain-v0, seeds: [7]}
  - {env: sb3_vic/Hopper-CartesianFixedGain-v0, env_kwargs: {kx: [[300.0, 1500.0]]}, seeds: [7]}
  - {env: sb3_vic/Hopper-CartesianVariableGain-v0, seeds: [8]}
  - {env: sb3_vic/Hopper-CartesianFixedGain-v0, env_kwargs: {kx: [[300.0, 1500.0]]}, seeds: [8]}
  - {env: sb3_vic/Hopper-CartesianVariableGain-v0, seeds: [9]}
  - {env: sb3_vic/Hopper-CartesianFixedGain-v0, env_kwargs: {kx: [[300.0, 1500.0]]}, seeds: [9]}
  # Seed 4 of the two fixed gains that cannot be the best any more: they complete the choice's seeds 0-4, last.
  - {env: sb3_vic/Hopper-CartesianFixedGain-v0, seeds: [4]}
  - {env: sb3_vic/Hopper-CartesianFixedGain-v0, env_kwargs: {kx: [[90.0, 450.0]]}, seeds: [4]}

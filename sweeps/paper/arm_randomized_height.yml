# Issue 47, point 2: does training under randomised actuators keep the arm's policies drawing across the reality
# gap, at what cost in the ideal simulator, and which parametrisation degrades least? The KUKA height panel's arms
# (variable gain, the best fixed gain 0.3x KUKA_KP, torque), each trained with actuator: randomized (the arm's
# actuator_randomization preset: delay 0-4 ms, strength 0.9-1.1, Coulomb 0-1 Nm, viscous 0-0.5 Nm s/rad, drawn per
# episode) and without it.
#   python -m sb3_vic.sweep sweeps/paper/arm_randomized_height.yml --max-workers 2
#   python benchmarks/robustness.py sweeps/results/arm_randomized_height --margin 0.2  # reality gap and verdicts
#   python -m sb3_vic.report sweeps/results/arm_randomized_height
# The height panel's recipe (sweeps/paper/arm_study_height.yml): SAC on SBX, the packaged entry, 300k steps, seeds 0-4
# on circles 0-4, evaluation every 10k steps over 5 episodes. The arms trained without randomisation rerun the
# panel's trials, because the panel kept no models and the reality gap needs them; their scores must equal the
# panel's (the same seeds, a deterministic training on the same machine), which the report checks by eye.
# An arm's 5 seeds train in one process (seeds_per_process 5); 6 groups of 40-60 minutes, two side by side: about 3 h.
# Rules, written on 2026-12-19 before any trial ran (the hopper's, sweeps/paper/hopper_randomized.yml, on the arm):
# - Each finished trial's final model is evaluated by benchmarks/robustness.py on the reality gap's conditions
#   (ideal, delay 2 ms, delay 10 ms, motor 80 %, friction, all of them) with evaluation seeds 0-4 for every trial,
#   and on the robustness sweep (strength 0.7-1.0, friction 0-2x the preset's, delay 0-20 ms). A trial is solved
#   under a condition when 4 of its 5 episodes meet the arm's solved criteria.
# - "Randomisation closes the gap" for an arm: its solved fraction under "all of them" trained with randomisation is
#   at least its ideal solved fraction trained without, minus 0.2 (one seed of five), and P(with > without) on the
#   mean return over the non-ideal conditions has a 95 % CI above 0.5.
# - "The cost in the ideal simulator": P(without > with) on the ideal return, with its CI; a cost is claimed only
#   where that CI lies above 0.5.
# - "Degrades least": per arm, the drop from ideal to "all of them" in mean return, trained with randomisation,
#   compared between variable gain and the fixed gain by P(smaller drop) with its CI.
# - At 5 seeds an arm the verdicts are provisional, with their intervals.
# Grouping changed on 2026-12-19, before any trial ran (an execution setting; the trials, arms and rules are the
# same): seeds_per_process 5 -> 2, and the cost above was the benchmark's rate, not a study's. Measured on the KUKA
# height panel the same day: a group of 5 SAC seeds reached 70k of 300k steps in 62 minutes beside another group
# (~4.5 h, longer than a sitting, which then loses it); a group of 2 reached 170k in those 62 minutes (~1.8 h).
# Grouping and order changed on 2026-12-24, before any trial ran (execution settings; the trials, arms and rules are the
# same): seeds_per_process 2 -> 1, and the arms are listed once per seed so that they run seed by seed (six arms at
# seed 0, then at seed 1, ...) and a sweep cut short stays balanced. Why one seed a process: the arms trained without
# randomisation must equal the height panel's trials, which trained seeds 0-4 one seed a process, and a seed trained
# in a group is another sample of the same training, not a copy (docs/training.md, "Many seeds in one process"); and
# on this machine the panel's single trials took 1163-1659 s two side by side, against about 1.8 h for a group of 2
# measured on 2026-12-19, so a sitting of 3 h finishes and commits single trials and would lose a group of 2.
# Found on 2026-12-25, after the first trials (the rules unchanged): the arms trained without randomisation do not
# equal the height panel's trials, with the same configs (variable gain seed 0 evaluates -246 at 10k steps against the
# panel's -1200, fixed gain -531 against -74; the panel ran on sb3_vic 0.1.0 and older wheels). They are fresh
# samples, on the same code and machine as the arms with randomisation, which is what the rules compare.
out: sweeps/results/arm_randomized_height
algo: sac
backend: sbx
n_timesteps: 300000
seeds: [0, 1, 2, 3, 4]  # every arm names its seed below
eval_freq: 10000
eval_episodes: 5
arms:
  - {env: sb3_vic/KukaCircleHeight-VariableGain-v0, env_kwargs: {<<: &circles {circle: {per_seed: [0, 1, 2, 3, 4, 5]}}, actuator: randomized}, seeds: [0]}
  - {env: sb3_vic/KukaCircleHeight-FixedGain-v0, env_kwargs: {<<: &soft_fixed_gain {<<: *circles, kp: [[90.0, 90.0, 45.0, 45.0, 15.0, 9.0, 3.0]]}, actuator: randomized}, seeds: [0]}
  - {env: sb3_vic/KukaCircleHeight-VariableGain-v0, env_kwargs: *circles, seeds: [0]}
  - {env: sb3_vic/KukaCircleHeight-FixedGain-v0, env_kwargs: *soft_fixed_gain, seeds: [0]}
  - {env: sb3_vic/KukaCircleHeight-Torque-v0, env_kwargs: {<<: *circles, actuator: randomized}, seeds: [0]}
  - {env: sb3_vic/KukaCircleHeight-Torque-v0, env_kwargs: *circles, seeds: [0]}
  - {env: sb3_vic/KukaCircleHeight-VariableGain-v0, env_kwargs: {<<: *circles, actuator: randomized}, seeds: [1]}
  - {env: sb3_vic/KukaCircleHeight-FixedGain-v0, env_kwargs: {<<: *soft_fixed_gain, actuator: randomized}, seeds: [1]}
  - {env: sb3_vic/KukaCircleHeight-VariableGain-v0, env_kwargs: *circles, seeds: [1]}
  - {env: sb3_vic/KukaCircleHeight-FixedGain-v0, env_kwargs: *soft_fixed_gain, seeds: [1]}
  - {env: sb3_vic/KukaCircleHeight-Torque-v0, env_kwargs: {<<: *circles, actuator: randomized}, seeds: [1]}
  - {env: sb3_vic/KukaCircleHeight-Torque-v0, env_kwargs: *circles, seeds: [1]}
  - {env: sb3_vic/KukaCircleHeight-VariableGain-v0, env_kwargs: {<<: *circles, actuator: randomized}, seeds: [2]}
  - {env: sb3_vic/KukaCircleHeight-FixedGain-v0, env_kwargs: {<<: *soft_fixed_gain, actuator: randomized}, seeds: [2]}
  - {env: sb3_vic/KukaCircleHeight-VariableGain-v0, env_kwargs: *circles, seeds: [2]}
  - {env: sb3_vic/KukaCircleHeight-FixedGain-v0, env_kwargs: *soft_fixed_gain, seeds: [2]}
  - {env: sb3_vic/KukaCircleHeight-Torque-v0, env_kwargs: {<<: *circles, actuator: randomized}, seeds: [2]}
  - {env: sb3_vic/KukaCircleHeight-Torque-v0, env_kwargs: *circles, seeds: [2]}
  - {env: sb3_vic/KukaCircleHeight-VariableGain-v0, env_kwargs: {<<: *circles, actuator: randomized}, seeds: [3]}
  - {env: sb3_vic/KukaCircleHeight-FixedGain-v0, env_kwargs: {<<: *soft_fixed_gain, actuator: randomized}, seeds: [3]}
  - {env: sb3_vic/KukaCircleHeight-VariableGain-v0, env_kwargs: *circles, seeds: [3]}
  - {env: sb3_vic/KukaCircleHeight-FixedGain-v0, env_kwargs: *soft_fixed_gain, seeds: [3]}
  - {env: sb3_vic/KukaCircleHeight-Torque-v0, env_kwargs: {<<: *circles, actuator: randomized}, seeds: [3]}
  - {env: sb3_vic/KukaCircleHeight-Torque-v0, env_kwargs: *circles, seeds: [3]}
  - {env: sb3_vic/KukaCircleHeight-VariableGain-v0, env_kwargs: {<<: *circles, actuator: randomized}, seeds: [4]}
  - {env: sb3_vic/KukaCircleHeight-FixedGain-v0, env_kwargs: {<<: *soft_fixed_gain, actuator: randomized}, seeds: [4]}
  - {env: sb3_vic/KukaCircleHeight-VariableGain-v0, env_kwargs: *circles, seeds: [4]}
  - {env: sb3_vic/KukaCircleHeight-FixedGain-v0, env_kwargs: *soft_fixed_gain, seeds: [4]}
  - {env: sb3_vic/KukaCircleHeight-Torque-v0, env_kwargs: {<<: *circles, actuator: randomized}, seeds: [4]}
  - {env: sb3_vic/KukaCircleHeight-Torque-v0, env_kwargs: *circles, seeds: [4]}

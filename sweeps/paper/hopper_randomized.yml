# Issue 47, point 2: does training under randomised actuators keep the hopper's policies hopping across the
# reality gap, at what cost in the ideal simulator, and which parametrisation degrades least?
#   python -m sb3_vic.sweep sweeps/paper/hopper_randomized.yml --max-workers 2
#   python benchmarks/robustness.py sweeps/results/hopper_randomized      # reality gap and verdicts (margin 0.1)
#   python -m sb3_vic.report sweeps/results/hopper_randomized
# Variable gain and the best fixed gain (Kp 10, the hopper study's), each trained with actuator: randomized
# (the hopper's actuator_randomization preset: delay 0-3 ms, strength 0.9-1.1, Coulomb 0-0.05 Nm, viscous
# 0-0.005 Nm s/rad, drawn per episode) and without it. The study's recipe: TD3 on SB3, the study's tuned entries
# (hopper_study_zoo.yml), 150k steps, 10 seeds. The arms trained without randomisation are the hopper study's
# trials rerun, because the study kept no models and the reality gap needs them; their scores must equal the
# study's (the same seeds, a deterministic training), which the report checks by eye against hopper_study.
# Trials run seed by seed (four arms at seed 0, then at seed 1, ...) so that a sweep cut short stays balanced.
# 40 trials of 150k TD3 steps: about 25 min each here, two side by side (about 8.5 h in all); the extension's 20
# below, about 4 h more.
# Rules, written on 2026-12-18 before any trial ran:
# - Each finished trial's final model (the one its final metrics score) is evaluated by benchmarks/robustness.py on the reality gap's conditions
#   (evaluate --reality-gap: ideal, delay 1 ms, delay 4 ms, motor 80 %, friction, all of them) with evaluation
#   seeds 0-4 for every trial, and on the robustness sweep (strength 0.7-1.0, friction 0-2x the preset's,
#   delay 0-20 ms). A trial is solved under a condition when 4 of its 5 episodes hop (report's rule).
# - "Randomisation closes the gap" for an arm: its solved fraction under "all of them" trained with
#   randomisation is at least its ideal solved fraction trained without, minus 0.1, and P(with > without) on
#   the mean return over the non-ideal conditions has a 95 % CI above 0.5.
# - "The cost in the ideal simulator": P(without > with) on the ideal return, with its CI; a cost is claimed
#   only where that CI lies above 0.5.
# - "Degrades least": per arm, the drop from ideal to "all of them" in mean return, trained with
#   randomisation, compared between variable gain and Kp 10 by P(smaller drop) with its CI.
# - At fewer than 10 seeds an arm the verdicts are written as provisional, with the seeds they used.
# - The tracking term (the paper's argument for its hardware) is a later extension of the same file: the
#   -Tracking ids with randomisation, seeds 0-9, after these 40 trials.
# The extension's rules, written on 2026-12-24 before any of its trials ran (the 40 above had 34 done):
# - Its 20 trials: Hopper-VariableGain-Tracking-v0 and Hopper-FixedGain-Tracking-v0 at Kp 10, both with
#   actuator: randomized, seeds 0-9, the study's entries for the tracking ids (their base ids'), 150k steps, run
#   seed by seed after the 40. They are compared with the same parametrisation trained with randomisation and
#   without the term (the arms above), because the paper's argument is about a policy that meets a robot.
# - Every return in these verdicts is the task return: the return less the term's own penalty (term/tracking),
#   so that arms with and without the term are scored on the same task.
# - "The tracking term helps" a parametrisation: with the term, its drop in task return from ideal to "all of
#   them" is smaller, P(a smaller drop) with a 95 % CI above 0.5, and its solved fraction under "all of them" is
#   at least the one without the term, minus 0.1. Below 10 seeds an arm, provisional.
out: sweeps/results/hopper_randomized
algo: td3
conf_file: sweeps/paper/hopper_study_zoo.yml
n_timesteps: 150000
eval_freq: 10000
eval_episodes: 5
solved_threshold: 100
seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]  # every arm names its seed below
arms:
  - env: sb3_vic/Hopper-VariableGain-v0
    env_kwargs: {actuator: randomized}
    seeds: [0]
  - env: sb3_vic/Hopper-FixedGain-v0
    env_kwargs: {kp: 10.0, actuator: randomized}
    seeds: [0]
  - env: sb3_vic/Hopper-VariableGain-v0
    seeds: [0]
  - env: sb3_vic/Hopper-FixedGain-v0
    env_kwargs: {kp: 10.0}
    seeds: [0]
  - env: sb3_vic/Hopper-VariableGain-v0
    env_kwargs: {actuator: randomized}
    seeds: [1]
  - env: sb3_vic/Hopper-FixedGain-v0
    env_kwargs: {kp: 10.0, actuator: randomized}
    seeds: [1]
  - env: sb3_vic/Hopper-VariableGain-v0
    seeds: [1]
  - env: sb3_vic/Hopper-FixedGain-v0
    env_kwargs: {kp: 10.0}
    seeds: [1]
  - env: sb3_vic/Hopper-VariableGain-v0
    env_kwargs: {actuator: randomized}
    seeds: [2]
  - env: sb3_vic/Hopper-FixedGain-v0
    env_kwargs: {kp: 10.0, actuator: randomized}
    seeds: [2]
  - env: sb3_vic/Hopper-VariableGain-v0
    seeds: [2]
  - env: sb3_vic/Hopper-FixedGain-v0
    env_kwargs: {kp: 10.0}
    seeds: [2]
  - env: sb3_vic/Hopper-VariableGain-v0
    env_kwargs: {actuator: randomized}
    seeds: [3]
  - env: sb3_vic/Hopper-FixedGain-v0
    env_kwargs: {kp: 10.0, actuator: randomized}
    seeds: [3]
  - env: sb3_vic/Hopper-VariableGain-v0
    seeds: [3]
  - env: sb3_vic/Hopper-FixedGain-v0
    env_kwargs: {kp: 10.0}
    seeds: [3]
  - env: sb3_vic/Hopper-VariableGain-v0
    env_kwargs: {actuator: randomized}
    seeds: [4]
  - env: sb3_vic/Hopper-FixedGain-v0
    env_kwargs: {kp: 10.0, actuator: randomized}
    seeds: [4]
  - env: sb3_vic/Hopper-VariableGain-v0
    seeds: [4]
  - env: sb3_vic/Hopper-FixedGain-v0
    env_kwargs: {kp: 10.0}
    seeds: [4]
  - env: sb3_vic/Hopper-VariableGain-v0
    env_kwargs: {actuator: randomized}
    seeds: [5]
  - env: sb3_vic/Hopper-FixedGain-v0
    env_kwargs: {kp: 10.0, actuator: randomized}
    seeds: [5]
  - env: sb3_vic/Hopper-VariableGain-v0
    seeds: [5]
  - env: sb3_vic/Hopper-FixedGain-v0
    env_kwargs: {kp: 10.0}
    seeds: [5]
  - env: sb3_vic/Hopper-VariableGain-v0
    env_kwargs: {actuator: randomized}
    seeds: [6]
  - env: sb3_vic/Hopper-FixedGain-v0
    env_kwargs: {kp: 10.0, actuator: randomized}
    seeds: [6]
  - env: sb3_vic/Hopper-VariableGain-v0
    seeds: [6]
  - env: sb3_vic/Hopper-FixedGain-v0
    env_kwargs: {kp: 10.0}
    seeds: [6]
  - env: sb3_vic/Hopper-VariableGain-v0
    env_kwargs: {actuator: randomized}
    seeds: [7]
  - env: sb3_vic/Hopper-FixedGain-v0
    env_kwargs: {kp: 10.0, actuator: randomized}
    seeds: [7]
  - env: sb3_vic/Hopper-VariableGain-v0
    seeds: [7]
  - env: sb3_vic/Hopper-FixedGain-v0
    env_kwargs: {kp: 10.0}
    seeds: [7]
  - env: sb3_vic/Hopper-VariableGain-v0
    env_kwargs: {actuator: randomized}
    seeds: [8]
  - env: sb3_vic/Hopper-FixedGain-v0
    env_kwargs: {kp: 10.0, actuator: randomized}
    seeds: [8]
  - env: sb3_vic/Hopper-VariableGain-v0
    seeds: [8]
  - env: sb3_vic/Hopper-FixedGain-v0
    env_kwargs: {kp: 10.0}
    seeds: [8]
  - env: sb3_vic/Hopper-VariableGain-v0
    env_kwargs: {actuator: randomized}
    seeds: [9]
  - env: sb3_vic/Hopper-FixedGain-v0
    env_kwargs: {kp: 10.0, actuator: randomized}
    seeds: [9]
  - env: sb3_vic/Hopper-VariableGain-v0
    seeds: [9]
  - env: sb3_vic/Hopper-FixedGain-v0
    env_kwargs: {kp: 10.0}
    seeds: [9]
  - env: sb3_vic/Hopper-VariableGain-Tracking-v0
    env_kwargs: {actuator: randomized}
    seeds: [0]
  - env: sb3_vic/Hopper-FixedGain-Tracking-v0
    env_kwargs: {kp: 10.0, actuator: randomized}
    seeds: [0]
  - env: sb3_vic/Hopper-VariableGain-Tracking-v0
    env_kwargs: {actuator: randomized}
    seeds: [1]
  - env: sb3_vic/Hopper-FixedGain-Tracking-v0
    env_kwargs: {kp: 10.0, actuator: randomized}
    seeds: [1]
  - env: sb3_vic/Hopper-VariableGain-Tracking-v0
    env_kwargs: {actuator: randomized}
    seeds: [2]
  - env: sb3_vic/Hopper-FixedGain-Tracking-v0
    env_kwargs: {kp: 10.0, actuator: randomized}
    seeds: [2]
  - env: sb3_vic/Hopper-VariableGain-Tracking-v0
    env_kwargs: {actuator: randomized}
    seeds: [3]
  - env: sb3_vic/Hopper-FixedGain-Tracking-v0
    env_kwargs: {kp: 10.0, actuator: randomized}
    seeds: [3]
  - env: sb3_vic/Hopper-VariableGain-Tracking-v0
    env_kwargs: {actuator: randomized}
    seeds: [4]
  - env: sb3_vic/Hopper-FixedGain-Tracking-v0
    env_kwargs: {kp: 10.0, actuator: randomized}
    seeds: [4]
  - env: sb3_vic/Hopper-VariableGain-Tracking-v0
    env_kwargs: {actuator: randomized}
    seeds: [5]
  - env: sb3_vic/Hopper-FixedGain-Tracking-v0
    env_kwargs: {kp: 10.0, actuator: randomized}
    seeds: [5]
  - env: sb3_vic/Hopper-VariableGain-Tracking-v0
    env_kwargs: {actuator: randomized}
    seeds: [6]
  - env: sb3_vic/Hopper-FixedGain-Tracking-v0
    env_kwargs: {kp: 10.0, actuator: randomized}
    seeds: [6]
  - env: sb3_vic/Hopper-VariableGain-Tracking-v0
    env_kwargs: {actuator: randomized}
    seeds: [7]
  - env: sb3_vic/Hopper-FixedGain-Tracking-v0
    env_kwargs: {kp: 10.0, actuator: randomized}
    seeds: [7]
  - env: sb3_vic/Hopper-VariableGain-Tracking-v0
    env_kwargs: {actuator: randomized}
    seeds: [8]
  - env: sb3_vic/Hopper-FixedGain-Tracking-v0
    env_kwargs: {kp: 10.0, actuator: randomized}
    seeds: [8]
  - env: sb3_vic/Hopper-VariableGain-Tracking-v0
    env_kwargs: {actuator: randomized}
    seeds: [9]
  - env: sb3_vic/Hopper-FixedGain-Tracking-v0
    env_kwargs: {kp: 10.0, actuator: randomized}
    seeds: [9]

# Issue 45, point 4: tuning that can decide, before the hopper's 2x2 (sweeps/paper/hopper_2x2.yml) reads its verdict.
#   python -m sb3_vic.tune sweeps/paper/tune_hopper_2x2.yml --workers 2
# Variable gain and the study's best fixed gain (Kp 10) with the same, larger budget than the study's tuning
# (sweeps/paper/tune_hopper.yml: 6 trials an arm, inside TPE's 10 random start-up trials, one seed, 30k steps):
# - 30 trials an arm: TPE's 10 random start-up trials, then 20 guided ones;
# - 60k steps at most, where the study's curves have separated (mean over 10 seeds at 60k: Kp 10 202, Kp 5 197,
#   variable gain 62; at 30k variable gain is still flat at 29-34), ASHA cutting at 20k (reduction factor 3);
# - each trial scored on seeds 0 and 1 (their mean evaluation return), trained in lockstep on SBX (the 2x2's new
#   cells train on SBX in groups: sb3_vic.groups, licensed by sweeps/paper/hopper_groups_check.yml);
# - the search starts from the study's entries (sweeps/paper/hopper_study_zoo.yml) and its ranges are the study
#   tuning's. The Kp 10 arm tunes the FixedGain id's entry, which the 2x2's Kp 5 arms take too, as in the study.
# Rule, written on 2026-12-19 before any trial ran: a tuned entry "changes" when the best trial is not the study's
# entry (the "(packaged)" row of tuning.md). Then hopper_2x2.yml's conf_file is this tuning's tuned.yml and its
# TD3-with-filter cell is rerun rather than copied from the study (hopper_2x2.yml says how); otherwise every cell runs
# the study's entries. DDPG takes TD3's entry (hopper_2x2.yml says why).
# Cost, estimated: ~1/3 of the trials reach 60k, so about 33k steps x 2 seeds a trial, ~8-9 min each on one core
# (the groups check ran 5 seeds at ~170 seed-steps/s a process, two side by side): 60 trials, ~4.5 h on 2 cores.
out: sweeps/tuning/hopper_2x2
algo: td3
backend: sbx
conf_file: sweeps/paper/hopper_study_zoo.yml
n_timesteps: 60000
trials: 30
startup_trials: 10
eval_freq: 10000
eval_episodes: 5
grace_period: 20000
seed: 0
seeds: [0, 1]
arms:
  - env: sb3_vic/Hopper-VariableGain-v0
  - env: sb3_vic/Hopper-FixedGain-v0
    env_kwargs: {kp: 10.0}
search:
  learning_rate: {loguniform: [3.0e-4, 3.0e-3]}
  noise_std: {uniform: [0.1, 0.5]}
  net_arch: {choice: [[64, 64], [128, 128]]}
  learning_starts: {choice: [1000, 5000]}
  train_freq: {choice: [1, 4]}
  gradient_steps: {choice: [1, -1]}

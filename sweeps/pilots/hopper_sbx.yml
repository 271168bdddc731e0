# Issue 14, point 3 ("use the fastest learner and backend that give the same result"): the hopper study's
# fixed Kp 5 arm on SBX (JAX), with the study's entries (hopper_study_zoo.yml), seeds 0-2, 150k steps, two
# side by side. SB3's side is sweeps/paper/hopper_study.yml's fixed Kp 5 seeds 0-2: final returns 236.2, 229.4 and
# 198.2, all solved, 1715-1795 s each as a pair. On the arm SBX trained SAC 2.0x faster with the same
# outcome (docs/ARM_TASK.md, section 12); on the hopper one of six SBX seeds did not hop within 60k steps
# in docs/BENCHMARKS.md's time-to-hop runs, so the hopper gets its own check.
# Rule, written before any run: the hopper study's remaining trials move to SBX (in a new out folder, the
# SB3 trials kept and reported as they are) if all three seeds' finals are solved, their median final return
# is at least 0.9x SB3's (206) and each trial took at most 0.75x SB3's time (1290 s); otherwise it stays on SB3.
# Result: finals 215.4, 201.7 and 198.6 (median 201.7, 0.88x SB3's 229.4), all solved and on all 3 grounds,
# 855, 869 and 597 s (at most 0.51x SB3's) -> the median return misses 206 by 2 %, so by the rule the hopper
# study stays on SB3 (three seeds cannot tell 201.7 from 229.4 apart; the rule asked for it before the runs).
out: sweeps/results/hopper_sbx
algo: td3
backend: sbx
conf_file: sweeps/paper/hopper_study_zoo.yml
n_timesteps: 150000
eval_freq: 10000
eval_episodes: 5
solved_threshold: 100
seeds: [0, 1, 2]
arms:
  - env: sb3_vic/Hopper-FixedGain-v0
    env_kwargs: {kp: 5.0}

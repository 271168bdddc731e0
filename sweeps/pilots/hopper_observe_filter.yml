# Issue 14, points 2 and 6: the action filter (alpha 0.15, the hopper's default) hides its state from the
# policy: each step's command is 0.85 of the last filtered action, which the observation does not hold,
# so the task is no longer Markov in what the policy sees. observe_filter=True appends that state (as
# legged-robot RL observes its last action). Hopper-VariableGain at the package's defaults, the packaged
# TD3 entry, 60k steps, seeds 0-2, as the filter's pilot.
# Baseline: sweeps/results/hopper_filter's "action_filter=0.15" arm (same id, entry, seeds and code; the
# default now): final 5 episodes, return median 50, gain chatter 0.150-0.157, every seed solved, landing
# ratio median 1.41; first hop (benchmarks/time_to_hop.py) median 22k steps.
# Rule, written before the results: observe_filter=True becomes every hopper parametrisation's default
# (the study restarting on it) if every seed is solved with a median gain chatter below 0.2 and a median
# landing ratio no higher than 1.41, and either the median final return is at least 65 (1.3x the
# baseline's) or the median first hop (time_to_hop.py, 3 seeds) comes within 16k steps; otherwise it stays
# an option, off.
out: sweeps/results/hopper_observe_filter
algo: td3
n_timesteps: 60000
seeds: [0, 1, 2]
eval_freq: 10000
eval_episodes: 5
arms:
  - env: sb3_vic/Hopper-VariableGain-v0
    env_kwargs: {observe_filter: true}

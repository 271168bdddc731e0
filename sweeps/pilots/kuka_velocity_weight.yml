# Issue 13, point 2: is standing still on the circle a local optimum because moving pays too little?
# Under the kernel reward a tool pressed still on the circle keeps 0.135 of the velocity term, and the
# scripted controller (half the commanded pace) about 0.37: the still policy's return (430 of 750
# at 190k, docs/ARM_TASK.md) is within 10 % of the scripted controller's. A velocity weight of 5 (the
# other terms 1) makes the commanded pace worth 5 and standing still 0.68.
# KukaCircleHeight, variable gains, relative map, kernel reward, seed 0, 150k; SAC (packaged entry), which
# moved more than TD3 under the same reward (sweeps/results/kuka_learners), so that one pilot tests both.
out: sweeps/results/kuka_velocity_weight
algo: sac
n_timesteps: 150000
seeds: [0]
eval_freq: 10000
eval_episodes: 5
arms:
  - env: sb3_vic/KukaCircleHeight-VariableGain-v0
    env_kwargs: {reward: kernel, velocity_weight: 5.0}

# Issue 13, point 3: does an entropy-driven learner leave the "press still on the circle" optimum that
# TD3 finds (docs/ARM_TASK.md, section 2)? KukaCircleHeight, variable gains, the relative map (the arm's
# default), the kernel reward, seed 0, 150k steps; the packaged SAC entry ([64, 64], as TD3's).
# Compare with sweeps/results/kuka_reward_shape (TD3, same env, seed 0) at the same steps.
out: sweeps/results/kuka_learners
algo: sac
n_timesteps: 150000
seeds: [0]
eval_freq: 10000
eval_episodes: 5
arms:
  - env: sb3_vic/KukaCircleHeight-VariableGain-v0
    env_kwargs: {reward: kernel}

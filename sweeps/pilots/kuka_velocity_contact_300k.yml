# Issue 13, points 2 and 4: the velocity term paid only in contact, at the goal's budget (300k steps), 3 seeds.
# The 120k pilot (sweeps/pilots/kuka_velocity_contact.yml) gave TD3's first solved episodes on the arm (1 of 5,
# circle progress 0.16, in contact 100 %), below that pilot's rule (progress >= 0.25), with its curves
# still moving. Rule, written before these results: the shaping becomes the arm's default if at least
# 2 of 3 seeds solve at least 3 of the 5 final episodes; the goal (4 of 5 seeds) then needs 5 seeds.
# KukaCircleHeight, variable gains, relative map, kernel reward, TD3 packaged entry.
# Stopped at 140k steps (seeds 0 and 1, no trial finished) when SAC's pilot moved on pace at 120k, to give the
# machine to sweeps/pilots/kuka_sac_contact.yml; it resumes from scratch with the same command.
out: sweeps/results/kuka_velocity_contact_300k
algo: td3
n_timesteps: 300000
seeds: [0, 1, 2]
eval_freq: 10000
eval_episodes: 5
arms:
  - env: sb3_vic/KukaCircleHeight-VariableGain-v0
    env_kwargs: {reward: kernel, velocity_weight: 3.0, velocity_in_contact: true}

# Issue 13, points 2-4: SAC with the velocity term paid only in contact (weight 3), 5 seeds, 200k steps.
# Its 120k pilot (sweeps/pilots/kuka_velocity_contact.yml) met the pilot's rule: circle progress 0.86, in contact
# 100 %, circle error 3.5 cm, force error 5.0 N (0 of 5 episodes solved); TD3 on the same env made
# progress 0.16-0.19 at 120-140k. 200k steps is what fits this sitting (about 32 min a trial, two side
# by side); the issue's goal allows 300k.
# Rule, written before these results: a seed solves if its final measurement solves at least 3 of its 5
# episodes. The shaping becomes the arm's default reward, and SAC the arm's recommended learner, if at
# least 3 of 5 seeds solve; the issue's goal is met if at least 4 of 5 do (and within 30 minutes).
# KukaCircleHeight, variable gains, relative map, kernel reward, SAC packaged entry.
out: sweeps/results/kuka_sac_contact
algo: sac
n_timesteps: 200000
seeds: [0, 1, 2, 3, 4]
eval_freq: 10000
eval_episodes: 5
arms:
  - env: sb3_vic/KukaCircleHeight-VariableGain-v0
    env_kwargs: {reward: kernel, velocity_weight: 3.0, velocity_in_contact: true}

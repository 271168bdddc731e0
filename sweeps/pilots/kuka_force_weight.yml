# Issue 13, points 2 and 4: the force term's weight. At 300k the sharp kernel circled within 1.6 cm at
# 1.55x the pace but pressed 2.58 N off (sweeps/results/kuka_force_sharpness_300k), its evaluations
# swinging between pressing right and circling. Per step the velocity term is worth 3 and the force
# term 0.5: pressing 2.5 N off while circling on pace costs 0.16 of the 5 a step can earn, standing still
# 2.6, so the reward barely asks for the force. force_weight 4 makes the force term worth 2 (2.5 N off
# costs 1.26 of 6.5). Otherwise the 300k trial's env (sharpness 2 above, velocity weight 3, paid in
# contact), SAC's packaged entry, seeds 0 and 1, 300k steps.
# Rule, written before the results: run on 5 seeds at 300k if both seeds' final measurements have a
# force error below 1.5 N with circle progress >= 0.5 and contact >= 90 %, or if either seed's final
# measurement is solved in at least 3 of its 5 episodes.
out: sweeps/results/kuka_force_weight
algo: sac
n_timesteps: 300000
seeds: [0, 1]
eval_freq: 10000
eval_episodes: 5
arms:
  - env: sb3_vic/KukaCircleHeight-VariableGain-v0
    env_kwargs: {reward: kernel, velocity_weight: 3.0, velocity_in_contact: true, force_sharpness_above: 2.0,
                 force_weight: 4.0}

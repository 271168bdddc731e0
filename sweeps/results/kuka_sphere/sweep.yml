out: sweeps/results/kuka_sphere
algo: sac
n_timesteps: 300000
seeds:
- 0
- 1
eval_freq: 10000
eval_episodes: 5
arms:
- env: sb3_vic/KukaCircleHeight-VariableGain-v0
  env_kwargs:
    reward: kernel
    velocity_weight: 3.0
    velocity_in_contact: true
    force_sharpness_above: 2.0
    force_weight: 4.0
    progress_weight: 2.0
    orientation_weight: 5.0
    distance_weight: 3.0
    tool: sphere

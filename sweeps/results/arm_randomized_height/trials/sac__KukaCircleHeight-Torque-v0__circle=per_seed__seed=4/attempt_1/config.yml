algo: sac
backend: sbx
env_id: sb3_vic/KukaCircleHeight-Torque-v0
seed: 4
conf_file: /work/snap25/sb3_vic/zoo_configs/sac.yml
hyperparams_source: sac.yml's entry for sb3_vic/KukaCircleHeight-Torque-v0
env_kwargs:
  circle: 4
env_defaults:
  circle: 0
  target_force: 5.0
  angular_velocity: 1.5707963267948966
  table_height_range:
  - 0.8
  - 1.0
  friction_range: null
  stiffness_range: null
  decimation: 10
  episode_duration: 5.0
  reward: tuned
  distance_weight: null
  velocity_weight: null
  orientation_weight: null
  contact_bonus: null
  force_weight: null
  link_contact_penalty: null
  progress_weight: null
  velocity_in_contact: null
  force_sharpness_above: null
  max_joint_velocity: null
  divergence_velocity: 1000.0
  actuator: null
  tool: sphere
  action_filter: 1.0
  observe_filter: false
hyperparams:
  n_timesteps: 300000
  policy: MlpPolicy
  learning_rate: 0.001
  buffer_size: 200000
  learning_starts: 5000
  batch_size: 256
  gamma: 0.98
  tau: 0.005
  train_freq: 1
  gradient_steps: 1
  ent_coef: auto
  policy_kwargs: dict(net_arch=[64, 64])
sb3_vic_version: 0.2.0.dev0
